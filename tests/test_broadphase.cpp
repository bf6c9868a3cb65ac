// The broadphase over obstacle bounds (src/collision/obstacle_tree.*): on scenes of a thousand and more obstacles,
// every answer of the checker with it (distance, per-link profile and nearest points, early stops, validity,
// single-joint sweeps) equals the answer of the plain loop over all obstacles.
#include <cmath>
#include <limits>
#include <random>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include <ompl/base/SpaceInformation.h>
#include <ompl/util/Console.h>

#include "burstar/collision/clearance_checker.h"
#include "burstar/problem/planning_problem.h"
#include "burstar/robot/urdf_loader.h"
#include "burstar/scene/scene.h"
#include "mesh_files.h"

namespace ob = ompl::base;
using namespace burstar;

namespace
{
    constexpr double kPi = 3.14159265358979323846;
    constexpr double kInf = std::numeric_limits<double>::infinity();
    const std::string kConfigs = std::string(BURSTAR_SOURCE_DIR) + "/configs/";

    std::shared_ptr<const RobotModel> loadPanda()
    {
        return loadRobot(kConfigs + "robots/panda/panda_spherized.urdf", kConfigs + "robots/panda/panda.srdf");
    }

    Eigen::Isometry3d randomPose(std::mt19937 &rng, double nearest, double farthest)
    {
        std::normal_distribution<double> normal(0.0, 1.0);
        std::uniform_real_distribution<double> distance(nearest, farthest);
        Eigen::Vector3d direction(normal(rng), normal(rng), normal(rng));
        Eigen::Quaterniond turn(normal(rng), normal(rng), normal(rng), normal(rng));
        Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
        pose.translation() = distance(rng) * direction.normalized();
        // Some of the boxes keep the world's axes: they take the kernels' axis-aligned path.
        if (std::uniform_int_distribution<int>(0, 3)(rng) > 0)
            pose.linear() = turn.normalized().toRotationMatrix();
        return pose;
    }

    /// count boxes, spheres and cylinders of 1-10 cm, between nearest and farthest metres from the origin.
    void addRandomObstacles(Scene &scene, int count, double nearest, double farthest, unsigned seed)
    {
        std::mt19937 rng(seed);
        std::uniform_real_distribution<double> size(0.01, 0.1);
        for (int i = 0; i < count; ++i)
        {
            const Eigen::Isometry3d pose = randomPose(rng, nearest, farthest);
            const std::string id = "random" + std::to_string(scene.obstacles.size());
            switch (i % 3)
            {
                case 0:
                    scene.obstacles.push_back({id, Shape::box({size(rng), size(rng), size(rng)}, pose)});
                    break;
                case 1:
                    scene.obstacles.push_back({id, Shape::sphere(0.5 * size(rng), pose)});
                    break;
                default:
                    scene.obstacles.push_back({id, Shape::cylinder(0.5 * size(rng), size(rng), pose)});
                    break;
            }
        }
    }

    std::vector<std::vector<double>> randomConfigurations(const RobotModel &robot, int count, unsigned seed)
    {
        std::mt19937 rng(seed);
        std::vector<std::vector<double>> configurations;
        for (int n = 0; n < count; ++n)
        {
            std::vector<double> q;
            for (const Joint &joint : robot.joints())
            {
                const double lower = std::isfinite(joint.lower) ? joint.lower : -kPi;
                const double upper = std::isfinite(joint.upper) ? joint.upper : kPi;
                q.push_back(std::uniform_real_distribution<double>(lower, upper)(rng));
            }
            configurations.push_back(q);
        }
        return configurations;
    }

    struct Checkers
    {
        ob::SpaceInformationPtr si;
        std::shared_ptr<ClearanceValidityChecker> culled, plain;
    };

    Checkers makeCheckers(const std::shared_ptr<const RobotModel> &robot, const Scene &scene)
    {
        Checkers checkers;
        checkers.si = std::make_shared<ob::SpaceInformation>(makeJointStateSpace(*robot));
        ClearanceValidityChecker::Options options;
        checkers.culled = std::make_shared<ClearanceValidityChecker>(checkers.si, robot, scene, options);
        options.broadphase = false;
        checkers.plain = std::make_shared<ClearanceValidityChecker>(checkers.si, robot, scene, options);
        return checkers;
    }

