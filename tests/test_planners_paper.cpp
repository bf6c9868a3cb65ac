// The planners on the paper's planar scenarios: the done-criteria as machine-independent counts, and
// the guarantees every bur successor and every returned path must meet.

#include <cmath>
#include <map>

#include <gtest/gtest.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/util/Console.h>

#include "burstar/planners/bur_arastar.h"
#include "burstar/planners/lattice_arastar.h"
#include "burstar/problem/planning_problem.h"
#include "burstar/robot/urdf_loader.h"
#include "burstar/search/bur_primitives.h"
#include "burstar/search/lattice.h"
#include "spine_check.h"
#include "config_problems.h"
#include "csv_rows.h"

namespace ob = ompl::base;
namespace og = ompl::geometric;

namespace
{
    const std::string kConfigs = std::string(BURSTAR_SOURCE_DIR) + "/configs/";

    struct PaperRow
    {
        double c{0.0};
        unsigned long nInit{0};
    };

    // paper_tables_2dof.csv: scenario,m_prim_deg,planner,t_init_ms,n_init,t_final_ms,n_final,c
    std::map<std::string, PaperRow> loadPaperTables()
    {
        std::map<std::string, PaperRow> rows;
        for (const auto &f : burstar_test::csvRows(kConfigs + "benchmarks/paper/reference/paper_tables_2dof.csv"))
            if (f.size() == 8)
                rows[f[0] + "/" + f[1] + "/" + f[2]] = {std::stod(f[7]), std::stoul(f[4])};
        return rows;
    }

    template <typename Planner>
    std::shared_ptr<Planner> solvePaperSettings(burstar::PlanningProblem &problem, int degrees, double epsilon,
                                                double planningTime, double repairTime,
                                                const std::string &heuristic = "experience")
    {
        auto planner = std::make_shared<Planner>(problem.setup->getSpaceInformation());
        planner->setHeuristic(heuristic);
        // The search's own first solution, not the guide path (the default publishes that first).
        planner->setPublishGuide(false);
        planner->setEpsilon(epsilon);
        planner->setPrimitiveLength(degrees * M_PI / 180.0);
        planner->setPlanningTime(planningTime);
        planner->setRepairTime(repairTime);
        problem.setup->setPlanner(planner);
        problem.setup->setup();
        problem.setup->solve(planningTime + repairTime + 1.0);
        return planner;
    }
}  // namespace

class PaperScenarios : public ::testing::Test
{
protected:
    void SetUp() override { ompl::msg::setLogLevel(ompl::msg::LOG_ERROR); }
};

TEST_F(PaperScenarios, TwoDofBothPlannersReachEpsilonOneWithPathsNoLongerThanThePapers)
{
    const auto paper = loadPaperTables();
    ASSERT_EQ(paper.size(), 54u) << "configs/benchmarks/paper/reference/paper_tables_2dof.csv";
    const char *names[] = {"2DoF_EASY", "2DoF_MEDIUM", "2DoF_HARD"};
    for (const std::string heuristic : {"joint", "experience"})
    for (int scene = 1; scene <= 3; ++scene)
        for (int degrees = 4; degrees <= 12; ++degrees)
        {
            SCOPED_TRACE(std::string(names[scene - 1]) + " at " + std::to_string(degrees) + " deg, heuristic " +
                         heuristic);
            auto fixedProblem = burstar_test::loadPlanar(2, scene);
            auto fixed =
                solvePaperSettings<burstar::LatticeARAstar>(fixedProblem, degrees, 10.0, 5.0, 1.0, heuristic);
            auto bursProblem = burstar_test::loadPlanar(2, scene);
            auto burs = solvePaperSettings<burstar::BurARAstar>(bursProblem, degrees, 10.0, 5.0, 1.0, heuristic);
            ASSERT_TRUE(fixedProblem.setup->haveExactSolutionPath());
            ASSERT_TRUE(bursProblem.setup->haveExactSolutionPath());
            EXPECT_DOUBLE_EQ(fixed->currentEpsilon(), 1.0);
            EXPECT_DOUBLE_EQ(burs->currentEpsilon(), 1.0);
            EXPECT_TRUE(burs->usesBurs());

            const std::string key = std::string(names[scene - 1]) + "/" + std::to_string(degrees) + "/";
            const double paperFixed = paper.at(key + "fixed").c, paperBurs = paper.at(key + "bur").c;
            EXPECT_LE(fixedProblem.setup->getSolutionPath().length(), 1.07 * paperFixed);
            EXPECT_LE(bursProblem.setup->getSolutionPath().length(), 1.07 * paperBurs);
            // Burs must never cost many more expansions than fixed primitives to a first solution.
            EXPECT_LE(double(burs->firstSolutionExpansions()), 1.05 * double(fixed->firstSolutionExpansions()));
        }
}

TEST_F(PaperScenarios, SevenDofEasyFirstSolutionWithBursUnderThePapersHeuristic)
{
    auto problem = burstar_test::loadPlanar(7, 1);
    auto burs = solvePaperSettings<burstar::BurARAstar>(problem, 9, 50.0, 60.0, 0.0, "joint");
    ASSERT_TRUE(problem.setup->haveExactSolutionPath());
    EXPECT_LT(burs->firstSolutionExpansions(), 1000u);
}

