// ClearanceValidityChecker and CollisionWorld: exactness of the closed-form path against independent formulas
// and against FCL, validity, early stop, self-collision, FCL pairs, thread safety. Also the planning problem
// built around the checker.
#include <algorithm>
#include <atomic>
#include <cstdlib>
#include <new>
#include <cmath>
#include <limits>
#include <random>
#include <thread>
#include <vector>

#include <gtest/gtest.h>

#include <fcl/geometry/shape/box.h>
#include <fcl/geometry/shape/cylinder.h>
#include <fcl/geometry/shape/sphere.h>
#include <fcl/narrowphase/distance.h>
#include <ompl/base/ScopedState.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/base/goals/GoalState.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/base/spaces/SO2StateSpace.h>
#include <ompl/util/Console.h>

#include "burstar/collision/clearance_checker.h"
#include "burstar/collision/collision_world.h"
#include "burstar/error.h"
#include "burstar/problem/joint_box_goal.h"
#include "burstar/problem/planning_problem.h"
#include "burstar/robot/urdf_loader.h"
#include "burstar/scene/scene.h"

#include "counting_allocator.h"

namespace ob = ompl::base;
using namespace burstar;

namespace
{
    constexpr double kPi = 3.14159265358979323846;
    constexpr double kInf = std::numeric_limits<double>::infinity();
    const std::string kConfigs = std::string(BURSTAR_SOURCE_DIR) + "/configs/";

    Eigen::Isometry3d translation(double x, double y, double z)
    {
        Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
        pose.translation() = Eigen::Vector3d(x, y, z);
        return pose;
    }

    // ---- The paper's planar arms, written out from their URDFs -------------------------------------------

    struct PlanarArm
    {
        int dof;
        double spacing;       // joint k+1 sits this far along link k's x axis
        double sphereRadius;  // link spheres, at x = 0, step, ... and z = 0.25
        int spheresPerLink;
        double sphereStep;
        double baseRadius;  // base sphere at z = 0.10
    };
    const PlanarArm kArm7{7, 0.08, 0.02, 5, 0.02, 0.05};
    const PlanarArm kArm2{2, 0.20, 0.05, 5, 0.05, 0.10};

    // Axis-aligned boxes 0.5 m tall on z = 0, as in the scenes; centre and half sides in the plane.
    struct PlanarBox
    {
        double x, y, halfX, halfY;
    };
    const std::vector<PlanarBox> kHard7 = {{0.33, 0.27, 0.035, 0.035},  {0.0, 0.28, 0.035, 0.035},
                                           {-0.33, 0.27, 0.035, 0.035}, {0.33, -0.27, 0.035, 0.035},
                                           {0.0, -0.28, 0.035, 0.035},  {-0.33, -0.27, 0.035, 0.035}};
    const std::vector<PlanarBox> kHard2 = {{0.22, 0.22, 0.03, 0.03},   {0.0, 0.3, 0.03, 0.03},
                                           {-0.22, -0.22, 0.03, 0.03}, {0.22, -0.22, 0.03, 0.03},
                                           {-0.22, 0.22, 0.03, 0.03},  {0.0, -0.3, 0.03, 0.03}};

    std::shared_ptr<const RobotModel> makePlanarRobot(const PlanarArm &arm)
    {
        std::vector<Link> links;
        std::vector<Joint> joints;
        Link base;
        base.name = "base_link";
        base.shapes.push_back(Shape::sphere(arm.baseRadius, translation(0.0, 0.0, 0.10)));
        links.push_back(base);
        for (int j = 0; j < arm.dof; ++j)
        {
            Link link;
            link.name = "link" + std::to_string(j + 1);
            link.parent = j;
            link.joint = j;
            link.origin = translation(j == 0 ? 0.0 : arm.spacing, 0.0, 0.0);
            for (int s = 0; s < arm.spheresPerLink; ++s)
                link.shapes.push_back(Shape::sphere(arm.sphereRadius, translation(s * arm.sphereStep, 0.0, 0.25)));
            links.push_back(link);
            Joint joint;
            joint.name = "joint" + std::to_string(j + 1);
            joint.type = JointType::Revolute;
            joint.lower = -3.14159;
            joint.upper = 3.14159;
            joint.link = j + 1;
            joints.push_back(joint);
        }
        return std::make_shared<RobotModel>("planar_" + std::to_string(arm.dof) + "dof", links, joints);
    }

    Scene makePlanarScene(const std::vector<PlanarBox> &boxes)
    {
        Scene scene;
        for (std::size_t i = 0; i < boxes.size(); ++i)
            scene.obstacles.push_back({"box" + std::to_string(i + 1),
                                       Shape::box(Eigen::Vector3d(2 * boxes[i].halfX, 2 * boxes[i].halfY, 0.5),
                                                  translation(boxes[i].x, boxes[i].y, 0.25))});
        return scene;
    }

    // Independent reference: planar FK by angle sums, and sphere-to-rectangle distances in the plane (every
    // sphere centre lies within the boxes' height, so the third dimension never contributes).
    struct PlanarReference
    {
        double clearance;
        std::vector<double> linkDistance;  // base, link1, ..., one per link
    };

    PlanarReference planarReference(const PlanarArm &arm, const std::vector<PlanarBox> &boxes, const double *q)
    {
        auto sphereToBoxes = [&](double x, double y, double radius)
        {
            double best = kInf;
            for (const PlanarBox &box : boxes)
            {
                const double dx = std::max(std::abs(x - box.x) - box.halfX, 0.0);
                const double dy = std::max(std::abs(y - box.y) - box.halfY, 0.0);
                best = std::min(best, std::sqrt(dx * dx + dy * dy) - radius);
            }
            return std::max(best, 0.0);
        };
        PlanarReference reference;
        reference.linkDistance.push_back(sphereToBoxes(0.0, 0.0, arm.baseRadius));
        double angle = 0.0, jointX = 0.0, jointY = 0.0;
        for (int k = 0; k < arm.dof; ++k)
        {
            if (k > 0)
            {
                jointX += arm.spacing * std::cos(angle);
                jointY += arm.spacing * std::sin(angle);
            }
            angle += q[k];
            double best = kInf;
            for (int s = 0; s < arm.spheresPerLink; ++s)
                best = std::min(best, sphereToBoxes(jointX + s * arm.sphereStep * std::cos(angle),
                                                    jointY + s * arm.sphereStep * std::sin(angle), arm.sphereRadius));
            reference.linkDistance.push_back(best);
        }
        reference.clearance = *std::min_element(reference.linkDistance.begin(), reference.linkDistance.end());
        return reference;
    }

