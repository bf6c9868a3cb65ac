// The Franka Panda on MotionBenchMaker problems: bur successors certified against the world and against
// self-collision, and the default planner solving development problems.

#include <cmath>

#include <gtest/gtest.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/util/Console.h>

#include "burstar/planners/bur_arastar.h"
#include "burstar/problem/planning_problem.h"
#include "burstar/robot/urdf_loader.h"
#include "burstar/search/bur_primitives.h"
#include "burstar/search/lattice.h"
#include "spine_check.h"
#include "config_problems.h"

namespace ob = ompl::base;
namespace og = ompl::geometric;

namespace
{
    const std::string kConfigs = std::string(BURSTAR_SOURCE_DIR) + "/configs/";

}  // namespace

class PandaPlanning : public ::testing::Test
{
protected:
    void SetUp() override { ompl::msg::setLogLevel(ompl::msg::LOG_ERROR); }
};

TEST_F(PandaPlanning, NoBurSuccessorIsInSelfOrWorldCollision)
{
    // Many expansions of a real search (the joint-distance heuristic explores widely), and every certified
    // spine from each of them re-checked densely against the world and the SRDF's self-collision pairs: the
    // paper's one-layer burs and generalized burs of five layers.
    for (const int layers : {1, 5})
    {
        const std::string what = "box_panda 0001, layers " + std::to_string(layers);
        SCOPED_TRACE(what);
        auto problem = burstar_test::loadPanda("box_panda", "0001");
        const auto si = problem.setup->getSpaceInformation();
        auto planner = std::make_shared<burstar::BurARAstar>(si);
        planner->setHeuristic("joint");
        planner->setEpsilon(50.0);
        planner->setRepairTime(0.0);
        planner->setMaxStates(30000);
        planner->setBurLayers(layers);
        planner->recordExpansions(true);
        problem.setup->setPlanner(planner);
        problem.setup->setup();
        problem.setup->solve(20.0);
        const auto expanded = planner->expandedStates();
        ASSERT_GT(expanded.size(), 100u);

        burstar::BurPrimitives::Options options;
        options.layers = layers;
        const auto checked = burstar_test::checkSpinesDensely(si, *problem.checker, expanded,
                                                              planner->getPrimitiveLength(), options, 400, what);
        ASSERT_TRUE(checked.passed);
        EXPECT_GT(checked.certified, 100u);
        // The self-distance bound must actually have been in force somewhere, or this test proves little.
        EXPECT_GT(checked.selfLimited, 0u);
        if (layers > 1)
            EXPECT_GT(checked.layeredSpines, 0u) << "no spine got a second layer: the test proves nothing";
    }
}

TEST_F(PandaPlanning, DefaultBurARAstarSolvesDevelopmentProblems)
{
    for (const auto &[scene, number] : std::vector<std::pair<std::string, std::string>>{
             {"box_panda", "0001"}, {"cage_panda", "0002"}, {"table_pick_panda", "0003"}})
    {
        auto problem = burstar_test::loadPanda(scene, number);
        auto planner = std::make_shared<burstar::BurARAstar>(problem.setup->getSpaceInformation());
        planner->setRepairTime(0.0);
        problem.setup->setPlanner(planner);
        problem.setup->setup();
        ASSERT_EQ(problem.setup->solve(30.0), ob::PlannerStatus::EXACT_SOLUTION) << scene << " " << number;
        EXPECT_TRUE(problem.setup->getSolutionPath().check()) << scene;
    }
}

TEST_F(PandaPlanning, InAnEmptySceneSpinesAreBoundedBySelfCollision)
{
    // With no obstacles the world allows any spine up to the joint limits; only the self-distance bound keeps
    // the arm from folding into itself. Random valid states, every certified spine re-checked densely.
    const auto robot = burstar::loadRobot(kConfigs + "robots/panda/panda_spherized.urdf",
                                          kConfigs + "robots/panda/panda.srdf");
    burstar::PlanningProblem problem =
        burstar::makePlanningProblem(robot, burstar::Scene{}, [&] {
            burstar::PlanRequest request;
            for (const auto &joint : robot->joints())
            {
                request.startNames.push_back(joint.name);
                request.startPositions.push_back(0.0);
                request.goal.push_back({joint.name, 0.0, 0.0, 0.0});
            }
            return request;
        }());
    const auto si = problem.setup->getSpaceInformation();
    const burstar::JointVectorMap &map = problem.checker->jointMap();
    auto sampler = si->allocStateSampler();
    ob::ScopedState<> state(si);
    std::vector<std::vector<double>> samples;
    for (int sample = 0; sample < 300; ++sample)
    {
        do
            sampler->sampleUniform(state.get());
        while (!si->isValid(state.get()));
        samples.push_back(map.toVector(state.get()));
    }
    const auto checked = burstar_test::checkSpinesDensely(si, *problem.checker, samples, 4.0 * M_PI / 180.0, {},
                                                          samples.size(), "empty scene");
    ASSERT_TRUE(checked.passed);
    const std::size_t spines = checked.certified;
    // With no obstacles there is nothing to layer against (the clearance is +inf and only the self-distance bound
    // limits a spine): generalized burs make exactly the same moves.
    burstar::BurPrimitives::Options fiveLayers;
    fiveLayers.layers = 5;
    burstar::BurPrimitives one(si, *problem.checker, map, {}), five(si, *problem.checker, map, fiveLayers);
    burstar::JointLattice lattice;
    burstar::JointLattice::Joints joints{map.lower(), map.upper(), std::vector<char>(map.size(), 0), {}};
    std::vector<burstar::Move> a, b;
    for (const auto &q : samples)
    {
        lattice.reset(joints, q.data(), 4.0 * M_PI / 180.0);
        a.clear();
        b.clear();
        one.moves(q.data(), lattice, a);
        five.moves(q.data(), lattice, b);
        ASSERT_EQ(a.size(), b.size());
        for (std::size_t m = 0; m < a.size(); ++m)
        {
            ASSERT_EQ(a[m].joint, b[m].joint);
            ASSERT_EQ(a[m].steps, b[m].steps);
            ASSERT_EQ(a[m].certified, b[m].certified);
        }
    }
    EXPECT_GT(spines, 1000u);
}
