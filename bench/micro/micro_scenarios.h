#pragma once

// The two problems the micro-benchmarks run on, and the states they are timed over: states that a real
// BurARAstar search expanded, so that the figures describe what a search pays, not random configurations.

#include <memory>
#include <string>
#include <vector>

#include "burstar/problem/planning_problem.h"

namespace burstar::micro
{
    struct MicroScenario
    {
        std::string name;
        PlanningProblem problem;
        double primitiveLength{0.0};  ///< lattice spacing of the recording search, radians
        double epsilon{50.0};
        double criticalDistance{0.03};
        /// Joint values of states expanded by a BurARAstar search from the problem's start, in expansion
        /// order, thinned to at most a few thousand.
        std::vector<std::vector<double>> states;
    };

    /// "7DoF_HARD" (planar 7-DoF arm, the paper's HARD scene, 9 deg) and "Panda_bookshelf" (MotionBenchMaker
    /// bookshelf_small 0001, 9 deg). Loaded once; the recording search runs at the first call.
    const std::vector<std::unique_ptr<MicroScenario>> &scenarios();
}  // namespace burstar::micro