    // ---- Checkers and states ------------------------------------------------------------------------------

    // The space information must outlive the checker (OMPL keeps a plain pointer to it).
    struct CheckerSetup
    {
        std::shared_ptr<const RobotModel> robot;
        ob::SpaceInformationPtr si;
        std::shared_ptr<ClearanceValidityChecker> checker;
    };

    CheckerSetup makeSetup(std::shared_ptr<const RobotModel> robot, const Scene &scene,
                    ClearanceValidityChecker::Options options = {})
    {
        CheckerSetup setup;
        setup.robot = std::move(robot);
        setup.si = std::make_shared<ob::SpaceInformation>(makeJointStateSpace(*setup.robot));
        setup.checker = std::make_shared<ClearanceValidityChecker>(setup.si, setup.robot, scene, options);
        setup.si->setStateValidityChecker(setup.checker);
        return setup;
    }

    ClearanceValidityChecker::Options fclOnlyOptions(bool self = true)
    {
        ClearanceValidityChecker::Options options;
        options.fclOnly = true;
        options.checkSelfCollision = self;
        return options;
    }

    std::vector<std::vector<double>> randomStates(const RobotModel &robot, std::size_t count, unsigned seed)
    {
        std::mt19937 rng(seed);
        std::vector<std::vector<double>> states(count, std::vector<double>(robot.dof()));
        for (auto &q : states)
            for (std::size_t j = 0; j < robot.dof(); ++j)
                q[j] = std::uniform_real_distribution<double>(robot.joints()[j].lower, robot.joints()[j].upper)(rng);
        return states;
    }

    std::shared_ptr<const RobotModel> loadPanda()
    {
        return loadRobot(kConfigs + "robots/panda/panda_spherized.urdf", kConfigs + "robots/panda/panda.srdf");
    }

    Scene loadMbm(const std::string &scene, int number = 1)
    {
        return loadScene(kConfigs + "scenarios/mbm_panda/" + scene + "/scene000" + std::to_string(number) + ".yaml");
    }

    double minimumOf(const std::vector<double> &values)
    {
        return values.empty() ? kInf : *std::min_element(values.begin(), values.end());
    }

    class ClearanceTest : public ::testing::Test
    {
    protected:
        void SetUp() override { ompl::msg::setLogLevel(ompl::msg::LOG_WARN); }
    };
}  // namespace

// ---- Exactness of the closed-form path ----------------------------------------------------------------------

TEST_F(ClearanceTest, PlanarClearanceMatchesIndependentSphereBoxDistances)
{
    for (const auto &[arm, boxes] : {std::make_pair(kArm7, kHard7), std::make_pair(kArm2, kHard2)})
    {
        ClearanceValidityChecker::Options worldOnly;
        worldOnly.checkSelfCollision = false;
        const CheckerSetup setup = makeSetup(makePlanarRobot(arm), makePlanarScene(boxes), worldOnly);
        ClearanceReport report;
        int inCollision = 0;
        for (const auto &q : randomStates(*setup.robot, 3000, 11))
        {
            const PlanarReference reference = planarReference(arm, boxes, q.data());
            ASSERT_EQ(setup.checker->computeClearance(q.data(), report), reference.clearance > 0.0);
            ASSERT_NEAR(report.clearance, reference.clearance, 1e-9);
            ASSERT_FALSE(report.stoppedEarly);
            for (std::size_t k = 0; k < reference.linkDistance.size(); ++k)
                ASSERT_NEAR(report.linkDistance[k], reference.linkDistance[k], 1e-9) << "link " << k;

            ob::ScopedState<> state(setup.si->getStateSpace());
            setup.checker->jointMap().fromVector(q.data(), state.get());
            ASSERT_NEAR(setup.checker->clearance(state.get()), reference.clearance, 1e-9);
            inCollision += reference.clearance <= 0.0;
        }
        EXPECT_GT(inCollision, 0) << "the sample should cover contact too";
        EXPECT_EQ(setup.checker->getSpecs().clearanceComputationType, ob::StateValidityCheckerSpecs::EXACT);
        EXPECT_EQ(setup.checker->margin(), 0.0);
    }
}

TEST_F(ClearanceTest, LoadedPlanarFilesMatchTheHandWrittenModel)
{
    struct Case
    {
        PlanarArm arm;
        std::vector<PlanarBox> boxes;
        std::string robot, scene;
    };
    const std::vector<Case> cases = {
        {kArm7, kHard7, "robots/planar_7dof/planar_7dof.urdf", "scenarios/planar_7dof/scene0003.yaml"},
        {kArm2, kHard2, "robots/planar_2dof/planar_2dof.urdf", "scenarios/planar_2dof/scene0003.yaml"}};
    for (const Case &c : cases)
    {
        const CheckerSetup setup = makeSetup(loadRobot(kConfigs + c.robot), loadScene(kConfigs + c.scene));
        ClearanceReport report;
        for (const auto &q : randomStates(*setup.robot, 2000, 5))
        {
            setup.checker->computeClearance(q.data(), report);
            const PlanarReference reference = planarReference(c.arm, c.boxes, q.data());
            ASSERT_NEAR(report.clearance, reference.clearance, 1e-9);
            for (std::size_t k = 0; k < reference.linkDistance.size(); ++k)
                ASSERT_NEAR(report.linkDistance[k], reference.linkDistance[k], 1e-9);
            for (std::size_t k = reference.linkDistance.size(); k < setup.robot->linkCount(); ++k)
                ASSERT_EQ(report.linkDistance[k], kInf) << "a link without geometry";
        }
    }
}

// ---- The fast path against FCL alone ----------------------------------------------------------------------

