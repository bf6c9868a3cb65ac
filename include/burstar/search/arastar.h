#pragma once

#include <cstdint>
#include <functional>
#include <limits>
#include <vector>

#include "burstar/search/grow_array.h"
#include "burstar/search/pending_edges.h"
#include "burstar/search/search_graph.h"

namespace burstar
{
    /// Anytime Repairing A* (Likhachev, Gordon, Thrun 2003) as the paper's Algorithms 1-2 and the authors' code
    /// run it: a sequence of weighted-A* searches with keys f = g + eps * h, each ending when min f >= g(goal);
    /// after each improvement eps drops by a step down to the final value, states improved after their
    /// expansion (INCONS) re-enter OPEN and OPEN is re-keyed. The search can be interrupted at any expansion and
    /// resumed later.
    ///
    /// Edges the graph gives unchecked (Successor::pending) are taken as Lazy Weighted A* takes them (Cohen,
    /// Phillips and Likhachev 2014): each is kept with the cost of the path through it, a state's key is made of
    /// the cheaper of its g and its cheapest pending edge, and when a state comes off OPEN through a pending edge
    /// the graph checks that edge first; a valid one makes the state's g, an invalid one is dropped and the state
    /// goes back with its next-best cost. g, parents, the goal's cost and path() stand on checked edges only, so
    /// each iteration is within eps of the best path of the graph of valid edges, as without lazy edges. A graph
    /// that gives none is searched exactly as before.
    class ARAStar
    {
    public:
        enum class TieBreak
        {
            /// Among equal f, the smaller h first: deeper states, fewer expansions. Deterministic.
            SmallerHeuristic,
            /// f alone, with the sift rules of SMPL's binary heap (the authors' code): reproduces their order.
            None
        };

        struct Options
        {
            double initialEpsilon{10.0};
            double epsilonStep{1.0};
            double finalEpsilon{1.0};
            TieBreak tieBreak{TieBreak::SmallerHeuristic};
            /// Truncate eps * h to an integer, as SMPL's unsigned keys do (the paper preset's integer costs).
            bool truncateInflatedHeuristic{false};
            /// Reopen INCONS as SMPL's ARA* does (the authors' code): at the start of an iteration each state of
            /// INCONS, in the order it went there, is pushed onto OPEN with the key it last had there (rising
            /// past equal keys), before all of OPEN is re-keyed and rebuilt; and a state improved twice after its
            /// expansion goes to INCONS twice (SMPL never marks it), so it can be expanded twice in the next
            /// iteration. Otherwise INCONS joins OPEN in one piece, each state once.
            bool smplIncons{false};
        };

        enum class Outcome
        {
            Solved,       ///< this iteration ended with a path within eps of the best in the graph
            Exhausted,    ///< OPEN ran empty: the goal is unreachable in this graph
            Interrupted,  ///< the stop function said stop
        };

        ARAStar(SearchGraph &graph, Heuristic &heuristic);

        /// Forgets all search data and starts from the graph's start state with these options.
        void reset(const Options &options);

        /// Runs the current iteration until it improves the solution, exhausts OPEN, or stop() returns true.
        /// stop is polled once before every expansion, and every few thousand states while OPEN is re-keyed.
        Outcome search(const std::function<bool()> &stop);

        /// Uses another heuristic from the next iteration on (call before nextIteration()); the g-values found so
        /// far stay, as they are costs of real paths.
        void replaceHeuristic(Heuristic &heuristic);

        /// Lowers eps by one step (not below the final value) and prepares the next iteration. The re-keying of
        /// OPEN this needs (every key changes with eps) is done by the next search(), which polls stop while it
        /// runs: with millions of states in OPEN it takes tens of milliseconds, too long to hold up a stop.
        void nextIteration();

        double epsilon() const { return epsilon_; }
        /// True once an iteration at the final eps has succeeded: the solution is optimal in the graph
        /// (for an admissible heuristic).
        bool finished() const { return finished_; }
        double goalCost() const;
        std::uint64_t expansions() const { return expansions_; }
        std::uint64_t iterations() const { return iterations_; }
        /// Pending edges checked (SearchGraph::edgeValid calls), and how many of them were valid.
        std::uint64_t pendingChecks() const { return pendingChecks_; }
        std::uint64_t pendingValid() const { return pendingValid_; }

