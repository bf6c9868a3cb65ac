#pragma once

#include <algorithm>
#include <cstdint>
#include <vector>

#include "burstar/search/types.h"
#include "burstar/search/grow_array.h"

namespace burstar
{
    /// A joint-space lattice: the grid of spacing `resolution` on every joint, anchored at the start, plus any
    /// number of off-grid states (goals). A grid state's identity is its integer cell; its joint values are
    /// anchor + cell * spacing, exactly, so that long sequences of moves do not drift. A joint that wraps
    /// around takes the largest spacing <= resolution that divides the turn evenly, so that its grid closes.
    ///
    /// Storage is flat (cells in contiguous arrays) with an open-addressing hash from cells to ids: inserting a
    /// state costs no allocation beyond amortised growth of those arrays. A grid state's joint values are not
    /// stored but computed from its cell when asked for (values()): they are most of a state's bytes, and a
    /// search of millions of states pays for every byte in page faults and cache misses. Neither growth
    /// stalls an insertion: the arrays grow by remapping (GrowArray) and a full hash table moves its states to
    /// its successor a few per insertion. Where every cell of the grid fits in one 64-bit word (7 joints of
    /// up to 512 cells, say), a state's cell is kept as that word, and its hash slot holds it: finding a state
    /// reads its slot only, not the state (a cache miss per lookup in a lattice of millions).
    ///
    /// With Identity::FirstState the lattice is the authors' (SMPL's ManipLattice, emulated): a move of `steps`
    /// cells adds steps * spacing to the joint values of the state it starts from; the result is identified by
    /// its cell on a finer key grid (1 degree: span / round(span / 1 deg) per bounded joint, counted from its
    /// lower limit), and a key cell keeps the joint values of the first state that reached it. States then lie
    /// on the spacing grid anchored at the start up to rounding, except those made by insertState().
    class JointLattice
    {
    public:
        enum class Identity
        {
            AnchoredGrid,  ///< burstar's: a state is a cell of the spacing grid, its values computed from it
            FirstState     ///< the authors': a key cell, holding the values of the first state that reached it
        };

        struct Joints
        {
            std::vector<double> lower;
            std::vector<double> upper;
            std::vector<char> wraps;
            /// Per joint that does not wrap: its spacing (and FirstState key spacing) in units of the
            /// resolution, for dimensions measured in other units (a rigid body's position). Empty: all 1.
            std::vector<double> scale;
        };

        JointLattice() = default;

        /// Clears all states and lays the grid at `anchor` with the given spacing; the anchor becomes state 0.
        /// keyResolution is the key grid's spacing of Identity::FirstState.
        void reset(const Joints &joints, const double *anchor, double resolution,
                   Identity identity = Identity::AnchoredGrid, double keyResolution = 0.017453292519943295);

        std::size_t dimension() const { return dimension_; }
        std::size_t size() const { return size_; }
        double spacing(std::size_t joint) const { return spacing_[joint]; }
        const Joints &joints() const { return joints_; }
        Identity identity() const { return identity_; }

        /// Joint values of a state: where the lattice keeps them (off-grid states, and every state of
        /// Identity::FirstState) a pointer to them, valid until the lattice changes; else they are computed from the
        /// state's cell into buffer (dimension() long), and buffer is returned.
        const double *values(StateId id, double *buffer) const
        {
            if (identity_ == Identity::FirstState)
                return &values_[std::size_t(id) * dimension_];
            if (!onGrid_[id])
                return &values_[keptIndex(id) * dimension_];
            if (packed_)
                valuesOfWord(words_[id], buffer);
            else
                valuesOfCell(&cells_[std::size_t(id) * dimension_], buffer);
            return buffer;
        }
        /// The same, always copied to out.
        void copyValues(StateId id, double *out) const
        {
            const double *v = values(id, out);
            if (v != out)
                std::copy(v, v + dimension_, out);
        }
        bool onGrid(StateId id) const { return onGrid_[id] != 0; }
        /// Whether cells are kept as single words (see the class comment); else as joint-wise cells, found by hash.
        bool packsCells() const { return packed_; }

