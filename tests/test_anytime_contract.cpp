// The OMPL planner contract of an anytime planner (issue 13), walked through as an application calls it, for
// BurARAstar and LatticeARAstar, each on two worlds: an application's own plain checker (R^2 with a wall, the
// issue's example) and burstar's ClearanceValidityChecker on the paper's planar 2-DoF arm (configs/). Asserted:
// an EXACT_SOLUTION always leaves a path in the problem definition, "optimized" means the cost threshold is met,
// repeated solve() goes on with one search and never publishes a worse path, thresholds stop or keep the repair
// going, clear() forgets the search, an already-true termination condition returns at once, a changed start or
// goal is planned anew, and a checker that rejects all but the start and goal gives no path.

#include <limits>
#include <memory>
#include <string>
#include <tuple>
#include <vector>

#include <gtest/gtest.h>
#include <ompl/base/ProblemDefinition.h>
#include <ompl/base/ScopedState.h>
#include <ompl/base/goals/GoalState.h>
#include <ompl/base/objectives/PathLengthOptimizationObjective.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/util/Console.h>

#include "burstar/planner_registry.h"
#include "burstar/planners/arastar_planner.h"
#include "config_problems.h"

namespace ob = ompl::base;
namespace og = ompl::geometric;

namespace
{
    constexpr double kInf = std::numeric_limits<double>::infinity();
    constexpr double kUnreachable = std::numeric_limits<double>::epsilon();

    /// The application's checker of issue 13: [0, 10]^2 with a wall x in [4.5, 5.5] up to y = 8.
    class WallChecker : public ob::StateValidityChecker
    {
    public:
        using ob::StateValidityChecker::StateValidityChecker;
        bool isValid(const ob::State *state) const override
        {
            const double *q = state->as<ob::RealVectorStateSpace::StateType>()->values;
            return si_->satisfiesBounds(state) && !(q[0] >= 4.5 && q[0] <= 5.5 && q[1] <= 8.0);
        }
    };

    /// Valid only at the two given states; everything else, and the clearance around them, is refused.
    template <typename Base>
    class OnlyEndpoints : public Base
    {
    public:
        template <typename... Args>
        OnlyEndpoints(std::vector<std::vector<double>> endpoints, const ob::SpaceInformationPtr &si, Args &&...args)
          : Base(si, std::forward<Args>(args)...), endpoints_(std::move(endpoints)), map_(si->getStateSpace())
        {
        }
        bool isValid(const ob::State *state) const override
        {
            const std::vector<double> q = map_.toVector(state);
            for (const auto &endpoint : endpoints_)
                if (q == endpoint)
                    return Base::isValid(state);
            return false;
        }
        bool isValid(const ob::State *state, double &dist) const override
        {
            dist = 0.0;
            return isValid(state);
        }
        double clearance(const ob::State *) const override { return 0.0; }

    private:
        std::vector<std::vector<double>> endpoints_;
        burstar::JointVectorMap map_;
    };

    /// burstar's checker refusing all but the endpoints, also in the clearance it gives burs.
    class OnlyEndpointsClearance : public OnlyEndpoints<burstar::ClearanceValidityChecker>
    {
    public:
        using OnlyEndpoints::OnlyEndpoints;
        bool computeClearance(const ob::State *state, burstar::ClearanceReport &report,
                              double stopBelow) const override
        {
            const bool valid = ClearanceValidityChecker::computeClearance(state, report, stopBelow);
            report.clearance = 0.0;
            return valid && isValid(state);
        }
    };

    enum class WorldKind
    {
        Wall,
        PlanarArm
    };

    struct World
    {
        std::shared_ptr<burstar::PlanningProblem> problem;  ///< the arm's, kept alive
        ob::SpaceInformationPtr si;
        ob::ProblemDefinitionPtr pdef;
        std::shared_ptr<ob::OptimizationObjective> objective;
        std::vector<double> start, goal;
        /// Another valid state, off the straight line between start and goal.
        std::vector<double> elsewhere;
    };

    ob::ScopedState<> stateOf(const World &world, const std::vector<double> &values)
    {
        ob::ScopedState<> state(world.si);
        burstar::JointVectorMap(world.si->getStateSpace()).fromVector(values.data(), state.get());
        return state;
    }

