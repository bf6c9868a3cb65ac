// What the speed work must not change, in machine-independent counts: JointMotionValidator gives
// DiscreteMotionValidator's answers and counts, searches expand the same states with either, and expansions in
// steady state allocate nothing.
#include <algorithm>
#include <atomic>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <new>
#include <random>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include <ompl/base/DiscreteMotionValidator.h>
#include <ompl/base/ScopedState.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/util/Console.h>

#include "burstar/collision/clearance_checker.h"
#include "burstar/problem/joint_motion_validator.h"
#include "burstar/problem/planning_problem.h"
#include "burstar/robot/robot_model.h"
#include "burstar/search/arastar.h"
#include "burstar/search/bur_primitives.h"
#include "burstar/search/joint_lattice_graph.h"

#include "counting_allocator.h"
#include "config_problems.h"

namespace ob = ompl::base;
using namespace burstar;

namespace
{
    constexpr double kDegree = 3.14159265358979323846 / 180.0;

    // A planar three-link arm whose middle link is a box and last link a cylinder: no sweeps, the generic path.
    PlanningProblem loadSolidArm()
    {
        auto translation = [](double x, double y, double z)
        {
            Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
            pose.translation() = Eigen::Vector3d(x, y, z);
            return pose;
        };
        std::vector<Link> links(4);
        std::vector<Joint> joints(3);
        links[0].name = "base";
        links[0].shapes.push_back(Shape::sphere(0.05, translation(0, 0, 0.1)));
        for (int j = 0; j < 3; ++j)
        {
            Link &link = links[j + 1];
            link.name = "link" + std::to_string(j + 1);
            link.parent = j;
            link.joint = j;
            link.origin = translation(j == 0 ? 0.0 : 0.2, 0.0, 0.0);
            joints[j] = {"joint" + std::to_string(j + 1), JointType::Revolute, Eigen::Vector3d::UnitZ(), -3.1, 3.1,
                         j + 1};
        }
        links[1].shapes.push_back(Shape::sphere(0.04, translation(0.1, 0, 0.25)));
        links[2].shapes.push_back(Shape::box(Eigen::Vector3d(0.2, 0.05, 0.05), translation(0.1, 0, 0.25)));
        links[3].shapes.push_back(Shape::cylinder(0.03, 0.2, translation(0.1, 0, 0.25)));
        auto robot = std::make_shared<RobotModel>("solid_arm", links, joints);
        Scene scene;
        scene.obstacles.push_back({"box", Shape::box(Eigen::Vector3d(0.1, 0.1, 0.5), translation(0.3, 0.3, 0.25))});
        scene.obstacles.push_back({"pillar", Shape::cylinder(0.05, 0.5, translation(-0.3, 0.2, 0.25))});
        PlanRequest request;
        for (int j = 0; j < 3; ++j)
        {
            request.startNames.push_back(joints[j].name);
            request.startPositions.push_back(0.0);
            request.goal.push_back({joints[j].name, j == 0 ? 3.0 : 0.0, 0.0, 0.0});
        }
        return makePlanningProblem(robot, scene, request);
    }

    class SpeedCounts : public ::testing::Test
    {
    protected:
        void SetUp() override { ompl::msg::setLogLevel(ompl::msg::LOG_WARN); }
    };

