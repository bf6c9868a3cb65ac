// The `authors` preset and its switches: what each preset sets, that every piece can be switched alone and
// rejects values it does not know, the first-state lattice, and the paper's Table I-III counts with the preset.

#include <cmath>
#include <map>
#include <string>

#include <gtest/gtest.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/base/StateValidityChecker.h>
#include <ompl/util/Console.h>
#include <ompl/util/Exception.h>

#include "burstar/planners/bur_arastar.h"
#include "burstar/planners/lattice_arastar.h"
#include "burstar/search/lattice.h"
#include "config_problems.h"
#include "csv_rows.h"

namespace ob = ompl::base;
using namespace burstar;

namespace
{
    constexpr double kDegree = 3.14159265358979323846 / 180.0;

    std::string param(ob::Planner &planner, const std::string &name)
    {
        std::string value;
        EXPECT_TRUE(planner.params().getParam(name, value)) << name;
        return value;
    }

    struct Counts
    {
        std::uint64_t first{0};
        std::uint64_t total{0};
        double length{0.0};
    };

    template <typename Planner>
    Counts solve2dof(int scene, int degrees, const std::map<std::string, std::string> &settings = {})
    {
        auto problem = burstar_test::loadPlanar(2, scene);
        auto planner = std::make_shared<Planner>(problem.setup->getSpaceInformation());
        EXPECT_TRUE(planner->params().setParam("preset", "authors"));
        planner->setWorkspace(problem.request.workspace);
        for (const auto &[key, value] : settings)
            EXPECT_TRUE(planner->params().setParam(key, value)) << key;
        planner->setEpsilon(10.0);
        planner->setPrimitiveLength(degrees * kDegree);
        planner->setPlanningTime(5.0);
        planner->setRepairTime(1.0);
        problem.setup->setPlanner(planner);
        problem.setup->setup();
        problem.setup->solve(7.0);
        Counts counts;
        counts.first = planner->firstSolutionExpansions();
        counts.total = planner->expansions();
        if (problem.setup->haveExactSolutionPath())
            counts.length = problem.setup->getSolutionPath().length();
        return counts;
    }

    struct PaperRow
    {
        unsigned long nInit{0}, nFinal{0};
        double c{0.0};
    };

    // paper_tables_2dof.csv: scenario,m_prim_deg,planner,t_init_ms,n_init,t_final_ms,n_final,c
    std::map<std::string, PaperRow> paperTables()
    {
        std::map<std::string, PaperRow> rows;
        for (const auto &f :
             burstar_test::csvRows(burstar_test::configsDir() + "benchmarks/paper/reference/paper_tables_2dof.csv"))
            if (f.size() == 8)
                rows[f[0] + "/" + f[1] + "/" + f[2]] = {std::stoul(f[4]), std::stoul(f[6]), std::stod(f[7])};
        return rows;
    }
}  // namespace

class AuthorsPreset : public ::testing::Test
{
protected:
    void SetUp() override { ompl::msg::setLogLevel(ompl::msg::LOG_ERROR); }
};