    World makeWorld(WorldKind kind, bool onlyEndpoints = false)
    {
        World world;
        if (kind == WorldKind::Wall)
        {
            auto space = std::make_shared<ob::RealVectorStateSpace>(2);
            space->setBounds(0.0, 10.0);
            world.si = std::make_shared<ob::SpaceInformation>(space);
            world.start = {1.0, 1.0};
            world.goal = {9.0, 1.0};
            world.elsewhere = {2.0, 9.0};
            if (onlyEndpoints)
                world.si->setStateValidityChecker(std::make_shared<OnlyEndpoints<WallChecker>>(
                    std::vector<std::vector<double>>{world.start, world.goal}, world.si));
            else
                world.si->setStateValidityChecker(std::make_shared<WallChecker>(world.si));
            world.si->setup();
            world.pdef = std::make_shared<ob::ProblemDefinition>(world.si);
            world.pdef->setStartAndGoalStates(stateOf(world, world.start), stateOf(world, world.goal));
        }
        else
        {
            world.problem = std::make_shared<burstar::PlanningProblem>(burstar_test::loadPlanar(2, 1));
            world.si = world.problem->setup->getSpaceInformation();
            world.pdef = world.problem->setup->getProblemDefinition();
            world.start = world.problem->start;
            world.goal = world.problem->goal;
            world.elsewhere = {-1.0, 0.5};
            if (onlyEndpoints)
                world.si->setStateValidityChecker(std::make_shared<OnlyEndpointsClearance>(
                    std::vector<std::vector<double>>{world.start, world.goal}, world.si, world.problem->robot,
                    world.problem->scene));
        }
        world.objective = std::make_shared<ob::PathLengthOptimizationObjective>(world.si);
        world.pdef->setOptimizationObjective(world.objective);
        return world;
    }

    void setQuery(const World &world, const std::vector<double> &start, const std::vector<double> &goal)
    {
        world.pdef->setStartAndGoalStates(stateOf(world, start), stateOf(world, goal));
    }

    /// A termination condition that lets the search poll it `polls` times: a slice of a few expansions.
    ob::PlannerTerminationCondition slice(int polls)
    {
        auto count = std::make_shared<int>(0);
        return ob::PlannerTerminationCondition([count, polls] { return ++*count > polls; });
    }

    ob::PlannerTerminationCondition generous()
    {
        return ob::timedPlannerTerminationCondition(60.0);
    }

    double solutionCost(const World &world)
    {
        return world.pdef->getSolutionPath()->cost(world.objective).value();
    }

    /// The problem definition's path is valid and goes from start to goal.
    void expectPathFor(const World &world, const std::vector<double> &start, const std::vector<double> &goal)
    {
        ASSERT_TRUE(world.pdef->hasSolution());
        auto *path = world.pdef->getSolutionPath()->as<og::PathGeometric>();
        const burstar::JointVectorMap map(world.si->getStateSpace());
        EXPECT_TRUE(path->check());
        EXPECT_EQ(map.toVector(path->getState(0)), start);
        EXPECT_LT(world.si->distance(path->getState(path->getStateCount() - 1), stateOf(world, goal).get()), 1e-9);
    }
}  // namespace

class AnytimeContract : public ::testing::TestWithParam<std::tuple<std::string, WorldKind>>
{
protected:
    void SetUp() override { ompl::msg::setLogLevel(ompl::msg::LOG_ERROR); }

    std::shared_ptr<burstar::ARAStarPlanner> makePlanner(const World &world) const
    {
        auto planner = std::dynamic_pointer_cast<burstar::ARAStarPlanner>(
            burstar::allocatePlanner(std::get<0>(GetParam()), world.si));
        planner->setProblemDefinition(world.pdef);
        planner->setup();
        return planner;
    }

    World world(bool onlyEndpoints = false) const { return makeWorld(std::get<1>(GetParam()), onlyEndpoints); }

    struct Result
    {
        double cost;
        std::uint64_t expansions;
    };

    /// A fresh planner solving one query in one call.
    Result freshRun(const std::vector<double> &start, const std::vector<double> &goal, double threshold) const
    {
        World w = world();
        setQuery(w, start, goal);
        w.objective->setCostThreshold(ob::Cost(threshold));
        auto planner = makePlanner(w);
        EXPECT_EQ(planner->solve(generous()), ob::PlannerStatus::EXACT_SOLUTION);
        return {w.pdef->hasSolution() ? solutionCost(w) : kInf, planner->expansions()};
    }
};

