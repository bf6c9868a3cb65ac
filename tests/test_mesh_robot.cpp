// Meshes in robots and scenes: URDF <mesh> elements (every way of naming the file, scale, errors naming the URDF,
// link and mesh), enclosing radii that bound every vertex, MoveIt scene meshes with their poses and errors, and the
// collision checker taking both (the distances themselves: test_mesh_collision.cpp).
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <random>
#include <string>
#include <vector>

#include <ompl/base/SpaceInformation.h>
#include <gtest/gtest.h>

#include "burstar/collision/clearance_checker.h"
#include "burstar/error.h"
#include "burstar/problem/planning_problem.h"
#include "burstar/robot/robot_model.h"
#include "burstar/robot/urdf_loader.h"
#include "burstar/scene/scene.h"
#include "expect_input_error.h"
#include "mesh_files.h"
#include "temporary_directory.h"

using namespace burstar;
using namespace burstar_test;

namespace
{
    const std::string kConfigs = std::string(BURSTAR_SOURCE_DIR) + "/configs/";

    std::string meshLink(const std::string &name, const std::string &filename, const std::string &extra = "",
                         const std::string &origin = "<origin xyz=\"0 0 0\" rpy=\"0 0 0\"/>")
    {
        return "<link name=\"" + name + "\"><collision>" + origin + "<geometry><mesh filename=\"" + filename + "\"" +
               extra + "/></geometry></collision></link>\n";
    }

    std::string revolute(const std::string &name, const std::string &parent, const std::string &child,
                         const std::string &xyz, const std::string &axis)
    {
        return "<joint name=\"" + name + "\" type=\"revolute\"><parent link=\"" + parent + "\"/><child link=\"" +
               child + "\"/><origin xyz=\"" + xyz + "\" rpy=\"0.3 0 0.2\"/><axis xyz=\"" + axis +
               "\"/><limit lower=\"-2\" upper=\"2\" effort=\"1\" velocity=\"1\"/></joint>\n";
    }

    std::string robotDocument(const std::string &body)
    {
        return "<?xml version=\"1.0\"?>\n<robot name=\"mesh_arm\">\n" + body + "</robot>\n";
    }

    /// Every vertex of every mesh shape in world coordinates.
    std::vector<std::pair<int, Eigen::Vector3d>> worldVertices(const RobotModel &robot,
                                                               const std::vector<Eigen::Isometry3d> &poses)
    {
        std::vector<std::pair<int, Eigen::Vector3d>> points;
        for (std::size_t k = 0; k < robot.linkCount(); ++k)
            for (const Shape &shape : robot.links()[k].shapes)
                if (shape.type == ShapeType::Mesh)
                    for (const Eigen::Vector3d &v : shape.mesh->vertices())
                        points.emplace_back(static_cast<int>(k), poses[k] * shape.pose * v);
        return points;
    }

    class MeshRobot : public TemporaryDirectoryTest
    {
    protected:
        void SetUp() override
        {
            TemporaryDirectoryTest::SetUp();
            std::filesystem::create_directories(path("robot/meshes"));
            std::filesystem::create_directories(path("plain/plain_pkg/meshes"));
            std::filesystem::create_directories(path("ws/src/group/arm_folder/meshes"));
            std::ofstream(path("ws/src/group/arm_folder/package.xml"))
                << "<?xml version=\"1.0\"?>\n<package format=\"2\">\n  <name>arm_description</name>\n</package>\n";
            writeBinaryStl(path("robot/meshes/base.stl"), boxMesh({0.3, 0.3, 0.1}));
            writeAsciiStl(path("robot/meshes/upper.stl"), cylinderMesh(0.05, 0.4, 32));
            writeObj(path("ws/src/group/arm_folder/meshes/fore.obj"), notchedBlockMesh());
            writeCollada(path("plain/plain_pkg/meshes/hand.dae"), boxMesh({40.0, 20.0, 10.0}), 0.001, "Z_UP");
            unsetenv("ROS_PACKAGE_PATH");
        }
        void TearDown() override
        {
            unsetenv("ROS_PACKAGE_PATH");
            TemporaryDirectoryTest::TearDown();
        }

        std::string path(const std::string &relative) const { return (dir_ / relative).string(); }