TEST_F(AuthorsPreset, SetsEveryPieceAndTheOtherPresetsResetThem)
{
    auto problem = burstar_test::loadPlanar(2, 1);
    BurARAstar burs(problem.setup->getSpaceInformation());
    LatticeARAstar fixed(problem.setup->getSpaceInformation());
    const std::map<std::string, std::string> bursDefault = {
        {"costs", "euclidean"}, {"ties", "smaller_h"}, {"incons", "once"}, {"goal_connection_first", "0"},
        {"lattice", "anchored"}, {"limits", "bounds"}, {"clearance_model", "exact"}, {"edge_check", "joint"},
        {"radii", "axis"},
        {"spine_limit", "joint_limits"}, {"spine_floor", "strict"}, {"fallback_prefix", "1"},
        {"spine_end", "floored"}};
    const std::map<std::string, std::string> bursAuthors = {
        {"costs", "authors"}, {"ties", "smpl"}, {"incons", "smpl"}, {"goal_connection_first", "0"},
        {"lattice", "first_state"}, {"limits", "pi"}, {"clearance_model", "voxel"}, {"edge_check", "waypoint"},
        {"radii", "authors"},
        {"spine_limit", "pi"}, {"spine_floor", "authors"}, {"fallback_prefix", "0"}, {"spine_end", "floored"},
        {"heuristic", "joint"}};
    ASSERT_TRUE(burs.params().setParam("preset", "authors"));
    for (const auto &[key, value] : bursAuthors)
        EXPECT_EQ(param(burs, key), value) << key;
    EXPECT_DOUBLE_EQ(burs.getClearanceOffset(), 0.02);
    ASSERT_TRUE(burs.params().setParam("preset", "default"));
    for (const auto &[key, value] : bursDefault)
        EXPECT_EQ(param(burs, key), value) << key;
    EXPECT_DOUBLE_EQ(burs.getClearanceOffset(), 0.0);
    // paper: the authors' search on burstar's exact geometry.
    ASSERT_TRUE(burs.params().setParam("preset", "paper"));
    EXPECT_EQ(param(burs, "costs"), "authors");
    EXPECT_EQ(param(burs, "ties"), "smpl");
    EXPECT_EQ(param(burs, "incons"), "once");
    EXPECT_EQ(param(burs, "clearance_model"), "exact");
    EXPECT_EQ(param(burs, "lattice"), "anchored");
    EXPECT_DOUBLE_EQ(burs.getClearanceOffset(), 0.02);

    ASSERT_TRUE(fixed.params().setParam("preset", "authors"));
    EXPECT_EQ(param(fixed, "goal_connection_first"), "1");
    EXPECT_EQ(param(fixed, "clearance_model"), "voxel");
    EXPECT_EQ(param(fixed, "limits"), "bounds");  // the authors' baseline checks the URDF's limits
    ASSERT_TRUE(fixed.params().setParam("preset", "default"));
    EXPECT_EQ(param(fixed, "goal_connection_first"), "0");
}

TEST_F(AuthorsPreset, EverySwitchRejectsWhatItDoesNotKnow)
{
    auto problem = burstar_test::loadPlanar(2, 1);
    BurARAstar burs(problem.setup->getSpaceInformation());
    for (const char *name : {"preset", "costs", "ties", "incons", "lattice", "limits", "clearance_model", "edge_check",
                             "radii", "spine_limit", "spine_floor", "spine_end"})
        EXPECT_THROW(burs.params().setParam(name, "nonsense"), ompl::Exception) << name;
    for (const char *name : {"base_radius", "voxel_size", "voxel_max_distance", "spine_unit"})
        EXPECT_THROW(burs.params().setParam(name, "-1"), ompl::Exception) << name;
    EXPECT_THROW(burs.params().setParam("voxel_size", "0"), ompl::Exception);
    EXPECT_THROW(burs.params().setParam("fallback_prefix", "2"), ompl::Exception);
    EXPECT_THROW(burs.params().setParam("workspace", "1,2,3"), ompl::Exception);
    EXPECT_THROW(burs.params().setParam("workspace", "0,0,0,1,-1,1"), ompl::Exception);
    EXPECT_THROW(burs.params().setParam("workspace", "0,0,0,1,1,x"), ompl::Exception);
    EXPECT_TRUE(burs.params().setParam("workspace", "-1,-1,-1,1,1,1"));
    EXPECT_EQ(param(burs, "workspace"), "-1,-1,-1,1,1,1");
    EXPECT_TRUE(burs.params().setParam("workspace", ""));
    EXPECT_EQ(param(burs, "workspace"), "");
}

TEST_F(AuthorsPreset, MovesOffTheGridNeedTheFirstStateLattice)
{
    auto problem = burstar_test::loadPlanar(2, 1);
    auto burs = std::make_shared<BurARAstar>(problem.setup->getSpaceInformation());
    ASSERT_TRUE(burs->params().setParam("spine_end", "raw"));
    problem.setup->setPlanner(burs);
    EXPECT_THROW(problem.setup->setup(), ompl::Exception);
    ASSERT_TRUE(burs->params().setParam("lattice", "first_state"));
    problem.setup->setup();
    EXPECT_EQ(problem.setup->solve(5.0), ob::PlannerStatus::EXACT_SOLUTION);
}