TEST_P(AnytimeContract, InfiniteThresholdStopsAtTheFirstSolutionAndIsMetByIt)
{
    World w = world();
    w.objective->setCostThreshold(ob::Cost(kInf));
    auto planner = makePlanner(w);
    ASSERT_EQ(planner->solve(generous()), ob::PlannerStatus::EXACT_SOLUTION);
    expectPathFor(w, w.start, w.goal);
    EXPECT_TRUE(w.pdef->hasOptimizedSolution());
    // Stopped after the first iteration: epsilon is still the initial one.
    EXPECT_DOUBLE_EQ(planner->currentEpsilon(), planner->getEpsilon());
    EXPECT_FALSE(planner->latticeOptimal());
}

TEST_P(AnytimeContract, UnreachableThresholdRepairsToTheLatticeOptimumUnmarked)
{
    World w = world();
    w.objective->setCostThreshold(ob::Cost(kUnreachable));
    auto planner = makePlanner(w);
    ASSERT_EQ(planner->solve(generous()), ob::PlannerStatus::EXACT_SOLUTION);
    expectPathFor(w, w.start, w.goal);
    EXPECT_FALSE(w.pdef->hasOptimizedSolution());
    EXPECT_TRUE(planner->latticeOptimal());
    EXPECT_DOUBLE_EQ(planner->currentEpsilon(), 1.0);
    EXPECT_DOUBLE_EQ(planner->bestCost(), solutionCost(w));

    // Finished: every further call returns at once and publishes the path again.
    const double cost = solutionCost(w);
    const auto expansions = planner->expansions();
    for (int call = 0; call < 2; ++call)
    {
        w.pdef->clearSolutionPaths();
        ASSERT_EQ(planner->solve(generous()), ob::PlannerStatus::EXACT_SOLUTION);
        expectPathFor(w, w.start, w.goal);
        EXPECT_DOUBLE_EQ(solutionCost(w), cost);
        EXPECT_EQ(planner->expansions(), expansions);
        EXPECT_EQ(w.pdef->getSolutionCount(), 1u);
    }
    // Without clearing, the path is not added twice.
    ASSERT_EQ(planner->solve(generous()), ob::PlannerStatus::EXACT_SOLUTION);
    EXPECT_EQ(w.pdef->getSolutionCount(), 1u);
}

TEST_P(AnytimeContract, RepeatedSolveContinuesOneSearchAndNeverPublishesAWorsePath)
{
    const Result oneCall = freshRun(world().start, world().goal, kUnreachable);

    World w = world();
    std::vector<double> callbackCosts;
    w.pdef->setIntermediateSolutionCallback(
        [&](const ob::Planner *, const std::vector<const ob::State *> &, const ob::Cost cost) {
            callbackCosts.push_back(cost.value());
        });
    w.objective->setCostThreshold(ob::Cost(kInf));
    auto planner = makePlanner(w);
    ASSERT_EQ(planner->solve(generous()), ob::PlannerStatus::EXACT_SOLUTION);
    double cost = solutionCost(w);
    auto expansions = planner->expansions();

    // Then in slices of a few expansions, the caller clearing the solutions before each call.
    w.objective->setCostThreshold(ob::Cost(kUnreachable));
    int calls = 0;
    while (!planner->latticeOptimal())
    {
        ASSERT_LT(++calls, 100000) << "the search does not progress across calls";
        w.pdef->clearSolutionPaths();
        ASSERT_EQ(planner->solve(slice(20)), ob::PlannerStatus::EXACT_SOLUTION);
        ASSERT_TRUE(w.pdef->hasSolution());
        EXPECT_LE(solutionCost(w), cost);
        EXPECT_GE(planner->expansions(), expansions);
        cost = solutionCost(w);
        expansions = planner->expansions();
    }
    EXPECT_GT(calls, 1);
    // The same search as one uninterrupted call: same expansions, same path.
    EXPECT_EQ(planner->expansions(), oneCall.expansions);
    EXPECT_DOUBLE_EQ(solutionCost(w), oneCall.cost);
    ASSERT_FALSE(callbackCosts.empty());
    for (std::size_t i = 1; i < callbackCosts.size(); ++i)
        EXPECT_LT(callbackCosts[i], callbackCosts[i - 1]);
}