        /// The grid state `steps` cells from `from` along `joint` (from must be on the grid). Returns kNoState
        /// when the move leaves the joint limits; *created tells whether the state is new.
        StateId neighbour(StateId from, std::size_t joint, std::int32_t steps, bool *created = nullptr);
        /// Identity::FirstState only: the state reached by moving `from` by `displacement` radians (metres)
        /// along `joint`, whether or not that is a whole number of cells.
        StateId displaced(StateId from, std::size_t joint, double displacement, bool *created = nullptr);
        /// The joint values the last neighbour() or displaced() moved to: those of the state it returned on
        /// an anchored grid; with Identity::FirstState the values the move reached, which may differ from
        /// those the state keeps. Valid until the next call that changes the lattice.
        const double *target() const { return target_.data(); }
        /// Identity::FirstState only: the state of the key cell of these values, made with them if new.
        StateId insertState(const double *values);

        /// Asks the memory system for the hash slot of the grid state `steps` cells from `from` along `joint`,
        /// so that a neighbour() call soon after finds it in cache: a successor generator calls it for all its
        /// moves before it makes them, and their cache misses overlap instead of following one another.
        void prefetchNeighbour(StateId from, std::size_t joint, std::int32_t steps) const;
        /// Asks for what values() and neighbour() read of the state itself.
        void prefetchState(StateId id) const
        {
            if (id >= size_)
                return;
            __builtin_prefetch(&onGrid_[id]);
            if (packed_)
                __builtin_prefetch(&words_[id]);
            else if (identity_ == Identity::AnchoredGrid)
                __builtin_prefetch(&cells_[std::size_t(id) * dimension_]);
            else
                __builtin_prefetch(&values_[std::size_t(id) * dimension_]);
        }

        /// Adds an off-grid state with these exact joint values (a goal, for instance).
        StateId addOffGrid(const double *values);

        /// Bytes of lattice storage per state (cells, values, hash slots), for memory reporting.
        double bytesPerState() const;

    private:
        /// Open-addressing hash slots of 16 bytes, all zero when empty: the cell's word where cells are packed,
        /// else the cell's 64-bit hash, and the state's id + 1. A probe that meets another cell's slot tells it
        /// from the word, without reading that state. A new table costs nothing to clear: small ones come from
        /// calloc, large ones are pages of their own (mapped_memory.h), the system's zero pages until written.
        /// The count is a power of two.
        struct Slot
        {
            std::uint64_t word;
            std::uint32_t idPlusOne;
            std::uint32_t unused;
        };
        class Slots
        {
        public:
            Slots() = default;
            explicit Slots(std::size_t count);
            ~Slots();
            Slots(Slots &&other) noexcept;
            Slots &operator=(Slots &&other) noexcept;
            Slots(const Slots &) = delete;
            Slots &operator=(const Slots &) = delete;
            std::size_t count() const { return count_; }
            Slot &operator[](std::size_t i) { return slot_[i]; }
            const Slot &operator[](std::size_t i) const { return slot_[i]; }
            const Slot *data() const { return slot_; }

        private:
            Slot *slot_{nullptr};
            std::size_t count_{0};
        };

        // A cell as the table knows it: its word (the packed cell, or the hash of the joint-wise cell in
        // `cell`), and the hash that places it.
        struct Key
        {
            std::uint64_t word;
            std::uint64_t hash;
            const std::int32_t *cell;  ///< joint-wise cells only
        };
        static std::uint64_t mix(std::uint64_t word);
        std::uint64_t hash(const std::int32_t *cell) const;
        Key keyOfCell(const std::int32_t *cell) const
        {
            const std::uint64_t h = hash(cell);
            return {h, h, cell};
        }
        Key keyOfWord(std::uint64_t word) const { return {word, mix(word), nullptr}; }

