// Generalized burs (bur_layers > 1): the half-space clearance bound never exceeds the true clearance, layered
// spines are never shorter than the paper's, one layer reproduces the paper's burs exactly, and the parameter is
// validated. The dense re-check of layered spines over real searches is in test_planners_paper and test_panda.

#include <algorithm>
#include <cmath>
#include <random>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <ompl/base/ScopedState.h>
#include <ompl/util/Console.h>
#include <ompl/util/Exception.h>

#include "burstar/collision/clearance_checker.h"
#include "burstar/collision/collision_world.h"
#include "burstar/planners/bur_arastar.h"
#include "burstar/problem/planning_problem.h"
#include "burstar/robot/urdf_loader.h"
#include "burstar/search/bur_primitives.h"
#include "burstar/search/lattice.h"
#include "spine_check.h"
#include "config_problems.h"

namespace ob = ompl::base;
using namespace burstar;

namespace
{
    constexpr double kPi = 3.14159265358979323846;

    Eigen::Isometry3d translation(double x, double y, double z)
    {
        Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
        pose.translation() = Eigen::Vector3d(x, y, z);
        return pose;
    }

    // Two revolute joints (about z, then about y) carrying a box, a cylinder and a sphere, among a box, a
    // cylinder and a sphere obstacle: robot solids go through FCL, their half-spaces through bounding spheres.
    PlanningProblem makeSolidArm()
    {
        std::vector<Link> links(3);
        links[0].name = "base";
        links[1].name = "upper";
        links[1].parent = 0;
        links[1].joint = 0;
        links[1].origin = translation(0.0, 0.0, 0.3);
        links[1].shapes.push_back(Shape::box(Eigen::Vector3d(0.3, 0.06, 0.06), translation(0.15, 0.0, 0.0)));
        links[2].name = "fore";
        links[2].parent = 1;
        links[2].joint = 1;
        links[2].origin = translation(0.3, 0.0, 0.0);
        Eigen::Isometry3d tilted = translation(0.15, 0.0, 0.0);
        tilted.linear() = Eigen::AngleAxisd(kPi / 2, Eigen::Vector3d::UnitY()).toRotationMatrix();
        links[2].shapes.push_back(Shape::cylinder(0.03, 0.3, tilted));
        links[2].shapes.push_back(Shape::sphere(0.04, translation(0.32, 0.0, 0.0)));
        std::vector<Joint> joints(2);
        joints[0].name = "turn";
        joints[0].link = 1;
        joints[1].name = "bend";
        joints[1].axis = Eigen::Vector3d::UnitY();
        joints[1].link = 2;
        for (Joint &joint : joints)
        {
            joint.lower = -kPi;
            joint.upper = kPi;
        }
        auto robot = std::make_shared<RobotModel>("solid_arm", links, joints);
        Scene scene;
        Eigen::Isometry3d wallPose = translation(0.5, 0.3, 0.3);
        wallPose.linear() = Eigen::AngleAxisd(0.4, Eigen::Vector3d::UnitZ()).toRotationMatrix();
        scene.obstacles.push_back({"wall", Shape::box(Eigen::Vector3d(0.05, 0.4, 0.6), wallPose)});
        scene.obstacles.push_back({"post", Shape::cylinder(0.05, 0.8, translation(-0.45, -0.3, 0.3))});
        scene.obstacles.push_back({"ball", Shape::sphere(0.08, translation(0.0, 0.55, 0.35))});
        PlanRequest request;
        for (const Joint &joint : joints)
        {
            request.startNames.push_back(joint.name);
            request.startPositions.push_back(0.0);
            request.goal.push_back({joint.name, 0.0, 0.0, 0.0});
        }
        return makePlanningProblem(robot, scene, request);
    }

