#pragma once

#include <cstdint>
#include <limits>

#include "burstar/search/grow_array.h"
#include "burstar/search/search_graph.h"

namespace burstar
{
    /// The lazy edges into each search state that have not been checked yet (Lazy Weighted A*, Cohen, Phillips
    /// and Likhachev 2014): per state, every edge offered with the cost of the path through it, the cheapest
    /// first. A state can have thousands (the goal is offered an edge from every expanded state), so each state's
    /// edges form a skew heap, all of them in one pool: offering and taking cost O(log n) amortised and no
    /// allocation once the pool has grown.
    class PendingEdges
    {
    public:
        struct Edge
        {
            double cost;  ///< of the path from the start through parent and this edge
            StateId parent;
            EdgeToken token;
        };

        /// Forgets every edge; the memory is kept.
        void clear();
        /// Whether an edge was ever offered since clear(): until then every question has the same answer.
        bool used() const { return used_; }

        /// The cost of the cheapest edge into state, +inf when it has none.
        double bestCost(StateId state) const
        {
            const std::uint32_t root = state < root_.size() ? root_[state] : 0;
            return root ? pool_[root - 1].edge.cost : std::numeric_limits<double>::infinity();
        }
        void offer(StateId state, const Edge &edge);
        /// Removes and returns the cheapest edge into state, which must have one.
        Edge takeBest(StateId state);
        /// Drops all edges into state.
        void drop(StateId state);

        std::size_t size() const { return live_; }
        /// Bytes held, for memory reporting.
        std::size_t bytes() const { return root_.size() * sizeof(std::uint32_t) + pool_.size() * sizeof(Entry); }

    private:
        struct Entry
        {
            Edge edge;
            std::uint32_t left;  ///< pool index + 1, 0 for none; the free list runs through left
            std::uint32_t right;
        };

        std::uint32_t merge(std::uint32_t a, std::uint32_t b);
        void release(std::uint32_t entry);

        GrowArray<std::uint32_t> root_;  ///< per state, its heap's root (pool index + 1), 0 for none
        GrowArray<Entry> pool_;
        std::uint32_t free_{0};
        std::size_t live_{0};
        bool used_{false};
    };
}  // namespace burstar