TEST_P(AnytimeContract, HugeThresholdReturnsTheBestPathAtOnce)
{
    World w = world();
    auto planner = makePlanner(w);
    // A first solution, then the search stopped in the middle of the repair.
    w.objective->setCostThreshold(ob::Cost(kInf));
    ASSERT_EQ(planner->solve(generous()), ob::PlannerStatus::EXACT_SOLUTION);
    w.objective->setCostThreshold(ob::Cost(kUnreachable));
    planner->solve(slice(3));
    const auto expansions = planner->expansions();
    const double best = planner->bestCost();

    w.objective->setCostThreshold(ob::Cost(1e9));
    w.pdef->clearSolutionPaths();
    ASSERT_EQ(planner->solve(generous()), ob::PlannerStatus::EXACT_SOLUTION);
    EXPECT_EQ(planner->expansions(), expansions);
    expectPathFor(w, w.start, w.goal);
    EXPECT_DOUBLE_EQ(solutionCost(w), best);
    EXPECT_TRUE(w.pdef->hasOptimizedSolution());

    // The same path, now meeting the threshold, is added again with its new flag even without clearing.
    w.objective->setCostThreshold(ob::Cost(kUnreachable));
    w.pdef->clearSolutionPaths();
    planner->solve(slice(0));
    EXPECT_FALSE(w.pdef->hasOptimizedSolution());
    w.objective->setCostThreshold(ob::Cost(1e9));
    ASSERT_EQ(planner->solve(slice(0)), ob::PlannerStatus::EXACT_SOLUTION);
    EXPECT_TRUE(w.pdef->hasOptimizedSolution());
}

TEST_P(AnytimeContract, ClearForgetsEverything)
{
    World w = world();
    w.objective->setCostThreshold(ob::Cost(kUnreachable));
    auto planner = makePlanner(w);
    ASSERT_EQ(planner->solve(generous()), ob::PlannerStatus::EXACT_SOLUTION);
    const double cost = solutionCost(w);
    const auto expansions = planner->expansions();

    planner->clear();
    EXPECT_EQ(planner->expansions(), 0u);
    EXPECT_EQ(planner->bestCost(), kInf);
    EXPECT_FALSE(planner->latticeOptimal());
    EXPECT_FALSE(planner->searchExhausted());
    w.pdef->clearSolutionPaths();
    ASSERT_EQ(planner->solve(generous()), ob::PlannerStatus::EXACT_SOLUTION);
    EXPECT_EQ(planner->expansions(), expansions);
    EXPECT_DOUBLE_EQ(solutionCost(w), cost);
}

TEST_P(AnytimeContract, AlwaysTrueTerminationConditionReturnsAtOnce)
{
    World w = world();
    w.objective->setCostThreshold(ob::Cost(kUnreachable));
    auto planner = makePlanner(w);
    EXPECT_EQ(planner->solve(ob::plannerAlwaysTerminatingCondition()), ob::PlannerStatus::TIMEOUT);
    EXPECT_FALSE(w.pdef->hasSolution());
    EXPECT_EQ(planner->expansions(), 0u);

    // Nothing was spoilt: the next call is the search a fresh planner makes.
    ASSERT_EQ(planner->solve(generous()), ob::PlannerStatus::EXACT_SOLUTION);
    const Result fresh = freshRun(w.start, w.goal, kUnreachable);
    EXPECT_EQ(planner->expansions(), fresh.expansions);
    EXPECT_DOUBLE_EQ(solutionCost(w), fresh.cost);

    // With a path known, the answer is that path, at once.
    const auto expansions = planner->expansions();
    w.pdef->clearSolutionPaths();
    EXPECT_EQ(planner->solve(ob::plannerAlwaysTerminatingCondition()), ob::PlannerStatus::EXACT_SOLUTION);
    expectPathFor(w, w.start, w.goal);
    EXPECT_EQ(planner->expansions(), expansions);

    planner->clear();
    w.pdef->clearSolutionPaths();
    EXPECT_EQ(planner->solve(ob::plannerAlwaysTerminatingCondition()), ob::PlannerStatus::TIMEOUT);
    EXPECT_FALSE(w.pdef->hasSolution());
}