    // Random roots with some clearance and random configurations near them, in every joint at once and along
    // one joint (as a layered spine moves): the bound from the root's half-spaces never exceeds the checker's
    // clearance there (plus the checker's GJK margin, which it takes off the exact distance).
    void expectBoundBelowClearance(const PlanningProblem &problem, int roots, int neighbours, unsigned seed,
                                   bool spheresOnly)
    {
        const ClearanceValidityChecker &checker = *problem.checker;
        const CollisionWorld &world = checker.world();
        const auto si = problem.setup->getSpaceInformation();
        const JointVectorMap &map = checker.jointMap();
        const std::size_t n = map.size();
        std::vector<Eigen::Vector4d> planes(world.halfSpaceCount());
        std::vector<double> linkBound(world.robot().linkCount());
        RobotGeometry geometry;
        ClearanceReport report;
        std::mt19937 random(seed);
        std::uniform_real_distribution<double> unit(0.0, 1.0);
        ob::ScopedState<> state(si);
        const double margin = checker.margin();
        int positive = 0, tested = 0;
        for (int r = 0; r < roots; ++r)
        {
            std::vector<double> q(n);
            do
            {
                for (std::size_t j = 0; j < n; ++j)
                    q[j] = map.lower()[j] + unit(random) * (map.upper()[j] - map.lower()[j]);
                map.fromVector(q.data(), state.get());
            } while (!(checker.clearance(state.get()) > 0.01));
            world.separatingHalfSpaces(q.data(), geometry, planes.data(), linkBound.data());
            // At the root the bound of a sphere robot is its exact clearance: each sphere's own plane touches.
            checker.computeClearance(q.data(), report);
            const double atRoot = *std::min_element(linkBound.begin(), linkBound.end());
            ASSERT_LE(atRoot, report.clearance + margin + 1e-12) << "root " << r;
            if (spheresOnly)
                ASSERT_NEAR(atRoot, report.clearance, 1e-9) << "root " << r;
            for (int k = 0; k < neighbours; ++k)
            {
                std::vector<double> p = q;
                const double reach = 0.05 + 0.6 * unit(random);
                if (k % 2 == 0)
                {
                    const std::size_t j = std::size_t(unit(random) * double(n)) % n;
                    p[j] += (unit(random) < 0.5 ? -1.0 : 1.0) * reach;
                }
                else
                    for (std::size_t j = 0; j < n; ++j)
                        p[j] += (2.0 * unit(random) - 1.0) * reach;
                for (std::size_t j = 0; j < n; ++j)
                    p[j] = std::clamp(p[j], map.lower()[j], map.upper()[j]);
                const double bound = world.halfSpaceDistance(p.data(), planes.data(), geometry, linkBound.data());
                checker.computeClearance(p.data(), report);
                ++tested;
                positive += bound > 0.0;
                ASSERT_LE(bound, report.clearance + margin + 1e-12) << "root " << r << " neighbour " << k;
                // Link by link too (the link profile uses them).
                for (std::size_t link = 0; link < linkBound.size(); ++link)
                    ASSERT_LE(linkBound[link], report.linkDistance[link] + margin + 1e-12)
                        << "root " << r << " neighbour " << k << " link " << link;
            }
        }
        // Not a vacuous test: most neighbours keep a positive bound.
        EXPECT_GT(positive, tested / 4) << positive << " of " << tested;
    }
}  // namespace

class BurLayers : public ::testing::Test
{
protected:
    void SetUp() override { ompl::msg::setLogLevel(ompl::msg::LOG_ERROR); }
};

TEST_F(BurLayers, HalfSpaceBoundNeverExceedsTheClearanceOnThePlanarArm)
{
    for (int scene = 1; scene <= 3; ++scene)
    {
        SCOPED_TRACE("7-DoF scene " + std::to_string(scene));
        expectBoundBelowClearance(burstar_test::loadPlanar(7, scene), 40, 40, 11u + unsigned(scene), true);
    }
}

TEST_F(BurLayers, HalfSpaceBoundNeverExceedsTheClearanceOnThePanda)
{
    // Boxes (box_panda) and cylinders (bookshelf_tall_panda) around the spherized Panda.
    for (const auto &[scene, number] :
         std::vector<std::pair<std::string, std::string>>{{"box_panda", "0001"}, {"bookshelf_tall_panda", "0001"}})
    {
        SCOPED_TRACE(scene);
        expectBoundBelowClearance(burstar_test::loadPanda(scene, number), 25, 30, 5u, true);
    }
}

