// BurARAstar and LatticeARAstar on a state space and checker of the test's own: the search against an
// independent Dijkstra, statuses, determinism, anytime behaviour, and generic spaces.

#include <cmath>
#include <map>
#include <queue>

#include <gtest/gtest.h>
#include <ompl/base/ProblemDefinition.h>
#include <ompl/base/goals/GoalState.h>
#include <ompl/base/spaces/SO2StateSpace.h>
#include <ompl/base/spaces/DubinsStateSpace.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/util/Console.h>
#include <ompl/util/Exception.h>

#include "burstar/planners/bur_arastar.h"
#include "burstar/planners/lattice_arastar.h"
#include "burstar/search/experience.h"
#include "burstar/search/successor_generator.h"
#include "planar_point_world.h"

namespace ob = ompl::base;
namespace og = ompl::geometric;
using namespace burstar_test;

namespace
{
    const std::vector<Disc> kDiscs = {{0.0, 0.0, 0.35}, {-0.5, 0.45, 0.2}, {0.55, -0.4, 0.25}};

    struct Problem
    {
        ob::SpaceInformationPtr si;
        ob::ProblemDefinitionPtr pdef;
    };

    template <typename Checker>
    Problem makeProblem(std::vector<double> start, std::vector<double> goal, std::vector<Disc> discs = kDiscs)
    {
        Problem p;
        p.si = makePlane();
        p.si->setStateValidityChecker(std::make_shared<Checker>(p.si, std::move(discs)));
        p.si->setStateValidityCheckingResolution(0.002);
        p.si->setup();
        p.pdef = std::make_shared<ob::ProblemDefinition>(p.si);
        ob::ScopedState<> s(p.si), g(p.si);
        s[0] = start[0];
        s[1] = start[1];
        g[0] = goal[0];
        g[1] = goal[1];
        p.pdef->setStartAndGoalStates(s, g);
        return p;
    }

    // Dijkstra over the lattice the planners search: cells of spacing delta anchored at the start, +-1 cell moves
    // checked by the motion validator, and a checked straight connection from every cell to the goal.
    double dijkstraCost(const Problem &p, const std::vector<double> &start, const std::vector<double> &goal,
                        double delta)
    {
        using Cell = std::pair<int, int>;
        auto toState = [&](const Cell &c, ob::State *s) {
            s->as<ob::RealVectorStateSpace::StateType>()->values[0] = start[0] + c.first * delta;
            s->as<ob::RealVectorStateSpace::StateType>()->values[1] = start[1] + c.second * delta;
        };
        ob::ScopedState<> a(p.si), b(p.si), goalState(p.si);
        goalState[0] = goal[0];
        goalState[1] = goal[1];
        std::map<Cell, double> dist;
        std::priority_queue<std::pair<double, Cell>, std::vector<std::pair<double, Cell>>, std::greater<>> open;
        dist[{0, 0}] = 0.0;
        open.push({0.0, {0, 0}});
        double best = std::numeric_limits<double>::infinity();
        while (!open.empty())
        {
            auto [d, c] = open.top();
            open.pop();
            if (d > dist[c] || d >= best)
                continue;
            toState(c, a.get());
            if (p.si->checkMotion(a.get(), goalState.get()))
                best = std::min(best, d + p.si->distance(a.get(), goalState.get()));
            const Cell next[4] = {{c.first + 1, c.second}, {c.first - 1, c.second}, {c.first, c.second + 1},
                                  {c.first, c.second - 1}};
            for (const Cell &n : next)
            {
                toState(n, b.get());
                if (!p.si->satisfiesBounds(b.get()) || !p.si->checkMotion(a.get(), b.get()))
                    continue;
                auto it = dist.find(n);
                if (it == dist.end() || d + delta < it->second)
                {
                    dist[n] = d + delta;
                    open.push({d + delta, n});
                }
            }
        }
        return best;
    }

