#include "burstar/problem/planning_problem.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include <ompl/base/ScopedState.h>
#include <ompl/base/goals/GoalState.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/base/spaces/SO2StateSpace.h>
#include <ompl/util/Console.h>
#include <ompl/util/Exception.h>

#include "burstar/error.h"
#include "burstar/problem/joint_box_goal.h"
#include "burstar/problem/joint_motion_validator.h"
#include "burstar/robot/urdf_loader.h"

namespace ob = ompl::base;
namespace og = ompl::geometric;

namespace burstar
{
    ob::StateSpacePtr makeJointStateSpace(const RobotModel &robot)
    {
        const auto &joints = robot.joints();
        if (joints.empty())
            throw ompl::Exception("makeJointStateSpace: robot '" + robot.name() + "' has no chain joints");

        std::vector<ob::StateSpacePtr> parts;
        for (std::size_t j = 0; j < joints.size();)
        {
            if (joints[j].wraps())
            {
                auto so2 = std::make_shared<ob::SO2StateSpace>();
                so2->setName(joints[j].name);
                parts.push_back(so2);
                ++j;
                continue;
            }
            std::size_t end = j;
            while (end < joints.size() && !joints[end].wraps())
                ++end;
            auto real = std::make_shared<ob::RealVectorStateSpace>(static_cast<unsigned int>(end - j));
            ob::RealVectorBounds bounds(static_cast<unsigned int>(end - j));
            for (std::size_t k = j; k < end; ++k)
            {
                bounds.setLow(static_cast<unsigned int>(k - j), joints[k].lower);
                bounds.setHigh(static_cast<unsigned int>(k - j), joints[k].upper);
                real->setDimensionName(static_cast<unsigned int>(k - j), joints[k].name);
            }
            real->setBounds(bounds);
            real->setName(joints[j].name + (end - j > 1 ? ".." + joints[end - 1].name : std::string()));
            parts.push_back(real);
            j = end;
        }
        if (parts.size() == 1)
            return parts.front();
        auto compound = std::make_shared<ob::CompoundStateSpace>();
        for (const auto &part : parts)
            compound->addSubspace(part, 1.0);
        compound->setName(robot.name() + "_joints");
        compound->lock();
        return compound;
    }

    namespace
    {
        void requireFinite(double value, const std::string &file, const std::string &field, const std::string &what)
        {
            if (!std::isfinite(value))
                throw InputError(file, field, "a finite " + what);
        }

        // Requests name joints beyond the chain (MotionBenchMaker: the fingers); say so once, not per joint.
        void informIgnored(const std::vector<std::string> &ignored, const std::string &requestFile)
        {
            if (ignored.empty())
                return;
            std::ostringstream names;
            for (std::size_t i = 0; i < ignored.size(); ++i)
                names << (i ? ", " : "") << ignored[i];
            OMPL_INFORM("%s: ignoring joints not in the planning chain: %s", requestFile.c_str(),
                        names.str().c_str());
        }
    }  // namespace