        /// States from start to goal along the best path found; empty when none.
        std::vector<StateId> path() const;

        /// Every expanded state, in the order of its first expansion (for pictures of the search).
        const std::vector<StateId> &expansionOrder() const { return expansionOrder_; }
        /// Every expansion in order, re-expansions in later iterations included (recorded with the above).
        const std::vector<StateId> &expansionSequence() const { return expansionSequence_; }
        void recordExpansions(bool record) { recordExpansions_ = record; }

        /// Bytes of search data per state, for memory reporting.
        static constexpr std::size_t bytesPerState() { return sizeof(Node); }
        /// Bytes held for pending edges (0 unless the graph gives them).
        std::size_t pendingBytes() const { return pending_.bytes(); }

    private:
        struct Key
        {
            double f;
            double tie;
        };
        struct Node
        {
            double g{kInfiniteCost};
            double h{-1.0};  ///< < 0 until first computed
            StateId parent{kNoState};
            std::uint32_t heapIndex{kNotInHeap};
            std::uint32_t closedIn{0};  ///< iteration number in which it was expanded, 0 if not
            bool inIncons{false};
        };
        static constexpr std::uint32_t kNotInHeap = std::numeric_limits<std::uint32_t>::max();

        Node &node(StateId id);
        double heuristic(StateId id);
        Key key(StateId id);
        static bool less(const Key &a, const Key &b) { return a.f < b.f || (a.f == b.f && a.tie < b.tie); }

        /// The cheaper of a state's g and its cheapest pending edge: the cost its key is made of.
        double bestCost(StateId id) const;
        /// Whether a state's cheapest pending edge is cheaper than its g.
        bool pendingFirst(StateId id) const { return pending_.used() && pending_.bestCost(id) < nodes_[id].g; }
        /// A state just off OPEN through a pending edge: the graph checks that edge. True when the state is to be
        /// expanded now (the edge is valid); otherwise it is back in OPEN with its next-best cost, or out of it.
        bool settlePending(StateId state);
        /// Keeps a pending edge from the state being expanded, and queues its end as an improved successor.
        void offerPending(StateId from, const Successor &successor, double cost);

        void heapPush(StateId id);
        void heapPush(StateId id, const Key &k);
        void rememberKey(StateId id, double f);
        void heapSiftUp(std::uint32_t index);
        void heapSiftDown(std::uint32_t index);
        StateId heapPop();
        /// Goes on with the re-keying nextIteration() asked for: the new keys, then Floyd's heap construction,
        /// polling stop between blocks of states. False when stopped before the end; the next call resumes.
        bool continueRekey(const std::function<bool()> &stop);

        enum class Rekey
        {
            Done,
            Keys,     ///< keys of heap_[rekeyCursor_ ..] still to compute
            Heapify,  ///< heap positions below rekeyCursor_ still to sift down
        };

        SearchGraph &graph_;
        Heuristic *heuristic_;
        Options options_;
        double epsilon_{1.0};
        bool finished_{false};
        std::uint32_t iteration_{1};
        std::uint64_t expansions_{0};
        std::uint64_t iterations_{0};
        std::uint64_t pendingChecks_{0};
        std::uint64_t pendingValid_{0};
        PendingEdges pending_;
        // Per-state arrays grow without copying (GrowArray): a copy of this size would stall the search.
        GrowArray<Node> nodes_;
        GrowArray<StateId> heap_;
        GrowArray<Key> heapKeys_;  ///< parallel to heap_, so that sifting reads contiguous keys
        GrowArray<StateId> incons_;
        GrowArray<double> lastKey_;  ///< Options::smplIncons: per state, the key it last had in OPEN
        std::vector<Successor> successors_;
        std::vector<StateId> expansionOrder_;
        std::vector<StateId> expansionSequence_;
        bool recordExpansions_{false};
        Rekey rekey_{Rekey::Done};
        std::size_t rekeyCursor_{0};
    };
}  // namespace burstar