        /// Four links, each mesh named another way: relative to the URDF, absolute, package:// found by crawling
        /// for package.xml, and package:// as a folder of the search path; the base also as file://.
        std::string armUrdf() const
        {
            return robotDocument(
                "<link name=\"base\"><collision><geometry><mesh filename=\"meshes/base.stl\"/></geometry>"
                "</collision><collision><origin xyz=\"0 0 -0.1\"/><geometry><mesh filename=\"file://" +
                path("robot/meshes/base.stl") + "\"/></geometry></collision></link>" +
                meshLink("upper", path("robot/meshes/upper.stl"), " scale=\"1 1 2\"",
                         "<origin xyz=\"0 0 0.2\" rpy=\"0 0 0\"/>") +
                meshLink("fore", "package://arm_description/meshes/fore.obj", " scale=\"0.1 0.1 0.1\"",
                         "<origin xyz=\"0.05 -0.05 0.1\" rpy=\"0.1 0.2 0.3\"/>") +
                meshLink("hand", "package://plain_pkg/meshes/hand.dae") +
                revolute("j1", "base", "upper", "0 0 0.05", "0 0 1") +
                revolute("j2", "upper", "fore", "0 0 0.4", "0 1 0") +
                revolute("j3", "fore", "hand", "0.3 0 0.05", "0.6 0 0.8"));
        }

        std::shared_ptr<const RobotModel> loadArm(RobotLoadOptions options = {})
        {
            if (options.packagePath.empty())
                options.packagePath = {path("plain"), path("ws")};
            const std::string file = path("robot/arm.urdf");
            std::ofstream(file) << armUrdf();
            return loadRobot(file, "", options);
        }
    };
}  // namespace

TEST_F(MeshRobot, MeshesLoadFromEveryKindOfName)
{
    const auto robot = loadArm();
    ASSERT_EQ(robot->linkCount(), 4u);
    for (const Link &link : robot->links())
    {
        ASSERT_EQ(link.shapes.size(), link.name == "base" ? 2u : 1u) << link.name;
        EXPECT_EQ(link.shapes[0].type, ShapeType::Mesh) << link.name;
        ASSERT_NE(link.shapes[0].mesh, nullptr);
    }
    const auto &links = robot->links();
    EXPECT_EQ(links[0].shapes[0].mesh, links[0].shapes[1].mesh) << "one file, one mesh, however it is named";
    EXPECT_NEAR(links[0].shapes[1].pose.translation().z(), -0.1, 1e-12);
    EXPECT_LT((links[0].shapes[0].mesh->bounds().max() - Eigen::Vector3d(0.15, 0.15, 0.05)).norm(), 1e-6);
    // scale 1 1 2 doubles the cylinder's length; the origin moves it.
    EXPECT_NEAR(links[1].shapes[0].mesh->bounds().sizes().z(), 0.8, 1e-6);
    EXPECT_NEAR(links[1].shapes[0].pose.translation().z(), 0.2, 1e-12);
    // The notched block at a tenth of its size, closed.
    EXPECT_LT((links[2].shapes[0].mesh->bounds().sizes() - Eigen::Vector3d(0.3, 0.1, 0.1)).norm(), 1e-6);
    EXPECT_TRUE(links[2].shapes[0].mesh->closed());
    // The COLLADA hand in millimetres.
    EXPECT_LT((links[3].shapes[0].mesh->bounds().sizes() - Eigen::Vector3d(0.04, 0.02, 0.01)).norm(), 1e-6);
    EXPECT_EQ(robot->selfCollisionPairs().size(), 3u) << "mesh links are checked against each other";
}

TEST_F(MeshRobot, RosPackagePathFindsPackagesToo)
{
    setenv("ROS_PACKAGE_PATH", (path("nowhere") + ":" + path("ws") + "::" + path("plain")).c_str(), 1);
    RobotLoadOptions options;
    options.packagePath = {path("empty_dir")};
    EXPECT_EQ(loadArm(options)->linkCount(), 4u);
    options.useRosPackagePath = false;
    expectInputError([&] { loadArm(options); },
                     {"arm.urdf", "link 'fore' collision mesh 'package://arm_description/",
                      "package 'arm_description' was not found", "empty_dir", "--package-path"});
}