    template <typename Planner>
    std::shared_ptr<Planner> makePlanner(const Problem &p, const std::map<std::string, std::string> &params)
    {
        auto planner = std::make_shared<Planner>(p.si);
        for (const auto &[key, value] : params)
            EXPECT_TRUE(planner->params().setParam(key, value)) << key;
        planner->setProblemDefinition(p.pdef);
        planner->setup();
        return planner;
    }

    double solutionLength(const Problem &p)
    {
        return p.pdef->getSolutionPath()->as<og::PathGeometric>()->length();
    }
}  // namespace

class GenericPlanners : public ::testing::Test
{
protected:
    void SetUp() override { ompl::msg::setLogLevel(ompl::msg::LOG_WARN); }
};

TEST_F(GenericPlanners, LatticeOptimumEqualsIndependentDijkstra)
{
    const std::vector<double> start{-0.8, -0.8}, goal{0.83, 0.71};
    for (const double delta : {0.1, 0.07, 0.15})
    {
        auto p = makeProblem<DiscChecker>(start, goal);
        auto planner = makePlanner<burstar::LatticeARAstar>(
            p, {{"epsilon", "1"}, {"heuristic", "joint"}, {"primitive_length", std::to_string(delta)}});
        const auto status = planner->solve(ob::timedPlannerTerminationCondition(30.0));
        ASSERT_EQ(status, ob::PlannerStatus::EXACT_SOLUTION);
        EXPECT_NEAR(solutionLength(p), dijkstraCost(p, start, goal, delta), 1e-9) << "delta " << delta;
        // Optimal in the lattice, which is not OMPL's "optimized": path length's default threshold (0) is unmet.
        EXPECT_TRUE(planner->latticeOptimal());
        EXPECT_FALSE(p.pdef->hasOptimizedSolution());
    }
}

TEST_F(GenericPlanners, ExperienceHeuristicEndsNoWorseThanTheLatticeOptimum)
{
    // The default heuristic follows a guide path to a first solution, then repairs on the joint distance down
    // to epsilon 1; the guide's states join the lattice, so the result can only be shorter.
    const std::vector<double> start{-0.8, -0.8}, goal{0.83, 0.71};
    for (const char *name : {"BurARAstar", "LatticeARAstar"})
    {
        auto p = makeProblem<DiscClearanceChecker>(start, goal);
        ob::PlannerPtr planner;
        if (std::string(name) == "BurARAstar")
            planner = makePlanner<burstar::BurARAstar>(p, {{"epsilon", "10"}, {"primitive_length", "0.1"}});
        else
            planner = makePlanner<burstar::LatticeARAstar>(p, {{"epsilon", "10"}, {"primitive_length", "0.1"}});
        ASSERT_EQ(planner->solve(ob::timedPlannerTerminationCondition(30.0)), ob::PlannerStatus::EXACT_SOLUTION);
        const auto *arastar = dynamic_cast<burstar::ARAStarPlanner *>(planner.get());
        EXPECT_EQ(arastar->getHeuristic(), "experience");
        EXPECT_DOUBLE_EQ(arastar->currentEpsilon(), 1.0);
        EXPECT_TRUE(arastar->latticeOptimal());
        EXPECT_LE(solutionLength(p), dijkstraCost(p, start, goal, 0.1) + 1e-9) << name;
        EXPECT_TRUE(p.pdef->getSolutionPath()->as<og::PathGeometric>()->check());
    }
}

