#pragma once

#include <cstdint>
#include <vector>

#include <Eigen/Core>

#include "burstar/scene/scene.h"

namespace burstar
{
    /// A Euclidean distance field on a voxel grid, as SMPL builds it for the authors' planner (burstar's
    /// emulation of their collision model; docs/algorithm.md, `clearance_model = voxel`):
    ///
    /// - cubic cells of side `resolution` over the box [minCorner, maxCorner]: n = round(size / resolution)
    ///   cells per axis, centred at minCorner + k * resolution, k = 0 .. n - 1;
    /// - a box obstacle is voxelized as its surface, triangle by triangle, with the conservative test of Huang,
    ///   Yagel, Filippov and Kurzion (1998): a cell is occupied when its centre lies within sqrt(3)/2 cells of
    ///   a triangle's corner or edge, or within the triangle's slab of half-thickness about half a cell. For a
    ///   point outside the box this gives the distances of a filled box whose faces are moved to the nearest
    ///   cell centres (up to half a cell outwards). Spheres and cylinders are voxelized filled, every cell
    ///   whose centre lies within sqrt(3)/2 cells of the solid;
    /// - the cells just outside the grid count as occupied too (SMPL's border cells);
    /// - a cell's value is the distance between its centre and the centre of the nearest occupied cell, at
    ///   most maxDistance (rounded up to whole cells);
    /// - a query point takes the value of the cell whose centre is nearest to it; a point outside the grid
    ///   reads 0 (in collision).
    ///
    /// Immutable once built and safe to share between threads.
    class VoxelDistanceField
    {
    public:
        struct Options
        {
            double resolution{0.02};  ///< cell side, metres
            double maxDistance{1.0};  ///< values are capped here, metres
        };

        VoxelDistanceField(const std::vector<Obstacle> &obstacles, const Eigen::Vector3d &minCorner,
                           const Eigen::Vector3d &maxCorner, const Options &options);

        /// The value of the cell nearest to p (SMPL's rounding), 0 outside the grid.
        double distance(const Eigen::Vector3d &p) const
        {
            const int x = cellIndex(p.x(), 0), y = cellIndex(p.y(), 1), z = cellIndex(p.z(), 2);
            if (x < 0 || y < 0 || z < 0 || x >= cells_[0] || y >= cells_[1] || z >= cells_[2])
                return 0.0;
            return root_[squared_[index(x, y, z)]];
        }

        const Eigen::Vector3i &cells() const { return cells_; }
        const Eigen::Vector3d &origin() const { return origin_; }
        double resolution() const { return resolution_; }
        /// The cap in whole cells: values are resolution * sqrt(d2) with d2 <= capCells^2.
        int capCells() const { return capCells_; }

        /// Grid access by cell index (0 .. cells() - 1 per axis), for tests and pictures.
        bool occupied(int x, int y, int z) const { return occupied_[index(x, y, z)] != 0; }
        double cellValue(int x, int y, int z) const { return root_[squared_[index(x, y, z)]]; }
        Eigen::Vector3d centre(int x, int y, int z) const
        {
            return origin_ + resolution_ * Eigen::Vector3d(double(x), double(y), double(z));
        }
        std::size_t occupiedCount() const;

    private:
        std::size_t index(int x, int y, int z) const
        {
            return (std::size_t(z) * std::size_t(cells_[1]) + std::size_t(y)) * std::size_t(cells_[0]) +
                   std::size_t(x);
        }
        // SMPL's world-to-grid rounding: int(((value - (origin - res)) / res) + 0.5) - 1.
        int cellIndex(double value, int axis) const
        {
            return int(inverseResolution_ * (value - (origin_[axis] - resolution_)) + 0.5) - 1;
        }
        // The voxel index whose centre is nearest to value, as SMPL's voxelizer discretizes (floor).
        int voxelIndex(double value, int axis) const;

        void voxelizeTriangle(const Eigen::Vector3d &a, const Eigen::Vector3d &b, const Eigen::Vector3d &c);
        void voxelizeSolid(const Obstacle &obstacle);
        void computeDistances();

        Eigen::Vector3d origin_;
        Eigen::Vector3i cells_;
        double resolution_;
        double inverseResolution_;
        int capCells_;
        std::vector<std::uint8_t> occupied_;
        std::vector<std::uint32_t> squared_;  ///< squared distance in cells, capped
        std::vector<double> root_;            ///< resolution * sqrt(d2) for every d2 up to the cap
    };
}  // namespace burstar
