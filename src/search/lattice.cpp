#include "burstar/search/lattice.h"

#include <cmath>
#include <stdexcept>

#include <boost/math/constants/constants.hpp>

namespace burstar
{
    namespace
    {
        constexpr double kTwoPi = 2.0 * boost::math::constants::pi<double>();

        // A value that lies on a cell boundary by construction must not fall to the neighbouring cell
        // because of rounding; this slack is far below any useful spacing.
        constexpr double kCellSlack = 1e-9;
    }  // namespace

    void JointLattice::reset(const Joints &joints, const double *anchor, double resolution)
    {
        if (!(resolution > 0.0) || !std::isfinite(resolution))
            throw std::invalid_argument("lattice resolution must be positive and finite");
        joints_ = joints;
        dimension_ = joints.lower.size();
        size_ = 0;
        anchor_.assign(anchor, anchor + dimension_);
        spacing_.assign(dimension_, resolution);
        cellsPerTurn_.assign(dimension_, 0);
        minCell_.assign(dimension_, 0);
        maxCell_.assign(dimension_, 0);
        for (std::size_t j = 0; j < dimension_; ++j)
        {
            if (joints.wraps[j])
            {
                const auto cells = std::int32_t(std::max(1.0, std::ceil(kTwoPi / resolution - kCellSlack)));
                cellsPerTurn_[j] = cells;
                spacing_[j] = kTwoPi / cells;
            }
            else
            {
                minCell_[j] = std::int32_t(std::ceil((joints.lower[j] - anchor[j]) / resolution - kCellSlack));
                maxCell_[j] = std::int32_t(std::floor((joints.upper[j] - anchor[j]) / resolution + kCellSlack));
            }
        }
        cells_.clear();
        values_.clear();
        onGrid_.clear();
        table_.assign(1024, kNoState);
        scratchCell_.assign(dimension_, 0);
        bool created = false;
        findOrInsert(scratchCell_.data(), &created);
    }

    std::uint64_t JointLattice::hash(const std::int32_t *cell) const
    {
        std::uint64_t h = 0x9E3779B97F4A7C15ull;
        for (std::size_t j = 0; j < dimension_; ++j)
        {
            h ^= std::uint32_t(cell[j]);
            h *= 0xBF58476D1CE4E5B9ull;
            h ^= h >> 29;
        }
        return h;
    }

    void JointLattice::growTable()
    {
        std::vector<StateId> bigger(table_.size() * 2, kNoState);
        const std::size_t mask = bigger.size() - 1;
        for (StateId id = 0; id < size_; ++id)
        {
            if (!onGrid_[id])
                continue;
            std::size_t slot = hash(cell(id)) & mask;
            while (bigger[slot] != kNoState)
                slot = (slot + 1) & mask;
            bigger[slot] = id;
        }
        table_.swap(bigger);
    }

    StateId JointLattice::findOrInsert(const std::int32_t *key, bool *created)
    {
        const std::size_t mask = table_.size() - 1;
        std::size_t slot = hash(key) & mask;
        for (; table_[slot] != kNoState; slot = (slot + 1) & mask)
        {
            const std::int32_t *stored = cell(table_[slot]);
            std::size_t j = 0;
            while (j < dimension_ && stored[j] == key[j])
                ++j;
            if (j == dimension_)
            {
                *created = false;
                return table_[slot];
            }
        }
        const auto id = StateId(size_++);
        cells_.insert(cells_.end(), key, key + dimension_);
        for (std::size_t j = 0; j < dimension_; ++j)
        {
            double v = anchor_[j] + key[j] * spacing_[j];
            if (joints_.wraps[j])
                v = std::remainder(v, kTwoPi);
            values_.push_back(v);
        }
        onGrid_.push_back(1);
        table_[slot] = id;
        if (2 * size_ > table_.size())
            growTable();
        *created = true;
        return id;
    }

    StateId JointLattice::neighbour(StateId from, std::size_t joint, std::int32_t steps, bool *created)
    {
        const std::int32_t *origin = cell(from);
        std::copy(origin, origin + dimension_, scratchCell_.begin());
        std::int32_t &c = scratchCell_[joint];
        if (cellsPerTurn_[joint] > 0)
        {
            c = (c + steps) % cellsPerTurn_[joint];
            if (c < 0)
                c += cellsPerTurn_[joint];
        }
        else
        {
            c += steps;
            if (c < minCell_[joint] || c > maxCell_[joint])
                return kNoState;
        }
        bool isNew = false;
        const StateId id = findOrInsert(scratchCell_.data(), &isNew);
        if (created)
            *created = isNew;
        return id;
    }

    StateId JointLattice::addOffGrid(const double *v)
    {
        const auto id = StateId(size_++);
        cells_.insert(cells_.end(), dimension_, 0);
        values_.insert(values_.end(), v, v + dimension_);
        onGrid_.push_back(0);
        return id;
    }

    double JointLattice::bytesPerState() const
    {
        if (size_ == 0)
            return 0.0;
        const double perState = double(dimension_) * (sizeof(std::int32_t) + sizeof(double)) + sizeof(char);
        return perState + double(table_.size() * sizeof(StateId)) / double(size_);
    }
}  // namespace burstar
