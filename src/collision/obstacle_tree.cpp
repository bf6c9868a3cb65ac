#include "obstacle_tree.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <limits>

namespace burstar
{
    namespace
    {
        // A box's centre, with 0 for an unbounded side (an obstacle of unknown bounds), so that splits stay
        // ordered.
        double centre(double lower, double upper)
        {
            const double mid = 0.5 * (lower + upper);
            return std::isfinite(mid) ? mid : 0.0;
        }
    }  // namespace

    ObstacleTree::ObstacleTree(const std::vector<std::int32_t> &obstacles,
                               const std::vector<Eigen::AlignedBox3d> &boxes)
      : obstacles_(obstacles)
    {
        assert(obstacles.size() == boxes.size() && !obstacles.empty());
        leafBoxes_.reserve(boxes.size());
        for (const Eigen::AlignedBox3d &box : boxes)
        {
            // Widened by far more than the rounding of the kernels and of the boxes themselves, so that a box
            // is never farther from a point than a kernel's distance to its obstacle: culling stays exact.
            const double size = std::max(box.min().cwiseAbs().maxCoeff(), box.max().cwiseAbs().maxCoeff());
            const double slack = 1e-9 * (1.0 + size);
            leafBoxes_.push_back({(box.min().array() - slack).matrix(), (box.max().array() + slack).matrix()});
        }
        nodes_.reserve(2 * obstacles_.size());
        nodes_.emplace_back();
        build(0, 0, static_cast<std::uint32_t>(obstacles_.size()), 0);
        buildGrid();
    }

    void ObstacleTree::buildGrid()
    {
        const auto finite = [](const Box &box) { return box.lower.allFinite() && box.upper.allFinite(); };
        Box bounds{Eigen::Vector3d::Constant(kInfinity), Eigen::Vector3d::Constant(-kInfinity)};
        for (const Box &box : leafBoxes_)
            if (finite(box))
            {
                bounds.lower = bounds.lower.cwiseMin(box.lower);
                bounds.upper = bounds.upper.cwiseMax(box.upper);
            }
        const std::size_t slots = leafBoxes_.size();
        firstCell_.assign(slots, {0, 0, 0});
        if (!finite(bounds))
        {
            // Nothing bounded: every query walks the tree.
            inverseCell_ = 0.0;
            cellStart_.assign(2, 0);
            for (std::size_t k = 0; k < slots; ++k)
                unbounded_.push_back(static_cast<std::int32_t>(k));
            return;
        }
        const Eigen::Vector3d extent = bounds.upper - bounds.lower;
        const double cell = std::max(extent.maxCoeff() / double(kGridSide), 1e-6);
        gridOrigin_ = bounds.lower;
        inverseCell_ = 1.0 / cell;
        for (int axis = 0; axis < 3; ++axis)
        {
            cells_[axis] = std::clamp<std::size_t>(std::size_t(std::ceil(extent[axis] * inverseCell_)), 1, kGridSide);
            gridLast_[axis] = double(cells_[axis] - 1);
        }
        const auto cellOf = [&](const Eigen::Vector3d &p)
        { return cellIndex(((p - gridOrigin_).array() * inverseCell_).floor().max(0.0).min(gridLast_)); };

        std::vector<CellIndex> lastCell(slots);
        cellStart_.assign(cells_[0] * cells_[1] * cells_[2] + 1, 0);
        const auto forEachCell = [&](std::size_t k, auto &&take)
        {
            for (std::int32_t z = firstCell_[k][2]; z <= lastCell[k][2]; ++z)
                for (std::int32_t y = firstCell_[k][1]; y <= lastCell[k][1]; ++y)
                    for (std::int32_t x = firstCell_[k][0]; x <= lastCell[k][0]; ++x)
                        take((std::size_t(z) * cells_[1] + std::size_t(y)) * cells_[0] + std::size_t(x));
        };
        std::vector<char> inGrid(slots, 0);
        for (std::size_t k = 0; k < slots; ++k)
        {
            if (!finite(leafBoxes_[k]))
            {
                unbounded_.push_back(static_cast<std::int32_t>(k));
                continue;
            }
            firstCell_[k] = cellOf(leafBoxes_[k].lower);
            lastCell[k] = cellOf(leafBoxes_[k].upper);
            double covered = 1.0;
            for (int axis = 0; axis < 3; ++axis)
                covered *= double(lastCell[k][axis] - firstCell_[k][axis] + 1);
            if (covered > double(kMaxCellsPerObstacle))
            {
                unbounded_.push_back(static_cast<std::int32_t>(k));
                continue;
            }
            inGrid[k] = 1;
            forEachCell(k, [&](std::size_t c) { ++cellStart_[c + 1]; });
        }
        for (std::size_t c = 1; c < cellStart_.size(); ++c)
            cellStart_[c] += cellStart_[c - 1];
        cellSlots_.resize(cellStart_.back());
        std::vector<std::uint32_t> fill(cellStart_.begin(), cellStart_.end() - 1);
        for (std::size_t k = 0; k < slots; ++k)
            if (inGrid[k])
                forEachCell(k, [&](std::size_t c) { cellSlots_[fill[c]++] = static_cast<std::uint32_t>(k); });
    }