    // Random motions: from random states, along one joint (short, long, one lattice cell, out of one anchor with
    // and without a certified prefix, after the anchor's clearance query) or along all joints.
    void expectSameAsDiscreteMotionValidator(PlanningProblem &problem, int motions, unsigned seed)
    {
        const ob::SpaceInformationPtr &si = problem.setup->getSpaceInformation();
        si->setup();
        ob::DiscreteMotionValidator reference(si);
        JointMotionValidator fast(si);
        const JointVectorMap &map = problem.checker->jointMap();
        const std::size_t dof = map.size();
        std::mt19937 rng(seed);
        auto uniform = [&](double low, double high) { return std::uniform_real_distribution<double>(low, high)(rng); };
        ob::ScopedState<> from(si->getStateSpace()), to(si->getStateSpace());
        std::vector<double> anchor(dof), a(dof), b(dof);
        const double cell = 9.0 * kDegree;
        int valid = 0;
        for (int motion = 0; motion < motions; ++motion)
        {
            if (motion % 16 == 0)
                for (std::size_t j = 0; j < dof; ++j)
                    anchor[j] = uniform(map.lower()[j], map.upper()[j]);
            const int kind = static_cast<int>(rng() % 7);
            const std::size_t joint = rng() % dof;
            if (kind >= 4)
            {
                a = anchor;
                b = anchor;
                const double step = rng() % 2 ? cell : -cell;
                if (kind >= 5)
                    a[joint] += step * uniform(0.0, 0.9);
                if (kind == 6)
                {
                    ClearanceReport report;
                    problem.checker->computeClearance(anchor.data(), report, 0.03);
                }
                b[joint] += step;
            }
            else
            {
                for (std::size_t j = 0; j < dof; ++j)
                    a[j] = uniform(map.lower()[j], map.upper()[j]);
                b = a;
                if (kind == 3)
                    for (std::size_t j = 0; j < dof; ++j)
                        b[j] += uniform(-0.3, 0.3);
                else
                    b[joint] += kind == 0 ? uniform(-0.05, 0.05) : kind == 1 ? uniform(-0.5, 0.5) : cell;
            }
            for (std::size_t j = 0; j < dof; ++j)
                b[j] = std::clamp(b[j], map.lower()[j], map.upper()[j]);
            map.fromVector(a.data(), from.get());
            map.fromVector(b.data(), to.get());
            problem.checker->resetCounters();
            const bool expected = reference.checkMotion(from.get(), to.get());
            const std::size_t expectedChecks = problem.checker->collisionChecks();
            problem.checker->resetCounters();
            const bool answer = fast.checkMotion(from.get(), to.get());
            ASSERT_EQ(answer, expected) << "motion " << motion << " of kind " << kind;
            ASSERT_EQ(problem.checker->collisionChecks(), expectedChecks) << "motion " << motion << " of kind " << kind;
            valid += expected;
        }
        EXPECT_EQ(fast.getValidMotionCount(), reference.getValidMotionCount());
        EXPECT_EQ(fast.getInvalidMotionCount(), reference.getInvalidMotionCount());
        // Both answers must have been exercised.
        EXPECT_GT(valid, motions / 10);
        EXPECT_LT(valid, motions - motions / 20);
    }

    struct SearchRecord
    {
        std::uint64_t expansions{0};
        std::size_t states{0};
        std::uint64_t edgeChecks{0};
        std::size_t stateChecks{0};
        double cost{0.0};
        std::vector<StateId> path;
        bool operator==(const SearchRecord &o) const
        {
            return expansions == o.expansions && states == o.states && edgeChecks == o.edgeChecks &&
                   stateChecks == o.stateChecks && cost == o.cost && path == o.path;
        }
    };

    SearchRecord searchWith(PlanningProblem &problem, const ob::MotionValidatorPtr &validator, bool burs,
                            double degrees, std::uint64_t budget)
    {
        const ob::SpaceInformationPtr &si = problem.setup->getSpaceInformation();
        si->setMotionValidator(validator);
        si->setup();
        problem.checker->resetCounters();
        BurPrimitives bur(si, *problem.checker, problem.checker->jointMap(), {});
        FixedPrimitives fixed;
        JointLatticeGraph graph(si, problem.checker->jointMap(), burs ? static_cast<SuccessorGenerator &>(bur) : fixed);
        JointDistanceHeuristic heuristic(graph);
        ARAStar search(graph, heuristic);
        JointLatticeGraph::Options options;
        options.resolution = degrees * kDegree;
        graph.reset(problem.start.data(), {problem.goal}, options);
        ARAStar::Options searchOptions;
        searchOptions.initialEpsilon = 50.0;
        search.reset(searchOptions);
        search.search([&] { return search.expansions() >= budget; });
        return {search.expansions(), graph.stateCount(), graph.edgeChecks(), problem.checker->collisionChecks(),
                search.goalCost(), search.path()};
    }
}  // namespace