TEST_P(AnytimeContract, NewStartAndGoalAfterClearArePlannedAsByAFreshPlanner)
{
    World w = world();
    auto planner = makePlanner(w);
    ASSERT_EQ(planner->solve(generous()), ob::PlannerStatus::EXACT_SOLUTION);

    planner->clear();
    w.pdef->clearSolutionPaths();
    setQuery(w, w.goal, w.start);
    ASSERT_EQ(planner->solve(generous()), ob::PlannerStatus::EXACT_SOLUTION);
    expectPathFor(w, w.goal, w.start);
    const Result fresh = freshRun(w.goal, w.start, 0.0);
    EXPECT_EQ(planner->expansions(), fresh.expansions);
    EXPECT_DOUBLE_EQ(solutionCost(w), fresh.cost);
}

TEST_P(AnytimeContract, NewStartAndGoalWithoutClearStartANewSearch)
{
    World w = world();
    auto planner = makePlanner(w);
    ASSERT_EQ(planner->solve(generous()), ob::PlannerStatus::EXACT_SOLUTION);

    // Start and goal replaced on the same problem definition (SimpleSetup::setStartAndGoalStates does this).
    setQuery(w, w.goal, w.start);
    ASSERT_EQ(planner->solve(generous()), ob::PlannerStatus::EXACT_SOLUTION);
    expectPathFor(w, w.goal, w.start);
    const burstar::JointVectorMap map(w.si->getStateSpace());
    for (const ob::PlannerSolution &solution : w.pdef->getSolutions())
        EXPECT_EQ(map.toVector(solution.path_->as<og::PathGeometric>()->getState(0)), w.goal)
            << "a path of the previous query is still there";
    const Result fresh = freshRun(w.goal, w.start, 0.0);
    EXPECT_EQ(planner->expansions(), fresh.expansions);
    EXPECT_DOUBLE_EQ(solutionCost(w), fresh.cost);

    // Only the start replaced, the goal object kept.
    w.pdef->clearStartStates();
    w.pdef->addStartState(stateOf(w, w.elsewhere));
    ASSERT_EQ(planner->solve(generous()), ob::PlannerStatus::EXACT_SOLUTION);
    expectPathFor(w, w.elsewhere, w.start);

    // The goal state changed in place.
    w.pdef->getGoal()->as<ob::GoalState>()->setState(stateOf(w, w.goal));
    ASSERT_EQ(planner->solve(generous()), ob::PlannerStatus::EXACT_SOLUTION);
    expectPathFor(w, w.elsewhere, w.goal);

    // Another problem definition: planned there; the old one keeps its path.
    auto other = std::make_shared<ob::ProblemDefinition>(w.si);
    other->setStartAndGoalStates(stateOf(w, w.start), stateOf(w, w.goal));
    planner->setProblemDefinition(other);
    ASSERT_EQ(planner->solve(generous()), ob::PlannerStatus::EXACT_SOLUTION);
    ASSERT_TRUE(other->hasSolution());
    EXPECT_EQ(burstar::JointVectorMap(w.si->getStateSpace())
                  .toVector(other->getSolutionPath()->as<og::PathGeometric>()->getState(0)),
              w.start);
    expectPathFor(w, w.elsewhere, w.goal);
}

TEST_P(AnytimeContract, CheckerRejectingAllButStartAndGoalGivesNoPath)
{
    World w = world(true);
    auto planner = makePlanner(w);
    planner->params().setParam("guide_time", "0.2");  // no guide path exists either
    EXPECT_EQ(planner->solve(generous()), ob::PlannerStatus::TIMEOUT);
    EXPECT_TRUE(planner->searchExhausted());
    EXPECT_FALSE(w.pdef->hasSolution());
    const auto expansions = planner->expansions();
    EXPECT_EQ(planner->solve(generous()), ob::PlannerStatus::TIMEOUT);
    EXPECT_EQ(planner->expansions(), expansions);
    planner->clear();
    EXPECT_EQ(planner->solve(generous()), ob::PlannerStatus::TIMEOUT);
    EXPECT_FALSE(w.pdef->hasSolution());

    // Nothing but the start was ever valid to expand.
    EXPECT_EQ(planner->expansions(), 1u);
}

INSTANTIATE_TEST_SUITE_P(
    BothPlannersBothCheckers, AnytimeContract,
    ::testing::Combine(::testing::Values("BurARAstar", "LatticeARAstar"),
                       ::testing::Values(WorldKind::Wall, WorldKind::PlanarArm)),
    [](const ::testing::TestParamInfo<AnytimeContract::ParamType> &info) {
        return std::get<0>(info.param) + (std::get<1>(info.param) == WorldKind::Wall ? "_AppWallChecker"
                                                                                        : "_BurstarChecker");
    });
