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

namespace ob = ompl::base;
namespace og = ompl::geometric;

namespace
{
    const std::string kConfigs = std::string(BURSTAR_SOURCE_DIR) + "/configs/";

    burstar::PlanningProblem loadPanda(const std::string &scene, const std::string &number)
    {
        const std::string dir = kConfigs + "scenarios/mbm_panda/" + scene + "/";
        return burstar::loadPlanningProblem(kConfigs + "robots/panda/panda_spherized.urdf",
                                            kConfigs + "robots/panda/panda.srdf", dir + "scene" + number + ".yaml",
                                            dir + "request" + number + ".yaml");
    }
}  // namespace

class PandaPlanning : public ::testing::Test
{
protected:
    void SetUp() override { ompl::msg::setLogLevel(ompl::msg::LOG_ERROR); }
};

TEST_F(PandaPlanning, NoBurSuccessorIsInSelfOrWorldCollision)
{
    // Many expansions of a real search (the joint-distance heuristic explores widely), and every certified
    // spine from each of them re-checked densely against the world and the SRDF's self-collision pairs.
    auto problem = loadPanda("box_panda", "0001");
    const auto si = problem.setup->getSpaceInformation();
    auto planner = std::make_shared<burstar::BurARAstar>(si);
    planner->setHeuristic("joint");
    planner->setEpsilon(50.0);
    planner->setRepairTime(0.0);
    planner->setMaxStates(30000);
    planner->recordExpansions(true);
    problem.setup->setPlanner(planner);
    problem.setup->setup();
    problem.setup->solve(20.0);
    const auto expanded = planner->expandedStates();
    ASSERT_GT(expanded.size(), 100u);

    burstar::JointVectorMap map(si->getStateSpace());
    burstar::BurPrimitives burs(si, *problem.checker, map, {});
    burstar::JointLattice lattice;
    burstar::JointLattice::Joints joints{map.lower(), map.upper(), std::vector<char>(map.size(), 0)};
    std::vector<burstar::Move> moves;
    std::size_t certified = 0, selfLimited = 0;
    const std::size_t stride = std::max<std::size_t>(1, expanded.size() / 400);
    for (std::size_t e = 0; e < expanded.size(); e += stride)
    {
        const auto &q = expanded[e];
        lattice.reset(joints, q.data(), planner->getPrimitiveLength());
        moves.clear();
        burs.moves(q.data(), lattice, moves);
        const auto &report = burs.lastReport();
        for (const burstar::Move &move : moves)
        {
            if (!move.certified)
                continue;
            ++certified;
            if (!report.selfClearance.empty() && report.selfClearance[move.joint] < report.clearance)
                ++selfLimited;
            const double length = move.steps * lattice.spacing(move.joint);
            const int samples = 1 + int(std::abs(length) / 0.002);
            std::vector<double> s = q;
            for (int k = 1; k <= samples; ++k)
            {
                s[move.joint] = q[move.joint] + length * k / samples;
                ASSERT_TRUE(problem.checker->isCollisionFree(s.data()))
                    << "spine of joint " << move.joint << " by " << length << " rad from expansion " << e;
            }
        }
    }
    EXPECT_GT(certified, 100u);
    // The self-distance bound must actually have been in force somewhere, or this test proves little.
    EXPECT_GT(selfLimited, 0u);
}

TEST_F(PandaPlanning, DefaultBurARAstarSolvesDevelopmentProblems)
{
    for (const auto &[scene, number] : std::vector<std::pair<std::string, std::string>>{
             {"box_panda", "0001"}, {"cage_panda", "0002"}, {"table_pick_panda", "0003"}})
    {
        auto problem = loadPanda(scene, number);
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
    burstar::JointVectorMap map(si->getStateSpace());
    burstar::BurPrimitives burs(si, *problem.checker, map, {});
    burstar::JointLattice lattice;
    burstar::JointLattice::Joints joints{map.lower(), map.upper(), std::vector<char>(map.size(), 0)};
    auto sampler = si->allocStateSampler();
    ob::ScopedState<> state(si);
    std::vector<burstar::Move> moves;
    std::size_t spines = 0;
    for (int sample = 0; sample < 300; ++sample)
    {
        do
            sampler->sampleUniform(state.get());
        while (!si->isValid(state.get()));
        const std::vector<double> q = map.toVector(state.get());
        lattice.reset(joints, q.data(), 4.0 * M_PI / 180.0);
        moves.clear();
        burs.moves(q.data(), lattice, moves);
        for (const burstar::Move &move : moves)
        {
            if (!move.certified)
                continue;
            ++spines;
            const double length = move.steps * lattice.spacing(move.joint);
            const int samples = 1 + int(std::abs(length) / 0.002);
            std::vector<double> s = q;
            for (int k = 1; k <= samples; ++k)
            {
                s[move.joint] = q[move.joint] + length * k / samples;
                ASSERT_TRUE(problem.checker->isCollisionFree(s.data()))
                    << "spine of joint " << move.joint << " by " << length << " rad, sample " << sample;
            }
        }
    }
    EXPECT_GT(spines, 1000u);
}
