#include "burstar/collision/sphere_hierarchy.h"

#include <algorithm>
#include <stdexcept>

namespace burstar
{
    namespace
    {
        // The smallest sphere holding both spheres a and b.
        void enclosePair(const SphereHierarchy::Node &a, const SphereHierarchy::Node &b, Eigen::Vector3d &centre,
                         double &radius)
        {
            const Eigen::Vector3d v = b.centre - a.centre;
            const double d = v.norm();
            if (a.radius > d + b.radius)
            {
                centre = a.centre;
                radius = a.radius;
            }
            else if (b.radius > d + a.radius)
            {
                centre = b.centre;
                radius = b.radius;
            }
            else
            {
                const Eigen::Vector3d u = v.normalized();
                const Eigen::Vector3d far = b.centre + u * b.radius;
                const Eigen::Vector3d near = a.centre - u * a.radius;
                centre = 0.5 * (far + near);
                radius = 0.5 * (far - near).norm();
            }
        }
    }  // namespace

    SphereHierarchy::SphereHierarchy(const std::vector<Eigen::Vector3d> &centres, const std::vector<double> &radii)
    {
        if (centres.size() != radii.size())
            throw std::invalid_argument("SphereHierarchy: one radius per centre expected");
        if (centres.empty())
            return;
        std::vector<int> order(centres.size());
        for (std::size_t i = 0; i < order.size(); ++i)
            order[i] = int(i);
        nodes_.reserve(2 * centres.size());
        root_ = build(order.begin(), order.end(), centres, radii);
    }

    int SphereHierarchy::build(std::vector<int>::iterator first, std::vector<int>::iterator last,
                               const std::vector<Eigen::Vector3d> &centres, const std::vector<double> &radii)
    {
        const auto count = std::distance(first, last);
        if (count == 1)
        {
            Node leaf;
            leaf.centre = centres[std::size_t(*first)];
            leaf.radius = radii[std::size_t(*first)];
            leaf.sphere = *first;
            nodes_.push_back(leaf);
            return int(nodes_.size()) - 1;
        }

        Eigen::Vector3d low = centres[std::size_t(*first)], high = low, centroid = Eigen::Vector3d::Zero();
        for (auto it = first; it != last; ++it)
        {
            low = low.cwiseMin(centres[std::size_t(*it)]);
            high = high.cwiseMax(centres[std::size_t(*it)]);
            centroid += centres[std::size_t(*it)];
        }
        centroid /= double(count);
        double compactRadius = 0.0;
        for (auto it = first; it != last; ++it)
            compactRadius = std::max(compactRadius,
                                     (centres[std::size_t(*it)] - centroid).norm() + radii[std::size_t(*it)]);

        // The longest axis; ties go to the later axis, as in SMPL.
        const Eigen::Vector3d span = high - low;
        const int axis = span.x() > span.y() && span.x() > span.z() ? 0 : span.y() > span.z() ? 1 : 2;
        auto middle = std::partition(first, last,
                                     [&](int i) { return centres[std::size_t(i)][axis] < centroid[axis]; });
        if (middle == first || middle == last)
            middle = first + count / 2;
        const int left = build(first, middle, centres, radii);
        const int right = build(middle, last, centres, radii);

        Node node;
        enclosePair(nodes_[std::size_t(left)], nodes_[std::size_t(right)], node.centre, node.radius);
        if (!(node.radius < compactRadius))
        {
            node.centre = centroid;
            node.radius = compactRadius;
        }
        node.left = left;
        node.right = right;
        nodes_.push_back(node);
        return int(nodes_.size()) - 1;
    }
}  // namespace burstar
