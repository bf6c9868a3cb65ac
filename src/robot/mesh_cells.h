#pragma once

// Internal to src/robot: a mesh cut into small convex pieces ("cells") by a grid of cubes, for the sphere
// covering. A cell is a list of points whose convex hull is what the cell stands for; the hulls of all cells hold
// the mesh's surface and, for a closed mesh, its solid.

#include <cstddef>
#include <cstdint>
#include <functional>
#include <vector>

#include <Eigen/Geometry>

#include "burstar/robot/mesh.h"

namespace burstar::detail
{
    class MeshCells
    {
    public:
        /// Fine cubes of edge fineEdge; kCoarse^3 of them make a coarse cube. Surface: every triangle clipped
        /// to every fine cube (Sutherland-Hodgman), the pieces of one cube making one cell. Closed meshes also:
        /// each fine cube of a coarse cube the surface crosses, when wholly inside (the surface misses it and its
        /// centre is inside), as its 8 corners, and each crossed fine cube's corners inside the solid with its
        /// pieces (a point of the solid in a crossed cube lies on a segment between points of the surface in the
        /// cube and corners inside, so the cell's hull holds the cube's share of the solid); each coarse cube the
        /// surface misses whose centre is inside, as its 8 corners.
        MeshCells(const Mesh &mesh, double fineEdge);

        std::size_t size() const { return centroids_.size(); }
        const Eigen::Vector3d &centroid(std::size_t cell) const { return centroids_[cell]; }
        /// The largest distance of a point of the cell from its centroid.
        double radius(std::size_t cell) const { return radii_[cell]; }
        const Eigen::Vector3d *begin(std::size_t cell) const { return points_.data() + first_[cell]; }
        const Eigen::Vector3d *end(std::size_t cell) const { return points_.data() + first_[cell + 1]; }
        double fineEdge() const { return fineEdge_; }

        /// The largest distance of a point of the cell from centre.
        double reach(std::size_t cell, const Eigen::Vector3d &centre) const;

        /// Cells are kept by coarse cube ("bucket"): bucketCount() buckets, cell c in bucket(c).
        std::size_t bucketCount() const { return bucketFirst_.size() - 1; }
        std::size_t bucket(std::size_t cell) const { return bucketOf_[cell]; }

        /// Calls visit(cell) for every cell that may lie within distance of centre (a superset: whole coarse
        /// cubes), skipping the buckets whose entry in skipEmpty (when given) is 0.
        void near(const Eigen::Vector3d &centre, double distance, const std::function<void(std::size_t)> &visit,
                  const std::vector<std::size_t> *skipEmpty = nullptr) const;
        /// The sum of counts[b] over the buckets near() would visit: a bound on what it can find.
        std::size_t countNear(const Eigen::Vector3d &centre, double distance,
                              const std::vector<std::size_t> &counts) const;
        /// The number of cells in each bucket.
        std::vector<std::size_t> bucketSizes() const;

    private:
        void close();

        double fineEdge_;
        double coarseEdge_;
        Eigen::Vector3d origin_;
        Eigen::Array3i coarseCount_;
        std::vector<Eigen::Vector3d> points_;
        std::vector<std::size_t> first_{0};
        std::vector<Eigen::Vector3d> centroids_;
        std::vector<double> radii_;
        std::vector<std::size_t> bucketFirst_;  ///< cells of coarse cube b: [bucketFirst_[b], bucketFirst_[b + 1])
        std::vector<std::size_t> bucketOf_;

        /// The range of buckets along each axis within distance of centre; false when there is none.
        bool bucketRange(const Eigen::Vector3d &centre, double distance, Eigen::Array3i &low,
                         Eigen::Array3i &high) const;
    };
}  // namespace burstar::detail