namespace
{
    void expectFastEqualsFcl(const std::shared_ptr<const RobotModel> &robot, const Scene &scene, std::size_t count,
                             const std::string &label)
    {
        const CheckerSetup fast = makeSetup(robot, scene);
        const CheckerSetup reference = makeSetup(robot, scene, fclOnlyOptions());
        ClearanceReport a, b;
        std::size_t valid = 0;
        for (const auto &q : randomStates(*robot, count, 3))
        {
            const bool validFast = fast.checker->computeClearance(q.data(), a);
            const bool validFcl = reference.checker->computeClearance(q.data(), b);
            ASSERT_EQ(validFast, validFcl) << label;
            ASSERT_EQ(fast.checker->isCollisionFree(q.data()), validFast) << label;
            ASSERT_EQ(reference.checker->isCollisionFree(q.data()), validFcl) << label;
            valid += validFast;
            ASSERT_NEAR(a.clearance, b.clearance, 1e-6) << label;
            for (std::size_t k = 0; k < robot->linkCount(); ++k)
            {
                if (std::isinf(b.linkDistance[k]))
                {
                    ASSERT_EQ(a.linkDistance[k], b.linkDistance[k]) << label << " link " << k;
                    continue;
                }
                ASSERT_NEAR(a.linkDistance[k], b.linkDistance[k], 1e-6) << label << " link " << k;
                if (b.linkDistance[k] > 1e-3)
                {
                    // Nearest points are unique away from contact (ties have probability zero).
                    ASSERT_LT((a.linkNearestOnRobot[k] - b.linkNearestOnRobot[k]).norm(), 1e-6) << label;
                    ASSERT_LT((a.linkNearestOnWorld[k] - b.linkNearestOnWorld[k]).norm(), 1e-6) << label;
                    ASSERT_NEAR((a.linkNearestOnRobot[k] - a.linkNearestOnWorld[k]).norm(), a.linkDistance[k], 1e-9);
                }
            }
            ASSERT_EQ(a.selfClearance.size(), b.selfClearance.size()) << label;
            for (std::size_t j = 0; j < a.selfClearance.size(); ++j)
            {
                if (std::isinf(b.selfClearance[j]))
                    ASSERT_EQ(a.selfClearance[j], b.selfClearance[j]);
                else
                    ASSERT_NEAR(a.selfClearance[j], b.selfClearance[j], 1e-6) << label << " joint " << j;
            }
            ASSERT_EQ(a.jointRadii, b.jointRadii);
        }
        EXPECT_GT(valid, 0u) << label;
        EXPECT_LT(valid, count) << label << ": the sample should cover contact too";
    }
}  // namespace

TEST_F(ClearanceTest, FastPathMatchesFclOnPlanarScenes)
{
    expectFastEqualsFcl(makePlanarRobot(kArm7), makePlanarScene(kHard7), 2000, "7DoF_HARD");
    expectFastEqualsFcl(makePlanarRobot(kArm2), makePlanarScene(kHard2), 2000, "2DoF_HARD");
}

TEST_F(ClearanceTest, FastPathMatchesFclOnPandaMbmScenes)
{
    const auto panda = loadPanda();
    for (const char *scene : {"box_panda", "cage_panda", "bookshelf_thin_panda", "table_under_pick_panda"})
        expectFastEqualsFcl(panda, loadMbm(scene), 600, scene);
}

TEST_F(ClearanceTest, ObstacleSpheresAndCylindersMatchFcl)
{
    // MBM scenes hold boxes and upright cylinders; add tilted cylinders and spheres around the Panda.
    Scene scene = loadMbm("table_pick_panda");
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> angle(-kPi, kPi), reach(0.45, 0.8), height(0.1, 1.0), size(0.02, 0.1);
    // Around the arm but clear of its base, which never moves.
    auto somewhere = [&]
    {
        const double heading = angle(rng), distance = reach(rng);
        return translation(distance * std::cos(heading), distance * std::sin(heading), height(rng));
    };
    for (int i = 0; i < 6; ++i)
    {
        Eigen::Isometry3d pose = somewhere();
        pose.linear() = (Eigen::AngleAxisd(angle(rng), Eigen::Vector3d::UnitX()) *
                         Eigen::AngleAxisd(angle(rng), Eigen::Vector3d::UnitY()))
                            .toRotationMatrix();
        scene.obstacles.push_back({"cylinder" + std::to_string(i), Shape::cylinder(size(rng), 3 * size(rng), pose)});
        scene.obstacles.push_back({"sphere" + std::to_string(i), Shape::sphere(size(rng), somewhere())});
    }
    expectFastEqualsFcl(loadPanda(), scene, 600, "spheres+cylinders");
}

// ---- Validity, profile, early stop --------------------------------------------------------------------------

TEST_F(ClearanceTest, CollisionExactlyWhenDistanceIsNotPositive)
{
    const auto panda = loadPanda();
    struct Case
    {
        std::shared_ptr<const RobotModel> robot;
        Scene scene;
    };
    const std::vector<Case> cases = {{makePlanarRobot(kArm7), makePlanarScene(kHard7)},
                                     {makePlanarRobot(kArm2), makePlanarScene(kHard2)},
                                     {panda, loadMbm("bookshelf_small_panda")},
                                     {panda, loadMbm("cage_panda")}};
    for (const Case &c : cases)
    {
        ClearanceValidityChecker::Options worldOnly;
        worldOnly.checkSelfCollision = false;
        const CheckerSetup setup = makeSetup(c.robot, c.scene, worldOnly);
        const CheckerSetup withSelf = makeSetup(c.robot, c.scene);
        ob::ScopedState<> state(setup.si->getStateSpace());
        ClearanceReport report;
        for (const auto &q : randomStates(*c.robot, 2000, 17))
        {
            setup.checker->jointMap().fromVector(q.data(), state.get());
            const double clearance = setup.checker->clearance(state.get());
            ASSERT_EQ(setup.checker->isValid(state.get()), clearance > 0.0);
            double dist = 0.0;
            ASSERT_EQ(setup.checker->isValid(state.get(), dist), clearance > 0.0);
            ASSERT_EQ(dist, clearance);
            ASSERT_GE(clearance, 0.0);

            const bool valid = withSelf.checker->computeClearance(state.get(), report);
            const double self = minimumOf(report.selfClearance);
            ASSERT_EQ(valid, clearance > 0.0 && self > 0.0);
            ASSERT_EQ(withSelf.checker->isValid(state.get()), valid);
        }
    }
}

TEST_F(ClearanceTest, PerLinkMinimumEqualsClearance)
{
    const CheckerSetup setup = makeSetup(loadPanda(), loadMbm("bookshelf_tall_panda"));
    ClearanceReport report;
    for (const auto &q : randomStates(*setup.robot, 1000, 23))
    {
        setup.checker->computeClearance(q.data(), report);
        ASSERT_EQ(minimumOf(report.linkDistance), report.clearance);
        ASSERT_EQ(report.linkCount(), setup.robot->linkCount());
        for (std::size_t k = 0; k < setup.robot->linkCount(); ++k)
            if (setup.robot->links()[k].shapes.empty())
                ASSERT_EQ(report.linkDistance[k], kInf);
        ASSERT_EQ(report.jointRadii.size(), setup.robot->dof());
        ASSERT_EQ(report.linkRadii.size(), setup.robot->dof() * setup.robot->linkCount());
        ASSERT_EQ(report.selfClearance.size(), setup.robot->dof());
    }
}

