// The paper's search on 7DoF_HARD (9 deg lattice, joint-distance heuristic, epsilon 50, d_crit 0.03 m) pinned in
// machine-independent counts: expansions, states, edge checks, counted state checks, distance queries and a digest
// of the path, for BurARAstar's and LatticeARAstar's graphs on a fixed expansion budget (BurARAstar's also with
// lazy edges, the planners' default), and whole searches to their first solution on 2DoF_HARD. The figures are
// main's at c6325b5, before the expansion was made cheaper (issue 15.3): speed work must leave every one as it is.
#include <cstdint>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include <ompl/util/Console.h>

#include "burstar/collision/clearance_checker.h"
#include "burstar/problem/planning_problem.h"
#include "burstar/search/arastar.h"
#include "burstar/search/bur_primitives.h"
#include "burstar/search/joint_lattice_graph.h"

#include "config_problems.h"

using namespace burstar;

namespace
{
    constexpr double kDegree = 3.14159265358979323846 / 180.0;

    struct Counts
    {
        std::uint64_t expansions;
        std::size_t states;
        std::uint64_t edgeChecks;
        std::size_t stateChecks;
        std::size_t distanceQueries;
        std::uint64_t pathDigest;  // FNV-1a over the path's state ids; 0 without a path
    };

    std::string describe(const Counts &c)
    {
        return "{" + std::to_string(c.expansions) + ", " + std::to_string(c.states) + ", " +
               std::to_string(c.edgeChecks) + ", " + std::to_string(c.stateChecks) + ", " +
               std::to_string(c.distanceQueries) + ", " + std::to_string(c.pathDigest) + "ull}";
    }

    // The search the planners run with the paper's settings (BurARAstar: d_crit 0.03 m; LatticeARAstar: the 2n
    // fixed primitives), from the problem's start, until the budget is spent or the goal is reached.
    Counts paperSearch(int dof, int scene, bool burs, double degrees, std::uint64_t budget, double &cost,
                       bool lazyEdges = false)
    {
        PlanningProblem problem = burstar_test::loadPlanar(dof, scene);
        const auto si = problem.setup->getSpaceInformation();
        si->setup();
        problem.checker->resetCounters();
        BurPrimitives::Options burOptions;
        burOptions.criticalDistance = 0.03;
        BurPrimitives bur(si, *problem.checker, problem.checker->jointMap(), burOptions);
        FixedPrimitives fixed;
        JointLatticeGraph graph(si, problem.checker->jointMap(),
                                burs ? static_cast<SuccessorGenerator &>(bur) : fixed);
        JointDistanceHeuristic heuristic(graph);
        ARAStar search(graph, heuristic);
        JointLatticeGraph::Options options;
        options.resolution = degrees * kDegree;
        options.lazyEdges = lazyEdges;
        graph.reset(problem.start.data(), {problem.goal}, options);
        ARAStar::Options searchOptions;
        searchOptions.initialEpsilon = 50.0;
        search.reset(searchOptions);
        search.search([&] { return search.expansions() >= budget; });
        std::uint64_t digest = 0;
        if (!search.path().empty())
        {
            digest = 1469598103934665603ull;
            for (const StateId id : search.path())
                digest = (digest ^ id) * 1099511628211ull;
        }
        cost = search.goalCost();
        return {search.expansions(),
                graph.stateCount(),
                graph.edgeChecks(),
                problem.checker->collisionChecks(),
                problem.checker->distanceQueries(),
                digest};
    }

    void expectCounts(const Counts &got, const Counts &pinned)
    {
        EXPECT_EQ(got.expansions, pinned.expansions);
        EXPECT_EQ(got.states, pinned.states);
        EXPECT_EQ(got.edgeChecks, pinned.edgeChecks);
        EXPECT_EQ(got.stateChecks, pinned.stateChecks);
        EXPECT_EQ(got.distanceQueries, pinned.distanceQueries);
        EXPECT_EQ(got.pathDigest, pinned.pathDigest);
        if (::testing::Test::HasFailure())
            ADD_FAILURE() << "measured " << describe(got);
    }

    // Measured at c6325b5 (release build; the counts do not depend on the machine).
    constexpr Counts kBurOnABudget{60000, 299077, 530954, 4733924, 60000, 0ull};
    constexpr Counts kLatticeOnABudget{60000, 258031, 673041, 8288062, 0, 0ull};
    constexpr Counts kLazyBurOnABudget{60000, 299436, 250447, 929704, 60000, 0ull};
    constexpr Counts kTwoDofBur{1211, 1450, 2561, 13115, 1211, 11946083641332506802ull};
    constexpr Counts kTwoDofLattice{1240, 1471, 3858, 24022, 0, 14864554439508036887ull};
    constexpr double kTwoDofBurCost = 6.9049490148237194;
    constexpr double kTwoDofLatticeCost = 7.4634543754619056;

    class ExpansionCounts : public ::testing::Test
    {
    protected:
        void SetUp() override { ompl::msg::setLogLevel(ompl::msg::LOG_WARN); }
    };
}  // namespace

TEST_F(ExpansionCounts, SevenDofHardBurSearchOnABudget)
{
    double cost = 0.0;
    expectCounts(paperSearch(7, 3, true, 9.0, 60000, cost), kBurOnABudget);
}

TEST_F(ExpansionCounts, SevenDofHardLatticeSearchOnABudget)
{
    double cost = 0.0;
    expectCounts(paperSearch(7, 3, false, 9.0, 60000, cost), kLatticeOnABudget);
}

TEST_F(ExpansionCounts, SevenDofHardBurSearchWithLazyEdgesOnABudget)
{
    // The planners' default checks edges when they are popped.
    double cost = 0.0;
    expectCounts(paperSearch(7, 3, true, 9.0, 60000, cost, true), kLazyBurOnABudget);
}

TEST_F(ExpansionCounts, TwoDofHardBothSearchesToTheirFirstSolution)
{
    double cost = 0.0;
    expectCounts(paperSearch(2, 3, true, 4.0, 1000000, cost), kTwoDofBur);
    EXPECT_DOUBLE_EQ(cost, kTwoDofBurCost) << cost;
    expectCounts(paperSearch(2, 3, false, 4.0, 1000000, cost), kTwoDofLattice);
    EXPECT_DOUBLE_EQ(cost, kTwoDofLatticeCost) << cost;
}
