#include "burstar/search/arastar.h"

#include <algorithm>
#include <cmath>

namespace burstar
{
    ARAStar::ARAStar(SearchGraph &graph, Heuristic &heuristic) : graph_(graph), heuristic_(&heuristic)
    {
    }

    void ARAStar::reset(const Options &options)
    {
        options_ = options;
        epsilon_ = std::max(options.initialEpsilon, options.finalEpsilon);
        finished_ = false;
        iteration_ = 1;
        expansions_ = 0;
        iterations_ = 0;
        pendingChecks_ = 0;
        pendingValid_ = 0;
        pending_.clear();
        nodes_.clear();
        heap_.clear();
        heapKeys_.clear();
        incons_.clear();
        lastKey_.clear();
        expansionOrder_.clear();
        expansionSequence_.clear();
        rekey_ = Rekey::Done;
        rekeyCursor_ = 0;
        const StateId start = graph_.startState();
        node(start).g = 0.0;
        heapPush(start);
    }

    ARAStar::Node &ARAStar::node(StateId id)
    {
        if (id >= nodes_.size())
            nodes_.resize(std::max<std::size_t>(std::size_t(id) + 1, graph_.stateCount()));
        return nodes_[id];
    }

    double ARAStar::heuristic(StateId id)
    {
        Node &n = node(id);
        if (n.h < 0.0)
            n.h = heuristic_->costToGo(id);
        return n.h;
    }

    ARAStar::Key ARAStar::key(StateId id)
    {
        const double h = heuristic(id);
        double inflated = epsilon_ * h;
        if (options_.truncateInflatedHeuristic)
            inflated = std::floor(inflated);
        return {bestCost(id) + inflated, options_.tieBreak == TieBreak::SmallerHeuristic ? h : 0.0};
    }

    double ARAStar::bestCost(StateId id) const
    {
        const double g = nodes_[id].g;
        return pending_.used() ? std::min(g, pending_.bestCost(id)) : g;
    }

    double ARAStar::goalCost() const
    {
        const StateId goal = graph_.goalState();
        return goal < nodes_.size() ? nodes_[goal].g : kInfiniteCost;
    }

    // The heap follows SMPL's sift rules exactly (an element rises past equal keys; sinking prefers the right
    // child unless the left is strictly smaller), so that TieBreak::None reproduces the authors' order.
    void ARAStar::rememberKey(StateId id, double f)
    {
        if (!options_.smplIncons)
            return;
        if (lastKey_.size() <= id)
            lastKey_.resize(std::max<std::size_t>(std::size_t(id) + 1, nodes_.size()), 0.0);
        lastKey_[id] = f;
    }

    void ARAStar::heapPush(StateId id)
    {
        heapPush(id, key(id));
    }

    void ARAStar::heapPush(StateId id, const Key &k)
    {
        rememberKey(id, k.f);
        nodes_[id].heapIndex = std::uint32_t(heap_.size());
        heap_.push_back(id);
        heapKeys_.push_back(k);
        heapSiftUp(nodes_[id].heapIndex);
    }

    void ARAStar::heapSiftUp(std::uint32_t index)
    {
        const StateId id = heap_[index];
        const Key k = heapKeys_[index];
        while (index > 0)
        {
            const std::uint32_t parent = (index - 1) / 2;
            if (less(heapKeys_[parent], k))
                break;
            heap_[index] = heap_[parent];
            heapKeys_[index] = heapKeys_[parent];
            nodes_[heap_[index]].heapIndex = index;
            index = parent;
        }
        heap_[index] = id;
        heapKeys_[index] = k;
        nodes_[id].heapIndex = index;
    }