TEST_F(ClearanceTest, ReportsWithoutNearestPointsHoldTheSameDistancesAndRadii)
{
    // nearestPoints = false skips the points only: what the planners read is the same. (A stopped query's
    // values depend on where the last one stopped, so only the full profile is compared value for value.)
    const CheckerSetup setup = makeSetup(loadPanda(), loadMbm("bookshelf_tall_panda"));
    ClearanceReport full, bare;
    bare.nearestPoints = false;
    std::size_t stopped = 0;
    for (const auto &q : randomStates(*setup.robot, 500, 29))
    {
        ASSERT_EQ(setup.checker->computeClearance(q.data(), full), setup.checker->computeClearance(q.data(), bare));
        ASSERT_EQ(full.clearance, bare.clearance);
        ASSERT_FALSE(bare.stoppedEarly);
        ASSERT_EQ(full.linkDistance, bare.linkDistance);
        ASSERT_EQ(full.jointRadii, bare.jointRadii);
        ASSERT_EQ(full.linkRadii, bare.linkRadii);
        ASSERT_EQ(full.selfClearance, bare.selfClearance);
        ASSERT_EQ(full.linkNearestOnRobot.size(), setup.robot->linkCount());
        ASSERT_EQ(full.linkNearestOnWorld.size(), setup.robot->linkCount());
        ASSERT_TRUE(bare.linkNearestOnRobot.empty());
        ASSERT_TRUE(bare.linkNearestOnWorld.empty());

        const double threshold = 0.05;
        const bool valid = setup.checker->computeClearance(q.data(), bare, threshold);
        ASSERT_EQ(valid, setup.checker->computeClearance(q.data(), full, threshold));
        ASSERT_EQ(bare.stoppedEarly, full.stoppedEarly);
        ASSERT_EQ(bare.stoppedEarly, full.clearance < threshold);
        ASSERT_TRUE(bare.linkNearestOnRobot.empty());
        stopped += bare.stoppedEarly;
    }
    EXPECT_GT(stopped, 0u);
    EXPECT_LT(stopped, 500u);
}

TEST_F(ClearanceTest, StopBelowStopsExactlyWhenTheClearanceIsBelowTheThreshold)
{
    const auto panda = loadPanda();
    for (const auto &[robot, scene] : {std::make_pair(makePlanarRobot(kArm7), makePlanarScene(kHard7)),
                                       std::make_pair(panda, loadMbm("box_panda"))})
    {
        const CheckerSetup setup = makeSetup(robot, scene);
        ClearanceReport full, partial;
        int stopped = 0, notStopped = 0;
        for (const auto &q : randomStates(*robot, 2000, 29))
        {
            const bool valid = setup.checker->computeClearance(q.data(), full);
            for (double threshold : {0.01, 0.03, 0.1})
            {
                const bool validPartial = setup.checker->computeClearance(q.data(), partial, threshold);
                ASSERT_EQ(validPartial, valid) << "validity must not depend on the threshold";
                if (full.clearance < threshold)
                {
                    ++stopped;
                    ASSERT_TRUE(partial.stoppedEarly);
                    ASSERT_LT(partial.clearance, threshold);
                    ASSERT_GE(partial.clearance, full.clearance);
                    if (full.clearance <= 0.0)
                        ASSERT_LE(partial.clearance, 0.0);
                }
                else
                {
                    ++notStopped;
                    ASSERT_FALSE(partial.stoppedEarly);
                    ASSERT_EQ(partial.clearance, full.clearance);
                    ASSERT_EQ(partial.linkDistance, full.linkDistance);
                    ASSERT_EQ(partial.selfClearance, full.selfClearance);
                }
            }
        }
        EXPECT_GT(stopped, 0);
        EXPECT_GT(notStopped, 0);

        // Everything at or below any distance: never stops.
        for (const auto &q : randomStates(*robot, 200, 31))
        {
            setup.checker->computeClearance(q.data(), partial, 0.0);
            ASSERT_FALSE(partial.stoppedEarly);
        }
    }
}

// ---- Self-collision and the ACM -----------------------------------------------------------------------------

TEST_F(ClearanceTest, PandaFoldedOntoItselfIsInvalid)
{
    const CheckerSetup setup = makeSetup(loadPanda(), Scene());
    ClearanceValidityChecker::Options worldOnly;
    worldOnly.checkSelfCollision = false;
    const CheckerSetup noSelf = makeSetup(setup.robot, Scene(), worldOnly);
    const CheckerSetup reference = makeSetup(setup.robot, Scene(), fclOnlyOptions());

    // Elbow bent fully back (joint 4 near its lower limit) with the wrist straight: the hand meets the upper arm.
    const std::vector<double> folded = {0.0, 0.0, 0.0, -3.0, 0.0, 0.0, 0.0};
    const std::vector<double> ready = {0.0, -0.785, 0.0, -2.356, 0.0, 1.571, 0.785};
    ClearanceReport report;
    EXPECT_FALSE(setup.checker->isCollisionFree(folded.data()));
    EXPECT_FALSE(setup.checker->computeClearance(folded.data(), report));
    EXPECT_EQ(minimumOf(report.selfClearance), 0.0);
    EXPECT_EQ(report.clearance, kInf) << "an empty world is infinitely far";
    EXPECT_FALSE(reference.checker->isCollisionFree(folded.data()));
    EXPECT_TRUE(noSelf.checker->isCollisionFree(folded.data()));

    EXPECT_TRUE(setup.checker->isCollisionFree(ready.data()));
    EXPECT_TRUE(setup.checker->computeClearance(ready.data(), report));
    const double selfReady = minimumOf(report.selfClearance);
    EXPECT_GT(selfReady, 0.0);
    EXPECT_LT(selfReady, kInf);
    for (double value : report.selfClearance)
        EXPECT_GE(value, selfReady);
}

