#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iterator>
#include <limits>
#include <random>
#include <regex>
#include <set>
#include <stdexcept>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "burstar/error.h"
#include "burstar/robot/robot_model.h"
#include "burstar/robot/urdf_loader.h"
#include "shared_material.h"

using namespace burstar;

namespace
{
    const std::string sourceDir = BURSTAR_SOURCE_DIR;
    const std::string sharedDir = burstar_test::sharedDir();
    constexpr double pi = 3.14159265358979323846;

    std::string robotFile(const std::string &relative)
    {
        return sourceDir + "/configs/robots/" + relative;
    }

    std::shared_ptr<const RobotModel> planarTwoDof()
    {
        return loadRobot(robotFile("planar_2dof/planar_2dof.urdf"));
    }

    std::shared_ptr<const RobotModel> planarSevenDof()
    {
        return loadRobot(robotFile("planar_7dof/planar_7dof.urdf"));
    }

    std::shared_ptr<const RobotModel> panda()
    {
        return loadRobot(robotFile("panda/panda_spherized.urdf"), robotFile("panda/panda.srdf"));
    }

    std::string readText(const std::string &path)
    {
        std::ifstream in(path, std::ios::binary);
        return std::string((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    }

    std::vector<double> randomConfiguration(const RobotModel &robot, std::mt19937 &rng)
    {
        std::vector<double> q(robot.dof());
        for (std::size_t j = 0; j < robot.dof(); ++j)
            q[j] = std::uniform_real_distribution<double>(robot.joints()[j].lower, robot.joints()[j].upper)(rng);
        return q;
    }

    /// Rotation about z written out, so that the planar checks do not lean on the code under test.
    Eigen::Matrix3d rotationZ(double angle)
    {
        Eigen::Matrix3d r;
        r << std::cos(angle), -std::sin(angle), 0.0, std::sin(angle), std::cos(angle), 0.0, 0.0, 0.0, 1.0;
        return r;
    }

    Eigen::Vector3d planarDirection(double angle)
    {
        return {std::cos(angle), std::sin(angle), 0.0};
    }

    /// Craig's modified DH link transform: RotX(alpha) TransX(a) RotZ(theta) TransZ(d).
    Eigen::Matrix4d modifiedDh(double a, double d, double alpha, double theta)
    {
        const double ct = std::cos(theta), st = std::sin(theta), ca = std::cos(alpha), sa = std::sin(alpha);
        Eigen::Matrix4d t;
        t << ct, -st, 0.0, a,                 //
            st * ca, ct * ca, -sa, -d * sa,  //
            st * sa, ct * sa, ca, d * ca,    //
            0.0, 0.0, 0.0, 1.0;
        return t;
    }

    /// A point fixed in some link's frame.
    struct BodyPoint
    {
        int link;
        Eigen::Vector3d local;
    };

    /// Points on the surface of every collision shape: sphere points in 26 lattice directions and 40 random
    /// ones, box corners and face centres, cylinder rim points on both caps and along the side.
    std::vector<BodyPoint> surfacePoints(const RobotModel &robot)
    {
        std::mt19937 rng(7);
        std::normal_distribution<double> normal;
        std::vector<Eigen::Vector3d> directions;
        for (int x = -1; x <= 1; ++x)
            for (int y = -1; y <= 1; ++y)
                for (int z = -1; z <= 1; ++z)
                    if (x || y || z)
                        directions.push_back(Eigen::Vector3d(x, y, z).normalized());
        for (int i = 0; i < 40; ++i)
            directions.push_back(Eigen::Vector3d(normal(rng), normal(rng), normal(rng)).normalized());

        std::vector<BodyPoint> points;
        for (std::size_t k = 0; k < robot.linkCount(); ++k)
        {
            for (const Shape &shape : robot.links()[k].shapes)
            {
                std::vector<Eigen::Vector3d> inShape;
                switch (shape.type)
                {
                    case ShapeType::Sphere:
                        for (const auto &d : directions)
                            inShape.push_back(shape.size.x() * d);
                        break;
                    case ShapeType::Box:
                    {
                        const Eigen::Vector3d half = 0.5 * shape.size;
                        for (int corner = 0; corner < 8; ++corner)
                            inShape.emplace_back((corner & 1) ? half.x() : -half.x(),
                                                 (corner & 2) ? half.y() : -half.y(),
                                                 (corner & 4) ? half.z() : -half.z());
                        for (int axis = 0; axis < 3; ++axis)
                            for (double sign : {-1.0, 1.0})
                            {
                                Eigen::Vector3d face = Eigen::Vector3d::Zero();
                                face[axis] = sign * half[axis];
                                inShape.push_back(face);
                            }
                        break;
                    }
                    case ShapeType::Cylinder:
                        for (int step = 0; step < 24; ++step)
                        {
                            const double angle = 2.0 * pi * step / 24.0;
                            const Eigen::Vector2d rim =
                                shape.size.x() * Eigen::Vector2d(std::cos(angle), std::sin(angle));
                            for (double z : {-0.5, -0.2, 0.3, 0.5})
                                inShape.emplace_back(rim.x(), rim.y(), z * shape.size.y());
                        }
                        break;
                }
                for (const auto &p : inShape)
                    points.push_back({static_cast<int>(k), shape.pose * p});
            }
        }
        return points;
    }

    /// Moves each joint alone by a few small and larger steps from q and returns the worst excess of any
    /// sampled surface point's displacement over R_i |delta| (whole robot) and R_ik |delta| (its own link).
    /// A revolute motion of angle delta moves a point at distance rho from the axis by 2 rho sin(delta/2), never
    /// more than rho |delta|, so a correct bound gives an excess <= 0 up to rounding.
    double worstRadiusExcess(const RobotModel &robot, const std::vector<double> &q,
                             const std::vector<BodyPoint> &points)
    {
        const std::size_t linkCount = robot.linkCount();
        const auto poses = robot.forwardKinematics(q);
        std::vector<double> radii(robot.dof(), -1.0), linkRadii(robot.dof() * linkCount, -1.0);
        robot.enclosingRadii(poses.data(), radii.data(), linkRadii.data());

        double worst = -std::numeric_limits<double>::infinity();
        for (std::size_t i = 0; i < robot.dof(); ++i)
        {
            for (double delta : {1e-3, -1e-3, 0.05, -0.05, 0.3})
            {
                std::vector<double> moved = q;
                moved[i] += delta;
                const auto movedPoses = robot.forwardKinematics(moved);
                for (const auto &point : points)
                {
                    const double displacement =
                        (movedPoses[point.link] * point.local - poses[point.link] * point.local).norm();
                    worst = std::max(worst, displacement - radii[i] * std::abs(delta));
                    worst = std::max(worst, displacement - linkRadii[i * linkCount + point.link] * std::abs(delta));
                }
            }
        }
        return worst;
    }

    /// Distance of a link-fixed point from joint i's axis, measured only through forward kinematics: a rotation by
    /// delta moves it by 2 rho sin(delta / 2).
    double measuredAxisDistance(const RobotModel &robot, const std::vector<double> &q, std::size_t joint,
                                const BodyPoint &point)
    {
        const double delta = 0.1;
        std::vector<double> moved = q;
        moved[joint] += delta;
        const auto before = robot.forwardKinematics(q);
        const auto after = robot.forwardKinematics(moved);
        const double displacement = (after[point.link] * point.local - before[point.link] * point.local).norm();
        return displacement / (2.0 * std::sin(0.5 * delta));
    }

    /// For robots made of spheres the enclosing radius is exact: the far side of the sphere whose centre lies
    /// farthest from the axis, i.e. max over spheres of (rho(centre) + r). Checks radii and per-link radii
    /// against that, measured by FK alone, and checks moves() against whether the link's pose changes.
    void expectExactSphereRadii(const RobotModel &robot, const std::vector<double> &q)
    {
        const std::size_t linkCount = robot.linkCount();
        const auto poses = robot.forwardKinematics(q);
        std::vector<double> radii(robot.dof()), linkRadii(robot.dof() * linkCount);
        robot.enclosingRadii(poses.data(), radii.data(), linkRadii.data());
        for (std::size_t i = 0; i < robot.dof(); ++i)
        {
            std::vector<double> moved = q;
            moved[i] += 0.1;
            const auto movedPoses = robot.forwardKinematics(moved);
            double expected = 0.0;
            for (std::size_t k = 0; k < linkCount; ++k)
            {
                const bool poseChanges = !movedPoses[k].isApprox(poses[k], 1e-12);
                EXPECT_EQ(robot.moves(i, k), poseChanges) << "joint " << i << " link " << robot.links()[k].name;
                double expectedForLink = 0.0;
                if (poseChanges)
                    for (const Shape &shape : robot.links()[k].shapes)
                    {
                        ASSERT_EQ(shape.type, ShapeType::Sphere);
                        const BodyPoint centre{static_cast<int>(k), shape.pose.translation()};
                        expectedForLink =
                            std::max(expectedForLink, measuredAxisDistance(robot, q, i, centre) + shape.size.x());
                    }
                EXPECT_NEAR(linkRadii[i * linkCount + k], expectedForLink, 1e-9)
                    << "joint " << i << " link " << robot.links()[k].name;
                expected = std::max(expected, expectedForLink);
            }
            EXPECT_NEAR(radii[i], expected, 1e-9) << "joint " << i;
        }
    }

    /// Runs f and checks it throws an InputError for that file whose message names the file and the field.
    void expectInputError(const std::function<void()> &f, const std::string &file, const std::string &field,
                          const std::string &messagePart = "")
    {
        try
        {
            f();
            ADD_FAILURE() << "no InputError thrown; expected one for " << file << ": " << field;
        }
        catch (const InputError &error)
        {
            const std::string what = error.what();
            EXPECT_EQ(error.file(), file) << what;
            EXPECT_EQ(error.field(), field) << what;
            EXPECT_NE(what.find(file), std::string::npos) << what;
            EXPECT_NE(what.find(field), std::string::npos) << what;
            EXPECT_NE(what.find(messagePart), std::string::npos) << what << "  (expected to contain '" << messagePart
                                                                   << "')";
        }
    }

    /// A small URDF: links and joints as XML snippets inside <robot name="test">.
    std::string urdfDocument(const std::string &body)
    {
        return "<?xml version=\"1.0\"?>\n<robot name=\"test\">\n" + body + "\n</robot>\n";
    }

    std::string sphereLink(const std::string &name, double radius = 0.05, const std::string &xyz = "0.1 0 0")
    {
        return "<link name=\"" + name + "\"><collision><origin xyz=\"" + xyz +
               "\"/><geometry><sphere radius=\"" + std::to_string(radius) + "\"/></geometry></collision></link>\n";
    }

    std::string joint(const std::string &name, const std::string &type, const std::string &parent,
                      const std::string &child, const std::string &extra = "<axis xyz=\"0 0 1\"/>"
                                                                           "<limit lower=\"-1\" upper=\"1\" "
                                                                           "effort=\"1\" velocity=\"1\"/>",
                      const std::string &xyz = "0.2 0 0")
    {
        return "<joint name=\"" + name + "\" type=\"" + type + "\"><parent link=\"" + parent + "\"/><child link=\"" +
               child + "\"/><origin xyz=\"" + xyz + "\" rpy=\"0 0 0\"/>" + extra + "</joint>\n";
    }

    /// base - j1 - l1 - j2 - l2 (a serial pair of revolute joints about z), the base for the bad-input cases.
    std::string twoJointArm(const std::string &secondJointExtra = "<axis xyz=\"0 0 1\"/>"
                                                                  "<limit lower=\"-1\" upper=\"1\" effort=\"1\" "
                                                                  "velocity=\"1\"/>")
    {
        return urdfDocument(sphereLink("base") + sphereLink("l1") + sphereLink("l2") +
                            joint("j1", "revolute", "base", "l1") +
                            joint("j2", "revolute", "l1", "l2", secondJointExtra));
    }

    std::string srdfDocument(const std::string &body)
    {
        return "<?xml version=\"1.0\"?>\n<robot name=\"test\">\n" + body + "\n</robot>\n";
    }
}  // namespace

// ---------------------------------------------------------------------------------------------------------------
// Forward kinematics

TEST(PlanarTwoDof, ForwardKinematicsMatchesClosedForm)
{
    const auto robot = planarTwoDof();
    ASSERT_EQ(robot->dof(), 2u);
    EXPECT_EQ(robot->joints()[0].name, "joint1");
    EXPECT_EQ(robot->joints()[1].name, "joint2");
    const int base = robot->linkIndex("base_link"), link1 = robot->linkIndex("link1"),
              link2 = robot->linkIndex("link2"), tool = robot->linkIndex("tool");
    ASSERT_GE(base, 0);
    ASSERT_GE(link1, 0);
    ASSERT_GE(link2, 0);
    ASSERT_GE(tool, 0);
    ASSERT_EQ(robot->links()[link1].shapes.size(), 5u);
    ASSERT_EQ(robot->links()[link2].shapes.size(), 5u);

    std::mt19937 rng(1);
    for (int trial = 0; trial < 50; ++trial)
    {
        const auto q = randomConfiguration(*robot, rng);
        const auto poses = robot->forwardKinematics(q);
        const double angle1 = q[0], angle12 = q[0] + q[1];
        const Eigen::Vector3d elbow = 0.2 * planarDirection(angle1);

        EXPECT_TRUE(poses[base].isApprox(Eigen::Isometry3d::Identity(), 1e-12));
        EXPECT_LT(poses[link1].translation().norm(), 1e-12);
        EXPECT_LT((poses[link1].linear() - rotationZ(angle1)).norm(), 1e-12);
        EXPECT_LT((poses[link2].translation() - elbow).norm(), 1e-12);
        EXPECT_LT((poses[link2].linear() - rotationZ(angle12)).norm(), 1e-12);
        EXPECT_LT((poses[tool].translation() - (elbow + 0.5 * planarDirection(angle12))).norm(), 1e-12);

        const Eigen::Vector3d height(0.0, 0.0, 0.25);
        for (int i = 0; i < 5; ++i)
        {
            const Eigen::Vector3d onLink1 = poses[link1] * robot->links()[link1].shapes[i].pose.translation();
            const Eigen::Vector3d onLink2 = poses[link2] * robot->links()[link2].shapes[i].pose.translation();
            EXPECT_LT((onLink1 - (0.05 * i * planarDirection(angle1) + height)).norm(), 1e-12);
            EXPECT_LT((onLink2 - (elbow + 0.05 * i * planarDirection(angle12) + height)).norm(), 1e-12);
            EXPECT_DOUBLE_EQ(robot->links()[link1].shapes[i].size.x(), 0.05);
        }
        const Eigen::Vector3d baseSphere = poses[base] * robot->links()[base].shapes.at(0).pose.translation();
        EXPECT_LT((baseSphere - Eigen::Vector3d(0.0, 0.0, 0.1)).norm(), 1e-12);
    }
}

TEST(PlanarSevenDof, ForwardKinematicsMatchesClosedForm)
{
    const auto robot = planarSevenDof();
    ASSERT_EQ(robot->dof(), 7u);
    std::mt19937 rng(2);
    for (int trial = 0; trial < 50; ++trial)
    {
        const auto q = randomConfiguration(*robot, rng);
        const auto poses = robot->forwardKinematics(q);
        Eigen::Vector3d jointPosition = Eigen::Vector3d::Zero();
        double angle = 0.0;
        for (int k = 1; k <= 7; ++k)
        {
            angle += q[k - 1];
            const int link = robot->linkIndex("link" + std::to_string(k));
            ASSERT_GE(link, 0);
            EXPECT_EQ(robot->joints()[k - 1].name, "joint" + std::to_string(k));
            EXPECT_EQ(robot->joints()[k - 1].link, link);
            EXPECT_LT((poses[link].translation() - jointPosition).norm(), 1e-12) << "link" << k;
            EXPECT_LT((poses[link].linear() - rotationZ(angle)).norm(), 1e-12) << "link" << k;
            const auto &shapes = robot->links()[link].shapes;
            ASSERT_EQ(shapes.size(), 5u);
            for (int i = 0; i < 5; ++i)
            {
                const Eigen::Vector3d expected =
                    jointPosition + 0.02 * i * planarDirection(angle) + Eigen::Vector3d(0.0, 0.0, 0.25);
                EXPECT_LT((poses[link] * shapes[i].pose.translation() - expected).norm(), 1e-12);
            }
            jointPosition += 0.08 * planarDirection(angle);
        }
        // The tool frame is 0.1 beyond joint 7, and jointPosition has run 0.08 past it.
        const Eigen::Vector3d tool = jointPosition + 0.02 * planarDirection(angle);
        EXPECT_LT((poses[robot->linkIndex("tool")].translation() - tool).norm(), 1e-12);
    }
}

TEST(Panda, ChainIsTheSevenArmJoints)
{
    const auto robot = panda();
    ASSERT_EQ(robot->dof(), 7u);
    for (int i = 0; i < 7; ++i)
    {
        const Joint &joint = robot->joints()[i];
        EXPECT_EQ(joint.name, "panda_joint" + std::to_string(i + 1));
        EXPECT_EQ(joint.type, JointType::Revolute);
        EXPECT_EQ(robot->links()[joint.link].name, "panda_link" + std::to_string(i + 1));
        EXPECT_EQ(robot->jointIndex(joint.name), i);
        EXPECT_LT(joint.lower, joint.upper);
    }
    EXPECT_DOUBLE_EQ(robot->joints()[3].lower, -3.1416);
    EXPECT_DOUBLE_EQ(robot->joints()[3].upper, 0.0873);
    EXPECT_EQ(robot->jointIndex("panda_finger_joint1"), -1);
    EXPECT_EQ(robot->jointIndex("panda_finger_joint2"), -1);
    EXPECT_EQ(robot->jointIndex("panda_joint8"), -1);

    // Every URDF link is present, parents first; the ones off the chain ride along rigidly.
    EXPECT_EQ(robot->linkCount(), 13u);
    for (const char *name : {"panda_link0", "panda_link8", "panda_hand", "panda_leftfinger", "panda_rightfinger",
                             "panda_grasptarget"})
        EXPECT_GE(robot->linkIndex(name), 0) << name;
    for (const char *name : {"panda_link8", "panda_hand", "panda_leftfinger", "panda_rightfinger"})
        EXPECT_EQ(robot->links()[robot->linkIndex(name)].joint, -1) << name;
    for (std::size_t k = 0; k < robot->linkCount(); ++k)
        EXPECT_LT(robot->links()[k].parent, static_cast<int>(k));
    EXPECT_EQ(robot->linkIndex("no_such_link"), -1);

    std::size_t sphereCount = 0;
    for (const auto &link : robot->links())
        sphereCount += link.shapes.size();
    EXPECT_EQ(sphereCount, 59u);
}

TEST(Panda, FlangeAtZeroConfiguration)
{
    const auto robot = panda();
    const auto poses = robot->forwardKinematics(std::vector<double>(7, 0.0));
    const auto &flange = poses[robot->linkIndex("panda_link8")];
    EXPECT_LT((flange.translation() - Eigen::Vector3d(0.088, 0.0, 0.926)).norm(), 1e-9);
    // At q = 0 the flange points straight down with its x axis along world x.
    EXPECT_LT((flange.linear() - Eigen::Vector3d(1.0, -1.0, -1.0).asDiagonal().toDenseMatrix()).norm(), 1e-9);
}

TEST(Panda, ForwardKinematicsMatchesModifiedDh)
{
    const auto robot = panda();
    const double a[7] = {0.0, 0.0, 0.0, 0.0825, -0.0825, 0.0, 0.088};
    const double d[7] = {0.333, 0.0, 0.316, 0.0, 0.384, 0.0, 0.0};
    const double alpha[7] = {0.0, -pi / 2, pi / 2, pi / 2, -pi / 2, pi / 2, pi / 2};
    std::mt19937 rng(3);
    for (int trial = 0; trial < 20; ++trial)
    {
        const auto q = randomConfiguration(*robot, rng);
        const auto poses = robot->forwardKinematics(q);
        Eigen::Matrix4d expected = Eigen::Matrix4d::Identity();
        for (int i = 0; i < 7; ++i)
        {
            expected = expected * modifiedDh(a[i], d[i], alpha[i], q[i]);
            const auto &pose = poses[robot->linkIndex("panda_link" + std::to_string(i + 1))];
            // The URDF's rpy of +-1.57079632679 is pi/2 to 1e-11.
            EXPECT_LT((pose.matrix() - expected).norm(), 1e-9) << "panda_link" << i + 1 << " trial " << trial;
        }
        expected = expected * modifiedDh(0.0, 0.107, 0.0, 0.0);
        EXPECT_LT((poses[robot->linkIndex("panda_link8")].matrix() - expected).norm(), 1e-9);
        expected = expected * modifiedDh(0.0, 0.0, 0.0, -pi / 4);
        EXPECT_LT((poses[robot->linkIndex("panda_hand")].matrix() - expected).norm(), 1e-9);
    }
}

TEST(ForwardKinematics, GeneralAxesMatchAngleAxis)
{
    // A chain over axes that are not +z (the fast path): -z, x, a skew axis, and prismatic ones, against Eigen's
    // AngleAxis and a plain translation.
    const Eigen::Vector3d axes[5] = {-Eigen::Vector3d::UnitZ(), Eigen::Vector3d::UnitX(),
                                     Eigen::Vector3d(1.0, -2.0, 0.5).normalized(), Eigen::Vector3d(0.0, 0.6, 0.8),
                                     Eigen::Vector3d(0.0, 0.0, -1.0)};
    const JointType types[5] = {JointType::Revolute, JointType::Continuous, JointType::Revolute,
                                JointType::Prismatic, JointType::Revolute};
    std::vector<Link> links(6);
    std::vector<Joint> joints(5);
    links[0].name = "base";
    for (int i = 0; i < 5; ++i)
    {
        Link &link = links[i + 1];
        link.name = "l" + std::to_string(i + 1);
        link.parent = i;
        link.joint = i;
        link.origin = Eigen::Translation3d(0.1 * i, 0.05, 0.2) * Eigen::AngleAxisd(0.3 * (i + 1), axes[(i + 2) % 5]);
        joints[i] = {"j" + std::to_string(i + 1), types[i], axes[i], -2.0, 2.0, i + 1};
    }
    const RobotModel robot("axes", links, joints);
    std::mt19937 rng(9);
    for (int trial = 0; trial < 20; ++trial)
    {
        const auto q = randomConfiguration(robot, rng);
        const auto poses = robot.forwardKinematics(q);
        Eigen::Isometry3d expected = Eigen::Isometry3d::Identity();
        EXPECT_TRUE(poses[0].isApprox(expected, 1e-15));
        for (int i = 0; i < 5; ++i)
        {
            expected = expected * links[i + 1].origin;
            if (types[i] == JointType::Prismatic)
                expected = expected * Eigen::Translation3d(q[i] * axes[i]);
            else
                expected = expected * Eigen::AngleAxisd(q[i], axes[i]);
            EXPECT_LT((poses[i + 1].matrix() - expected.matrix()).norm(), 1e-12) << "link " << i + 1;
        }
    }
}

TEST(ForwardKinematics, RejectsWrongNumberOfJointValues)
{
    const auto robot = planarTwoDof();
    EXPECT_THROW(robot->forwardKinematics(std::vector<double>(3, 0.0)), std::invalid_argument);
}

// ---------------------------------------------------------------------------------------------------------------
// Enclosing radii

TEST(EnclosingRadii, PlanarTwoDofKnownValues)
{
    const auto robot = planarTwoDof();
    std::vector<Eigen::Isometry3d> poses(robot->linkCount());
    double radii[2];
    // Stretched out: the far edge of link 2's last sphere is 0.2 + 0.2 + 0.05 from joint 1 and 0.25 from joint 2.
    const double stretched[2] = {0.0, 0.0};
    robot->forwardKinematics(stretched, poses.data());
    robot->enclosingRadii(poses.data(), radii);
    EXPECT_NEAR(radii[0], 0.45, 1e-12);
    EXPECT_NEAR(radii[1], 0.25, 1e-12);

    // Elbow at 90 degrees: link 2's last sphere centre is at (0.2, 0.2).
    const double bent[2] = {0.7, pi / 2};
    robot->forwardKinematics(bent, poses.data());
    robot->enclosingRadii(poses.data(), radii);
    EXPECT_NEAR(radii[0], std::sqrt(0.08) + 0.05, 1e-12);
    EXPECT_NEAR(radii[1], 0.25, 1e-12);

    // Folded back: link 2's spheres lie between the axes, link 1's last sphere (0.2 out) is the farthest.
    const double folded[2] = {0.0, pi};
    robot->forwardKinematics(folded, poses.data());
    robot->enclosingRadii(poses.data(), radii);
    EXPECT_NEAR(radii[0], 0.25, 1e-12);
}

TEST(EnclosingRadii, BoundSphereSurfaceMotionOfPlanarArms)
{
    std::mt19937 rng(4);
    for (const auto &robot : {planarTwoDof(), planarSevenDof()})
    {
        const auto points = surfacePoints(*robot);
        for (int trial = 0; trial < 20; ++trial)
            EXPECT_LE(worstRadiusExcess(*robot, randomConfiguration(*robot, rng), points), 1e-12) << robot->name();
    }
}

TEST(EnclosingRadii, BoundSphereSurfaceMotionOfPanda)
{
    const auto robot = panda();
    const auto points = surfacePoints(*robot);
    std::mt19937 rng(5);
    for (int trial = 0; trial < 20; ++trial)
        EXPECT_LE(worstRadiusExcess(*robot, randomConfiguration(*robot, rng), points), 1e-12);
}

TEST(EnclosingRadii, ExactForSphereRobots)
{
    std::mt19937 rng(6);
    for (const auto &robot : {planarTwoDof(), planarSevenDof(), panda()})
        for (int trial = 0; trial < 5; ++trial)
        {
            SCOPED_TRACE(robot->name() + " trial " + std::to_string(trial));
            expectExactSphereRadii(*robot, randomConfiguration(*robot, rng));
        }
}

TEST(EnclosingRadii, PandaUsesDistanceToTheAxisNotToTheJointOrigin)
{
    // Joint 1 of the Panda is vertical: the hand, high above the base on the axis at q = 0, is close to the axis
    // although far from the joint origin. Any point-distance formula would give about 0.6 m here.
    const auto robot = panda();
    const auto poses = robot->forwardKinematics(std::vector<double>(7, 0.0));
    std::vector<double> radii(7);
    robot->enclosingRadii(poses.data(), radii.data());
    EXPECT_LT(radii[0], 0.3);
    EXPECT_GT(radii[0], 0.088);
}

TEST(EnclosingRadii, BoxesCylindersAndPrismaticJointsOnASpatialChain)
{
    auto placed = [](const Eigen::Vector3d &xyz, double angle, const Eigen::Vector3d &axis)
    {
        Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
        pose.translate(xyz);
        pose.rotate(Eigen::AngleAxisd(angle, axis.normalized()));
        return pose;
    };
    std::vector<Link> links(6);
    links[0].name = "base";
    links[0].shapes = {Shape::box({0.3, 0.3, 0.1})};
    links[1].name = "upper";
    links[1].parent = 0;
    links[1].origin = placed({0.05, -0.02, 0.2}, 0.4, {1, 2, 3});
    links[1].joint = 0;
    links[1].shapes = {Shape::box({0.25, 0.06, 0.04}, placed({0.1, 0.03, 0.0}, 0.3, {0, 1, 1}))};
    links[2].name = "fore";
    links[2].parent = 1;
    links[2].origin = placed({0.25, 0.0, 0.05}, -0.7, {1, 0, 0});
    links[2].joint = 1;
    links[2].shapes = {Shape::cylinder(0.03, 0.3, placed({0.0, 0.1, 0.12}, 1.1, {1, -1, 0}))};
    links[3].name = "bracket";  // rigidly attached to "fore"
    links[3].parent = 2;
    links[3].origin = placed({0.0, 0.2, 0.0}, 0.5, {0, 0, 1});
    links[3].shapes = {Shape::box({0.05, 0.08, 0.12}, placed({0.02, 0.0, 0.01}, 0.2, {1, 1, 1})),
                       Shape::sphere(0.04, placed({0.0, 0.05, -0.03}, 0.0, {0, 0, 1}))};
    links[4].name = "slider";
    links[4].parent = 3;
    links[4].origin = placed({0.0, 0.0, 0.1}, 0.9, {0, 1, 0});
    links[4].joint = 2;
    links[4].shapes = {Shape::cylinder(0.02, 0.1, placed({0.0, 0.0, 0.05}, 0.0, {0, 0, 1}))};
    links[5].name = "wrist";
    links[5].parent = 4;
    links[5].origin = placed({0.03, 0.0, 0.1}, 0.0, {0, 0, 1});
    links[5].joint = 3;
    links[5].shapes = {Shape::box({0.1, 0.02, 0.05}, placed({0.06, 0.01, 0.0}, 0.6, {2, 1, 0}))};

    std::vector<Joint> joints(4);
    joints[0] = {"shoulder", JointType::Revolute, Eigen::Vector3d(0, 0, 1), -pi, pi, 1};
    joints[1] = {"elbow", JointType::Revolute, Eigen::Vector3d(1, 1, 0).normalized(), -pi, pi, 2};
    joints[2] = {"extend", JointType::Prismatic, Eigen::Vector3d(0, 0, 1), -0.1, 0.2, 4};
    joints[3] = {"twist", JointType::Continuous, Eigen::Vector3d(-1, 0.5, 2).normalized(), -pi, pi, 5};
    const RobotModel robot("spatial", links, joints);

    const auto points = surfacePoints(robot);
    std::mt19937 rng(8);
    for (int trial = 0; trial < 30; ++trial)
    {
        const auto q = randomConfiguration(robot, rng);
        EXPECT_LE(worstRadiusExcess(robot, q, points), 1e-12);

        const auto poses = robot.forwardKinematics(q);
        std::vector<double> radii(4), linkRadii(4 * 6);
        robot.enclosingRadii(poses.data(), radii.data(), linkRadii.data());
        EXPECT_EQ(radii[2], 1.0);
        // A box's farthest point from an axis is a corner: the radius of "upper" under joint 0 is exact.
        double farthestCorner = 0.0;
        for (const auto &point : points)
            if (point.link == 1)
                farthestCorner = std::max(farthestCorner, measuredAxisDistance(robot, q, 0, point));
        EXPECT_NEAR(linkRadii[0 * 6 + 1], farthestCorner, 1e-9);
        // The cylinder bound is the farther cap centre plus the radius.
        const Shape &cylinder = robot.links()[2].shapes[0];
        const Eigen::Vector3d cap = cylinder.pose.linear().col(2) * (0.5 * cylinder.size.y());
        const double capDistance =
            std::max(measuredAxisDistance(robot, q, 1, {2, cylinder.pose.translation() + cap}),
                     measuredAxisDistance(robot, q, 1, {2, cylinder.pose.translation() - cap}));
        EXPECT_NEAR(linkRadii[1 * 6 + 2], capDistance + cylinder.size.x(), 1e-9);
        // Per-link radii: zero where the joint does not move the link, and the joint radius is their maximum.
        for (std::size_t j = 0; j < 4; ++j)
        {
            double largest = 0.0;
            for (std::size_t k = 0; k < 6; ++k)
            {
                if (!robot.moves(j, k))
                {
                    EXPECT_EQ(linkRadii[j * 6 + k], 0.0);
                }
                largest = std::max(largest, linkRadii[j * 6 + k]);
            }
            EXPECT_DOUBLE_EQ(largest, radii[j]);
        }
    }
    // The prismatic joint translates its subtree by exactly its displacement.
    std::vector<double> q(4, 0.1), moved = q;
    moved[2] += 0.05;
    const auto before = robot.forwardKinematics(q), after = robot.forwardKinematics(moved);
    EXPECT_NEAR((after[5].translation() - before[5].translation()).norm(), 0.05, 1e-12);
    EXPECT_TRUE(after[3].isApprox(before[3], 1e-15));
}

// ---------------------------------------------------------------------------------------------------------------
// Model structure

TEST(RobotModel, MovesFollowsTheSubtree)
{
    const auto robot = panda();
    const int hand = robot->linkIndex("panda_hand"), link0 = robot->linkIndex("panda_link0");
    for (std::size_t j = 0; j < robot->dof(); ++j)
    {
        EXPECT_TRUE(robot->moves(j, hand));
        EXPECT_FALSE(robot->moves(j, link0));
        for (std::size_t i = 0; i < robot->dof(); ++i)
            EXPECT_EQ(robot->moves(j, robot->joints()[i].link), i >= j);
    }
}

TEST(RobotModel, PandaSelfCollisionPairsAreTheUndisabledNonAdjacentOnes)
{
    const auto robot = panda();
    std::set<std::pair<std::string, std::string>> disabled;
    const std::string srdf = readText(robotFile("panda/panda.srdf"));
    const std::regex pairPattern("link1=\"([^\"]+)\" link2=\"([^\"]+)\"");
    for (auto it = std::sregex_iterator(srdf.begin(), srdf.end(), pairPattern); it != std::sregex_iterator(); ++it)
    {
        disabled.insert({(*it)[1], (*it)[2]});
        disabled.insert({(*it)[2], (*it)[1]});
    }
    ASSERT_EQ(disabled.size(), 2u * 34u);

    std::set<std::pair<std::string, std::string>> pairs;
    for (const auto &[a, b] : robot->selfCollisionPairs())
    {
        const Link &first = robot->links()[a];
        const Link &second = robot->links()[b];
        EXPECT_FALSE(first.shapes.empty());
        EXPECT_FALSE(second.shapes.empty());
        EXPECT_NE(first.parent, b);
        EXPECT_NE(second.parent, a);
        EXPECT_EQ(disabled.count({first.name, second.name}), 0u) << first.name << " " << second.name;
        bool movesRelative = false;
        for (std::size_t j = 0; j < robot->dof(); ++j)
            movesRelative = movesRelative || robot->moves(j, a) != robot->moves(j, b);
        EXPECT_TRUE(movesRelative) << first.name << " " << second.name;
        pairs.insert(std::minmax(first.name, second.name));
    }
    // Worked out by hand from the SRDF: links 0 and 1 against 5, 6, 7 and the hand; link 2 against 5, 7 and the
    // hand; link 5 against 7 and the hand (hand = panda_hand and both fingers).
    std::set<std::pair<std::string, std::string>> expected;
    auto add = [&](const std::string &a, const std::string &b) { expected.insert(std::minmax(a, b)); };
    for (const std::string hand : {"panda_hand", "panda_leftfinger", "panda_rightfinger"})
    {
        for (const char *link : {"panda_link0", "panda_link1", "panda_link2", "panda_link5"})
            add(link, hand);
    }
    for (const char *link : {"panda_link0", "panda_link1"})
        for (const char *other : {"panda_link5", "panda_link6", "panda_link7"})
            add(link, other);
    add("panda_link2", "panda_link5");
    add("panda_link2", "panda_link7");
    add("panda_link5", "panda_link7");
    EXPECT_EQ(pairs, expected);
}

TEST(RobotModel, RigidBodiesAndAdjacentBodiesAreNotSelfChecked)
{
    // Without the SRDF nothing is disabled, so only the structure removes pairs.
    const auto robot = loadRobot(robotFile("panda/panda_spherized.urdf"));
    std::set<std::pair<std::string, std::string>> pairs;
    for (const auto &[a, b] : robot->selfCollisionPairs())
        pairs.insert(std::minmax(robot->links()[a].name, robot->links()[b].name));
    auto has = [&](const std::string &a, const std::string &b) { return pairs.count(std::minmax(a, b)) > 0; };
    EXPECT_FALSE(has("panda_link0", "panda_link1"));        // parent and child
    EXPECT_FALSE(has("panda_link7", "panda_hand"));         // one rigid body through fixed joints
    EXPECT_FALSE(has("panda_hand", "panda_leftfinger"));    // fingers are fixed in this URDF
    EXPECT_FALSE(has("panda_link6", "panda_hand"));         // joined by joint 7 alone
    EXPECT_TRUE(has("panda_link0", "panda_link2"));
    EXPECT_TRUE(has("panda_link5", "panda_hand"));
    EXPECT_TRUE(has("panda_link5", "panda_link7"));
    // 11 links with spheres on 8 bodies in a row (link 7, hand and fingers are one): 55 pairs, minus 6 inside
    // that body, minus 7 links joined by one joint, minus link 6 against the hand and the fingers.
    EXPECT_EQ(pairs.size(), 55u - 6u - 7u - 3u);
}

TEST(RobotModel, ConstructorRejectsInconsistentInput)
{
    std::vector<Link> links(2);
    links[0].name = "base";
    links[1].name = "arm";
    links[1].parent = 0;
    links[1].joint = 0;
    std::vector<Joint> joints(1);
    joints[0] = {"j", JointType::Revolute, Eigen::Vector3d::UnitZ(), -1.0, 1.0, 1};
    EXPECT_NO_THROW(RobotModel("ok", links, joints));

    auto badAxis = joints;
    badAxis[0].axis = Eigen::Vector3d(0, 0, 2);
    EXPECT_THROW(RobotModel("axis", links, badAxis), std::invalid_argument);

    auto childFirst = links;
    std::swap(childFirst[0], childFirst[1]);
    childFirst[0].parent = 1;
    childFirst[1].parent = -1;
    EXPECT_THROW(RobotModel("order", childFirst, joints), std::invalid_argument);

    auto wrongLink = joints;
    wrongLink[0].link = 0;
    EXPECT_THROW(RobotModel("link", links, wrongLink), std::invalid_argument);

    EXPECT_THROW(RobotModel("pairs", links, joints, {{0, 5}}), std::invalid_argument);
}

// ---------------------------------------------------------------------------------------------------------------
// Loading

TEST(Loader, EveryUrdfUnderSharedLoads)
{
    BURSTAR_NEEDS_SHARED_DIR();
    int loaded = 0;
    for (const auto &entry : std::filesystem::recursive_directory_iterator(sharedDir))
    {
        if (entry.path().extension() != ".urdf")
            continue;
        SCOPED_TRACE(entry.path().string());
        std::shared_ptr<const RobotModel> robot;
        ASSERT_NO_THROW(robot = loadRobot(entry.path().string()));
        EXPECT_GE(robot->dof(), 1u);
        ++loaded;
    }
    EXPECT_GE(loaded, 3);

    EXPECT_EQ(loadRobot(sharedDir + "/datasets/paper_planar/planar_2dof/planar_2dof.urdf")->dof(), 2u);
    EXPECT_EQ(loadRobot(sharedDir + "/datasets/paper_planar/planar_7dof/planar_7dof.urdf")->dof(), 7u);
    EXPECT_EQ(loadRobot(sharedDir + "/robots/panda/panda_spherized.urdf", sharedDir + "/robots/panda/panda.srdf")
                  ->dof(),
              7u);
}

TEST(Loader, ConfigCopiesAreUnchanged)
{
    BURSTAR_NEEDS_SHARED_DIR();
    const std::pair<const char *, const char *> copies[] = {
        {"planar_2dof/planar_2dof.urdf", "datasets/paper_planar/planar_2dof/planar_2dof.urdf"},
        {"planar_7dof/planar_7dof.urdf", "datasets/paper_planar/planar_7dof/planar_7dof.urdf"},
        {"panda/panda_spherized.urdf", "robots/panda/panda_spherized.urdf"},
        {"panda/panda.srdf", "robots/panda/panda.srdf"},
        {"panda/joint_limits_datasheet.yaml", "robots/panda/joint_limits_datasheet.yaml"}};
    for (const auto &[copy, original] : copies)
    {
        const std::string originalText = readText(sharedDir + "/" + original);
        EXPECT_FALSE(originalText.empty()) << original;
        EXPECT_EQ(readText(robotFile(copy)), originalText) << copy;
    }
}

TEST(Loader, WithoutSrdfTheLongestMovablePathIsTheChain)
{
    // Panda without SRDF: the finger joints are fixed, so the arm is the longest path.
    const auto robot = loadRobot(robotFile("panda/panda_spherized.urdf"));
    ASSERT_EQ(robot->dof(), 7u);
    for (int i = 0; i < 7; ++i)
        EXPECT_EQ(robot->joints()[i].name, "panda_joint" + std::to_string(i + 1));

    // A tree: a short branch (one joint) and a long one (two joints with a fixed one between). Names make the
    // short branch come first in any name order.
    const std::string urdf = urdfDocument(
        sphereLink("base") + sphereLink("a1") + sphereLink("b1") + sphereLink("b2") + sphereLink("b3") +
        joint("a_joint", "revolute", "base", "a1") + joint("b_joint1", "revolute", "base", "b1") +
        joint("b_fixed", "fixed", "b1", "b2", "") +
        joint("b_joint2", "continuous", "b2", "b3", "<axis xyz=\"0 1 0\"/>"));
    const auto tree = parseRobot(urdf, "", "tree.urdf");
    ASSERT_EQ(tree->dof(), 2u);
    EXPECT_EQ(tree->joints()[0].name, "b_joint1");
    EXPECT_EQ(tree->joints()[1].name, "b_joint2");
    EXPECT_EQ(tree->joints()[1].type, JointType::Continuous);
    EXPECT_TRUE(tree->joints()[1].wraps());
    EXPECT_DOUBLE_EQ(tree->joints()[1].lower, -pi);
    EXPECT_DOUBLE_EQ(tree->joints()[1].upper, pi);
    EXPECT_EQ(tree->linkCount(), 5u);
    EXPECT_EQ(tree->links()[tree->linkIndex("a1")].joint, -1);
    // Deterministic: a second load picks the same chain.
    EXPECT_EQ(parseRobot(urdf, "", "tree.urdf")->joints()[0].name, "b_joint1");
}

TEST(Loader, SrdfGroupOfJointsOrLinksPicksTheChainInTreeOrder)
{
    const std::string urdf = urdfDocument(
        sphereLink("base") + sphereLink("l1") + sphereLink("l2") + sphereLink("l3") +
        joint("j1", "revolute", "base", "l1") + joint("j2", "prismatic", "l1", "l2") +
        joint("j3", "revolute", "l2", "l3"));
    const auto byJoints = parseRobot(urdf, srdfDocument("<group name=\"arm\"><joint name=\"j3\"/><joint name=\"j2\"/>"
                                                        "</group><group name=\"other\"><joint name=\"j1\"/></group>"));
    ASSERT_EQ(byJoints->dof(), 2u);
    EXPECT_EQ(byJoints->joints()[0].name, "j2");
    EXPECT_EQ(byJoints->joints()[0].type, JointType::Prismatic);
    EXPECT_EQ(byJoints->joints()[1].name, "j3");

    const auto byLinks =
        parseRobot(urdf, srdfDocument("<group name=\"arm\"><link name=\"l1\"/><link name=\"l3\"/></group>"));
    ASSERT_EQ(byLinks->dof(), 2u);
    EXPECT_EQ(byLinks->joints()[0].name, "j1");
    EXPECT_EQ(byLinks->joints()[1].name, "j3");

    const auto byChain = parseRobot(
        urdf, srdfDocument("<group name=\"arm\"><chain base_link=\"l1\" tip_link=\"l3\"/></group>"
                           "<disable_collisions link1=\"base\" link2=\"l3\" reason=\"Never\"/>"));
    ASSERT_EQ(byChain->dof(), 2u);
    EXPECT_EQ(byChain->joints()[0].name, "j2");
    for (const auto &[a, b] : byChain->selfCollisionPairs())
        EXPECT_FALSE(std::minmax(a, b) == std::minmax(byChain->linkIndex("base"), byChain->linkIndex("l3")));
    // j1 is off the chain, so base and l1 are one body; l2 hangs from it by j2, base-l3 is disabled: only l1-l3
    // is left.
    ASSERT_EQ(byChain->selfCollisionPairs().size(), 1u);
    EXPECT_EQ(byChain->selfCollisionPairs()[0],
              std::make_pair(byChain->linkIndex("l1"), byChain->linkIndex("l3")));
}

TEST(Loader, JointsOffTheChainAreFrozenIntoTheirLimits)
{
    const std::string urdf = urdfDocument(
        sphereLink("base") + sphereLink("l1") + sphereLink("side") + sphereLink("slide") +
        joint("j1", "revolute", "base", "l1") +
        joint("side_joint", "revolute", "base", "side",
              "<axis xyz=\"0 0 1\"/><limit lower=\"0.2\" upper=\"0.5\" effort=\"1\" velocity=\"1\"/>", "0 0.3 0") +
        joint("slide_joint", "prismatic", "side", "slide",
              "<axis xyz=\"1 0 0\"/><limit lower=\"-0.3\" upper=\"-0.1\" effort=\"1\" velocity=\"1\"/>", "0 0 0"));
    const auto robot = parseRobot(urdf, srdfDocument("<group name=\"arm\"><joint name=\"j1\"/></group>"));
    ASSERT_EQ(robot->dof(), 1u);
    const int side = robot->linkIndex("side"), slide = robot->linkIndex("slide");
    EXPECT_EQ(robot->links()[side].joint, -1);
    EXPECT_EQ(robot->links()[slide].joint, -1);
    const auto poses = robot->forwardKinematics(std::vector<double>{0.4});
    EXPECT_LT((poses[side].linear() - rotationZ(0.2)).norm(), 1e-12);
    EXPECT_LT((poses[side].translation() - Eigen::Vector3d(0.0, 0.3, 0.0)).norm(), 1e-12);
    EXPECT_LT((poses[slide].translation() - (Eigen::Vector3d(0.0, 0.3, 0.0) - 0.1 * planarDirection(0.2))).norm(),
              1e-12);
    // Frozen links do not move with j1: they belong to the base's rigid body, to which l1 is joined by j1 alone,
    // so nothing is left to self-check.
    EXPECT_FALSE(robot->moves(0, side));
    EXPECT_FALSE(robot->moves(0, slide));
    EXPECT_TRUE(robot->selfCollisionPairs().empty());
}

TEST(Loader, AxesAreNormalised)
{
    const auto robot = parseRobot(
        twoJointArm("<axis xyz=\"0 0 2\"/><limit lower=\"-1\" upper=\"1\" effort=\"1\" velocity=\"1\"/>"), "");
    EXPECT_LT((robot->joints()[1].axis - Eigen::Vector3d::UnitZ()).norm(), 1e-15);
}

TEST(LoaderErrors, MissingFiles)
{
    expectInputError([] { loadRobot("/nonexistent/robot.urdf"); }, "/nonexistent/robot.urdf", "",
                     "cannot read file");
    const std::string urdf = robotFile("panda/panda_spherized.urdf");
    expectInputError([&] { loadRobot(urdf, "/nonexistent/robot.srdf"); }, "/nonexistent/robot.srdf", "",
                     "cannot read file");
    expectInputError([] { loadRobot(sourceDir); }, sourceDir, "", "cannot read file");
}

TEST(LoaderErrors, MalformedXml)
{
    expectInputError([] { parseRobot("<robot name=\"x\"><link name=\"a\">", "", "broken.urdf"); }, "broken.urdf", "",
                     "not a valid URDF document");
    expectInputError([] { parseRobot("", "", "empty.urdf"); }, "empty.urdf", "", "not a valid URDF document");
    expectInputError([] { parseRobot(twoJointArm(), "<robot><group", "arm.urdf", "broken.srdf"); }, "broken.srdf", "",
                     "not a valid SRDF document");
}

TEST(LoaderErrors, MeshCollision)
{
    const std::string urdf = urdfDocument(
        sphereLink("base") +
        "<link name=\"arm\"><collision><geometry><mesh filename=\"arm.stl\"/></geometry></collision></link>" +
        joint("j1", "revolute", "base", "arm"));
    expectInputError([&] { parseRobot(urdf, "", "mesh.urdf"); }, "mesh.urdf", "link 'arm' collision",
                     "mesh geometry is not supported (use spheres, boxes or cylinders)");
}

TEST(LoaderErrors, BadGeometrySizes)
{
    const std::string negative = urdfDocument(sphereLink("base") + sphereLink("arm", -0.1) +
                                              joint("j1", "revolute", "base", "arm"));
    expectInputError([&] { parseRobot(negative, "", "negative.urdf"); }, "negative.urdf",
                     "link 'arm' collision sphere radius", "positive");
    const std::string flatBox = urdfDocument(
        sphereLink("base") +
        "<link name=\"arm\"><collision><geometry><box size=\"0.1 0 0.1\"/></geometry></collision></link>" +
        joint("j1", "revolute", "base", "arm"));
    expectInputError([&] { parseRobot(flatBox, "", "box.urdf"); }, "box.urdf", "link 'arm' collision box size",
                     "positive");
    const std::string nanOrigin = urdfDocument(sphereLink("base") + sphereLink("arm", 0.1, "0 nan 0") +
                                               joint("j1", "revolute", "base", "arm"));
    // urdfdom drops a collision element it cannot read (with a console message) and carries on; the loader
    // must not let a robot lose geometry that way.
    expectInputError([&] { parseRobot(nanOrigin, "", "nan.urdf"); }, "nan.urdf", "link 'arm' collision",
                     "could not read");
    const std::string capsule = urdfDocument(
        sphereLink("base") +
        "<link name=\"arm\"><collision><geometry><capsule radius=\"0.1\" length=\"0.2\"/></geometry></collision>"
        "</link>" +
        joint("j1", "revolute", "base", "arm"));
    expectInputError([&] { parseRobot(capsule, "", "capsule.urdf"); }, "capsule.urdf", "link 'arm' collision",
                     "sphere, box or cylinder");
}

TEST(LoaderErrors, ZeroAxis)
{
    const std::string urdf =
        twoJointArm("<axis xyz=\"0 0 0\"/><limit lower=\"-1\" upper=\"1\" effort=\"1\" velocity=\"1\"/>");
    expectInputError([&] { parseRobot(urdf, "", "axis.urdf"); }, "axis.urdf", "joint 'j2' axis", "non-zero");
}

TEST(LoaderErrors, LowerAboveUpper)
{
    const std::string urdf =
        twoJointArm("<axis xyz=\"0 0 1\"/><limit lower=\"1\" upper=\"-1\" effort=\"1\" velocity=\"1\"/>");
    expectInputError([&] { parseRobot(urdf, "", "limits.urdf"); }, "limits.urdf", "joint 'j2' limit",
                     "lower < upper");
}

TEST(LoaderErrors, FloatingJoint)
{
    const std::string urdf = urdfDocument(sphereLink("world") + sphereLink("base") + sphereLink("arm") +
                                          joint("free", "floating", "world", "base", "") +
                                          joint("j1", "revolute", "base", "arm"));
    expectInputError([&] { parseRobot(urdf, "", "floating.urdf"); }, "floating.urdf", "joint 'free'",
                     "floating joints are not supported");
}

TEST(LoaderErrors, UnknownSrdfNames)
{
    const std::string urdf = twoJointArm();
    expectInputError([&] { parseRobot(urdf, srdfDocument("<group name=\"arm\"><joint name=\"j9\"/></group>"),
                                      "arm.urdf", "arm.srdf"); },
                     "arm.srdf", "group 'arm' joint 'j9'", "a joint of arm.urdf");
    expectInputError([&] { parseRobot(urdf, srdfDocument("<group name=\"arm\"><link name=\"l9\"/></group>"),
                                      "arm.urdf", "arm.srdf"); },
                     "arm.srdf", "group 'arm' link 'l9'", "a link of arm.urdf");
    expectInputError([&] { parseRobot(urdf, srdfDocument("<group name=\"arm\"><chain base_link=\"l2\" "
                                                         "tip_link=\"l1\"/></group>"),
                                      "arm.urdf", "arm.srdf"); },
                     "arm.srdf", "group 'arm' chain tip_link 'l1'", "below base_link 'l2'");
    expectInputError([&] { parseRobot(urdf, srdfDocument("<disable_collisions link1=\"l1\" link2=\"ghost\"/>"),
                                      "arm.urdf", "arm.srdf"); },
                     "arm.srdf", "disable_collisions link2 'ghost'", "a link of arm.urdf");
    expectInputError([&] { parseRobot(urdf, srdfDocument("<group name=\"root\"><link name=\"base\"/></group>"),
                                      "arm.urdf", "arm.srdf"); },
                     "arm.srdf", "group 'root'", "at least one revolute, continuous or prismatic joint");
}