    void ARAStar::heapSiftDown(std::uint32_t index)
    {
        const auto count = std::uint32_t(heap_.size());
        const StateId id = heap_[index];
        const Key k = heapKeys_[index];
        for (;;)
        {
            const std::uint32_t left = 2 * index + 1;
            if (left >= count)
                break;
            const std::uint32_t right = left + 1;
            const std::uint32_t child =
                right < count && !less(heapKeys_[left], heapKeys_[right]) ? right : left;
            if (!less(heapKeys_[child], k))
                break;
            heap_[index] = heap_[child];
            heapKeys_[index] = heapKeys_[child];
            nodes_[heap_[index]].heapIndex = index;
            index = child;
        }
        heap_[index] = id;
        heapKeys_[index] = k;
        nodes_[id].heapIndex = index;
    }

    StateId ARAStar::heapPop()
    {
        const StateId top = heap_.front();
        nodes_[top].heapIndex = kNotInHeap;
        heap_.front() = heap_.back();
        heapKeys_.front() = heapKeys_.back();
        heap_.pop_back();
        heapKeys_.pop_back();
        if (!heap_.empty())
        {
            nodes_[heap_.front()].heapIndex = 0;
            heapSiftDown(0);
        }
        return top;
    }

    bool ARAStar::continueRekey(const std::function<bool()> &stop)
    {
        // A poll costs about as much as re-keying a few states; a block of them takes well under a millisecond.
        constexpr std::size_t kBlock = 4096;
        if (rekey_ == Rekey::Keys)
        {
            while (rekeyCursor_ < heap_.size())
            {
                const std::size_t end = std::min(heap_.size(), rekeyCursor_ + kBlock);
                for (; rekeyCursor_ < end; ++rekeyCursor_)
                {
                    heapKeys_[rekeyCursor_] = key(heap_[rekeyCursor_]);
                    rememberKey(heap_[rekeyCursor_], heapKeys_[rekeyCursor_].f);
                    nodes_[heap_[rekeyCursor_]].heapIndex = std::uint32_t(rekeyCursor_);
                }
                if (rekeyCursor_ < heap_.size() && stop())
                    return false;
            }
            rekey_ = Rekey::Heapify;
            rekeyCursor_ = heap_.size() / 2;
        }
        if (rekey_ == Rekey::Heapify)
        {
            while (rekeyCursor_ > 0)
            {
                const std::size_t end = rekeyCursor_ > kBlock ? rekeyCursor_ - kBlock : 0;
                while (rekeyCursor_ > end)
                    heapSiftDown(std::uint32_t(--rekeyCursor_));
                if (rekeyCursor_ > 0 && stop())
                    return false;
            }
            rekey_ = Rekey::Done;
        }
        return true;
    }

    ARAStar::Outcome ARAStar::search(const std::function<bool()> &stop)
    {
        if (rekey_ != Rekey::Done && !continueRekey(stop))
            return Outcome::Interrupted;
        const StateId goal = graph_.goalState();
        for (;;)
        {
            // The success test comes before the stop test, as in SMPL: a finished iteration is never lost.
            const double goalG = goalCost();
            // Only states the heuristic calls dead ends left (h = +inf): no path, whatever their number.
            if (heap_.empty() || (goalG == kInfiniteCost && heapKeys_.front().f == kInfiniteCost))
                return goalG < kInfiniteCost ? Outcome::Solved : Outcome::Exhausted;
            if ((heap_.front() == goal && !pendingFirst(goal)) || heapKeys_.front().f >= goalG)
            {
                ++iterations_;
                if (epsilon_ <= options_.finalEpsilon)
                    finished_ = true;
                return Outcome::Solved;
            }
            if (stop())
                return Outcome::Interrupted;

            // The top's memory is asked for before the heap is reordered, whose own misses it then overlaps.
            graph_.prefetch(heap_.front());
            const StateId state = heapPop();
            if (pendingFirst(state) && !settlePending(state))
                continue;
            Node &expanded = nodes_[state];
            if (recordExpansions_)
            {
                if (expanded.closedIn == 0)
                    expansionOrder_.push_back(state);
                expansionSequence_.push_back(state);
            }
            expanded.closedIn = iteration_;
            ++expansions_;
            const double g = expanded.g;
            // Pending edges into a state cost no less than its g once it is expanded: none can improve it.
            if (pending_.used())
                pending_.drop(state);

            successors_.clear();
            graph_.successors(state, successors_);
            // The successors' nodes are asked for at once, so that their cache misses overlap.
            for (const Successor &succ : successors_)
                if (succ.state < nodes_.size())
                    __builtin_prefetch(&nodes_[succ.state]);
            for (const Successor &succ : successors_)
            {
                Node &next = node(succ.state);
                const double candidate = g + succ.cost;
                if (!(candidate < next.g))
                    continue;
                if (succ.pending != kCheckedEdge)
                {
                    offerPending(state, succ, candidate);
                    continue;
                }
                next.g = candidate;
                next.parent = state;
                if (next.closedIn == iteration_)
                {
                    if (!next.inIncons)
                    {
                        next.inIncons = !options_.smplIncons;
                        incons_.push_back(succ.state);
                    }
                }
                else if (next.heapIndex != kNotInHeap)
                {
                    heapKeys_[next.heapIndex] = key(succ.state);
                    rememberKey(succ.state, heapKeys_[next.heapIndex].f);
                    heapSiftUp(next.heapIndex);
                }
                else
                    heapPush(succ.state);
            }
        }
    }