TEST_F(BurLayers, HalfSpaceBoundNeverExceedsTheClearanceForRobotSolids)
{
    // A robot box and cylinder (FCL pairs, GJK margin) against a rotated box, a cylinder and a sphere: their
    // half-spaces come from bounding spheres, which are looser but still below the clearance.
    const PlanningProblem problem = makeSolidArm();
    ASSERT_TRUE(problem.checker->world().hasGjkPairs());
    expectBoundBelowClearance(problem, 60, 40, 3u, false);
}

TEST_F(BurLayers, LayeredSpinesAreNeverShorterAndSometimesLonger)
{
    // The same states through one-layer and five-layer generators: each spine (joint, direction) with layers
    // reaches at least as far, and on the 7-DoF scenes many reach farther.
    for (int scene = 1; scene <= 3; ++scene)
    {
        SCOPED_TRACE("7-DoF scene " + std::to_string(scene));
        PlanningProblem problem = burstar_test::loadPlanar(7, scene);
        const auto si = problem.setup->getSpaceInformation();
        si->setup();
        const JointVectorMap &map = problem.checker->jointMap();
        BurPrimitives::Options one, five;
        five.layers = 5;
        BurPrimitives paper(si, *problem.checker, map, one), layered(si, *problem.checker, map, five);
        ASSERT_TRUE(layered.layered());
        ASSERT_FALSE(paper.layered());
        JointLattice lattice;
        JointLattice::Joints joints{map.lower(), map.upper(), std::vector<char>(map.size(), 0), {}};
        std::mt19937 random(7u);
        std::uniform_real_distribution<double> unit(0.0, 1.0);
        std::vector<Move> a, b;
        std::vector<std::vector<double>> states;
        std::size_t longer = 0;
        for (int sample = 0; sample < 300; ++sample)
        {
            std::vector<double> q(map.size());
            for (std::size_t j = 0; j < q.size(); ++j)
                q[j] = map.lower()[j] + unit(random) * (map.upper()[j] - map.lower()[j]);
            if (!problem.checker->isCollisionFree(q.data()))
                continue;
            states.push_back(q);
            lattice.reset(joints, q.data(), 5.0 * kPi / 180.0);
            a.clear();
            b.clear();
            paper.moves(q.data(), lattice, a);
            layered.moves(q.data(), lattice, b);
            ASSERT_EQ(a.size(), b.size());  // one move per joint and direction either way
            for (std::size_t m = 0; m < a.size(); ++m)
            {
                ASSERT_EQ(a[m].joint, b[m].joint);
                ASSERT_EQ(a[m].steps > 0, b[m].steps > 0);
                ASSERT_GE(std::abs(b[m].steps), std::abs(a[m].steps));
                ASSERT_TRUE(!a[m].certified || b[m].certified);
                longer += std::abs(b[m].steps) > std::abs(a[m].steps) || (b[m].certified && !a[m].certified);
            }
        }
        EXPECT_GT(longer, 20u);
        EXPECT_GT(layered.layerEvaluations(), 0u);
        EXPECT_EQ(paper.layerEvaluations(), 0u);
        EXPECT_EQ(layered.distanceQueries(), paper.distanceQueries());
        // And the longer spines are free when checked densely (on a few of the states: open-space spines are
        // long, and the suite also runs under ASan), also with the link profile and the closed-form iterated
        // spine in every layer.
        for (const bool profile : {false, true})
        {
            BurPrimitives::Options options = five;
            options.linkProfile = profile;
            options.spineIterations = profile ? 0 : 1;
            const auto checked =
                burstar_test::checkSpinesDensely(si, *problem.checker, states, 5.0 * kPi / 180.0, options, 12,
                                                 profile ? "random, link profile" : "random");
            EXPECT_TRUE(checked.passed);
            EXPECT_GT(checked.layeredSpines, 0u);
        }
    }
}

