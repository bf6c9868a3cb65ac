#pragma once

// The mesh-robot micro-benchmarks (micro_meshes.cpp): a mesh arm against its primitive twin.

#include <benchmark/benchmark.h>

namespace burstar::micro
{
    /// Registers them; iterations > 0 fixes their iteration count (BURSTAR_MICRO_ITERATIONS).
    void registerMeshBenchmarks(benchmark::IterationCount iterations);
}  // namespace burstar::micro