TEST_F(MeshRobot, AFileAndScaleIsReadOnceAndShared)
{
    const std::string urdf = robotDocument(
        "<link name=\"a\"><collision><geometry><mesh filename=\"meshes/base.stl\"/></geometry></collision>"
        "<collision><origin xyz=\"1 0 0\"/><geometry><mesh filename=\"meshes/base.stl\"/></geometry></collision>"
        "<collision><geometry><mesh filename=\"meshes/base.stl\" scale=\"2 2 2\"/></geometry></collision></link>" +
        meshLink("b", "meshes/base.stl") + revolute("j", "a", "b", "1 0 0", "0 0 1"));
    RobotLoadOptions options;
    options.baseDirectory = path("robot");
    const auto robot = parseRobot(urdf, "", "shared.urdf", "", options);
    const auto &a = robot->links()[0].shapes;
    ASSERT_EQ(a.size(), 3u);
    EXPECT_EQ(a[0].mesh, a[1].mesh);
    EXPECT_NE(a[0].mesh, a[2].mesh);
    EXPECT_EQ(a[0].mesh, robot->links()[1].shapes[0].mesh);
    EXPECT_NEAR(a[2].mesh->boundingSphere().radius, 2.0 * a[0].mesh->boundingSphere().radius, 1e-6);
}

TEST_F(MeshRobot, VisualMeshesAreNotRead)
{
    const std::string urdf = robotDocument(
        "<link name=\"a\"><visual><geometry><mesh filename=\"missing.dae\"/></geometry></visual>"
        "<collision><geometry><sphere radius=\"0.1\"/></geometry></collision></link>"
        "<link name=\"b\"><visual><geometry><mesh filename=\"package://nobody/x.stl\"/></geometry></visual></link>" +
        revolute("j", "a", "b", "1 0 0", "0 0 1"));
    EXPECT_EQ(parseRobot(urdf, "", "visual.urdf")->linkCount(), 2u);
}

TEST_F(MeshRobot, BadMeshesNameTheUrdfTheLinkAndTheMesh)
{
    std::ofstream(path("robot/meshes/empty.stl")).flush();
    std::ofstream(path("robot/meshes/nan.obj")) << "v 0 0 0\nv 0 nan 0\nv 0 0 1\nf 1 2 3\n";
    std::ofstream(path("robot/meshes/range.obj")) << "v 0 0 0\nv 1 0 0\nv 0 0 1\nf 1 2 4\n";
    RobotLoadOptions options;
    options.baseDirectory = path("robot");
    const auto withMesh = [&](const std::string &mesh, const std::string &extra = "") {
        return [&options, mesh, extra] {
            parseRobot(robotDocument("<link name=\"base\"/>" + meshLink("arm", mesh, extra) +
                                     revolute("j", "base", "arm", "0 0 0", "0 0 1")),
                       "", "bad.urdf", "", options);
        };
    };
    const std::string field = "link 'arm' collision mesh '";
    expectInputError(withMesh("meshes/missing.stl"),
                     {"bad.urdf", field + "meshes/missing.stl'", path("robot/meshes/missing.stl"), "cannot read file"});
    expectInputError(withMesh("meshes/empty.stl"), {"bad.urdf", field + "meshes/empty.stl'", "assimp"});
    expectInputError(withMesh("meshes/nan.obj"), {"bad.urdf", field, "nan.obj", "vertex 1", "finite"});
    expectInputError(withMesh("meshes/range.obj"), {"bad.urdf", field, "range.obj", "index out of range"});
    expectInputError(withMesh("package://ghost/m.stl"), {"bad.urdf", field, "package 'ghost' was not found"});
    expectInputError(withMesh("package://ghost"), {"bad.urdf", field, "package://NAME/PATH"});
    expectInputError(withMesh("http://example.com/m.stl"), {"bad.urdf", field, "'http://'"});
    expectInputError(withMesh("meshes/base.stl", " scale=\"1 0 1\""),
                     {"bad.urdf", field + "meshes/base.stl' scale", "non-zero"});
    expectInputError(withMesh("meshes/base.stl", " scale=\"1 2\""), {"bad.urdf", "link 'arm' collision", "urdfdom"});
    expectInputError(withMesh(""), {"bad.urdf", "link 'arm' collision"});
}

