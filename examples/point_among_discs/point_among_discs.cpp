// BurARAstar in an OMPL application of its own: its own state spaces and validity checkers, no burstar robot
// model, only the installed headers and burstar::allocatePlanner.
//
// 1. A point in the plane among discs, on a RealVectorStateSpace(2), with a checker that also implements
//    burstar::ClearanceProvider: BurARAstar takes long, provably free steps (burs) where the point is far from
//    every disc.
// 2. A rod (x, y, heading) among the same discs, on a compound space R^2 + SO2, with a plain checker: BurARAstar
//    then plans with fixed primitives only (and says so once), as LatticeARAstar would.
//
// Prints what each planner found; exits 1 unless both problems got an exact solution.

#include <algorithm>
#include <cmath>
#include <iostream>
#include <limits>
#include <memory>
#include <vector>

#include <burstar/burstar.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/base/spaces/SO2StateSpace.h>
#include <ompl/geometric/SimpleSetup.h>
#include <ompl/util/Console.h>

namespace ob = ompl::base;
namespace og = ompl::geometric;

namespace
{
    struct Disc
    {
        double x, y, radius;
    };

    // Metres; the workspace is the square [-1, 1]^2.
    const std::vector<Disc> kDiscs = {{0.0, 0.0, 0.3}, {-0.55, 0.4, 0.2}, {0.5, -0.45, 0.25}, {0.45, 0.5, 0.12}};
    constexpr double kRodHalfLength = 0.15;

    double pointClearance(double x, double y)
    {
        double nearest = std::numeric_limits<double>::infinity();
        for (const Disc &disc : kDiscs)
            nearest = std::min(nearest, std::hypot(x - disc.x, y - disc.y) - disc.radius);
        return nearest;
    }

    double segmentClearance(double ax, double ay, double bx, double by)
    {
        double nearest = std::numeric_limits<double>::infinity();
        const double dx = bx - ax, dy = by - ay;
        const double lengthSquared = dx * dx + dy * dy;
        for (const Disc &disc : kDiscs)
        {
            const double along = std::clamp(((disc.x - ax) * dx + (disc.y - ay) * dy) / lengthSquared, 0.0, 1.0);
            nearest = std::min(nearest, std::hypot(ax + along * dx - disc.x, ay + along * dy - disc.y) - disc.radius);
        }
        return nearest;
    }

    /// The point's checker with the clearance extension. A unit of either coordinate moves the point one metre,
    /// so both enclosing radii are 1: no state within distance d of a state with clearance d can collide.
    class PointChecker : public ob::StateValidityChecker, public burstar::ClearanceProvider
    {
    public:
        explicit PointChecker(const ob::SpaceInformationPtr &si) : ob::StateValidityChecker(si) {}

        bool isValid(const ob::State *state) const override
        {
            const double *q = state->as<ob::RealVectorStateSpace::StateType>()->values;
            return si_->satisfiesBounds(state) && pointClearance(q[0], q[1]) > 0.0;
        }

        // Every query is cheap here, so stopBelow is not needed to cut it short.
        bool computeClearance(const ob::State *state, burstar::ClearanceReport &report, double) const override
        {
            const double *q = state->as<ob::RealVectorStateSpace::StateType>()->values;
            report.clearance = pointClearance(q[0], q[1]);
            report.stoppedEarly = false;
            report.jointRadii.assign(2, 1.0);
            return si_->satisfiesBounds(state) && report.clearance > 0.0;
        }
    };

    /// The rod's checker: collision only. The rod is centred at (x, y) and points along its heading.
    class RodChecker : public ob::StateValidityChecker
    {
    public:
        explicit RodChecker(const ob::SpaceInformationPtr &si) : ob::StateValidityChecker(si) {}

        bool isValid(const ob::State *state) const override
        {
            if (!si_->satisfiesBounds(state))
                return false;
            const auto *compound = state->as<ob::CompoundState>();
            const double *centre = compound->as<ob::RealVectorStateSpace::StateType>(0)->values;
            const double heading = compound->as<ob::SO2StateSpace::StateType>(1)->value;
            const double ux = kRodHalfLength * std::cos(heading), uy = kRodHalfLength * std::sin(heading);
            return segmentClearance(centre[0] - ux, centre[1] - uy, centre[0] + ux, centre[1] + uy) > 0.0;
        }
    };