TEST_F(ClearanceTest, SrdfDisabledPairsAndAcmEntriesDoNotCount)
{
    // Base sphere and a two-link arm whose tip sphere can swing onto the base.
    auto build = [](std::vector<std::pair<int, int>> disabled)
    {
        std::vector<Link> links(3);
        links[0].name = "base";
        links[0].shapes.push_back(Shape::sphere(0.1));
        links[1].name = "upper";
        links[1].parent = 0;
        links[1].joint = 0;
        links[1].shapes.push_back(Shape::sphere(0.05, translation(0.25, 0.0, 0.0)));
        links[2].name = "fore";
        links[2].parent = 1;
        links[2].joint = 1;
        links[2].origin = translation(0.5, 0.0, 0.0);
        links[2].shapes.push_back(Shape::sphere(0.05, translation(0.5, 0.0, 0.0)));
        std::vector<Joint> joints(2);
        for (int j = 0; j < 2; ++j)
        {
            joints[j].name = "j" + std::to_string(j);
            joints[j].lower = -kPi;
            joints[j].upper = kPi;
            joints[j].link = j + 1;
        }
        return std::make_shared<RobotModel>("swing", links, joints, disabled);
    };
    const std::vector<double> touching = {0.0, kPi};  // fore's sphere back at the base
    const std::vector<double> apart = {0.0, 0.0};

    const auto robot = build({});
    ASSERT_EQ(robot->selfCollisionPairs().size(), 1u);  // base-fore; the others are adjacent
    const CheckerSetup checked = makeSetup(robot, Scene());
    EXPECT_FALSE(checked.checker->isCollisionFree(touching.data()));
    EXPECT_TRUE(checked.checker->isCollisionFree(apart.data()));
    ClearanceReport report;
    checked.checker->computeClearance(apart.data(), report);
    ASSERT_EQ(report.selfClearance.size(), 2u);
    // Both joints move fore relative to base.
    EXPECT_NEAR(report.selfClearance[0], 1.0 - 0.15, 1e-12);
    EXPECT_NEAR(report.selfClearance[1], 1.0 - 0.15, 1e-12);

    const CheckerSetup disabled = makeSetup(build({{0, 2}}), Scene());
    EXPECT_TRUE(disabled.checker->isCollisionFree(touching.data()));
    EXPECT_TRUE(disabled.checker->computeClearance(touching.data(), report));
    EXPECT_TRUE(report.selfClearance.empty()) << "no pairs left to check";

    Scene allowSelf;
    allowSelf.acm.allow("base", "fore");
    EXPECT_TRUE(makeSetup(robot, allowSelf).checker->isCollisionFree(touching.data()));

    // Robot-world: an obstacle on the fore link's sphere, allowed for that link only.
    Scene world;
    world.obstacles.push_back({"post", Shape::box(Eigen::Vector3d(0.1, 0.1, 0.1), translation(1.0, 0.0, 0.0))});
    EXPECT_FALSE(makeSetup(robot, world).checker->isCollisionFree(apart.data()));
    world.acm.allow("fore", "post");
    const CheckerSetup allowedWorld = makeSetup(robot, world);
    EXPECT_TRUE(allowedWorld.checker->isCollisionFree(apart.data()));
    allowedWorld.checker->computeClearance(apart.data(), report);
    EXPECT_EQ(report.linkDistance[2], kInf);
    EXPECT_NEAR(report.linkDistance[1], 1.0 - 0.05 - 0.25 - 0.05, 1e-12);
}

// ---- Robot boxes and cylinders go through FCL ---------------------------------------------------------------

namespace
{
    // One revolute link about z carrying a box (and optionally a cylinder) away from the axis.
    std::shared_ptr<const RobotModel> makeBoxArm(bool withCylinder)
    {
        std::vector<Link> links(2);
        links[0].name = "base";
        links[1].name = "paddle";
        links[1].parent = 0;
        links[1].joint = 0;
        links[1].origin = translation(0.0, 0.0, 0.3);
        Eigen::Isometry3d boxPose = translation(0.4, 0.0, 0.0);
        boxPose.linear() = Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitY()).toRotationMatrix();
        links[1].shapes.push_back(Shape::box(Eigen::Vector3d(0.2, 0.1, 0.05), boxPose));
        if (withCylinder)
            links[1].shapes.push_back(Shape::cylinder(0.03, 0.2, translation(0.7, 0.0, 0.0)));
        std::vector<Joint> joints(1);
        joints[0].name = "turn";
        joints[0].lower = -kPi;
        joints[0].upper = kPi;
        joints[0].link = 1;
        return std::make_shared<RobotModel>("paddle", links, joints);
    }
}  // namespace

TEST_F(ClearanceTest, RobotBoxAgainstObstacleSpheresIsExactThroughFcl)
{
    Scene scene;
    scene.obstacles.push_back({"ball", Shape::sphere(0.05, translation(0.3, 0.35, 0.32))});
    scene.obstacles.push_back({"ball2", Shape::sphere(0.08, translation(-0.5, -0.1, 0.2))});
    const CheckerSetup setup = makeSetup(makeBoxArm(false), scene);
    EXPECT_FALSE(setup.checker->world().hasGjkPairs());
    EXPECT_EQ(setup.checker->getSpecs().clearanceComputationType, ob::StateValidityCheckerSpecs::EXACT);

    ClearanceReport report;
    int contacts = 0;
    for (const auto &q : randomStates(*setup.robot, 2000, 37))
    {
        // Independent: the sphere centres in the box's frame, clamped to the box.
        const std::vector<Eigen::Isometry3d> poses = setup.robot->forwardKinematics(q);
        const Shape &box = setup.robot->links()[1].shapes[0];
        const Eigen::Isometry3d boxWorld = poses[1] * box.pose;
        double expected = kInf;
        for (const Obstacle &obstacle : scene.obstacles)
        {
            const Eigen::Vector3d local = boxWorld.inverse() * obstacle.shape.pose.translation();
            const Eigen::Vector3d outside = (local.cwiseAbs() - 0.5 * box.size).cwiseMax(0.0);
            expected = std::min(expected, std::max(outside.norm() - obstacle.shape.size.x(), 0.0));
        }
        const bool valid = setup.checker->computeClearance(q.data(), report);
        ASSERT_NEAR(report.clearance, expected, 1e-9);
        ASSERT_EQ(valid, expected > 0.0);
        ASSERT_EQ(setup.checker->isCollisionFree(q.data()), expected > 0.0);
        contacts += expected <= 0.0;
    }
    EXPECT_GT(contacts, 0);
}

