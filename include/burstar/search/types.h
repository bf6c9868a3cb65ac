#pragma once

#include <cstdint>
#include <limits>

namespace burstar
{
    /// Index of a search state; states are numbered densely from 0 in the order they are discovered.
    using StateId = std::uint32_t;
    constexpr StateId kNoState = std::numeric_limits<StateId>::max();

    constexpr double kInfiniteCost = std::numeric_limits<double>::infinity();
}  // namespace burstar