TEST_F(SpeedCounts, JointMotionValidatorAnswersAndCountsAsDiscreteMotionValidator)
{
    for (const auto &[name, problem] : std::vector<std::pair<std::string, PlanningProblem>>{
             {"7DoF_HARD", burstar_test::loadPlanar(7, 3)},
             {"2DoF_HARD", burstar_test::loadPlanar(2, 3)},
             {"Panda bookshelf_small", burstar_test::loadPanda("bookshelf_small_panda")},
             {"Panda cage", burstar_test::loadPanda("cage_panda")},
             {"arm with a box and a cylinder", loadSolidArm()}})
    {
        SCOPED_TRACE(name);
        PlanningProblem copy = problem;
        expectSameAsDiscreteMotionValidator(copy, 20000, 11);
    }
}

TEST_F(SpeedCounts, PlanningProblemsCheckMotionsWithTheJointMotionValidator)
{
    const PlanningProblem problem = burstar_test::loadPlanar(7, 3);
    const auto validator = problem.setup->getSpaceInformation()->getMotionValidator();
    EXPECT_NE(dynamic_cast<const JointMotionValidator *>(validator.get()), nullptr);
}

TEST_F(SpeedCounts, SearchesExpandTheSameStatesWithEitherValidator)
{
    // The same search twice, once with OMPL's validator: the same expansions, states, edge checks, counted
    // state checks, cost and path.
    struct Case
    {
        int dof, scene;
        bool burs;
        double degrees;
        std::uint64_t budget;
    };
    for (const Case c : {Case{7, 3, true, 9, 3000}, Case{7, 3, false, 9, 3000}, Case{7, 1, true, 8, 100000},
                         Case{7, 2, true, 12, 4000}, Case{2, 3, true, 4, 100000}, Case{2, 2, false, 6, 100000}})
    {
        SCOPED_TRACE(std::to_string(c.dof) + "-DoF scene " + std::to_string(c.scene) + (c.burs ? " burs" : " fixed"));
        PlanningProblem problem = burstar_test::loadPlanar(c.dof, c.scene);
        const auto si = problem.setup->getSpaceInformation();
        const SearchRecord reference =
            searchWith(problem, std::make_shared<ob::DiscreteMotionValidator>(si), c.burs, c.degrees, c.budget);
        const SearchRecord fast =
            searchWith(problem, std::make_shared<JointMotionValidator>(si), c.burs, c.degrees, c.budget);
        EXPECT_TRUE(fast == reference) << "expansions " << fast.expansions << " vs " << reference.expansions
                                       << ", states " << fast.states << " vs " << reference.states
                                       << ", state checks " << fast.stateChecks << " vs " << reference.stateChecks;
        EXPECT_GT(reference.expansions, 10u);
    }
}

TEST_F(SpeedCounts, ClearanceReportRadiiAreTheRobotModels)
{
    // The clearance query computes the enclosing radii from the sphere centres it placed; RobotModel computes
    // them shape by shape from the link poses. The same bound, up to rounding.
    for (PlanningProblem problem : {burstar_test::loadPlanar(7, 3), burstar_test::loadPlanar(2, 2),
                                    burstar_test::loadPanda("bookshelf_small_panda")})
    {
        const RobotModel &robot = *problem.robot;
        std::mt19937 rng(5);
        ClearanceReport report;
        std::vector<double> radii(robot.dof()), linkRadii(robot.dof() * robot.linkCount());
        for (int i = 0; i < 2000; ++i)
        {
            std::vector<double> q(robot.dof());
            for (std::size_t j = 0; j < robot.dof(); ++j)
                q[j] = std::uniform_real_distribution<double>(robot.joints()[j].lower, robot.joints()[j].upper)(rng);
            problem.checker->computeClearance(q.data(), report);
            const auto poses = robot.forwardKinematics(q);
            robot.enclosingRadii(poses.data(), radii.data(), linkRadii.data());
            for (std::size_t j = 0; j < robot.dof(); ++j)
                ASSERT_NEAR(report.jointRadii[j], radii[j], 1e-12) << robot.name() << " joint " << j;
            for (std::size_t k = 0; k < linkRadii.size(); ++k)
                ASSERT_NEAR(report.linkRadii[k], linkRadii[k], 1e-12) << robot.name() << " entry " << k;
        }
    }
}