TEST_F(ClearanceTest, RobotSolidsAgainstBoxesAndCylindersUseGjkWithAMargin)
{
    Scene scene;
    scene.obstacles.push_back({"wall", Shape::box(Eigen::Vector3d(0.05, 0.6, 0.6), translation(0.55, 0.35, 0.3))});
    scene.obstacles.push_back({"post", Shape::cylinder(0.04, 0.8, translation(-0.45, -0.3, 0.3))});
    scene.obstacles.push_back({"ball", Shape::sphere(0.05, translation(0.0, 0.6, 0.3))});
    const CheckerSetup setup = makeSetup(makeBoxArm(true), scene);
    const CheckerSetup reference = makeSetup(setup.robot, scene, fclOnlyOptions());
    ASSERT_TRUE(setup.checker->world().hasGjkPairs());
    EXPECT_EQ(setup.checker->getSpecs().clearanceComputationType,
              ob::StateValidityCheckerSpecs::BOUNDED_APPROXIMATE);
    const double margin = ClearanceValidityChecker::Options().gjkMargin;
    EXPECT_EQ(setup.checker->margin(), margin);

    // Independent of burstar's bookkeeping: FCL called directly on every pair.
    const Link &paddle = setup.robot->links()[1];
    std::vector<std::shared_ptr<fcl::CollisionGeometryd>> robotGeometry, worldGeometry;
    auto geometry = [](const Shape &shape) -> std::shared_ptr<fcl::CollisionGeometryd>
    {
        if (shape.type == ShapeType::Box)
            return std::make_shared<fcl::Boxd>(shape.size);
        if (shape.type == ShapeType::Cylinder)
            return std::make_shared<fcl::Cylinderd>(shape.size.x(), shape.size.y());
        return std::make_shared<fcl::Sphered>(shape.size.x());
    };
    for (const Shape &shape : paddle.shapes)
        robotGeometry.push_back(geometry(shape));
    for (const Obstacle &obstacle : scene.obstacles)
        worldGeometry.push_back(geometry(obstacle.shape));

    ClearanceReport report, referenceReport;
    int contacts = 0, free = 0;
    for (const auto &q : randomStates(*setup.robot, 1500, 41))
    {
        const std::vector<Eigen::Isometry3d> poses = setup.robot->forwardKinematics(q);
        double expected = kInf;
        for (std::size_t s = 0; s < paddle.shapes.size(); ++s)
            for (std::size_t o = 0; o < scene.obstacles.size(); ++o)
            {
                fcl::DistanceRequestd request(true, false, 0.0, 0.0, 1e-8, fcl::GST_LIBCCD);
                fcl::DistanceResultd result;
                fcl::distance(robotGeometry[s].get(), poses[1] * paddle.shapes[s].pose, worldGeometry[o].get(),
                              scene.obstacles[o].shape.pose, request, result);
                expected = std::min(expected, std::max(result.min_distance, 0.0));
            }
        const bool valid = setup.checker->computeClearance(q.data(), report);
        reference.checker->computeClearance(q.data(), referenceReport);
        ASSERT_NEAR(report.clearance, expected - margin, 1e-12);
        ASSERT_NEAR(referenceReport.clearance, expected - margin, 1e-12);
        ASSERT_NEAR(report.linkDistance[1], expected - margin, 1e-12);
        ASSERT_EQ(valid, expected > 0.0);
        // collide() and distance() agree on these shapes except within GJK's tolerance of contact.
        if (std::abs(expected) > 1e-6)
            ASSERT_EQ(setup.checker->isCollisionFree(q.data()), expected > 0.0);
        contacts += expected <= 0.0;
        free += expected > 0.0;
    }
    EXPECT_GT(contacts, 0);
    EXPECT_GT(free, 0);
}

// ---- Empty worlds, allocation, counters ---------------------------------------------------------------------

TEST_F(ClearanceTest, EmptyWorldIsInfinitelyFar)
{
    const CheckerSetup setup = makeSetup(makePlanarRobot(kArm7), Scene());
    ob::ScopedState<> state(setup.si->getStateSpace());
    const std::vector<double> straight(7, 0.0);
    setup.checker->jointMap().fromVector(straight.data(), state.get());
    EXPECT_EQ(setup.checker->clearance(state.get()), kInf);
    EXPECT_TRUE(setup.checker->isValid(state.get()));
    ClearanceReport report;
    EXPECT_TRUE(setup.checker->computeClearance(state.get(), report, 0.03));
    EXPECT_FALSE(report.stoppedEarly);
    EXPECT_EQ(report.clearance, kInf);
    for (double distance : report.linkDistance)
        EXPECT_EQ(distance, kInf);
    ASSERT_EQ(report.selfClearance.size(), 7u) << "without an ACM the non-adjacent links are checked";
    EXPECT_GT(minimumOf(report.selfClearance), 0.0);
}

TEST_F(ClearanceTest, OutOfBoundsStatesAreInvalidButStillMeasured)
{
    const CheckerSetup setup = makeSetup(loadPanda(), loadMbm("box_panda"));
    ob::ScopedState<> state(setup.si->getStateSpace());
    const std::vector<double> ready = {0.0, -0.785, 0.0, -2.356, 0.0, 1.571, 0.785};
    setup.checker->jointMap().fromVector(ready.data(), state.get());
    EXPECT_TRUE(setup.checker->isValid(state.get()));
    std::vector<double> beyond = ready;
    beyond[3] = 0.5;  // joint 4's upper limit is 0.0873 (URDF)
    setup.checker->jointMap().fromVector(beyond.data(), state.get());
    EXPECT_FALSE(setup.checker->isValid(state.get()));
    ClearanceReport report;
    EXPECT_FALSE(setup.checker->computeClearance(state.get(), report));
    EXPECT_TRUE(std::isfinite(report.clearance));
}

TEST_F(ClearanceTest, ReportsAreReusedWithoutReallocation)
{
    const CheckerSetup setup = makeSetup(loadPanda(), loadMbm("cage_panda"));
    ClearanceReport report;
    const auto states = randomStates(*setup.robot, 100, 43);
    setup.checker->computeClearance(states[0].data(), report);
    const double *linkData = report.linkDistance.data();
    const double *radiiData = report.linkRadii.data();
    const double *selfData = report.selfClearance.data();
    for (const auto &q : states)
    {
        setup.checker->computeClearance(q.data(), report, q[0] > 0 ? 0.05 : -kInf);
        ASSERT_EQ(report.linkDistance.data(), linkData);
        ASSERT_EQ(report.linkRadii.data(), radiiData);
        ASSERT_EQ(report.selfClearance.data(), selfData);
    }
}

