#pragma once

// A broadphase over obstacle bounds, built once with the world, that hands a query the obstacles whose
// axis-aligned box comes within a reach of a point: a uniform grid for short reaches (the cost of a contact check
// is then the cells it covers and what they hold), a static tree of boxes for long ones, nearest boxes first. It
// knows obstacles only by index and box, so any obstacle kind with a bounding box takes part.

#include <array>
#include <cmath>
#include <algorithm>
#include <cstdint>
#include <limits>
#include <vector>

#include <Eigen/Geometry>

namespace burstar
{
    class ObstacleTree
    {
    public:
        /// boxes[k] bounds obstacle obstacles[k]; the tree keeps its own copies.
        ObstacleTree(const std::vector<std::int32_t> &obstacles, const std::vector<Eigen::AlignedBox3d> &boxes);

        std::size_t size() const { return obstacles_.size(); }

        /// Calls visit(o) for each obstacle o whose box is nearer to point than reach() (squared distances:
        /// a box at squared distance d2 is skipped when d2 >= reach()^2), skipping skip, until a call returns
        /// true. reach() is asked again before every box, so that a query that found something near narrows the
        /// rest. True when a call did. A short reach reads the grid cells it covers; a long one walks the tree,
        /// nearer boxes first.
        template <class Reach, class Visit>
        bool visit(const Eigen::Vector3d &point, std::int32_t skip, Reach &&reach, Visit &&visit) const
        {
            const double r = reach();
            if (!(r < kInfinity) || inverseCell_ == 0.0)
                return visitTree(point, skip, reach, visit);
            // The cells the cube of half side r about point covers, clamped to the grid (in doubles first: a
            // point far outside must not overflow the indices).
            CellIndex from, to;
            double cells = 1.0;
            for (int axis = 0; axis < 3; ++axis)
            {
                const double offset = (point[axis] - gridOrigin_[axis]) * inverseCell_;
                const double low = std::min(std::max(std::floor(offset - r * inverseCell_), 0.0), gridLast_[axis]);
                const double high = std::min(std::max(std::floor(offset + r * inverseCell_), 0.0), gridLast_[axis]);
                from[axis] = static_cast<std::int32_t>(low);
                to[axis] = static_cast<std::int32_t>(high);
                cells *= high - low + 1.0;
            }
            if (cells > double(kMaxCellsPerQuery))
                return visitTree(point, skip, reach, visit);
            for (const std::int32_t slot : unbounded_)
            {
                const std::int32_t o = obstacles_[std::size_t(slot)];
                const double limit = reach();
                if (o != skip && squaredDistance(leafBoxes_[std::size_t(slot)], point) < limit * limit && visit(o))
                    return true;
            }
            for (std::int32_t z = from[2]; z <= to[2]; ++z)
                for (std::int32_t y = from[1]; y <= to[1]; ++y)
                {
                    const std::size_t row = (std::size_t(z) * cells_[1] + std::size_t(y)) * cells_[0];
                    for (std::int32_t x = from[0]; x <= to[0]; ++x)
                    {
                        const std::size_t cell = row + std::size_t(x);
                        for (std::uint32_t k = cellStart_[cell]; k < cellStart_[cell + 1]; ++k)
                        {
                            const std::uint32_t slot = cellSlots_[k];
                            // An obstacle in several of the cells is visited in the first of them only.
                            const CellIndex &first = firstCell_[slot];
                            if (std::max(first[0], from[0]) != x || std::max(first[1], from[1]) != y ||
                                std::max(first[2], from[2]) != z)
                                continue;
                            const std::int32_t o = obstacles_[slot];
                            if (o == skip)
                                continue;
                            const double limit = reach();
                            if (squaredDistance(leafBoxes_[slot], point) < limit * limit && visit(o))
                                return true;
                        }
                    }
                }
            return false;
        }

