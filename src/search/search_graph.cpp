#include "burstar/search/search_graph.h"

#include <stdexcept>

namespace burstar
{
    bool SearchGraph::edgeValid(StateId, StateId, EdgeToken)
    {
        throw std::logic_error("SearchGraph::edgeValid: this graph gave a pending edge but cannot check one");
    }
}  // namespace burstar
