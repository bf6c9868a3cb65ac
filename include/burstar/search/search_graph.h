#pragma once

#include <cstdint>
#include <vector>

#include "burstar/search/types.h"

namespace burstar
{
    /// What a graph says about an edge it gives without having checked it (a lazy edge): its own description,
    /// handed back to SearchGraph::edgeValid when the search needs the answer. kCheckedEdge marks an edge known
    /// to be valid.
    using EdgeToken = std::uint32_t;
    constexpr EdgeToken kCheckedEdge = 0;

    struct Successor
    {
        StateId state;
        double cost;
        /// kCheckedEdge, or the graph's token of an edge not checked yet: the search calls edgeValid before any
        /// path through it counts.
        EdgeToken pending{kCheckedEdge};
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
        /// Appends the successors of state to out (cleared by the caller). Called once per expansion. An edge may
        /// be given unchecked (Successor::pending), with the cost it has if it is valid.
        virtual void successors(StateId state, std::vector<Successor> &out) = 0;
        /// Whether the edge that successors(from, ...) gave to `to` with this token is valid. The search asks only
        /// about edges it is about to rely on, and may ask again about one (after a state's re-expansion). A graph
        /// that gives no pending edges is never asked; this one throws std::logic_error.
        virtual bool edgeValid(StateId from, StateId to, EdgeToken token);
        /// A hint that successors(state) comes next: the graph may ask the memory system for what that reads, so
        /// that its cache misses overlap the search's own work in between. No effect on results.
        virtual void prefetch(StateId state) const { (void)state; }
    };

    /// An estimate of the cost from a state to the goal state; 0 at the goal.
    class Heuristic
    {
    public:
        virtual ~Heuristic() = default;
        virtual double costToGo(StateId state) = 0;
    };
}  // namespace burstar
