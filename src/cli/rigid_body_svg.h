#pragma once

// The picture `burstar plan --config FILE.cfg --svg FILE` draws for an SE(2) problem of OMPL.app's: a top view of
// the world's triangles and of the robot's footprint along the path, with the path of its origin.

#include <string>
#include <vector>

#include <ompl/geometric/PathGeometric.h>

#include "burstar/problem/omplapp_problem.h"

namespace burstar::cli
{
    /// path: the solution on problem's SE(2) space, or null without one (then the robot is drawn at start and
    /// goal); drawn as OMPL interpolates it. header: text lines on top.
    std::string renderRigidBodySvg(const OmplAppProblem &problem, const ompl::geometric::PathGeometric *path,
                                   const std::vector<std::string> &header);
}  // namespace burstar::cli