TEST_F(MeshRobot, EnclosingRadiiBoundEveryVertexAndReachOne)
{
    const auto robot = loadArm();
    std::mt19937 rng(11);
    std::vector<double> jointRadii(robot->dof()), linkRadii(robot->dof() * robot->linkCount());
    for (int trial = 0; trial < 50; ++trial)
    {
        std::vector<double> q;
        for (const Joint &joint : robot->joints())
            q.push_back(std::uniform_real_distribution<double>(joint.lower, joint.upper)(rng));
        const auto poses = robot->forwardKinematics(q);
        robot->enclosingRadii(poses.data(), jointRadii.data(), linkRadii.data());
        for (std::size_t j = 0; j < robot->dof(); ++j)
        {
            const Joint &joint = robot->joints()[j];
            const Eigen::Vector3d a = poses[joint.link].translation();
            const Eigen::Vector3d u = poses[joint.link].linear() * joint.axis;
            double farthest = 0.0;
            std::vector<double> perLink(robot->linkCount(), 0.0);
            for (const auto &[link, point] : worldVertices(*robot, poses))
                if (robot->moves(j, link))
                {
                    const double d = (point - a).cross(u).norm();
                    farthest = std::max(farthest, d);
                    perLink[link] = std::max(perLink[link], d);
                }
            // Exact: the largest vertex distance (the distance to a line is convex, so no surface point is farther).
            EXPECT_NEAR(jointRadii[j], farthest, 1e-9) << "joint " << j;
            EXPECT_GE(jointRadii[j], farthest - 1e-12);
            for (std::size_t k = 0; k < robot->linkCount(); ++k)
                EXPECT_NEAR(linkRadii[j * robot->linkCount() + k], perLink[k], 1e-9);
        }
    }
}

TEST(SceneMeshes, BothLayoutsAndThePosesApply)
{
    const std::string yaml = R"(
world:
  collision_objects:
    - id: wedge
      pose: {position: [1, 0, 0], orientation: [0, 0, 0.7071067811865476, 0.7071067811865476]}
      meshes:
        - vertices: [{x: 0, y: 0, z: 0}, {x: 1, y: 0, z: 0}, {x: 0, y: 1, z: 0}, {x: 0, y: 0, z: 1}]
          triangles: [{vertex_indices: [0, 2, 1]}, {vertex_indices: [0, 1, 3]}, {vertex_indices: [0, 3, 2]},
                      {vertex_indices: [1, 2, 3]}]
        - vertices: [[0, 0, 0], [2, 0, 0], [0, 2, 0]]
          triangles: [[0, 1, 2]]
      mesh_poses:
        - {position: [0, 0, 1], orientation: [0, 0, 0, 1]}
        - position: {x: 0, y: 0, z: 5}
          orientation: {x: 0, y: 0, z: 0, w: 1}
      primitives: [{type: sphere, dimensions: [0.1]}]
      primitive_poses: [{position: [0, 0, 0], orientation: [0, 0, 0, 1]}]
)";
    const Scene scene = parseScene(yaml, "meshes.yaml");
    ASSERT_EQ(scene.obstacles.size(), 3u);
    EXPECT_EQ(scene.obstacles[0].shape.type, ShapeType::Sphere);
    const Shape &tetrahedron = scene.obstacles[1].shape;
    ASSERT_EQ(tetrahedron.type, ShapeType::Mesh);
    EXPECT_TRUE(tetrahedron.mesh->closed());
    EXPECT_FALSE(scene.obstacles[2].shape.mesh->closed());
    // The object's pose turns 90 degrees about z and moves by x = 1; the mesh pose lifts by 1 in the object frame.
    const Eigen::Vector3d corner = tetrahedron.pose * Eigen::Vector3d(1.0, 0.0, 0.0);
    EXPECT_LT((corner - Eigen::Vector3d(1.0, 1.0, 1.0)).norm(), 1e-12);
    EXPECT_LT((scene.obstacles[2].shape.pose.translation() - Eigen::Vector3d(1.0, 0.0, 5.0)).norm(), 1e-12);
    EXPECT_EQ(scene.obstacles[1].id, "wedge");
}

TEST(SceneMeshes, AddReplacesAndAppendExtendsMeshesToo)
{
    const std::string mesh = "{vertices: [[0, 0, 0], [1, 0, 0], [0, 1, 0]], triangles: [[0, 1, 2]]}";
    const std::string pose = "{position: [0, 0, 0], orientation: [0, 0, 0, 1]}";
    const std::string object = "meshes: [" + mesh + "]\n      mesh_poses: [" + pose + "]\n";
    const std::string yaml = "world:\n  collision_objects:\n    - id: a\n      " + object +
                             "    - id: a\n      operation: APPEND\n      " + object + "    - id: b\n      " +
                             object + "    - id: b\n      operation: ADD\n      " + object;
    const Scene scene = parseScene(yaml);
    ASSERT_EQ(scene.obstacles.size(), 3u);
    EXPECT_EQ(scene.obstacles[0].id, "a");
    EXPECT_EQ(scene.obstacles[1].id, "a");
    EXPECT_EQ(scene.obstacles[2].id, "b");
}