    bool ARAStar::settlePending(StateId state)
    {
        const PendingEdges::Edge edge = pending_.takeBest(state);
        ++pendingChecks_;
        if (graph_.edgeValid(edge.parent, state, edge.token))
        {
            ++pendingValid_;
            Node &n = nodes_[state];
            n.g = edge.cost;
            n.parent = edge.parent;
            // Its key has not changed, so it is still the least in OPEN; the goal goes back for the success test.
            if (state != graph_.goalState())
                return true;
        }
        if (bestCost(state) < kInfiniteCost)
            heapPush(state);
        return false;
    }

    void ARAStar::offerPending(StateId from, const Successor &successor, double cost)
    {
        pending_.offer(successor.state, {cost, from, successor.pending});
        Node &next = nodes_[successor.state];
        if (next.closedIn == iteration_)
        {
            if (!next.inIncons)
            {
                next.inIncons = true;
                incons_.push_back(successor.state);
            }
        }
        else if (next.heapIndex != kNotInHeap)
        {
            const Key k = key(successor.state);
            if (less(k, heapKeys_[next.heapIndex]))
            {
                heapKeys_[next.heapIndex] = k;
                heapSiftUp(next.heapIndex);
            }
        }
        else
            heapPush(successor.state);
    }

    void ARAStar::replaceHeuristic(Heuristic &heuristic)
    {
        heuristic_ = &heuristic;
        finished_ = false;
        for (Node &n : nodes_)
            n.h = -1.0;
    }

    void ARAStar::nextIteration()
    {
        epsilon_ = std::max(epsilon_ - options_.epsilonStep, options_.finalEpsilon);
        ++iteration_;
        for (const StateId id : incons_)
        {
            Node &n = nodes_[id];
            n.inIncons = false;
            if (options_.smplIncons)
                heapPush(id, {lastKey_[id], 0.0});
            else if (n.heapIndex == kNotInHeap)
            {
                n.heapIndex = std::uint32_t(heap_.size());
                heap_.push_back(id);
                heapKeys_.push_back({});
            }
        }
        incons_.clear();
        rekey_ = Rekey::Keys;
        rekeyCursor_ = 0;
    }

    std::vector<StateId> ARAStar::path() const
    {
        std::vector<StateId> states;
        const StateId goal = graph_.goalState();
        if (goalCost() == kInfiniteCost)
            return states;
        for (StateId s = goal; s != kNoState; s = nodes_[s].parent)
            states.push_back(s);
        std::reverse(states.begin(), states.end());
        return states;
    }
}  // namespace burstar
