#pragma once

#include <vector>

#include <Eigen/Core>

namespace burstar
{
    /// A binary tree of bounding spheres over a set of spheres, built the way SMPL's robot collision model
    /// builds the tree of each link (the authors' code; burstar's emulation of it, docs/algorithm.md): a node
    /// over several spheres splits them at their centroid along the longest axis of their centres' bounding box
    /// (in halves when one side would be empty), and its sphere is the smaller of two: centred at the centroid
    /// and reaching the farthest sphere, or the smallest sphere holding its two children. Either way a node
    /// holds every sphere below it (not always its child nodes' spheres), so where a node is clear, so are they.
    ///
    /// Centres are in whatever frame the caller uses (a link's frame); the tree is immutable once built.
    class SphereHierarchy
    {
    public:
        struct Node
        {
            Eigen::Vector3d centre{Eigen::Vector3d::Zero()};
            double radius{0.0};
            int left{-1};    ///< children; -1 for a leaf
            int right{-1};
            int sphere{-1};  ///< for a leaf: the index of its sphere in the input
            bool leaf() const { return left < 0; }
        };

        SphereHierarchy() = default;
        /// centres and radii are parallel; an empty set gives an empty tree.
        SphereHierarchy(const std::vector<Eigen::Vector3d> &centres, const std::vector<double> &radii);

        bool empty() const { return nodes_.empty(); }
        int rootIndex() const { return root_; }
        const Node &root() const { return nodes_[std::size_t(root_)]; }
        const Node &node(int index) const { return nodes_[std::size_t(index)]; }
        const std::vector<Node> &nodes() const { return nodes_; }

    private:
        int build(std::vector<int>::iterator first, std::vector<int>::iterator last,
                  const std::vector<Eigen::Vector3d> &centres, const std::vector<double> &radii);

        std::vector<Node> nodes_;
        int root_{-1};
    };
}  // namespace burstar
