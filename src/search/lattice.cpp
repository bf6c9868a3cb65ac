#include "burstar/search/lattice.h"

#include <cmath>
#include <cstdlib>
#include <new>
#include <utility>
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
        table_ = Slots(1024);
        oldTable_ = Slots();
        migrated_ = 0;
        migrationEnd_ = 0;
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

    JointLattice::Slots::Slots(std::size_t count)
      : slot_(static_cast<StateId *>(std::calloc(count, sizeof(StateId)))), count_(count)
    {
        if (!slot_)
            throw std::bad_alloc();
    }

    JointLattice::Slots::~Slots()
    {
        std::free(slot_);
    }

    JointLattice::Slots::Slots(Slots &&other) noexcept
    {
        *this = std::move(other);
    }

    JointLattice::Slots &JointLattice::Slots::operator=(Slots &&other) noexcept
    {
        std::swap(slot_, other.slot_);
        std::swap(count_, other.count_);
        return *this;
    }

    StateId JointLattice::find(const Slots &slots, const std::int32_t *key, std::size_t *emptySlot) const
    {
        const std::size_t mask = slots.count() - 1;
        std::size_t slot = hash(key) & mask;
        for (; slots[slot] != 0; slot = (slot + 1) & mask)
        {
            const StateId id = slots[slot] - 1;
            const std::int32_t *stored = cell(id);
            std::size_t j = 0;
            while (j < dimension_ && stored[j] == key[j])
                ++j;
            if (j == dimension_)
                return id;
        }
        if (emptySlot)
            *emptySlot = slot;
        return kNoState;
    }

    void JointLattice::place(StateId id)
    {
        const std::size_t mask = table_.count() - 1;
        std::size_t slot = hash(cell(id)) & mask;
        while (table_[slot] != 0)
            slot = (slot + 1) & mask;
        table_[slot] = id + 1;
    }

    // Rehashing millions of states at once would stall the search for a quarter of a second: the new table
    // takes them over a few per insertion instead, long before it is full in its turn.
    void JointLattice::startGrowth()
    {
        while (oldTable_.count() != 0)
            migrateSome();
        oldTable_ = std::move(table_);
        table_ = Slots(2 * oldTable_.count());
        migrated_ = 0;
        migrationEnd_ = StateId(size_);
    }

    void JointLattice::migrateSome()
    {
        if (oldTable_.count() == 0)
            return;
        for (int moved = 0; moved < 4 && migrated_ < migrationEnd_; ++moved, ++migrated_)
            if (onGrid_[migrated_])
                place(migrated_);
        if (migrated_ == migrationEnd_)
            oldTable_ = Slots();
    }

    StateId JointLattice::findOrInsert(const std::int32_t *key, bool *created)
    {
        migrateSome();
        std::size_t slot = 0;
        StateId found = find(table_, key, &slot);
        if (found == kNoState && oldTable_.count() != 0)
            found = find(oldTable_, key, nullptr);
        if (found != kNoState)
        {
            *created = false;
            return found;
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
        table_[slot] = id + 1;
        if (2 * size_ > table_.count())
            startGrowth();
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
        return perState + double((table_.count() + oldTable_.count()) * sizeof(StateId)) / double(size_);
    }
}  // namespace burstar