    bool solveAndReport(const char *title, og::SimpleSetup &setup, const ob::PlannerPtr &planner)
    {
        setup.setPlanner(planner);
        setup.setup();
        const ob::PlannerStatus status = setup.solve(10.0);
        const bool exact = status == ob::PlannerStatus::EXACT_SOLUTION && setup.haveExactSolutionPath();

        std::cout << title << ": " << planner->getName() << " " << status.asString();
        if (exact)
        {
            og::PathGeometric &path = setup.getSolutionPath();
            std::cout << ", " << path.getStateCount() << " states, length " << path.length()
                      << (path.check() ? "" : " (FAILS its own check)");
        }
        if (const auto *arastar = dynamic_cast<const burstar::ARAStarPlanner *>(planner.get()))
            std::cout << ", " << arastar->expansions() << " expansions, epsilon " << arastar->currentEpsilon();
        if (const auto *burs = dynamic_cast<const burstar::BurARAstar *>(planner.get()))
            std::cout << (burs->usesBurs() ? ", with burs" : ", fixed primitives only");
        std::cout << "\n";
        return exact && setup.getSolutionPath().check();
    }

    bool planPoint()
    {
        auto space = std::make_shared<ob::RealVectorStateSpace>(2);
        space->setBounds(-1.0, 1.0);
        og::SimpleSetup setup(space);
        setup.setStateValidityChecker(std::make_shared<PointChecker>(setup.getSpaceInformation()));
        // Edges that no bur certifies are checked every 0.1 % of the space's extent (about 3 mm).
        setup.getSpaceInformation()->setStateValidityCheckingResolution(0.001);

        ob::ScopedState<> start(space), goal(space);
        start[0] = -0.9;
        start[1] = -0.9;
        goal[0] = 0.9;
        goal[1] = 0.85;
        setup.setStartAndGoalStates(start, goal);

        const ob::PlannerPtr planner = burstar::allocatePlanner("BurARAstar", setup.getSpaceInformation());
        planner->params().setParam("primitive_length", "0.02");  // lattice spacing, in the space's units
        planner->params().setParam("d_crit", "0.01");            // below this clearance: fixed primitives
        planner->params().setParam("repair_time", "1");          // improve the first path for at most 1 s
        return solveAndReport("point among discs (R^2, clearance checker)", setup, planner);
    }

    bool planRod()
    {
        auto space = std::make_shared<ob::CompoundStateSpace>();
        auto plane = std::make_shared<ob::RealVectorStateSpace>(2);
        plane->setBounds(-1.0, 1.0);
        space->addSubspace(plane, 1.0);
        space->addSubspace(std::make_shared<ob::SO2StateSpace>(), 0.5);
        og::SimpleSetup setup(space);
        setup.setStateValidityChecker(std::make_shared<RodChecker>(setup.getSpaceInformation()));
        setup.getSpaceInformation()->setStateValidityCheckingResolution(0.002);

        ob::ScopedState<ob::CompoundStateSpace> start(space), goal(space);
        start->as<ob::RealVectorStateSpace::StateType>(0)->values[0] = -0.85;
        start->as<ob::RealVectorStateSpace::StateType>(0)->values[1] = -0.85;
        start->as<ob::SO2StateSpace::StateType>(1)->value = 0.0;
        goal->as<ob::RealVectorStateSpace::StateType>(0)->values[0] = 0.85;
        goal->as<ob::RealVectorStateSpace::StateType>(0)->values[1] = 0.85;
        goal->as<ob::SO2StateSpace::StateType>(1)->value = M_PI / 2.0;
        setup.setStartAndGoalStates(start, goal);

        const ob::PlannerPtr planner = burstar::allocatePlanner("BurARAstar", setup.getSpaceInformation());
        planner->params().setParam("primitive_length", "0.05");
        planner->params().setParam("repair_time", "0");  // stop at the first solution
        return solveAndReport("rod among discs (R^2 + SO2, plain checker)", setup, planner);
    }
}  // namespace

int main()
{
    // OMPL's informational chatter would hide the result; warnings (such as "fixed primitives only") stay.
    ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
    const bool pointSolved = planPoint();
    const bool rodSolved = planRod();
    if (!pointSolved || !rodSolved)
    {
        std::cerr << "point_among_discs: no exact solution for "
                  << (pointSolved ? "the rod" : rodSolved ? "the point" : "either problem") << "\n";
        return 1;
    }
    return 0;
}