    void ObstacleTree::build(std::uint32_t node, std::uint32_t first, std::uint32_t count, std::size_t depth)
    {
        Box bounds{leafBoxes_[first].lower, leafBoxes_[first].upper};
        auto centreOf = [this](std::uint32_t k, int axis)
        { return centre(leafBoxes_[k].lower[axis], leafBoxes_[k].upper[axis]); };
        Eigen::Vector3d lowest = Eigen::Vector3d::Constant(std::numeric_limits<double>::infinity());
        Eigen::Vector3d highest = -lowest;
        for (std::uint32_t k = first; k < first + count; ++k)
        {
            bounds.lower = bounds.lower.cwiseMin(leafBoxes_[k].lower);
            bounds.upper = bounds.upper.cwiseMax(leafBoxes_[k].upper);
            for (int axis = 0; axis < 3; ++axis)
            {
                lowest[axis] = std::min(lowest[axis], centreOf(k, axis));
                highest[axis] = std::max(highest[axis], centreOf(k, axis));
            }
        }
        nodes_[node].lower = bounds.lower;
        nodes_[node].upper = bounds.upper;
        if (count <= kLeafSize || depth + 1 >= kMaxDepth)
        {
            nodes_[node].first = first;
            nodes_[node].count = count;
            return;
        }

        // Halve at the median centre along the axis the centres spread most on.
        int axis = 0;
        (highest - lowest).maxCoeff(&axis);
        std::vector<std::uint32_t> order(count);
        for (std::uint32_t k = 0; k < count; ++k)
            order[k] = first + k;
        const std::uint32_t half = count / 2;
        std::nth_element(order.begin(), order.begin() + half, order.end(),
                         [&](std::uint32_t a, std::uint32_t b) { return centreOf(a, axis) < centreOf(b, axis); });
        std::vector<std::int32_t> obstacles(count);
        std::vector<Box> boxes(count);
        for (std::uint32_t k = 0; k < count; ++k)
        {
            obstacles[k] = obstacles_[order[k]];
            boxes[k] = leafBoxes_[order[k]];
        }
        std::copy(obstacles.begin(), obstacles.end(), obstacles_.begin() + first);
        std::copy(boxes.begin(), boxes.end(), leafBoxes_.begin() + first);

        const auto children = static_cast<std::uint32_t>(nodes_.size());
        nodes_.emplace_back();
        nodes_.emplace_back();
        nodes_[node].first = children;
        nodes_[node].count = 0;
        build(children, first, half, depth + 1);
        build(children + 1, first + half, count - half, depth + 1);
    }
}  // namespace burstar
