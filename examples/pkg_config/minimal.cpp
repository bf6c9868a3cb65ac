// The smallest BurARAstar program, built without CMake through burstar.pc:
//   g++ -std=c++17 minimal.cpp $(pkg-config --cflags --libs burstar) -o minimal
// A point in the unit square must get round a wall; exits 1 unless the solution is exact.

#include <cmath>
#include <iostream>

#include <burstar/planner_registry.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/geometric/SimpleSetup.h>
#include <ompl/util/Console.h>

namespace ob = ompl::base;

int main()
{
    ompl::msg::setLogLevel(ompl::msg::LOG_ERROR);
    auto space = std::make_shared<ob::RealVectorStateSpace>(2);
    space->setBounds(0.0, 1.0);
    ompl::geometric::SimpleSetup setup(space);
    // Any checker will do; without burstar::ClearanceProvider the planner uses fixed primitives.
    setup.setStateValidityChecker([](const ob::State *state) {
        const double *q = state->as<ob::RealVectorStateSpace::StateType>()->values;
        return !(std::abs(q[0] - 0.5) < 0.05 && q[1] < 0.7);
    });
    ob::ScopedState<> start(space), goal(space);
    start[0] = 0.2;
    start[1] = 0.2;
    goal[0] = 0.8;
    goal[1] = 0.2;
    setup.setStartAndGoalStates(start, goal);
    setup.setPlanner(burstar::allocatePlanner("BurARAstar", setup.getSpaceInformation()));
    const ob::PlannerStatus status = setup.solve(5.0);
    std::cout << "minimal: " << status.asString() << "\n";
    return status == ob::PlannerStatus::EXACT_SOLUTION ? 0 : 1;
}
