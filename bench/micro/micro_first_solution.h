#pragma once

// The first-solution micro-benchmarks (micro_first_solution.cpp): BurARAstar's guide path alone, BurARAstar's
// solve() to its first solution, and OMPL's RRTConnect's solve(), warm, in one process, on the paper's six
// scenarios and the Panda in a bookshelf, each with a time limit polled in the planner's own thread.

#include <benchmark/benchmark.h>

namespace burstar::micro
{
    /// Registers them; iterations > 0 fixes their iteration count (BURSTAR_MICRO_ITERATIONS), at most 20.
    void registerFirstSolutionBenchmarks(benchmark::IterationCount iterations);
}  // namespace burstar::micro