    PlanningProblem makePlanningProblem(std::shared_ptr<const RobotModel> robot, Scene scene, PlanRequest request,
                                        const ProblemOptions &options, const std::string &requestFile)
    {
        if (!robot)
            throw ompl::Exception("makePlanningProblem: no robot model");
        const auto &joints = robot->joints();
        const std::size_t dof = joints.size();

        PlanningProblem problem;
        problem.start.assign(dof, 0.0);
        problem.goal.assign(dof, 0.0);
        problem.goalLower.assign(dof, 0.0);
        problem.goalUpper.assign(dof, 0.0);

        const std::string startField = "start_state.joint_state.name";
        if (request.startNames.size() != request.startPositions.size())
            throw InputError(requestFile, "start_state.joint_state.position",
                             "as many positions as names (" + std::to_string(request.startNames.size()) + ")");
        std::vector<char> haveStart(dof, 0);
        std::vector<std::string> ignored;
        for (std::size_t i = 0; i < request.startNames.size(); ++i)
        {
            const int j = robot->jointIndex(request.startNames[i]);
            if (j < 0)
            {
                ignored.push_back(request.startNames[i]);
                continue;
            }
            requireFinite(request.startPositions[i], requestFile, "start_state.joint_state.position",
                          "value for joint '" + request.startNames[i] + "'");
            problem.start[static_cast<std::size_t>(j)] = request.startPositions[i];
            haveStart[static_cast<std::size_t>(j)] = 1;
        }
        for (std::size_t j = 0; j < dof; ++j)
            if (!haveStart[j])
                throw InputError(requestFile, startField, "a value for joint '" + joints[j].name + "'");

        const std::string goalField = "goal_constraints[0].joint_constraints";
        std::vector<char> haveGoal(dof, 0);
        bool exactGoal = true;
        for (const JointGoal &constraint : request.goal)
        {
            const int j = robot->jointIndex(constraint.joint);
            if (j < 0)
            {
                if (std::find(ignored.begin(), ignored.end(), constraint.joint) == ignored.end())
                    ignored.push_back(constraint.joint);
                continue;
            }
            const std::string what = "for joint '" + constraint.joint + "'";
            requireFinite(constraint.position, requestFile, goalField, "position " + what);
            requireFinite(constraint.toleranceAbove, requestFile, goalField, "tolerance_above " + what);
            requireFinite(constraint.toleranceBelow, requestFile, goalField, "tolerance_below " + what);
            if (constraint.toleranceAbove < 0.0 || constraint.toleranceBelow < 0.0)
                throw InputError(requestFile, goalField, "non-negative tolerances " + what);
            const auto k = static_cast<std::size_t>(j);
            problem.goal[k] = constraint.position;
            problem.goalLower[k] = constraint.position - constraint.toleranceBelow;
            problem.goalUpper[k] = constraint.position + constraint.toleranceAbove;
            exactGoal = exactGoal && constraint.toleranceAbove == 0.0 && constraint.toleranceBelow == 0.0;
            haveGoal[k] = 1;
        }
        for (std::size_t j = 0; j < dof; ++j)
            if (!haveGoal[j])
                throw InputError(requestFile, goalField, "a value for joint '" + joints[j].name + "'");
        informIgnored(ignored, requestFile);

        auto space = makeJointStateSpace(*robot);
        auto setup = std::make_shared<og::SimpleSetup>(space);
        const ob::SpaceInformationPtr &si = setup->getSpaceInformation();
        auto checker = std::make_shared<ClearanceValidityChecker>(si, robot, scene, options.checker);
        setup->setStateValidityChecker(checker);
        // DiscreteMotionValidator's answers without its allocations, and single-joint edges checked by sweeps.
        si->setMotionValidator(std::make_shared<JointMotionValidator>(si));
        si->setStateValidityCheckingResolution(options.edgeResolution / si->getMaximumExtent());

        const JointVectorMap &map = checker->jointMap();
        ob::ScopedState<> start(space);
        map.fromVector(problem.start.data(), start.get());
        setup->setStartState(start);
        if (exactGoal)
        {
            ob::ScopedState<> goal(space);
            map.fromVector(problem.goal.data(), goal.get());
            setup->setGoalState(goal);
        }
        else
            setup->setGoal(std::make_shared<JointBoxGoal>(si, problem.goalLower, problem.goalUpper));

        problem.robot = std::move(robot);
        problem.scene = std::move(scene);
        problem.request = std::move(request);
        problem.setup = std::move(setup);
        problem.checker = std::move(checker);
        return problem;
    }

    PlanningProblem loadPlanningProblem(const std::string &urdf, const std::string &srdf, const std::string &scene,
                                        const std::string &request, const ProblemOptions &options)
    {
        auto robot = loadRobot(urdf, srdf, options.robot);
        Scene world = loadScene(scene);
        PlanRequest planRequest = loadRequest(request);
        return makePlanningProblem(std::move(robot), std::move(world), std::move(planRequest), options, request);
    }
}  // namespace burstar