TEST_F(ClearanceTest, SteadyStateQueriesAllocateNothing)
{
    const CheckerSetup setup = makeSetup(loadPanda(), loadMbm("table_pick_panda"));
    const auto states = randomStates(*setup.robot, 300, 53);
    ob::ScopedState<> state(setup.si->getStateSpace());
    ClearanceReport report;
    setup.checker->computeClearance(states[0].data(), report);  // sizes the report and this thread's scratch
    setup.checker->isValid(state.get());

    burstar_test::AllocationCounter allocations;
    double sink = 0.0;
    for (const auto &q : states)
    {
        sink += setup.checker->computeClearance(q.data(), report);
        sink += setup.checker->computeClearance(q.data(), report, 0.05);
        sink += setup.checker->isCollisionFree(q.data());
        setup.checker->jointMap().fromVector(q.data(), state.get());
        sink += setup.checker->isValid(state.get()) + setup.checker->clearance(state.get());
    }
    EXPECT_EQ(allocations.stop(), 0) << sink;
}

TEST_F(ClearanceTest, CountersCountQueriesAndChecks)
{
    const CheckerSetup setup = makeSetup(makePlanarRobot(kArm2), makePlanarScene(kHard2));
    ob::ScopedState<> state(setup.si->getStateSpace());
    state.random();
    ClearanceReport report;
    setup.checker->resetCounters();
    setup.checker->isValid(state.get());
    setup.checker->isValid(state.get());
    setup.checker->clearance(state.get());
    setup.checker->computeClearance(state.get(), report);
    EXPECT_EQ(setup.checker->collisionChecks(), 2u);
    EXPECT_EQ(setup.checker->distanceQueries(), 2u);
    setup.checker->resetCounters();
    EXPECT_EQ(setup.checker->collisionChecks(), 0u);
    EXPECT_EQ(setup.checker->distanceQueries(), 0u);
}

// ---- Thread safety ------------------------------------------------------------------------------------------

TEST_F(ClearanceTest, ConcurrentQueriesGiveTheSerialAnswers)
{
    const CheckerSetup setup = makeSetup(loadPanda(), loadMbm("bookshelf_thin_panda"));
    const auto states = randomStates(*setup.robot, 1000, 47);
    struct Answer
    {
        bool valid, collisionFree;
        double clearance;
        std::vector<double> linkDistance, selfClearance, jointRadii;
    };
    auto answer = [&](const std::vector<double> &q, ClearanceReport &report)
    {
        Answer a;
        a.valid = setup.checker->computeClearance(q.data(), report);
        a.collisionFree = setup.checker->isCollisionFree(q.data());
        a.clearance = report.clearance;
        a.linkDistance = report.linkDistance;
        a.selfClearance = report.selfClearance;
        a.jointRadii = report.jointRadii;
        return a;
    };
    std::vector<Answer> serial;
    ClearanceReport report;
    for (const auto &q : states)
        serial.push_back(answer(q, report));

    std::atomic<int> mismatches{0};
    std::vector<std::thread> threads;
    for (int t = 0; t < 4; ++t)
        threads.emplace_back(
            [&, t]
            {
                ClearanceReport own;
                // Each thread walks the states from its own offset, so that the threads' hints differ.
                for (std::size_t i = 0; i < states.size(); ++i)
                {
                    const std::size_t index = (i + 250 * static_cast<std::size_t>(t)) % states.size();
                    const Answer a = answer(states[index], own);
                    const Answer &s = serial[index];
                    if (a.valid != s.valid || a.collisionFree != s.collisionFree || a.clearance != s.clearance ||
                        a.linkDistance != s.linkDistance || a.selfClearance != s.selfClearance ||
                        a.jointRadii != s.jointRadii)
                        ++mismatches;
                }
            });
    for (auto &thread : threads)
        thread.join();
    EXPECT_EQ(mismatches.load(), 0);
}

// ---- The planning problem around the checker ----------------------------------------------------------------

TEST_F(ClearanceTest, JointStateSpaceFollowsTheJointKinds)
{
    const auto panda = loadPanda();
    const auto space = makeJointStateSpace(*panda);
    ASSERT_EQ(space->getType(), ob::STATE_SPACE_REAL_VECTOR);
    const auto &bounds = space->as<ob::RealVectorStateSpace>()->getBounds();
    for (std::size_t j = 0; j < panda->dof(); ++j)
    {
        EXPECT_EQ(bounds.low[j], panda->joints()[j].lower);
        EXPECT_EQ(bounds.high[j], panda->joints()[j].upper);
    }

    // Joints bounded, continuous, bounded, bounded, continuous: four parts [b], [c], [b b], [c].
    std::vector<Link> links(6);
    std::vector<Joint> joints(5);
    for (int j = 0; j < 5; ++j)
    {
        links[j + 1].name = "l" + std::to_string(j);
        links[j + 1].parent = j;
        links[j + 1].joint = j;
        joints[j].name = "q" + std::to_string(j);
        joints[j].link = j + 1;
        const bool continuous = j == 1 || j == 4;
        joints[j].type = continuous ? JointType::Continuous : JointType::Revolute;
        joints[j].lower = continuous ? -kPi : -1.0 - j;
        joints[j].upper = continuous ? kPi : 1.0 + j;
    }
    links[0].name = "root";
    const RobotModel mixed("mixed", links, joints);
    const auto mixedSpace = makeJointStateSpace(mixed);
    ASSERT_TRUE(mixedSpace->isCompound());
    const auto &parts = mixedSpace->as<ob::CompoundStateSpace>()->getSubspaces();
    ASSERT_EQ(parts.size(), 4u);
    EXPECT_EQ(parts[0]->getType(), ob::STATE_SPACE_REAL_VECTOR);
    EXPECT_EQ(parts[1]->getType(), ob::STATE_SPACE_SO2);
    EXPECT_EQ(parts[2]->getDimension(), 2u);
    EXPECT_EQ(parts[2]->as<ob::RealVectorStateSpace>()->getBounds().low[1], -4.0);
    EXPECT_EQ(parts[3]->getType(), ob::STATE_SPACE_SO2);
    const JointVectorMap map(mixedSpace);
    ASSERT_EQ(map.size(), 5u);
    EXPECT_TRUE(map.wraps(1));
    EXPECT_FALSE(map.wraps(2));
}

