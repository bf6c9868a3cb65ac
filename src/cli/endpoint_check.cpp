#include "endpoint_check.h"

#include <sstream>

#include "burstar/collision/clearance_checker.h"
#include "burstar/error.h"

namespace burstar::cli
{
    namespace
    {
        std::string number(double value)
        {
            std::ostringstream text;
            text << value;
            return text.str();
        }

        std::string interval(double lower, double upper)
        {
            return "[" + number(lower) + ", " + number(upper) + "]";
        }

        // The first chain joint whose value lies outside its limits; continuous joints have none.
        std::string outOfLimits(const RobotModel &robot, const std::vector<double> &q)
        {
            for (std::size_t j = 0; j < robot.dof(); ++j)
            {
                const Joint &joint = robot.joints()[j];
                if (!joint.wraps() && !(q[j] >= joint.lower && q[j] <= joint.upper))
                    return "joint '" + joint.name + "' = " + number(q[j]) + " is outside its limits " +
                           interval(joint.lower, joint.upper);
            }
            return "";
        }

        std::string inContact(const PlanningProblem &problem, const std::vector<double> &q)
        {
            const ClearanceValidityChecker &checker = *problem.checker;
            if (checker.isCollisionFree(q.data()))
                return "";
            ClearanceReport report;
            checker.computeClearance(q.data(), report);
            const RobotModel &robot = checker.robot();
            for (std::size_t k = 0; k < report.linkDistance.size() && k < robot.linkCount(); ++k)
                if (report.linkDistance[k] <= 0.0)
                    return "link '" + robot.links()[k].name + "' is in contact with the scene";
            return "the robot is in contact with itself";
        }

        std::string check(const PlanningProblem &problem, const std::vector<double> &q)
        {
            const std::string limits = outOfLimits(*problem.robot, q);
            return limits.empty() ? inContact(problem, q) : limits;
        }
    }  // namespace

    std::string explainInvalidEndpoints(const PlanningProblem &problem, const std::string &requestFile)
    {
        const std::string start = check(problem, problem.start);
        if (!start.empty())
            return InputError(requestFile, "start_state.joint_state", "a valid start; " + start).what();

        const RobotModel &robot = *problem.robot;
        const std::string goalField = "goal_constraints[0].joint_constraints";
        const bool exactGoal = problem.goalLower == problem.goalUpper;
        if (exactGoal)
        {
            const std::string goal = check(problem, problem.goal);
            if (!goal.empty())
                return InputError(requestFile, goalField, "a valid goal; " + goal).what();
            return "";
        }
        for (std::size_t j = 0; j < robot.dof(); ++j)
        {
            const Joint &joint = robot.joints()[j];
            if (!joint.wraps() && (problem.goalUpper[j] < joint.lower || problem.goalLower[j] > joint.upper))
                return InputError(requestFile, goalField,
                                  "a goal region within the joint limits; joint '" + joint.name + "' asks for " +
                                      interval(problem.goalLower[j], problem.goalUpper[j]) + ", outside " +
                                      interval(joint.lower, joint.upper))
                    .what();
        }
        return "";
    }
}  // namespace burstar::cli