TEST_F(GenericPlanners, ExperienceWeightIsRaisedUntilTheGuideIsPreferredFromEveryWaypoint)
{
    // With a guide much longer than the straight way, weight * joint distance would undercut the guide's own
    // cost-to-go and the search would ignore it; the weight is raised to 1.25 x the largest ratio.
    const std::vector<double> start{-0.1, -0.8}, goal{0.1, -0.8};
    auto p = makeProblem<DiscChecker>(start, goal, {});
    burstar::JointVectorMap map(p.si->getStateSpace());
    burstar::FixedPrimitives fixed;
    burstar::JointLatticeGraph graph(p.si, map, fixed);
    burstar::JointLatticeGraph::Options options;
    options.resolution = 0.1;
    graph.reset(start.data(), {goal}, options);

    const burstar::ExperienceHeuristic straight(graph, burstar::densifyPath(graph, {start, goal}, 0.1), 5.0, 0.1);
    EXPECT_DOUBLE_EQ(straight.weight(), 5.0);

    // Up 1.6, across 0.2, down 1.6: 3.4 long where the straight way is 0.2.
    const auto detour = burstar::densifyPath(graph, {start, {-0.1, 0.8}, {0.1, 0.8}, goal}, 0.1);
    burstar::ExperienceHeuristic guided(graph, detour, 5.0, 0.1);
    double largest = 0.0, length = 0.0;
    for (std::size_t i = detour.size() - 1; i-- > 0;)
    {
        length += std::hypot(detour[i + 1][0] - detour[i][0], detour[i + 1][1] - detour[i][1]);
        const double toGoal = std::hypot(goal[0] - detour[i][0], goal[1] - detour[i][1]);
        if (toGoal > 0.1)
            largest = std::max(largest, length / toGoal);
    }
    EXPECT_NEAR(length, 3.4, 1e-9);
    EXPECT_GT(largest, 5.0);
    EXPECT_NEAR(guided.weight(), 1.25 * largest, 1e-9);
    // From the start the guide is now the cheaper estimate: h = its length, below weight * straight distance.
    EXPECT_NEAR(guided.costToGo(graph.startState()), 3.4, 1e-9);
    EXPECT_GT(guided.weight() * 0.2, 3.4);

    // An explicit weight above what the guide needs is kept.
    EXPECT_DOUBLE_EQ(burstar::ExperienceHeuristic(graph, detour, 100.0, 0.1).weight(), 100.0);
}

TEST_F(GenericPlanners, AnytimeSearchEndsAtTheLatticeOptimum)
{
    const std::vector<double> start{-0.8, -0.8}, goal{0.83, 0.71};
    auto p = makeProblem<DiscChecker>(start, goal);
    auto planner = makePlanner<burstar::LatticeARAstar>(
        p, {{"epsilon", "10"}, {"heuristic", "joint"}, {"primitive_length", "0.1"}});
    ASSERT_EQ(planner->solve(ob::timedPlannerTerminationCondition(30.0)), ob::PlannerStatus::EXACT_SOLUTION);
    EXPECT_DOUBLE_EQ(planner->currentEpsilon(), 1.0);
    EXPECT_NEAR(solutionLength(p), dijkstraCost(p, start, goal, 0.1), 1e-9);
    EXPECT_GE(planner->expansions(), planner->firstSolutionExpansions());
    EXPECT_GT(planner->firstSolutionExpansions(), 0u);
}

TEST_F(GenericPlanners, BurEdgesAreCollisionFreeAndPathsPassAFineCheck)
{
    const std::vector<double> start{-0.8, -0.8}, goal{0.83, 0.71};
    auto p = makeProblem<DiscClearanceChecker>(start, goal);
    auto planner = makePlanner<burstar::BurARAstar>(p, {{"epsilon", "3"}, {"primitive_length", "0.05"},
                                                       {"d_crit", "0.01"}});
    ASSERT_EQ(planner->solve(ob::timedPlannerTerminationCondition(30.0)), ob::PlannerStatus::EXACT_SOLUTION);
    EXPECT_TRUE(planner->usesBurs());
    auto *path = p.pdef->getSolutionPath()->as<og::PathGeometric>();
    // Re-check every segment at a resolution far finer than the planner's.
    for (std::size_t i = 0; i + 1 < path->getStateCount(); ++i)
    {
        const ob::State *a = path->getState(i), *b = path->getState(i + 1);
        const int steps = 1 + int(p.si->distance(a, b) / 1e-4);
        ob::ScopedState<> s(p.si);
        for (int k = 0; k <= steps; ++k)
        {
            p.si->getStateSpace()->interpolate(a, b, double(k) / steps, s.get());
            ASSERT_TRUE(p.si->isValid(s.get())) << "segment " << i;
        }
    }
    // A bur path has steps longer than one primitive.
    double longest = 0.0;
    for (std::size_t i = 0; i + 1 < path->getStateCount(); ++i)
        longest = std::max(longest, p.si->distance(path->getState(i), path->getState(i + 1)));
    EXPECT_GT(longest, 0.05 * 1.5);
}