    private:
        static constexpr double kInfinity = std::numeric_limits<double>::infinity();
        static constexpr std::size_t kMaxDepth = 48;
        static constexpr std::uint32_t kLeafSize = 4;
        // A grid of at most this many cells a side; queries that would read more cells walk the tree instead,
        // and obstacles that would fill more cells are visited by every grid query.
        static constexpr std::size_t kGridSide = 64;
        static constexpr std::size_t kMaxCellsPerQuery = 512;
        static constexpr std::size_t kMaxCellsPerObstacle = 4096;
        using CellIndex = std::array<std::int32_t, 3>;

        static CellIndex cellIndex(const Eigen::Array3d &cell)
        {
            return {std::int32_t(cell[0]), std::int32_t(cell[1]), std::int32_t(cell[2])};
        }

        template <class Reach, class Visit>
        bool visitTree(const Eigen::Vector3d &point, std::int32_t skip, Reach &&reach, Visit &&visit) const
        {
            // The depth is bounded at build (kMaxDepth), and a node pushes at most its two children.
            std::array<std::pair<double, std::uint32_t>, 2 * kMaxDepth + 2> stack;
            std::size_t top = 0;
            stack[top++] = {squaredDistance(nodes_[0], point), 0};
            while (top > 0)
            {
                const auto [nodeDistance, index] = stack[--top];
                const double r = reach();
                if (nodeDistance >= r * r)
                    continue;
                const Node &node = nodes_[index];
                if (node.count > 0)
                {
                    for (std::uint32_t k = node.first; k < node.first + node.count; ++k)
                    {
                        const std::int32_t o = obstacles_[k];
                        if (o == skip)
                            continue;
                        const double limit = reach();
                        if (squaredDistance(leafBoxes_[k], point) < limit * limit && visit(o))
                            return true;
                    }
                    continue;
                }
                const double near = squaredDistance(nodes_[node.first], point);
                const double far = squaredDistance(nodes_[node.first + 1], point);
                // The nearer child on top, so that it is searched first.
                if (near <= far)
                {
                    stack[top++] = {far, node.first + 1};
                    stack[top++] = {near, node.first};
                }
                else
                {
                    stack[top++] = {near, node.first};
                    stack[top++] = {far, node.first + 1};
                }
            }
            return false;
        }

        struct Box
        {
            Eigen::Vector3d lower, upper;
        };
        // An inner node's children are nodes first and first + 1; a leaf holds obstacles_[first, first + count).
        struct Node : Box
        {
            std::uint32_t first{0}, count{0};
        };

        static double squaredDistance(const Box &box, const Eigen::Vector3d &p)
        {
            const Eigen::Vector3d below = (box.lower - p).cwiseMax(0.0);
            const Eigen::Vector3d above = (p - box.upper).cwiseMax(0.0);
            return (below + above).squaredNorm();
        }

        void build(std::uint32_t node, std::uint32_t first, std::uint32_t count, std::size_t depth);
        void buildGrid();

        std::vector<Node> nodes_;
        std::vector<std::int32_t> obstacles_;  // in leaf order: the slots
        std::vector<Box> leafBoxes_;           // slot k's box
        // The grid: cell (x, y, z) lists the slots whose box overlaps it in cellSlots_[cellStart_[c], ...[c + 1])
        // with c = (z * cells_[1] + y) * cells_[0] + x; firstCell_[k] is the lowest cell slot k overlaps.
        Eigen::Vector3d gridOrigin_{Eigen::Vector3d::Zero()};
        double inverseCell_{1.0};
        Eigen::Array3d gridLast_{Eigen::Array3d::Zero()};  // the highest cell index on each axis
        std::array<std::size_t, 3> cells_{{1, 1, 1}};
        std::vector<std::uint32_t> cellStart_, cellSlots_;
        std::vector<CellIndex> firstCell_;
        std::vector<std::int32_t> unbounded_;  // the slots no grid query may skip: unbounded or huge boxes
    };
}  // namespace burstar