TEST(SceneMeshes, BadMeshesNameTheFileAndTheDottedField)
{
    const auto sceneWith = [](const std::string &mesh, const std::string &poses = "[{position: [0, 0, 0]}]") {
        return [mesh, poses] {
            parseScene("world:\n  collision_objects:\n    - id: m\n      meshes: [" + mesh + "]\n      mesh_poses: " +
                           poses + "\n",
                       "bad.yaml");
        };
    };
    const std::string vertices = "vertices: [[0, 0, 0], [1, 0, 0], [0, 1, 0]]";
    const std::string prefix = "world.collision_objects[0].meshes[0].";
    expectInputError(sceneWith("{" + vertices + ", triangles: [[0, 1, 2], {vertex_indices: [0, 1, 3]}]}"),
                     {"bad.yaml", prefix + "triangles[1].vertex_indices[2]", "from 0 to 2", "got 3"});
    expectInputError(sceneWith("{" + vertices + ", triangles: [[0, 1, -1]]}"),
                     {"bad.yaml", prefix + "triangles[0][2]", "got -1"});
    expectInputError(sceneWith("{" + vertices + ", triangles: [[0, 1]]}"),
                     {"bad.yaml", prefix + "triangles[0]", "three vertex indices"});
    expectInputError(sceneWith("{" + vertices + ", triangles: [[0, 1, 1.5]]}"),
                     {"bad.yaml", prefix + "triangles[0][2]", "integer"});
    expectInputError(sceneWith("{" + vertices + ", triangles: []}"),
                     {"bad.yaml", prefix + "triangles", "at least one triangle"});
    expectInputError(sceneWith("{" + vertices + ", triangles: [[0, 1, 1]]}"),
                     {"bad.yaml", prefix + "triangles", "three distinct vertices"});
    expectInputError(sceneWith("{vertices: [[0, 0, 0], {x: .nan, y: 0, z: 0}, [0, 1, 0]], triangles: [[0, 1, 2]]}"),
                     {"bad.yaml", prefix + "vertices[1].x", "finite"});
    expectInputError(sceneWith("{vertices: [[0, 0, 0], [1, 0], [0, 1, 0]], triangles: [[0, 1, 2]]}"),
                     {"bad.yaml", prefix + "vertices[1]", "[x, y, z]"});
    expectInputError(sceneWith("{triangles: [[0, 1, 2]]}"), {"bad.yaml", prefix + "vertices", "list of vertices"});
    expectInputError(sceneWith("{" + vertices + ", triangles: [[0, 1, 2]]}", "[]"),
                     {"bad.yaml", "world.collision_objects[0].mesh_poses", "one pose per mesh"});
    expectInputError(sceneWith("[1, 2]"), {"bad.yaml", "world.collision_objects[0].meshes[0]", "a mesh"});
}

TEST_F(MeshRobot, TheCollisionCheckerMeasuresMeshRobotsAndMeshScenes)
{
    // What the checker refused until issue 17's phase 2: a mesh robot, and a scene with a mesh object.
    const auto meshArm = loadArm();
    auto si = std::make_shared<ompl::base::SpaceInformation>(makeJointStateSpace(*meshArm));
    const Scene meshScene = parseScene("name: walls\nworld:\n  collision_objects:\n    - id: wall\n      meshes: "
                                       "[{vertices: [[0, 0, 0], [1, 0, 0], [0, 1, 0]], triangles: [[0, 1, 2]]}]\n"
                                       "      mesh_poses: [{position: [2, 0, 0]}]\n");
    ClearanceValidityChecker checker(si, meshArm, meshScene);
    const std::vector<double> zero(meshArm->dof(), 0.0);
    ClearanceReport report;
    checker.computeClearance(zero.data(), report);
    // The triangle lies in the plane z = 0 from x = 2: the arm (within about 0.8 m of the origin) is clear of it,
    // by less than the 2 m to its corner.
    EXPECT_GT(report.clearance, 0.5);
    EXPECT_LT(report.clearance, 2.0);
}
