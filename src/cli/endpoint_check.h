#pragma once

#include <string>

#include "burstar/problem/planning_problem.h"

namespace burstar::cli
{
    /// Why the planner will refuse the problem's start or goal, as one "FILE: FIELD: expected ..." line naming the
    /// request file: a joint outside its limits, a goal interval outside them, or a state in contact with the
    /// world or with the robot itself. Empty when start and goal are fine (a goal region in collision is left for
    /// the planner to find out).
    std::string explainInvalidEndpoints(const PlanningProblem &problem, const std::string &requestFile);
}  // namespace burstar::cli