TEST_F(PaperScenarios, SevenDofFirstSolutionsAtEveryPrimitiveLengthWithTheDefaultHeuristic)
{
    // Issue 9's target in counts: 7DoF_MEDIUM and 7DoF_HARD solved at 5-12 deg, and at 9-12 deg with at
    // least 10x fewer first-solution expansions than the authors' burs (their medians, authors_summary_7dof.csv:
    // MEDIUM 240882 / 111786 / 108877 / 33741, HARD 437794 / 259862 / 140061 / 90120 at 9 / 10 / 11 / 12 deg).
    const std::map<std::pair<int, int>, unsigned long> authors = {
        {{2, 9}, 240882}, {{2, 10}, 111786}, {{2, 11}, 108877}, {{2, 12}, 33741},
        {{3, 9}, 437794}, {{3, 10}, 259862}, {{3, 11}, 140061}, {{3, 12}, 90120}};
    for (int scene = 2; scene <= 3; ++scene)
        for (int degrees = 5; degrees <= 12; ++degrees)
        {
            SCOPED_TRACE("scene " + std::to_string(scene) + " at " + std::to_string(degrees) + " deg");
            auto problem = burstar_test::loadPlanar(7, scene);
            auto burs = solvePaperSettings<burstar::BurARAstar>(problem, degrees, 50.0, 10.0, 0.0);
            ASSERT_TRUE(problem.setup->haveExactSolutionPath());
            const auto it = authors.find({scene, degrees});
            if (it != authors.end())
                EXPECT_LE(10 * burs->firstSolutionExpansions(), it->second);
        }
}

TEST_F(PaperScenarios, EveryBurSuccessorIsCollisionFreeAlongItsWholeEdge)
{
    // Replays the planner's successor generator on every state the search expanded and re-checks each
    // certified spine densely with the exact checker; with one layer (the paper's bur) and with generalized
    // burs of five layers, each on the states of a search made with the same setting.
    for (const int layers : {1, 5})
        for (const int dof : {2, 7})
            for (int scene = 1; scene <= 3; ++scene)
            {
                const std::string what =
                    std::to_string(dof) + "-DoF scene " + std::to_string(scene) + ", layers " + std::to_string(layers);
                SCOPED_TRACE(what);
                auto problem = burstar_test::loadPlanar(dof, scene);
                auto planner = std::make_shared<burstar::BurARAstar>(problem.setup->getSpaceInformation());
                planner->setPrimitiveLength(8 * M_PI / 180.0);
                planner->setEpsilon(dof == 2 ? 10.0 : 50.0);
                // The first solution is the guide path itself: the search runs in the repair time.
                planner->setRepairTime(30.0);
                planner->setMaxStates(dof == 2 ? 100000 : 20000);
                planner->setBurLayers(layers);
                planner->recordExpansions(true);
                problem.setup->setPlanner(planner);
                problem.setup->setup();
                problem.setup->solve(30.0);
                const auto expanded = planner->expandedStates();
                ASSERT_FALSE(expanded.empty());

                burstar::BurPrimitives::Options options;
                options.layers = layers;
                const auto checked =
                    burstar_test::checkSpinesDensely(problem.setup->getSpaceInformation(), *problem.checker,
                                                     expanded, planner->getPrimitiveLength(), options, 300, what);
                ASSERT_TRUE(checked.passed);
                EXPECT_GT(checked.certified, 0u);
                if (layers > 1 && dof == 7)
                    EXPECT_GT(checked.layeredSpines, 0u) << "no spine got a second layer: the test proves nothing";
            }
}

TEST_F(PaperScenarios, ReturnedPathsPassAFineMotionCheckAndRepeat)
{
    for (int scene = 1; scene <= 3; ++scene)
    {
        std::vector<std::vector<double>> first;
        std::uint64_t firstExpansions = 0;
        for (int run = 0; run < 2; ++run)
        {
            auto problem = burstar_test::loadPlanar(7, scene);
            auto planner = std::make_shared<burstar::BurARAstar>(problem.setup->getSpaceInformation());
            planner->setPrimitiveLength(12 * M_PI / 180.0);
            planner->setEpsilon(50.0);
            planner->setRepairTime(0.0);
            problem.setup->setPlanner(planner);
            problem.setup->setup();
            ASSERT_EQ(problem.setup->solve(60.0), ob::PlannerStatus::EXACT_SOLUTION) << "scene " << scene;
            og::PathGeometric path = problem.setup->getSolutionPath();
            std::vector<std::vector<double>> values;
            for (const ob::State *s : path.getStates())
                values.push_back(problem.checker->jointMap().toVector(s));
            // A re-check at a tenth of the planners' edge resolution.
            const auto si = problem.setup->getSpaceInformation();
            for (std::size_t i = 0; i + 1 < path.getStateCount(); ++i)
            {
                const double d = si->distance(path.getState(i), path.getState(i + 1));
                const int samples = 1 + int(d / (0.05 * M_PI / 180.0));
                ob::ScopedState<> s(si);
                for (int k = 0; k <= samples; ++k)
                {
                    si->getStateSpace()->interpolate(path.getState(i), path.getState(i + 1), double(k) / samples,
                                                     s.get());
                    ASSERT_TRUE(si->isValid(s.get())) << "scene " << scene << " segment " << i;
                }
            }
            if (run == 0)
            {
                first = values;
                firstExpansions = planner->expansions();
            }
            EXPECT_EQ(values, first);
            EXPECT_EQ(planner->expansions(), firstExpansions);
        }
    }
}