TEST_F(GenericPlanners, BurNeedsFewerExpansionsThanFixedPrimitivesInOpenSpace)
{
    const std::vector<double> start{-0.9, -0.9}, goal{0.9, 0.9};
    const std::vector<Disc> sparse = {{0.0, 0.0, 0.3}};
    auto fixed = makeProblem<DiscClearanceChecker>(start, goal, sparse);
    auto lattice = makePlanner<burstar::LatticeARAstar>(
        fixed, {{"epsilon", "1"}, {"heuristic", "joint"}, {"primitive_length", "0.02"}});
    auto bursProblem = makeProblem<DiscClearanceChecker>(start, goal, sparse);
    auto burs = makePlanner<burstar::BurARAstar>(
        bursProblem, {{"epsilon", "1"}, {"heuristic", "joint"}, {"primitive_length", "0.02"}, {"repair_time", "0"}});
    ASSERT_TRUE(lattice->solve(ob::timedPlannerTerminationCondition(30.0)));
    ASSERT_TRUE(burs->solve(ob::timedPlannerTerminationCondition(30.0)));
    EXPECT_LT(burs->firstSolutionExpansions() * 5, lattice->firstSolutionExpansions());
}

TEST_F(GenericPlanners, WithoutClearanceBurARAstarBehavesAsLatticeARAstar)
{
    const std::vector<double> start{-0.8, -0.8}, goal{0.83, 0.71};
    auto a = makeProblem<DiscChecker>(start, goal);
    auto b = makeProblem<DiscChecker>(start, goal);
    auto lattice = makePlanner<burstar::LatticeARAstar>(a, {{"epsilon", "5"}});
    auto burs = makePlanner<burstar::BurARAstar>(b, {{"epsilon", "5"}});
    ASSERT_TRUE(lattice->solve(ob::timedPlannerTerminationCondition(30.0)));
    ASSERT_TRUE(burs->solve(ob::timedPlannerTerminationCondition(30.0)));
    EXPECT_FALSE(burs->usesBurs());
    EXPECT_EQ(burs->firstSolutionExpansions(), lattice->firstSolutionExpansions());
    EXPECT_EQ(burs->expansions(), lattice->expansions());
    EXPECT_DOUBLE_EQ(solutionLength(a), solutionLength(b));
}

TEST_F(GenericPlanners, SameInputSamePathAndCounts)
{
    const std::vector<double> start{-0.8, -0.8}, goal{0.83, 0.71};
    std::vector<std::vector<double>> firstPath;
    std::uint64_t firstExpansions = 0;
    for (int run = 0; run < 3; ++run)
    {
        auto p = makeProblem<DiscClearanceChecker>(start, goal);
        auto planner = makePlanner<burstar::BurARAstar>(p, {{"epsilon", "10"}, {"primitive_length", "0.05"}});
        ASSERT_TRUE(planner->solve(ob::timedPlannerTerminationCondition(30.0)));
        std::vector<std::vector<double>> path;
        for (const ob::State *s : p.pdef->getSolutionPath()->as<og::PathGeometric>()->getStates())
        {
            const double *v = s->as<ob::RealVectorStateSpace::StateType>()->values;
            path.push_back({v[0], v[1]});
        }
        if (run == 0)
        {
            firstPath = path;
            firstExpansions = planner->expansions();
        }
        EXPECT_EQ(path, firstPath);
        EXPECT_EQ(planner->expansions(), firstExpansions);
    }
}