TEST_F(SpeedCounts, SteadyStateExpansionsAllocateNothingButLatticeGrowth)
{
    // JointLatticeGraph::successors on 7-DoF states in breadth-first order, BurPrimitives' clearance query and
    // edge checks included. After a warm-up only the lattice's (and the edge caches') amortised growth may
    // allocate: a few times per doubling, nothing per expansion.
    // Generalized burs (five layers) too: their half-spaces and layer geometry are sized once.
    for (const int layers : {1, 5, 0})
    {
        const bool burs = layers > 0;
        const std::string name = burs ? "BurPrimitives, " + std::to_string(layers) + " layers" : "FixedPrimitives";
        SCOPED_TRACE(name);
        PlanningProblem problem = burstar_test::loadPlanar(7, 3);
        const ob::SpaceInformationPtr &si = problem.setup->getSpaceInformation();
        si->setup();
        BurPrimitives::Options burOptions;
        burOptions.layers = std::max(layers, 1);
        BurPrimitives bur(si, *problem.checker, problem.checker->jointMap(), burOptions);
        FixedPrimitives fixed;
        JointLatticeGraph graph(si, problem.checker->jointMap(), burs ? static_cast<SuccessorGenerator &>(bur) : fixed);
        JointLatticeGraph::Options options;
        options.resolution = 9.0 * kDegree;
        graph.reset(problem.start.data(), {problem.goal}, options);
        std::vector<Successor> out;
        out.reserve(64);
        StateId next = 0;
        auto expand = [&](StateId count)
        {
            for (StateId end = next + count; next < end; ++next)
            {
                out.clear();
                graph.successors(next, out);
            }
        };
        expand(1000);
        const std::size_t statesBefore = graph.stateCount();
        burstar_test::AllocationCounter counter;
        const StateId measured = 4000;
        expand(measured);
        const long allocations = counter.stop();
        const double growth = std::log2(double(graph.stateCount()) / double(statesBefore));
        RecordProperty("allocations", static_cast<int>(allocations));
        std::cout << name << ": " << allocations << " allocations in "
                  << measured << " expansions (" << double(allocations) / measured << " per expansion), lattice "
                  << statesBefore << " -> " << graph.stateCount() << " states, "
                  << graph.lattice().bytesPerState() + double(ARAStar::bytesPerState()) << " bytes per state\n";
        // A handful of growing arrays, each allocating once per doubling.
        EXPECT_LE(allocations, static_cast<long>(8 * std::ceil(growth + 1.0)));
    }
}

TEST_F(SpeedCounts, DiscreteMotionValidatorAllocatesPerMotionJointMotionValidatorDoesNot)
{
    // Why the problem has a motion validator of its own: OMPL 1.5.2 allocates a state and a queue per motion.
    PlanningProblem problem = burstar_test::loadPlanar(7, 3);
    const ob::SpaceInformationPtr &si = problem.setup->getSpaceInformation();
    si->setup();
    ob::DiscreteMotionValidator ompl(si);
    JointMotionValidator burstar(si);
    ob::ScopedState<> from(si->getStateSpace()), to(si->getStateSpace()), goal(si->getStateSpace());
    problem.checker->jointMap().fromVector(problem.start.data(), from.get());
    problem.checker->jointMap().fromVector(problem.goal.data(), goal.get());
    to = from;
    to[0] = 9.0 * kDegree;
    burstar.checkMotion(from.get(), to.get());  // sizes this thread's work arrays
    burstar.checkMotion(from.get(), goal.get());
    for (const bool useOmpl : {true, false})
    {
        burstar_test::AllocationCounter counter;
        for (int i = 0; i < 100; ++i)
        {
            const ob::MotionValidator &validator = useOmpl ? static_cast<const ob::MotionValidator &>(ompl) : burstar;
            validator.checkMotion(from.get(), to.get());
            validator.checkMotion(from.get(), goal.get());
        }
        const long allocations = counter.stop();
        if (useOmpl)
            EXPECT_GE(allocations, 200);
        else
            EXPECT_EQ(allocations, 0);
    }
}
