#include "burstar/search/lattice.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <new>
#include <utility>
#include <stdexcept>

#include <boost/math/constants/constants.hpp>

#include "burstar/search/mapped_memory.h"

namespace burstar
{
    namespace
    {
        constexpr double kTwoPi = 2.0 * boost::math::constants::pi<double>();

        // A value that lies on a cell boundary by construction must not fall to the neighbouring cell
        // because of rounding; this slack is far below any useful spacing.
        constexpr double kCellSlack = 1e-9;

        // Lattices of more dimensions than this are not prefetched (a key on the stack).
        constexpr std::size_t kMaxPrefetchDimension = 32;
    }  // namespace

    void JointLattice::reset(const Joints &joints, const double *anchor, double resolution, Identity identity,
                             double keyResolution)
    {
        if (!(resolution > 0.0) || !std::isfinite(resolution))
            throw std::invalid_argument("lattice resolution must be positive and finite");
        if (identity == Identity::FirstState && (!(keyResolution > 0.0) || !std::isfinite(keyResolution)))
            throw std::invalid_argument("lattice key resolution must be positive and finite");
        joints_ = joints;
        identity_ = identity;
        dimension_ = joints.lower.size();
        size_ = 0;
        anchor_.assign(anchor, anchor + dimension_);
        if (!joints.scale.empty() && joints.scale.size() != dimension_)
            throw std::invalid_argument("lattice scale must have one entry per joint");
        const auto scaleOf = [&](std::size_t j) { return joints.scale.empty() ? 1.0 : joints.scale[j]; };
        for (std::size_t j = 0; j < dimension_; ++j)
            if (!(scaleOf(j) > 0.0) || !std::isfinite(scaleOf(j)))
                throw std::invalid_argument("lattice scale must be positive and finite");
        spacing_.resize(dimension_);
        for (std::size_t j = 0; j < dimension_; ++j)
            spacing_[j] = resolution * scaleOf(j);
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
                minCell_[j] = std::int32_t(std::ceil((joints.lower[j] - anchor[j]) / spacing_[j] - kCellSlack));
                maxCell_[j] = std::int32_t(std::floor((joints.upper[j] - anchor[j]) / spacing_[j] + kCellSlack));
            }
        }
        words_.clear();
        cells_.clear();
        values_.clear();
        onGrid_.clear();
        table_ = Slots(1024);
        oldTable_ = Slots();
        migrated_ = 0;
        scratchCell_.assign(dimension_, 0);
        target_.assign(anchor, anchor + dimension_);
        fromValues_.assign(dimension_, 0.0);
        targetFrom_ = kNoState;
        bool created = false;
        packed_ = identity_ == Identity::AnchoredGrid && packCells();
        if (identity_ == Identity::AnchoredGrid)
        {
            findOrInsert(packed_ ? keyOfWord(anchorWord()) : keyOfCell(scratchCell_.data()), &created);
            return;
        }
        // The authors' key grid (SMPL's ManipLattice): span / round(span / resolution) per bounded joint.
        for (std::size_t j = 0; j < dimension_; ++j)
            spacing_[j] = resolution * scaleOf(j);
        keySpacing_.assign(dimension_, 0.0);
        keysPerTurn_.assign(dimension_, 0);
        for (std::size_t j = 0; j < dimension_; ++j)
        {
            if (joints.wraps[j])
            {
                keysPerTurn_[j] = std::max(1, int(std::round(kTwoPi / keyResolution)));
                keySpacing_[j] = kTwoPi / keysPerTurn_[j];
            }
            else
            {
                const double span = std::abs(joints.upper[j] - joints.lower[j]);
                keySpacing_[j] = span / std::max(1, int(std::round(span / (keyResolution * scaleOf(j)))));
            }
        }
        keyOf(anchor, scratchCell_.data());
        findOrInsert(keyOfCell(scratchCell_.data()), &created, anchor);
    }

    bool JointLattice::packCells()
    {
        wordShift_.assign(dimension_, 0);
        wordMask_.assign(dimension_, 0);
        unsigned bits = 0;
        for (std::size_t j = 0; j < dimension_; ++j)
        {
            // The anchor's cell (0) lies in the range unless the anchor is outside the limits.
            if (!joints_.wraps[j] && (minCell_[j] > 0 || maxCell_[j] < 0))
                return false;
            const std::uint64_t last = joints_.wraps[j] ? std::uint64_t(cellsPerTurn_[j] - 1)
                                                        : std::uint64_t(std::int64_t(maxCell_[j]) - minCell_[j]);
            unsigned width = 0;
            while (width < 64 && (last >> width) != 0)
                ++width;
            if (width == 0)
                continue;  // one cell: no bits (and no shift of 64)
            if (bits + width > 64)
                return false;
            wordShift_[j] = bits;
            wordMask_[j] = width == 64 ? ~0ull : (1ull << width) - 1;
            bits += width;
        }
        return true;
    }

    std::uint64_t JointLattice::anchorWord() const
    {
        std::uint64_t word = 0;
        for (std::size_t j = 0; j < dimension_; ++j)
            if (!joints_.wraps[j])
                word |= std::uint64_t(-std::int64_t(minCell_[j])) << wordShift_[j];
        return word;
    }

    void JointLattice::keyOf(const double *values, std::int32_t *key) const
    {
        for (std::size_t j = 0; j < dimension_; ++j)
        {
            if (keysPerTurn_[j] > 0)
            {
                const double turned = values[j] - kTwoPi * std::floor(values[j] / kTwoPi);
                key[j] = std::int32_t((turned + 0.5 * keySpacing_[j]) / keySpacing_[j]);
                if (key[j] >= keysPerTurn_[j])
                    key[j] = 0;
            }
            else  // SMPL's truncation, which is a floor for every value inside the limits
                key[j] = std::int32_t(((values[j] - joints_.lower[j]) / keySpacing_[j]) + 0.5);
        }
    }

    bool JointLattice::moveTarget(StateId from, std::size_t joint, double displacement)
    {
        const double *origin = &values_[std::size_t(from) * dimension_];
        std::copy(origin, origin + dimension_, target_.begin());
        double &v = target_[joint];
        v += displacement;
        if (joints_.wraps[joint])
            v = std::remainder(v, kTwoPi);
        else if (v < joints_.lower[joint] || v > joints_.upper[joint])
            return false;
        return true;
    }

    StateId JointLattice::displaced(StateId from, std::size_t joint, double displacement, bool *created)
    {
        if (identity_ != Identity::FirstState)
            throw std::logic_error("JointLattice::displaced needs Identity::FirstState");
        if (!moveTarget(from, joint, displacement))
            return kNoState;
        bool isNew = false;
        keyOf(target_.data(), scratchCell_.data());
        const StateId id = findOrInsert(keyOfCell(scratchCell_.data()), &isNew, target_.data());
        if (created)
            *created = isNew;
        return id;
    }

    StateId JointLattice::insertState(const double *v)
    {
        if (identity_ != Identity::FirstState)
            throw std::logic_error("JointLattice::insertState needs Identity::FirstState");
        bool created = false;
        keyOf(v, scratchCell_.data());
        return findOrInsert(keyOfCell(scratchCell_.data()), &created, v);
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

    // SplitMix64's finaliser: a bijection, so distinct words never share a hash.
    std::uint64_t JointLattice::mix(std::uint64_t word)
    {
        word ^= word >> 30;
        word *= 0xBF58476D1CE4E5B9ull;
        word ^= word >> 27;
        word *= 0x94D049BB133111EBull;
        word ^= word >> 31;
        return word;
    }

    // Small tables from calloc; large ones in pages of their own, which need no clearing (calloc clears memory
    // it takes back from the heap, and glibc keeps freed tables of up to 32 MB on the heap).
    JointLattice::Slots::Slots(std::size_t count) : count_(count)
    {
        const std::size_t bytes = count * sizeof(Slot);
        slot_ = static_cast<Slot *>(mapped_memory::ownPages(bytes) ? mapped_memory::map(bytes)
                                                                   : std::calloc(count, sizeof(Slot)));
        if (!slot_)
            throw std::bad_alloc();
    }

    JointLattice::Slots::~Slots()
    {
        const std::size_t bytes = count_ * sizeof(Slot);
        if (mapped_memory::ownPages(bytes))
            mapped_memory::unmap(slot_, bytes);
        else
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

    StateId JointLattice::find(const Slots &slots, const Key &key, std::size_t *emptySlot) const
    {
        const std::size_t mask = slots.count() - 1;
        std::size_t slot = key.hash & mask;
        for (; slots[slot].idPlusOne != 0; slot = (slot + 1) & mask)
        {
            if (slots[slot].word != key.word)
                continue;
            const StateId id = StateId(slots[slot].idPlusOne - 1);
            if (!key.cell)
                return id;
            // Joint-wise cells: the word is their hash, which another cell may share.
            const std::int32_t *stored = &cells_[std::size_t(id) * dimension_];
            if (std::equal(key.cell, key.cell + dimension_, stored))
                return id;
        }
        if (emptySlot)
            *emptySlot = slot;
        return kNoState;
    }

    void JointLattice::place(const Slot &moved)
    {
        const std::size_t mask = table_.count() - 1;
        std::size_t slot = (packed_ ? mix(moved.word) : moved.word) & mask;
        while (table_[slot].idPlusOne != 0)
            slot = (slot + 1) & mask;
        table_[slot] = moved;
    }

    // Rehashing millions of states at once would stall the search for a quarter of a second: the new table
    // takes them over a few per insertion instead, long before it is full in its turn (it grows at twice the
    // states, a quarter of the old table's slots later).
    void JointLattice::startGrowth()
    {
        while (oldTable_.count() != 0)
            migrateSome();
        oldTable_ = std::move(table_);
        table_ = Slots(2 * oldTable_.count());
        migrated_ = 0;
    }

    void JointLattice::migrateSome()
    {
        if (oldTable_.count() == 0)
            return;
        for (int moved = 0; moved < 8 && migrated_ < oldTable_.count(); ++moved, ++migrated_)
            if (oldTable_[migrated_].idPlusOne != 0)
                place(oldTable_[migrated_]);
        if (migrated_ == oldTable_.count())
            oldTable_ = Slots();
    }

    StateId JointLattice::findOrInsert(const Key &key, bool *created, const double *v)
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
        if (key.cell)
            cells_.insert(cells_.end(), key.cell, key.cell + dimension_);
        else
            words_.push_back(key.word);
        if (identity_ == Identity::FirstState)
            values_.insert(values_.end(), v, v + dimension_);
        onGrid_.push_back(1);
        table_[slot] = {key.word, id + 1u, 0u};
        if (2 * size_ > table_.count())
            startGrowth();
        *created = true;
        return id;
    }

    inline std::int32_t JointLattice::cellOfWord(std::uint64_t word, std::size_t joint) const
    {
        return std::int32_t(std::int64_t(word >> wordShift_[joint] & wordMask_[joint]) + minCell_[joint]);
    }

    inline double JointLattice::valueOfCell(std::size_t joint, std::int32_t cell) const
    {
        const double value = anchor_[joint] + cell * spacing_[joint];
        return joints_.wraps[joint] ? std::remainder(value, kTwoPi) : value;
    }

    StateId JointLattice::neighbour(StateId from, std::size_t joint, std::int32_t steps, bool *created)
    {
        if (identity_ == Identity::FirstState)
        {
            // As the authors' code moves: the sign times (steps times the spacing).
            const double length = double(steps < 0 ? -steps : steps) * spacing_[joint];
            return displaced(from, joint, steps < 0 ? -length : length, created);
        }
        Key key{};
        if (!movedKey(from, joint, steps, scratchCell_.data(), &key))
            return kNoState;
        // The target differs from `from` in one joint's cell: the others' values are from's, made by the same
        // arithmetic from the same cells. A successor generator moves from one state many times over.
        if (targetFrom_ != from)
        {
            values(from, fromValues_.data());
            targetFrom_ = from;
        }
        std::copy(fromValues_.begin(), fromValues_.end(), target_.begin());
        target_[joint] = valueOfCell(joint, packed_ ? cellOfWord(key.word, joint) : scratchCell_[joint]);
        bool isNew = false;
        const StateId id = findOrInsert(key, &isNew);
        if (created)
            *created = isNew;
        return id;
    }

    void JointLattice::valuesOfCell(const std::int32_t *cell, double *out) const
    {
        for (std::size_t j = 0; j < dimension_; ++j)
            out[j] = valueOfCell(j, cell[j]);
    }

    void JointLattice::valuesOfWord(std::uint64_t word, double *out) const
    {
        for (std::size_t j = 0; j < dimension_; ++j)
            out[j] = valueOfCell(j, cellOfWord(word, j));
    }

    void JointLattice::prefetchNeighbour(StateId from, std::size_t joint, std::int32_t steps) const
    {
        if (identity_ != Identity::AnchoredGrid || steps == 0 || (!packed_ && dimension_ > kMaxPrefetchDimension))
            return;
        std::int32_t cell[kMaxPrefetchDimension];
        Key key{};
        if (!movedKey(from, joint, steps, cell, &key))
            return;
        __builtin_prefetch(table_.data() + (key.hash & (table_.count() - 1)));
        // While a table grows, a state not yet moved is found in the one before.
        if (oldTable_.count() != 0)
            __builtin_prefetch(oldTable_.data() + (key.hash & (oldTable_.count() - 1)));
    }

    bool JointLattice::movedKey(StateId from, std::size_t joint, std::int32_t steps, std::int32_t *cell,
                                Key *key) const
    {
        assert(onGrid_[from] && "an off-grid state has no cell to move from");
        if (packed_)
        {
            std::uint64_t word = 0;
            if (!movedWord(words_[from], joint, steps, &word))
                return false;
            *key = keyOfWord(word);
            return true;
        }
        if (!movedCell(from, joint, steps, cell))
            return false;
        *key = keyOfCell(cell);
        return true;
    }

    bool JointLattice::movedWord(std::uint64_t word, std::size_t joint, std::int32_t steps, std::uint64_t *out) const
    {
        const std::uint64_t mask = wordMask_[joint];
        std::int64_t c = std::int64_t(word >> wordShift_[joint] & mask);
        if (cellsPerTurn_[joint] > 0)
        {
            c = (c + steps) % cellsPerTurn_[joint];
            if (c < 0)
                c += cellsPerTurn_[joint];
        }
        else
        {
            c += steps;
            if (c < 0 || c > std::int64_t(maxCell_[joint]) - minCell_[joint])
                return false;
        }
        *out = (word & ~(mask << wordShift_[joint])) | std::uint64_t(c) << wordShift_[joint];
        return true;
    }

    bool JointLattice::movedCell(StateId from, std::size_t joint, std::int32_t steps, std::int32_t *out) const
    {
        const std::int32_t *origin = &cells_[std::size_t(from) * dimension_];
        std::copy(origin, origin + dimension_, out);
        std::int32_t &c = out[joint];
        if (cellsPerTurn_[joint] > 0)
        {
            c = (c + steps) % cellsPerTurn_[joint];
            if (c < 0)
                c += cellsPerTurn_[joint];
            return true;
        }
        c += steps;
        return c >= minCell_[joint] && c <= maxCell_[joint];
    }

    StateId JointLattice::addOffGrid(const double *v)
    {
        const auto id = StateId(size_++);
        const std::size_t index = values_.size() / dimension_;
        if (identity_ == Identity::AnchoredGrid && index > std::numeric_limits<std::uint32_t>::max())
            throw std::length_error("JointLattice: too many off-grid states");
        if (packed_)
            words_.push_back(index);
        else
        {
            cells_.insert(cells_.end(), dimension_, 0);
            cells_[std::size_t(id) * dimension_] = std::int32_t(std::uint32_t(index));
        }
        values_.insert(values_.end(), v, v + dimension_);
        onGrid_.push_back(0);
        return id;
    }

    double JointLattice::bytesPerState() const
    {
        if (size_ == 0)
            return 0.0;
        const double cell = packed_ ? double(sizeof(std::uint64_t)) : double(dimension_ * sizeof(std::int32_t));
        const double perState = cell + double(values_.size() * sizeof(double)) / double(size_) + sizeof(char);
        return perState + double((table_.count() + oldTable_.count()) * sizeof(Slot)) / double(size_);
    }
}  // namespace burstar
