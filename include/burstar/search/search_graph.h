#pragma once

#include <vector>

#include "burstar/search/types.h"

namespace burstar
{
    struct Successor
    {
        StateId state;
        double cost;
    };

    /// The graph a search runs on (SMPL's split): states, their successors and edge costs. It knows nothing of
    /// the search; the search knows nothing of joints, collisions or primitives.
    class SearchGraph
    {
    public:
        virtual ~SearchGraph() = default;

        virtual StateId startState() const = 0;
        /// The single state the search must reach; goal regions are joined to it by zero-cost edges.
        virtual StateId goalState() const = 0;
        /// Number of states discovered so far; ids are below it.
        virtual std::size_t stateCount() const = 0;
        /// Appends the successors of state to out (cleared by the caller). Called once per expansion.
        virtual void successors(StateId state, std::vector<Successor> &out) = 0;
    };

    /// An estimate of the cost from a state to the goal state; 0 at the goal.
    class Heuristic
    {
    public:
        virtual ~Heuristic() = default;
        virtual double costToGo(StateId state) = 0;
    };
}  // namespace burstar