    void expectSameReports(const ClearanceReport &culled, const ClearanceReport &plain, const std::string &what)
    {
        ASSERT_EQ(culled.stoppedEarly, plain.stoppedEarly) << what;
        ASSERT_NEAR(culled.clearance, plain.clearance, 1e-12) << what;
        ASSERT_EQ(culled.linkDistance.size(), plain.linkDistance.size()) << what;
        for (std::size_t k = 0; k < plain.linkDistance.size(); ++k)
        {
            if (plain.linkDistance[k] == kInf)
            {
                ASSERT_EQ(culled.linkDistance[k], kInf) << what << " link " << k;
                continue;
            }
            ASSERT_NEAR(culled.linkDistance[k], plain.linkDistance[k], 1e-12) << what << " link " << k;
            // In contact any touching pair is the link's nearest, and which one is found first depends on the order.
            if (plain.linkDistance[k] <= 0.0)
                continue;
            ASSERT_LT((culled.linkNearestOnRobot[k] - plain.linkNearestOnRobot[k]).norm(), 1e-9) << what;
            ASSERT_LT((culled.linkNearestOnWorld[k] - plain.linkNearestOnWorld[k]).norm(), 1e-9) << what;
        }
        for (std::size_t j = 0; j < plain.jointRadii.size(); ++j)
            ASSERT_EQ(culled.jointRadii[j], plain.jointRadii[j]) << what;
        ASSERT_EQ(culled.selfClearance, plain.selfClearance) << what;
    }

    /// Distances with their profile, thresholds around the true distance, validity and sweeps along each joint.
    void expectCullingChangesNothing(const std::shared_ptr<const RobotModel> &robot, const Scene &scene,
                                     int configurations, unsigned seed)
    {
        const Checkers checkers = makeCheckers(robot, scene);
        ClearanceReport culled, plain;
        int touching = 0, free = 0;
        std::mt19937 rng(seed);
        for (const std::vector<double> &q : randomConfigurations(*robot, configurations, seed))
        {
            const bool valid = checkers.plain->computeClearance(q.data(), plain);
            ASSERT_EQ(checkers.culled->computeClearance(q.data(), culled), valid);
            expectSameReports(culled, plain, "full query");
            (valid ? free : touching) += 1;
            ASSERT_EQ(checkers.culled->isCollisionFree(q.data()), checkers.plain->isCollisionFree(q.data()));

            // A threshold below the distance never stops; one above it always does, below the threshold.
            for (const double offset : {-0.02, -1e-6, 1e-6, 0.05})
            {
                const double stopBelow = plain.clearance + offset;
                const bool validPlain = checkers.plain->computeClearance(q.data(), plain, stopBelow);
                ASSERT_EQ(checkers.culled->computeClearance(q.data(), culled, stopBelow), validPlain);
                ASSERT_EQ(culled.stoppedEarly, plain.stoppedEarly) << "stopBelow " << stopBelow;
                if (plain.stoppedEarly)
                    ASSERT_LT(culled.clearance, stopBelow);
                else
                    expectSameReports(culled, plain, "threshold query");
            }

            // Sweeps, where the robot can sweep: each joint over a random range.
            for (std::size_t joint = 0; joint < robot->dof(); ++joint)
            {
                if (!checkers.plain->canCheckAlongJoint(joint))
                    continue;
                std::vector<double> values;
                const double step = std::uniform_real_distribution<double>(-0.05, 0.05)(rng);
                const Joint &moving = robot->joints()[joint];
                for (int i = 1; i <= 12; ++i)
                    values.push_back(std::clamp(q[joint] + i * step, moving.lower, moving.upper));
                ASSERT_EQ(checkers.culled->firstInvalidAlongJoint(q.data(), joint, values.data(), values.size()),
                          checkers.plain->firstInvalidAlongJoint(q.data(), joint, values.data(), values.size()))
                    << "joint " << joint;
            }
        }
        // Both kinds of answer were put to the test.
        EXPECT_GT(touching, configurations / 20);
        EXPECT_GT(free, configurations / 20);
    }
}  // namespace

class BroadphaseTest : public ::testing::Test
{
protected:
    void SetUp() override { ompl::msg::setLogLevel(ompl::msg::LOG_WARN); }
};

TEST_F(BroadphaseTest, ClutterAroundThePandaChangesNoAnswer)
{
    // 1,500 obstacles within the arm's reach and beyond: some touch it, many are near, most are far.
    Scene scene;
    addRandomObstacles(scene, 40, 0.3, 1.0, 3);
    addRandomObstacles(scene, 1460, 1.0, 2.5, 4);
    expectCullingChangesNothing(loadPanda(), scene, 300, 17);
}