TEST_F(BurLayers, OneLayerExpandsExactlyAsBefore)
{
    // Expansion counts of the code before generalized burs (commit 5474ed5), on paper scenarios: bur_layers = 1
    // (the default and the paper preset's) must reproduce them exactly.
    struct Case
    {
        int dof, scene, degrees;
        bool paper;
        unsigned long first, final;
    };
    for (const Case &c : {Case{7, 1, 9, false, 105, 105}, Case{7, 1, 12, false, 36, 36}, Case{7, 1, 5, false, 192, 192},
                          Case{2, 3, 8, true, 322, 324}})
    {
        for (const bool explicitOne : {false, true})
        {
            SCOPED_TRACE(std::to_string(c.dof) + "-DoF scene " + std::to_string(c.scene) + " at " +
                         std::to_string(c.degrees) + " deg" + (explicitOne ? ", bur_layers = 1" : ""));
            PlanningProblem problem = burstar_test::loadPlanar(c.dof, c.scene);
            auto planner = std::make_shared<BurARAstar>(problem.setup->getSpaceInformation());
            if (c.paper)
                planner->params().setParam("preset", "paper");
            else
                planner->setHeuristic("joint");
            if (explicitOne)
                ASSERT_TRUE(planner->params().setParam("bur_layers", "1"));
            // The reference counts are of eager edge checks.
            ASSERT_TRUE(planner->params().setParam("lazy_edges", "0"));
            // As Python's math.radians, which made the reference figures through the command line.
            planner->setPrimitiveLength(c.degrees * (kPi / 180.0));
            planner->setEpsilon(c.dof == 2 ? 10.0 : 50.0);
            planner->setRepairTime(c.paper ? 1000.0 : 0.0);
            problem.setup->setPlanner(planner);
            problem.setup->setup();
            ASSERT_EQ(problem.setup->solve(30.0), ob::PlannerStatus::EXACT_SOLUTION);
            EXPECT_EQ(planner->firstSolutionExpansions(), c.first);
            EXPECT_EQ(planner->expansions(), c.final);
        }
    }
}

TEST_F(BurLayers, TheParameterIsValidated)
{
    PlanningProblem problem = burstar_test::loadPlanar(7, 1);
    auto planner = std::make_shared<BurARAstar>(problem.setup->getSpaceInformation());
    EXPECT_EQ(planner->getBurLayers(), 1) << "off by default";
    EXPECT_EQ(planner->params().getParams().at("bur_layers")->getValue(), "1");
    EXPECT_TRUE(planner->params().setParam("bur_layers", "5"));
    EXPECT_EQ(planner->getBurLayers(), 5);
    EXPECT_EQ(planner->params().getParams().at("bur_layers")->getValue(), "5");
    EXPECT_TRUE(planner->params().setParam("bur_layers", "100"));
    // OMPL's parameter interface passes the planner's exception on (or reports failure); either way the value
    // is rejected and nothing changes.
    const auto rejected = [&](const std::string &value)
    {
        try
        {
            return !planner->params().setParam("bur_layers", value);
        }
        catch (const ompl::Exception &)
        {
            return true;
        }
    };
    for (const std::string bad : {"0", "-1", "101", "1000000", "99999999999999999999", "2.5", "5abc", "", "five"})
    {
        SCOPED_TRACE("'" + bad + "'");
        EXPECT_TRUE(rejected(bad));
        EXPECT_EQ(planner->getBurLayers(), 100) << "a rejected value changes nothing";
    }
    for (const int bad : {0, -1, -100, 101, 1 << 30})
        EXPECT_THROW(planner->setBurLayers(bad), ompl::Exception) << bad;
    try
    {
        planner->setBurLayers(0);
        FAIL() << "0 accepted";
    }
    catch (const ompl::Exception &error)
    {
        EXPECT_NE(std::string(error.what()).find("bur_layers"), std::string::npos) << error.what();
    }
    EXPECT_THROW(planner->setBurLayers(BurPrimitives::kMaxLayers + 1), ompl::Exception);
    // The paper preset turns layers off.
    EXPECT_TRUE(planner->params().setParam("bur_layers", "5"));
    EXPECT_TRUE(planner->params().setParam("preset", "paper"));
    EXPECT_EQ(planner->getBurLayers(), 1);
}