TEST_F(ClearanceTest, PlanningProblemFromTheMbmFiles)
{
    const std::string dir = kConfigs + "scenarios/mbm_panda/box_panda/";
    PlanningProblem problem =
        loadPlanningProblem(kConfigs + "robots/panda/panda_spherized.urdf", kConfigs + "robots/panda/panda.srdf",
                            dir + "scene0001.yaml", dir + "request0001.yaml");
    ASSERT_EQ(problem.start.size(), 7u);
    EXPECT_NEAR(problem.start[3], -2.356, 1e-12);
    EXPECT_NEAR(problem.goal[0], 0.4534448383669427, 1e-15);
    EXPECT_EQ(problem.goalLower, problem.goal);
    auto &ss = *problem.setup;
    ss.setup();
    auto *goal = dynamic_cast<ob::GoalState *>(ss.getGoal().get());
    ASSERT_NE(goal, nullptr) << "no tolerances: an exact goal";
    EXPECT_TRUE(problem.checker->isValid(ss.getProblemDefinition()->getStartState(0)));
    EXPECT_TRUE(problem.checker->isValid(goal->getState()));
    EXPECT_EQ(ss.getStateValidityChecker(), problem.checker);
    const double resolution = ss.getSpaceInformation()->getStateValidityCheckingResolution();
    EXPECT_NEAR(resolution * ss.getSpaceInformation()->getMaximumExtent(), ProblemOptions().edgeResolution, 1e-12);
}

TEST_F(ClearanceTest, PlanningProblemRejectsMissingAndNonFiniteJoints)
{
    const auto robot = makePlanarRobot(kArm2);
    PlanRequest request;
    request.startNames = {"joint1", "joint2", "finger"};
    request.startPositions = {0.1, 0.2, 0.065};
    request.goal = {{"joint1", 1.0, 0.0, 0.0}, {"joint2", -1.0, 0.0, 0.0}};
    EXPECT_NO_THROW(makePlanningProblem(robot, Scene(), request, {}, "req.yaml"));

    PlanRequest missing = request;
    missing.startNames[1] = "other";
    try
    {
        makePlanningProblem(robot, Scene(), missing, {}, "req.yaml");
        FAIL() << "expected InputError";
    }
    catch (const InputError &e)
    {
        EXPECT_EQ(e.file(), "req.yaml");
        EXPECT_EQ(e.field(), "start_state.joint_state.name");
        EXPECT_NE(std::string(e.what()).find("joint2"), std::string::npos);
    }
    PlanRequest noGoal = request;
    noGoal.goal.pop_back();
    try
    {
        makePlanningProblem(robot, Scene(), noGoal, {}, "req.yaml");
        FAIL() << "expected InputError";
    }
    catch (const InputError &e)
    {
        EXPECT_EQ(e.field(), "goal_constraints[0].joint_constraints");
        EXPECT_NE(std::string(e.what()).find("'joint2'"), std::string::npos);
    }
    PlanRequest notFinite = request;
    notFinite.startPositions[0] = std::numeric_limits<double>::quiet_NaN();
    EXPECT_THROW(makePlanningProblem(robot, Scene(), notFinite, {}, "req.yaml"), InputError);
    PlanRequest infiniteGoal = request;
    infiniteGoal.goal[0].position = kInf;
    EXPECT_THROW(makePlanningProblem(robot, Scene(), infiniteGoal, {}, "req.yaml"), InputError);
}

TEST_F(ClearanceTest, GoalWithTolerancesIsASampleableBox)
{
    const auto robot = makePlanarRobot(kArm2);
    PlanRequest request;
    request.startNames = {"joint1", "joint2"};
    request.startPositions = {0.0, 0.0};
    request.goal = {{"joint1", 1.0, 0.1, 0.2}, {"joint2", 3.1, 0.5, 0.5}};  // joint2's box pokes past the limit
    PlanningProblem problem = makePlanningProblem(robot, Scene(), request);
    EXPECT_NEAR(problem.goalLower[0], 0.8, 1e-15);
    EXPECT_NEAR(problem.goalUpper[1], 3.6, 1e-15);
    auto goal = std::dynamic_pointer_cast<JointBoxGoal>(problem.setup->getGoal());
    ASSERT_TRUE(goal);
    EXPECT_GT(goal->maxSampleCount(), 1000000u);

    const auto si = problem.setup->getSpaceInformation();
    ob::ScopedState<> state(si->getStateSpace());
    const JointVectorMap &map = problem.checker->jointMap();
    for (int i = 0; i < 500; ++i)
    {
        goal->sampleGoal(state.get());
        const std::vector<double> q = map.toVector(state.get());
        ASSERT_TRUE(si->satisfiesBounds(state.get()));
        ASSERT_GE(q[0], 0.8);
        ASSERT_LE(q[0], 1.1);
        ASSERT_GE(q[1], 2.6);
        ASSERT_LE(q[1], 3.14159);
        ASSERT_TRUE(goal->isSatisfied(state.get()));
        ASSERT_EQ(goal->distanceGoal(state.get()), 0.0);
    }
    const std::vector<double> outside = {1.5, 2.0};
    map.fromVector(outside.data(), state.get());
    double distance = 0.0;
    EXPECT_FALSE(goal->isSatisfied(state.get(), &distance));
    EXPECT_NEAR(distance, std::hypot(0.4, 0.6), 1e-12);

    // A box entirely outside the bounds cannot be sampled.
    JointBoxGoal unreachable(si, {4.0, 0.0}, {5.0, 0.0});
    EXPECT_EQ(unreachable.maxSampleCount(), 0u);
}

TEST_F(ClearanceTest, GoalBoxWrapsOnContinuousJoints)
{
    std::vector<Link> links(2);
    links[0].name = "root";
    links[1].name = "wheel";
    links[1].parent = 0;
    links[1].joint = 0;
    std::vector<Joint> joints(1);
    joints[0].name = "spin";
    joints[0].type = JointType::Continuous;
    joints[0].lower = -kPi;
    joints[0].upper = kPi;
    joints[0].link = 1;
    const RobotModel wheel("wheel", links, joints);
    auto si = std::make_shared<ob::SpaceInformation>(makeJointStateSpace(wheel));
    ASSERT_EQ(si->getStateSpace()->getType(), ob::STATE_SPACE_SO2);
    const JointBoxGoal goal(si, {3.0}, {3.3});  // straddles +-pi
    const double inside[] = {-3.1}, outside[] = {-2.9};
    EXPECT_EQ(goal.distance(inside), 0.0);
    EXPECT_NEAR(goal.distance(outside), 2 * kPi - 2.9 - 3.3, 1e-12);
    ob::ScopedState<> state(si->getStateSpace());
    for (int i = 0; i < 200; ++i)
    {
        goal.sampleGoal(state.get());
        ASSERT_TRUE(goal.isSatisfied(state.get()));
        ASSERT_TRUE(si->satisfiesBounds(state.get()));
    }
}