TEST_F(BroadphaseTest, FarBoxesAroundAMotionBenchMakerSceneChangeNoAnswer)
{
    Scene scene = loadScene(kConfigs + "scenarios/mbm_panda/box_panda/scene0001.yaml");
    addRandomObstacles(scene, 2000, 1.6, 3.0, 5);
    // Half of the robot's links may touch the near ones: the ACM's selections differ from link to link.
    scene.acm.allow("panda_link3", "random7");
    scene.acm.allow("panda_hand", "random12");
    expectCullingChangesNothing(loadPanda(), scene, 300, 23);
}

namespace
{
    // A revolute arm of two links carrying boxes and cylinders, which meet the obstacles through FCL.
    std::shared_ptr<const RobotModel> makeSolidArm()
    {
        std::vector<Link> links(3);
        links[0].name = "base";
        links[1].name = "upper";
        links[1].parent = 0;
        links[1].joint = 0;
        links[1].origin.translation() = Eigen::Vector3d(0.0, 0.0, 0.3);
        Eigen::Isometry3d boxPose = Eigen::Isometry3d::Identity();
        boxPose.translation() = Eigen::Vector3d(0.25, 0.0, 0.0);
        boxPose.linear() = Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitY()).toRotationMatrix();
        links[1].shapes.push_back(Shape::box({0.5, 0.08, 0.05}, boxPose));
        links[2].name = "fore";
        links[2].parent = 1;
        links[2].joint = 1;
        links[2].origin.translation() = Eigen::Vector3d(0.5, 0.0, 0.0);
        Eigen::Isometry3d cylinderPose = Eigen::Isometry3d::Identity();
        cylinderPose.translation() = Eigen::Vector3d(0.2, 0.0, 0.0);
        cylinderPose.linear() = Eigen::AngleAxisd(kPi / 2, Eigen::Vector3d::UnitY()).toRotationMatrix();
        links[2].shapes.push_back(Shape::cylinder(0.03, 0.4, cylinderPose));
        links[2].shapes.push_back(Shape::sphere(0.05));
        std::vector<Joint> joints(2);
        joints[0].name = "shoulder";
        joints[0].link = 1;
        joints[1].name = "elbow";
        joints[1].link = 2;
        joints[1].axis = Eigen::Vector3d::UnitY();
        for (Joint &joint : joints)
        {
            joint.lower = -kPi;
            joint.upper = kPi;
        }
        return std::make_shared<RobotModel>("solid_arm", links, joints);
    }
}  // namespace

TEST_F(BroadphaseTest, RobotSolidsThroughFclChangeNoAnswer)
{
    // Spheres only as obstacles: FCL's sphere pairs are closed form, so both paths are exact and comparable
    // to 1e-12 (GJK's answers would depend on its starting point, not on culling).
    Scene scene;
    std::mt19937 rng(11);
    std::uniform_real_distribution<double> radius(0.005, 0.02);
    for (int i = 0; i < 1200; ++i)
        scene.obstacles.push_back({"ball" + std::to_string(i), Shape::sphere(radius(rng), randomPose(rng, 0.3, 3.0))});
    expectCullingChangesNothing(makeSolidArm(), scene, 200, 29);
}

TEST_F(BroadphaseTest, MeshObstaclesAmongManyObjectsChangeNoAnswer)
{
    // Mesh obstacles have no closed-form kernel: with a broadphase (a scene of many objects) their own trees must
    // still answer every sphere query, as without one. Closed box meshes within reach, and 1,500 far primitives.
    Scene scene;
    addRandomObstacles(scene, 1500, 1.2, 2.5, 6);
    std::mt19937 rng(8);
    std::uniform_real_distribution<double> where(-0.5, 0.5);
    for (int i = 0; i < 6; ++i)
    {
        Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
        pose.translation() = Eigen::Vector3d(where(rng), where(rng), 0.3 + 0.5 * (where(rng) + 0.5));
        const auto mesh = std::make_shared<const Mesh>(burstar_test::boxMesh({0.15, 0.2, 0.1}).mesh());
        scene.obstacles.push_back({"mesh" + std::to_string(i), Shape::triangleMesh(mesh, pose)});
    }
    expectCullingChangesNothing(loadPanda(), scene, 200, 19);
}