        /// values: Identity::FirstState, the values a new state keeps; unused on an anchored grid.
        StateId findOrInsert(const Key &key, bool *created, const double *values = nullptr);
        /// The state with this key in slots, or kNoState and (emptySlot) where it would go.
        StateId find(const Slots &slots, const Key &key, std::size_t *emptySlot) const;
        void place(const Slot &slot);
        void startGrowth();
        void migrateSome();

        // Identity::FirstState: target_ becomes from's values moved along joint; false outside the limits.
        bool moveTarget(StateId from, std::size_t joint, double displacement);
        void keyOf(const double *values, std::int32_t *key) const;
        // Anchored grid: the key of the cell `steps` cells from `from` along `joint` (joint-wise cells are made in
        // `cell`, dimension() long); false when that leaves the limits.
        bool movedKey(StateId from, std::size_t joint, std::int32_t steps, std::int32_t *cell, Key *key) const;
        bool movedCell(StateId from, std::size_t joint, std::int32_t steps, std::int32_t *out) const;
        bool movedWord(std::uint64_t word, std::size_t joint, std::int32_t steps, std::uint64_t *out) const;
        // Anchored grid: the joint values of a cell, every one made by valueOfCell so that all agree bit for bit.
        double valueOfCell(std::size_t joint, std::int32_t cell) const;
        void valuesOfCell(const std::int32_t *cell, double *out) const;
        void valuesOfWord(std::uint64_t word, double *out) const;
        // Packed cells: joint's cell in word.
        std::int32_t cellOfWord(std::uint64_t word, std::size_t joint) const;
        std::size_t keptIndex(StateId offGrid) const
        {
            if (packed_)
                return std::size_t(words_[offGrid]);
            return std::size_t(std::uint32_t(cells_[std::size_t(offGrid) * dimension_]));
        }
        // Whether every cell of the anchored grid fits in a word; if so, lays out the words.
        bool packCells();
        std::uint64_t anchorWord() const;  ///< packed cells: the anchor's word

        Joints joints_;
        Identity identity_{Identity::AnchoredGrid};
        std::vector<double> keySpacing_;          ///< Identity::FirstState: key cell size per joint
        std::vector<std::int32_t> keysPerTurn_;   ///< Identity::FirstState, wrapping joints: key cells per turn
        std::size_t dimension_{0};
        std::size_t size_{0};
        std::vector<double> anchor_;
        std::vector<double> spacing_;
        std::vector<std::int32_t> cellsPerTurn_;  ///< wrapping joints only, else 0
        std::vector<std::int32_t> minCell_;       ///< cell range inside the limits, non-wrapping joints
        std::vector<std::int32_t> maxCell_;
        bool packed_{false};
        std::vector<unsigned> wordShift_;         ///< packed cells: where each joint's cell - minCell sits
        std::vector<std::uint64_t> wordMask_;     ///< packed cells: its bits, before the shift
        // Per-state arrays grow without copying (GrowArray): a copy of this size would stall the search.
        GrowArray<std::uint64_t> words_;          ///< packed cells: each state's word
        GrowArray<std::int32_t> cells_;           ///< cells not packed: each state's cell
        /// Kept joint values: Identity::FirstState, every state's (at id * dimension()); on an anchored grid, the
        /// off-grid states' only, in the order they were added; an off-grid state has no cell, and its word (its
        /// first joint-wise cell) holds its index here.
        GrowArray<double> values_;
        GrowArray<char> onGrid_;
        Slots table_;
        Slots oldTable_;           ///< while growing: the table before, whose states move to table_
        std::size_t migrated_{0};  ///< slots of oldTable_ below this have moved to table_
        std::vector<std::int32_t> scratchCell_;
        std::vector<double> target_;
        std::vector<double> fromValues_;  ///< the values of targetFrom_, the grid state neighbour() last moved from
        StateId targetFrom_{kNoState};
    };
}  // namespace burstar