TEST_F(GenericPlanners, InvalidStartInvalidGoalUnreachableGoal)
{
    {
        auto p = makeProblem<DiscClearanceChecker>({0.0, 0.1}, {0.8, 0.8});
        auto planner = makePlanner<burstar::BurARAstar>(p, {});
        EXPECT_EQ(planner->solve(1.0), ob::PlannerStatus::INVALID_START);
    }
    {
        auto p = makeProblem<DiscClearanceChecker>({-0.8, -0.8}, {0.1, 0.0});
        auto planner = makePlanner<burstar::BurARAstar>(p, {});
        EXPECT_EQ(planner->solve(1.0), ob::PlannerStatus::INVALID_GOAL);
    }
    {
        // The goal sits inside a ring of discs: no path at all.
        std::vector<Disc> ring;
        for (int k = 0; k < 24; ++k)
            ring.push_back({0.5 + 0.25 * std::cos(k * M_PI / 12), 0.5 + 0.25 * std::sin(k * M_PI / 12), 0.06});
        auto p = makeProblem<DiscClearanceChecker>({-0.8, -0.8}, {0.5, 0.5}, ring);
        auto planner = makePlanner<burstar::LatticeARAstar>(p, {{"primitive_length", "0.1"}, {"guide_time", "0.2"}});
        const auto status = planner->solve(5.0);
        EXPECT_EQ(status, ob::PlannerStatus::TIMEOUT);
        EXPECT_TRUE(planner->searchExhausted());
        EXPECT_FALSE(p.pdef->hasSolution());
    }
}

TEST_F(GenericPlanners, StopsAtTheTerminationCondition)
{
    std::vector<Disc> ring;
    for (int k = 0; k < 24; ++k)
        ring.push_back({0.5 + 0.25 * std::cos(k * M_PI / 12), 0.5 + 0.25 * std::sin(k * M_PI / 12), 0.06});
    auto p = makeProblem<DiscClearanceChecker>({-0.8, -0.8}, {0.5, 0.5}, ring);
    auto planner = makePlanner<burstar::LatticeARAstar>(p, {{"primitive_length", "0.0005"}});
    const auto started = std::chrono::steady_clock::now();
    EXPECT_EQ(planner->solve(0.2), ob::PlannerStatus::TIMEOUT);
    const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
    EXPECT_LT(elapsed, 2.0);  // generous: CI machines are noisy
    EXPECT_FALSE(planner->searchExhausted());
}

TEST_F(GenericPlanners, MemoryBudgetStopsTheSearchCleanly)
{
    std::vector<Disc> ring;
    for (int k = 0; k < 24; ++k)
        ring.push_back({0.5 + 0.25 * std::cos(k * M_PI / 12), 0.5 + 0.25 * std::sin(k * M_PI / 12), 0.06});
    auto p = makeProblem<DiscClearanceChecker>({-0.8, -0.8}, {0.5, 0.5}, ring);
    auto planner = makePlanner<burstar::LatticeARAstar>(p, {{"primitive_length", "0.001"}, {"max_states", "5000"}});
    EXPECT_EQ(planner->solve(30.0), ob::PlannerStatus::TIMEOUT);
    EXPECT_TRUE(planner->memoryLimitReached());
}

