#pragma once

// The picture `burstar plan --config FILE.cfg --svg FILE` draws for an SE(2) problem of OMPL.app's: a top view of
// the world's triangles and of the robot's footprint along the path, with the path of its origin.

#include <string>
#include <vector>

#include "burstar/problem/omplapp_problem.h"

namespace burstar::cli
{
    /// path: the solution's states as [x, y, yaw], start to goal (empty without a solution); interpolated along
    /// OMPL's SE(2) interpolation for the drawing. header: text lines on top.
    std::string renderRigidBodySvg(const OmplAppProblem &problem, const std::vector<std::vector<double>> &path,
                                   const std::vector<std::string> &header);
}  // namespace burstar::cli