TEST_F(AuthorsPreset, TheVoxelModelNeedsBurstarsChecker)
{
    auto problem = burstar_test::loadPlanar(2, 1);
    auto si = std::make_shared<ob::SpaceInformation>(problem.setup->getStateSpace());
    si->setStateValidityChecker([](const ob::State *) { return true; });
    si->setup();
    LatticeARAstar fixed(si);
    ASSERT_TRUE(fixed.params().setParam("clearance_model", "voxel"));
    auto pdef = std::make_shared<ob::ProblemDefinition>(si);
    pdef->setStartAndGoalStates(problem.setup->getProblemDefinition()->getStartState(0),
                                problem.setup->getProblemDefinition()->getStartState(0));
    fixed.setProblemDefinition(pdef);
    EXPECT_THROW(fixed.setup(), ompl::Exception);
}

TEST_F(AuthorsPreset, TheFirstStateLatticeKeepsTheFirstValuesOfEveryKeyCell)
{
    JointLattice lattice;
    JointLattice::Joints joints{{-3.14159, -3.14159}, {3.14159, 3.14159}, {0, 0}, {}};
    const double start[] = {0.5, -0.3};
    lattice.reset(joints, start, 8 * kDegree, JointLattice::Identity::FirstState, kDegree);
    ASSERT_EQ(lattice.size(), 1u);
    std::vector<double> buffer(2);
    bool created = false;
    const StateId plus = lattice.neighbour(0, 0, 1, &created);
    EXPECT_TRUE(created);
    EXPECT_DOUBLE_EQ(lattice.values(plus, buffer.data())[0], 0.5 + 8 * kDegree);
    EXPECT_DOUBLE_EQ(lattice.target()[0], 0.5 + 8 * kDegree);
    // Back again: the start's cell, with the start's values, whatever the rounding of the way back.
    const StateId back = lattice.neighbour(plus, 0, -1, &created);
    EXPECT_FALSE(created);
    EXPECT_EQ(back, 0u);
    EXPECT_EQ(lattice.values(back, buffer.data())[0], 0.5);
    // A displacement inside the same 1-degree cell finds the state there, and reports where it went.
    const StateId near = lattice.displaced(0, 1, 0.2 * kDegree, &created);
    EXPECT_FALSE(created);
    EXPECT_EQ(near, 0u);
    EXPECT_DOUBLE_EQ(lattice.target()[1], -0.3 + 0.2 * kDegree);
    EXPECT_EQ(lattice.values(near, buffer.data())[1], -0.3);
    // A value inserted first keeps its cell: a later move into it finds those values.
    const double goal[] = {0.5 + 16 * kDegree + 0.3 * kDegree, -0.3};
    const StateId goalCell = lattice.insertState(goal);
    const StateId two = lattice.neighbour(plus, 0, 1, &created);
    EXPECT_EQ(two, goalCell);
    EXPECT_EQ(lattice.values(two, buffer.data())[0], goal[0]);
    // The limits: no state beyond them.
    const double high[] = {3.1, 0.0};
    lattice.reset(joints, high, 8 * kDegree, JointLattice::Identity::FirstState, kDegree);
    EXPECT_EQ(lattice.neighbour(0, 0, 1), kNoState);
    EXPECT_NE(lattice.neighbour(0, 0, -1), kNoState);
    // The anchored grid has no displaced moves.
    lattice.reset(joints, start, 8 * kDegree);
    EXPECT_THROW(lattice.displaced(0, 0, 0.1), std::logic_error);
}

