#pragma once

#include <memory>
#include <string>
#include <vector>

#include <ompl/geometric/SimpleSetup.h>

#include "burstar/collision/clearance_checker.h"
#include "burstar/robot/robot_model.h"
#include "burstar/robot/urdf_loader.h"
#include "burstar/scene/scene.h"

namespace burstar
{
    /// The state space of a robot's chain: bounded joints as one RealVectorStateSpace per run of consecutive
    /// bounded joints, continuous joints as SO2StateSpace, compound when mixed; dimensions in chain order.
    ompl::base::StateSpacePtr makeJointStateSpace(const RobotModel &robot);

    struct ProblemOptions
    {
        /// Joint-space distance (rad) between the states an edge check tests; every planner in a benchmark
        /// shares it. 0.5 deg makes solution paths pass a finer re-check on the paper's scenes.
        double edgeResolution{0.5 * 3.14159265358979323846 / 180.0};
        ClearanceValidityChecker::Options checker{};
        /// Where loadPlanningProblem finds the robot's mesh files (package:// search path).
        RobotLoadOptions robot{};
    };

    /// Robot, scene and request made into an OMPL problem: state space, validity checker, motion-validation
    /// resolution, start and goal. The goal is an exact GoalState when every tolerance is 0, else a
    /// GoalSampleableRegion box of the joint tolerances.
    struct PlanningProblem
    {
        std::shared_ptr<const RobotModel> robot;
        Scene scene;
        PlanRequest request;
        std::vector<double> start;  ///< chain order
        std::vector<double> goal;
        std::vector<double> goalLower;  ///< goal minus its tolerances, chain order
        std::vector<double> goalUpper;
        std::shared_ptr<ompl::geometric::SimpleSetup> setup;
        std::shared_ptr<ClearanceValidityChecker> checker;
    };

    /// Joint values are matched by name; a chain joint missing from the start or goal is an InputError naming
    /// requestFile, as is a value that is not finite. Joints not in the chain are ignored (logged once).
    PlanningProblem makePlanningProblem(std::shared_ptr<const RobotModel> robot, Scene scene,
                                        PlanRequest request, const ProblemOptions &options = {},
                                        const std::string &requestFile = "<request>");

    /// Loads robot (URDF, optional SRDF), scene and request files and builds the problem.
    PlanningProblem loadPlanningProblem(const std::string &urdf, const std::string &srdf,
                                        const std::string &scene, const std::string &request,
                                        const ProblemOptions &options = {});
}  // namespace burstar