TEST_F(GenericPlanners, BadParametersAreRejected)
{
    auto p = makeProblem<DiscChecker>({-0.8, -0.8}, {0.8, 0.8});
    burstar::BurARAstar planner(p.si);
    EXPECT_THROW(planner.setEpsilon(0.5), ompl::Exception);
    EXPECT_THROW(planner.setPrimitiveLength(0.0), ompl::Exception);
    EXPECT_THROW(planner.setPrimitiveLength(-0.1), ompl::Exception);
    EXPECT_THROW(planner.setPlanningTime(0.0), ompl::Exception);
    EXPECT_THROW(planner.setCriticalDistance(-1.0), ompl::Exception);
    EXPECT_THROW(planner.params().setParam("preset", "fast"), ompl::Exception);
    bool accepted = true;
    try
    {
        accepted = planner.params().setParam("epsilon", "abc");
    }
    catch (const std::exception &)
    {
        accepted = false;
    }
    EXPECT_FALSE(accepted);
    EXPECT_FALSE(planner.params().hasParam("no_such_parameter"));
}

TEST_F(GenericPlanners, UnsupportedSpaceIsNamedAtSetup)
{
    // Dubins curves are not the straight lines the lattice's edges are.
    auto space = std::make_shared<ob::DubinsStateSpace>(0.2);
    ob::RealVectorBounds bounds(2);
    bounds.setLow(-1);
    bounds.setHigh(1);
    space->setBounds(bounds);
    auto si = std::make_shared<ob::SpaceInformation>(space);
    si->setStateValidityChecker([](const ob::State *) { return true; });
    si->setup();
    auto pdef = std::make_shared<ob::ProblemDefinition>(si);
    burstar::BurARAstar planner(si);
    planner.setProblemDefinition(pdef);
    try
    {
        planner.setup();
        FAIL() << "setup accepted a Dubins space";
    }
    catch (const ompl::Exception &e)
    {
        EXPECT_NE(std::string(e.what()).find("interpolation of its own"), std::string::npos) << e.what();
    }
}

TEST_F(GenericPlanners, CompoundSpaceWithSO2WrapsAround)
{
    // One bounded joint and one continuous joint; the goal is reached fastest the short way round, through
    // the -pi/pi seam.
    auto space = std::make_shared<ob::CompoundStateSpace>();
    auto line = std::make_shared<ob::RealVectorStateSpace>(1);
    line->setBounds(-1.0, 1.0);
    space->addSubspace(line, 1.0);
    space->addSubspace(std::make_shared<ob::SO2StateSpace>(), 1.0);
    auto si = std::make_shared<ob::SpaceInformation>(space);
    si->setStateValidityChecker([](const ob::State *s) {
        const double x = s->as<ob::CompoundState>()->as<ob::RealVectorStateSpace::StateType>(0)->values[0];
        const double a = s->as<ob::CompoundState>()->as<ob::SO2StateSpace::StateType>(1)->value;
        return !(std::abs(a) < 0.5 && std::abs(x) < 0.9);  // a wall across the middle of the angles
    });
    si->setStateValidityCheckingResolution(0.002);
    si->setup();
    auto pdef = std::make_shared<ob::ProblemDefinition>(si);
    ob::ScopedState<ob::CompoundStateSpace> start(si), goal(si);
    start->as<ob::RealVectorStateSpace::StateType>(0)->values[0] = 0.0;
    start->as<ob::SO2StateSpace::StateType>(1)->value = 3.0;
    goal->as<ob::RealVectorStateSpace::StateType>(0)->values[0] = 0.2;
    goal->as<ob::SO2StateSpace::StateType>(1)->value = -3.0;
    pdef->setStartAndGoalStates(start, goal);
    auto planner = std::make_shared<burstar::BurARAstar>(si);
    planner->setProblemDefinition(pdef);
    planner->params().setParam("primitive_length", "0.05");
    planner->setup();
    ASSERT_EQ(planner->solve(10.0), ob::PlannerStatus::EXACT_SOLUTION);
    auto *path = pdef->getSolutionPath()->as<og::PathGeometric>();
    // Short way: about 0.28 rad of angle and 0.2 of x; the long way round would be over 6 rad.
    EXPECT_LT(path->length(), 1.0);
    EXPECT_TRUE(path->check());
}
