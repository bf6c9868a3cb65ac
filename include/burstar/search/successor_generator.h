#pragma once

#include <cstdint>
#include <vector>

namespace burstar
{
    class JointLattice;

    /// A lattice move: `steps` cells along one joint. `certified` moves are known to be collision-free along
    /// the whole edge (a bur spine); others must be edge-checked, except for their first `certifiedPrefix`
    /// radians, which a bur too short for the whole move still covers.
    ///
    /// A move with steps == 0 moves by `displacement` radians (metres) instead, not a whole number of cells:
    /// only lattices that keep continuous states (JointLattice::Identity::FirstState) can take it.
    struct Move
    {
        std::uint32_t joint;
        std::int32_t steps;
        bool certified;
        double certifiedPrefix{0.0};
        double displacement{0.0};
    };

    /// What makes the bur planner and the fixed-primitive planner differ: the moves out of a lattice state.
    class SuccessorGenerator
    {
    public:
        virtual ~SuccessorGenerator() = default;

        /// Appends the moves to try from the grid state with joint values q (out is cleared by the caller).
        virtual void moves(const double *q, const JointLattice &lattice, std::vector<Move> &out) = 0;
    };

    /// The baseline: +-1 cell on every joint, in the order +j0, -j0, +j1, -j1, ...; every edge is checked.
    class FixedPrimitives : public SuccessorGenerator
    {
    public:
        void moves(const double *q, const JointLattice &lattice, std::vector<Move> &out) override;
    };
}  // namespace burstar
