#include "burstar/search/pending_edges.h"

#include <stdexcept>
#include <utility>

namespace burstar
{
    void PendingEdges::clear()
    {
        root_.clear();
        pool_.clear();
        free_ = 0;
        live_ = 0;
        used_ = false;
    }

    // Top-down skew-heap merge, without recursion: the smaller root keeps its left subtree as its right one, and
    // its new left subtree is the merge of its old right one with the other heap.
    std::uint32_t PendingEdges::merge(std::uint32_t a, std::uint32_t b)
    {
        std::uint32_t result = 0;
        std::uint32_t *link = &result;
        while (a && b)
        {
            if (pool_[b - 1].edge.cost < pool_[a - 1].edge.cost)
                std::swap(a, b);
            Entry &top = pool_[a - 1];
            *link = a;
            const std::uint32_t right = top.right;
            top.right = top.left;
            link = &top.left;
            a = right;
        }
        *link = a ? a : b;
        return result;
    }

    void PendingEdges::offer(StateId state, const Edge &edge)
    {
        used_ = true;
        if (root_.size() <= state)
            root_.resize(std::size_t(state) + 1 + root_.size() / 8, 0);
        std::uint32_t entry = free_;
        if (entry)
            free_ = pool_[entry - 1].left;
        else
        {
            if (pool_.size() >= std::numeric_limits<std::uint32_t>::max())
                throw std::length_error("PendingEdges: more than 2^32 - 1 pending edges");
            pool_.push_back({});
            entry = std::uint32_t(pool_.size());
        }
        pool_[entry - 1] = {edge, 0, 0};
        ++live_;
        root_[state] = merge(root_[state], entry);
    }

    void PendingEdges::release(std::uint32_t entry)
    {
        pool_[entry - 1].left = free_;
        free_ = entry;
        --live_;
    }

    PendingEdges::Edge PendingEdges::takeBest(StateId state)
    {
        const std::uint32_t root = root_[state];
        const Entry top = pool_[root - 1];
        root_[state] = merge(top.left, top.right);
        release(root);
        return top.edge;
    }

    void PendingEdges::drop(StateId state)
    {
        if (state >= root_.size())
            return;
        // Frees the tree without a stack: a left child is rotated up until the root has none, then the root goes.
        std::uint32_t node = root_[state];
        root_[state] = 0;
        while (node)
        {
            Entry &top = pool_[node - 1];
            if (top.left)
            {
                const std::uint32_t left = top.left;
                top.left = pool_[left - 1].right;
                pool_[left - 1].right = node;
                node = left;
            }
            else
            {
                const std::uint32_t right = top.right;
                release(node);
                node = right;
            }
        }
    }
}  // namespace burstar
