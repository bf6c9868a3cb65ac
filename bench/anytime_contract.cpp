// The table of issue 13, rerun: what an OMPL application sees when it calls an anytime planner several times on
// one problem definition and changes the objective's cost threshold in between (docs/results.md, "The anytime
// contract"). The application is the issue's: R^2 with a wall, its own plain validity checker (no clearance), goal
// threshold 1e-3, a PathLengthOptimizationObjective on the problem definition, the planner from allocatePlanner with
// its defaults. RRTstar, OMPL's own anytime planner, is the reference. The last column is the ARA* planners'
// planner-data property "lattice optimal" (epsilon 1 on an admissible heuristic), which is not OMPL's "optimized".
// Prints a markdown table. Usage: burstar_anytime_contract [PLANNER ...] (default: BurARAstar LatticeARAstar RRTstar)
#include <cmath>
#include <iomanip>
#include <iostream>
#include <limits>
#include <sstream>
#include <string>
#include <vector>

#include <ompl/base/PlannerData.h>
#include <ompl/base/ProblemDefinition.h>
#include <ompl/base/objectives/PathLengthOptimizationObjective.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>

#include "burstar/planner_registry.h"

namespace ob = ompl::base;

namespace
{
    /// The square [0, 10]^2 with a wall x in [4.5, 5.5] from y = 0 up to y = 8.
    class WallChecker : public ob::StateValidityChecker
    {
    public:
        using ob::StateValidityChecker::StateValidityChecker;
        bool isValid(const ob::State *state) const override
        {
            const double *q = state->as<ob::RealVectorStateSpace::StateType>()->values;
            const bool inWall = q[0] >= 4.5 && q[0] <= 5.5 && q[1] <= 8.0;
            return si_->satisfiesBounds(state) && !inWall;
        }
    };

    struct Step
    {
        std::string call;
        double threshold;
        bool clearSolutions;
        double seconds;
    };

    std::string statusOf(const ob::Planner &planner, const ob::ProblemDefinition &pdef, ob::PlannerStatus status)
    {
        std::ostringstream cell;
        cell << status.asString() << " | ";
        if (const ob::PathPtr path = pdef.getSolutionPath())
            cell << "yes, cost " << std::fixed << std::setprecision(2)
                 << path->cost(pdef.getOptimizationObjective()).value();
        else
            cell << "**none**";
        cell << " | " << (pdef.hasOptimizedSolution() ? 1 : 0) << " | ";
        ob::PlannerData data(planner.getSpaceInformation());
        planner.getPlannerData(data);
        const auto latticeOptimal = data.properties.find("lattice optimal BOOLEAN");
        cell << (latticeOptimal == data.properties.end() ? "-" : latticeOptimal->second);
        return cell.str();
    }

    void runPlanner(const std::string &name)
    {
        auto space = std::make_shared<ob::RealVectorStateSpace>(2);
        space->setBounds(0.0, 10.0);
        auto si = std::make_shared<ob::SpaceInformation>(space);
        si->setStateValidityChecker(std::make_shared<WallChecker>(si));
        si->setup();
        auto pdef = std::make_shared<ob::ProblemDefinition>(si);
        ob::ScopedState<> start(si), goal(si);
        start[0] = 1.0;
        start[1] = 1.0;
        goal[0] = 9.0;
        goal[1] = 1.0;
        pdef->setStartAndGoalStates(start, goal, 1e-3);
        auto objective = std::make_shared<ob::PathLengthOptimizationObjective>(si);
        pdef->setOptimizationObjective(objective);

        const ob::PlannerPtr planner = burstar::allocatePlanner(name, si);
        planner->setProblemDefinition(pdef);
        planner->setup();

        const double inf = std::numeric_limits<double>::infinity();
        const std::vector<Step> steps = {
            {"`solve(1.0)`, cost threshold infinite", inf, false, 1.0},
            {"threshold machine epsilon (unreachable); `clearSolutionPaths()`; `solve(0.1)`",
             std::numeric_limits<double>::epsilon(), true, 0.1},
            {"again `clearSolutionPaths()`; `solve(0.1)`", std::numeric_limits<double>::epsilon(), true, 0.1},
            {"threshold 1e9; `clearSolutionPaths()`; `solve(0.1)`", 1e9, true, 0.1},
        };
        for (const Step &step : steps)
        {
            objective->setCostThreshold(ob::Cost(step.threshold));
            if (step.clearSolutions)
                pdef->clearSolutionPaths();
            const ob::PlannerStatus status = planner->solve(step.seconds);
            std::cout << "| " << name << " | " << step.call << " | " << statusOf(*planner, *pdef, status) << " |\n";
        }
    }
}  // namespace

int main(int argc, char **argv)
{
    ompl::msg::setLogLevel(ompl::msg::LOG_ERROR);
    ompl::RNG::setSeed(1);
    std::vector<std::string> planners(argv + 1, argv + argc);
    if (planners.empty())
        planners = {"BurARAstar", "LatticeARAstar", "RRTstar"};
    std::cout << "| planner | call | status returned | solution path in the problem definition | "
                 "`hasOptimizedSolution()` | `lattice optimal` |\n|---|---|---|---|---|---|\n";
    for (const std::string &name : planners)
        runPlanner(name);
    return 0;
}