TEST_F(AuthorsPreset, ReproducesThePapersTableOneAndNearlyTablesTwoAndThree)
{
    // 2DoF_EASY: every row of Table I (n_init, n_final, c), both planners, 4-12 degrees. MEDIUM and HARD: the
    // first-solution expansions within one, the totals within 0.2% (the means of the paper's tables there differ
    // from our single deterministic runs by up to 3 expansions at 4-5 degrees, docs/results.md).
    const auto paper = paperTables();
    ASSERT_EQ(paper.size(), 54u);
    const char *names[] = {"2DoF_EASY", "2DoF_MEDIUM", "2DoF_HARD"};
    for (int scene = 1; scene <= 3; ++scene)
        for (int degrees = 4; degrees <= 12; ++degrees)
            for (const char *planner : {"fixed", "bur"})
            {
                const std::string key = std::string(names[scene - 1]) + "/" + std::to_string(degrees) + "/" + planner;
                SCOPED_TRACE(key);
                const Counts ours = std::string(planner) == "fixed" ? solve2dof<LatticeARAstar>(scene, degrees)
                                                                    : solve2dof<BurARAstar>(scene, degrees);
                const PaperRow &theirs = paper.at(key);
                if (scene == 1)
                {
                    EXPECT_EQ(ours.first, theirs.nInit);
                    EXPECT_EQ(ours.total, theirs.nFinal);
                }
                else
                {
                    EXPECT_NEAR(double(ours.first), double(theirs.nInit), 1.0);
                    EXPECT_NEAR(double(ours.total), double(theirs.nFinal), 0.002 * double(theirs.nFinal));
                }
                EXPECT_NEAR(ours.length, theirs.c, 0.005);
            }
}

namespace
{
    // authors_summary_7dof.csv: scenario,m_prim_deg,planner,runs,solved_runs,t_init_s_median,n_init_median,...
    std::map<std::string, unsigned long> authors7dof()
    {
        std::map<std::string, unsigned long> rows;
        for (const auto &f :
             burstar_test::csvRows(burstar_test::configsDir() + "benchmarks/paper/reference/authors_summary_7dof.csv"))
            if (f.size() >= 7 && f[4] != "0")
                rows[f[0] + "/" + f[1] + "/" + f[2]] = std::stoul(f[6]);
        return rows;
    }

    template <typename Planner>
    std::uint64_t firstSolution7dof(int scene, int degrees, const std::string &limits = "")
    {
        auto problem = burstar_test::loadPlanar(7, scene);
        auto planner = std::make_shared<Planner>(problem.setup->getSpaceInformation());
        EXPECT_TRUE(planner->params().setParam("preset", "authors"));
        if (!limits.empty())
            EXPECT_TRUE(planner->params().setParam("limits", limits));
        planner->setWorkspace(problem.request.workspace);
        planner->setBaseRadius(0.1);  // the authors' collision model file (configs/benchmarks/paper_authors/)
        planner->setEpsilon(50.0);
        planner->setPrimitiveLength(degrees * kDegree);
        planner->setRepairTime(0.0);
        problem.setup->setPlanner(planner);
        problem.setup->setup();
        problem.setup->solve(600.0);
        EXPECT_TRUE(problem.setup->haveExactSolutionPath());
        return planner->firstSolutionExpansions();
    }
}  // namespace

TEST_F(AuthorsPreset, ReproducesTheAuthorsSevenDofFirstSolutions)
{
    // The authors' medians (deterministic: all 100 of their runs agree): 7DoF_EASY at every length with both
    // planners, and 7DoF_MEDIUM at 12 degrees, where the lattice from joint 1 = 0 reaches 180 degrees: burs with
    // the preset's limits = pi, the authors' fixed-primitive count only if their baseline reached it too (it
    // checks the URDF's +-3.14159, and at 10 degrees it did not: docs/results.md).
    const auto authors = authors7dof();
    ASSERT_EQ(authors.size(), 34u);  // the rows with a solution
    for (int degrees = 5; degrees <= 12; ++degrees)
    {
        SCOPED_TRACE("7DoF_EASY at " + std::to_string(degrees) + " deg");
        const std::string key = "7DoF_EASY/" + std::to_string(degrees) + "/";
        EXPECT_EQ(firstSolution7dof<LatticeARAstar>(1, degrees), authors.at(key + "fixed"));
        EXPECT_EQ(firstSolution7dof<BurARAstar>(1, degrees), authors.at(key + "bur"));
    }
    EXPECT_EQ(firstSolution7dof<LatticeARAstar>(2, 12, "pi"), authors.at("7DoF_MEDIUM/12/fixed"));
    EXPECT_EQ(firstSolution7dof<BurARAstar>(2, 12), authors.at("7DoF_MEDIUM/12/bur"));
}
