#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "burstar/error.h"
#include "burstar/scene/scene.h"
#include "shared_material.h"

namespace fs = std::filesystem;
using namespace burstar;

namespace
{
    const fs::path sharedDatasets = fs::path(burstar_test::sharedDir()) / "datasets";
    const fs::path scenarios = fs::path(BURSTAR_SOURCE_DIR) / "configs" / "scenarios";

    bool startsWith(const std::string &text, const std::string &prefix)
    {
        return text.compare(0, prefix.size(), prefix) == 0;
    }

    bool isSceneFile(const fs::path &path)
    {
        return path.extension() == ".yaml" && startsWith(path.filename().string(), "scene");
    }

    bool isRequestFile(const fs::path &path)
    {
        return path.extension() == ".yaml" && startsWith(path.filename().string(), "request");
    }

    std::vector<fs::path> filesUnder(const fs::path &root, bool (*matches)(const fs::path &))
    {
        std::vector<fs::path> files;
        if (!fs::is_directory(root))
            return files;
        for (const auto &entry : fs::recursive_directory_iterator(root))
            if (entry.is_regular_file() && matches(entry.path()))
                files.push_back(entry.path());
        return files;
    }

    std::string readBytes(const fs::path &path)
    {
        std::ifstream stream(path, std::ios::binary);
        return {std::istreambuf_iterator<char>(stream), std::istreambuf_iterator<char>()};
    }

    fs::path writeTemporary(const std::string &name, const std::string &text)
    {
        const fs::path path = fs::path(::testing::TempDir()) / ("burstar_test_scene_" + name + ".yaml");
        std::ofstream(path, std::ios::binary) << text;
        return path;
    }

    /// Loads every scene and request file under root, failing the test with the loader's message on error.
    std::size_t loadAllUnder(const fs::path &root)
    {
        std::size_t loaded = 0;
        for (const fs::path &file : filesUnder(root, isSceneFile))
        {
            try
            {
                const Scene scene = loadScene(file.string());
                EXPECT_FALSE(scene.obstacles.empty()) << file;
                EXPECT_FALSE(scene.acm.empty()) << file;
                ++loaded;
            }
            catch (const std::exception &error)
            {
                ADD_FAILURE() << file << ": " << error.what();
            }
        }
        for (const fs::path &file : filesUnder(root, isRequestFile))
        {
            try
            {
                const PlanRequest request = loadRequest(file.string());
                EXPECT_FALSE(request.startNames.empty()) << file;
                EXPECT_FALSE(request.goal.empty()) << file;
                ++loaded;
            }
            catch (const std::exception &error)
            {
                ADD_FAILURE() << file << ": " << error.what();
            }
        }
        return loaded;
    }

    Eigen::Quaterniond rotationOf(const Shape &shape)
    {
        return Eigen::Quaterniond(shape.pose.rotation());
    }

    Eigen::Quaterniond aboutZ(double angle)
    {
        return Eigen::Quaterniond(Eigen::AngleAxisd(angle, Eigen::Vector3d::UnitZ()));
    }

    /// Quaternions q and -q are the same rotation.
    bool sameRotation(const Eigen::Quaterniond &a, const Eigen::Quaterniond &b, double tolerance = 1e-9)
    {
        return std::abs(std::abs(a.dot(b)) - 1.0) < tolerance;
    }
}  // namespace

TEST(SceneFiles, EverySharedDatasetFileLoads)
{
    BURSTAR_NEEDS_SHARED_DIR();
    // 7 MotionBenchMaker scenes x 3 problems + 2 planar robots x 3 problems, a scene and a request each.
    EXPECT_GE(loadAllUnder(sharedDatasets), 2u * (21u + 6u)) << sharedDatasets;
}

TEST(SceneFiles, EveryScenarioFileLoads)
{
    EXPECT_EQ(loadAllUnder(scenarios), 2u * (21u + 6u)) << scenarios;
}

TEST(SceneFiles, ScenarioCopiesEqualTheirSources)
{
    BURSTAR_NEEDS_SHARED_DIR();
    std::size_t compared = 0;
    auto compareTree = [&](const fs::path &copies, const fs::path &sources)
    {
        for (auto matches : {isSceneFile, isRequestFile})
            for (const fs::path &copy : filesUnder(copies, matches))
            {
                const fs::path source = sources / fs::relative(copy, copies);
                ASSERT_TRUE(fs::is_regular_file(source)) << source;
                EXPECT_EQ(readBytes(copy), readBytes(source)) << copy << " differs from " << source;
                ++compared;
            }
    };
    compareTree(scenarios / "planar_2dof", sharedDatasets / "paper_planar" / "planar_2dof");
    compareTree(scenarios / "planar_7dof", sharedDatasets / "paper_planar" / "planar_7dof");
    compareTree(scenarios / "mbm_panda", sharedDatasets / "mbm_panda_dev");
    EXPECT_EQ(compared, 2u * (21u + 6u));
}

TEST(SceneFiles, PlanarHardSceneHasSixPillars)
{
    const Scene scene = loadScene((scenarios / "planar_2dof" / "scene0003.yaml").string());
    const std::vector<std::pair<std::string, Eigen::Vector3d>> expected = {
        {"box1", {0.22, 0.22, 0.25}},  {"box2", {0.0, 0.3, 0.25}},   {"box3", {-0.22, -0.22, 0.25}},
        {"box4", {0.22, -0.22, 0.25}}, {"box5", {-0.22, 0.22, 0.25}}, {"box6", {0.0, -0.3, 0.25}}};
    ASSERT_EQ(scene.obstacles.size(), expected.size());
    for (std::size_t i = 0; i < expected.size(); ++i)
    {
        const Obstacle &obstacle = scene.obstacles[i];
        EXPECT_EQ(obstacle.id, expected[i].first);
        EXPECT_EQ(obstacle.shape.type, ShapeType::Box);
        EXPECT_TRUE(obstacle.shape.size.isApprox(Eigen::Vector3d(0.06, 0.06, 0.5))) << obstacle.shape.size;
        EXPECT_TRUE(obstacle.shape.pose.translation().isApprox(expected[i].second))
            << obstacle.id << ": " << obstacle.shape.pose.translation().transpose();
        EXPECT_TRUE(obstacle.shape.pose.linear().isIdentity(1e-12)) << obstacle.id;
    }
    EXPECT_TRUE(scene.acm.allowed("base_link", "link1"));
    EXPECT_TRUE(scene.acm.allowed("link2", "link1"));
    EXPECT_FALSE(scene.acm.allowed("link1", "link1"));
    EXPECT_FALSE(scene.acm.allowed("link1", "box1"));
}

TEST(SceneFiles, MotionBenchMakerCylinderIsHeightThenRadius)
{
    const Scene scene = loadScene((scenarios / "mbm_panda" / "box_panda" / "scene0001.yaml").string());
    ASSERT_EQ(scene.obstacles.size(), 7u);
    const Obstacle &can = scene.obstacles.front();
    EXPECT_EQ(can.id, "Can1");
    ASSERT_EQ(can.shape.type, ShapeType::Cylinder);
    // The file says dimensions: [0.14, 0.03], i.e. height 0.14 and radius 0.03.
    EXPECT_DOUBLE_EQ(can.shape.size.x(), 0.03);
    EXPECT_DOUBLE_EQ(can.shape.size.y(), 0.14);
    EXPECT_TRUE(can.shape.pose.translation().isApprox(
        Eigen::Vector3d(0.5408380884576693, 0.3580155146897772, -0.3762264457751537)));
    EXPECT_TRUE(sameRotation(rotationOf(can.shape), Eigen::Quaterniond(0.9972531602635496, 0, 0, 0.07406844364750122)
                                                        .normalized()));

    const Obstacle &base = scene.obstacles[1];
    EXPECT_EQ(base.id, "base");
    EXPECT_EQ(base.shape.type, ShapeType::Box);
    EXPECT_TRUE(base.shape.size.isApprox(Eigen::Vector3d(0.7, 0.7, 0.04)));
}

TEST(SceneFiles, MotionBenchMakerAcmFollowsTheFile)
{
    const Scene scene = loadScene((scenarios / "mbm_panda" / "box_panda" / "scene0001.yaml").string());
    // The file's entry_names and its first row (panda_hand), copied by hand.
    const std::vector<std::string> names = {"panda_hand",  "panda_leftfinger", "panda_link0", "panda_link1",
                                            "panda_link2", "panda_link3",      "panda_link4", "panda_link5",
                                            "panda_link6", "panda_link7",      "panda_rightfinger"};
    const std::vector<bool> handRow = {false, true, false, false, false, true, true, false, true, true, true};
    for (std::size_t j = 0; j < names.size(); ++j)
    {
        EXPECT_EQ(scene.acm.allowed("panda_hand", names[j]), handRow[j]) << names[j];
        EXPECT_EQ(scene.acm.allowed(names[j], "panda_hand"), handRow[j]) << names[j];
    }
    EXPECT_TRUE(scene.acm.allowed("panda_hand", "panda_leftfinger"));
    EXPECT_FALSE(scene.acm.allowed("panda_link0", "panda_hand"));
    EXPECT_TRUE(scene.acm.allowed("panda_link0", "panda_link1"));
    EXPECT_FALSE(scene.acm.allowed("panda_link0", "panda_link5"));
    // Objects have no entry and therefore are never allowed to touch the robot.
    EXPECT_FALSE(scene.acm.allowed("panda_hand", "Can1"));
}

TEST(SceneParsing, ObjectPoseComposesWithPrimitivePoses)
{
    const Scene scene = parseScene(R"(
world:
  collision_objects:
    - id: shelf
      header: {frame_id: some_other_frame}
      pose:
        position: [1, 0, 0]
        orientation: [0, 0, 0.7071067811865476, 0.7071067811865476]
      primitives:
        - {type: box, dimensions: [0.1, 0.2, 0.3]}
        - {type: sphere, dimensions: [0.25]}
      primitive_poses:
        - position: [1, 0, 0]
          orientation: [0, 0, 0, 1]
        - position: [0, 0, 2]
          orientation: [0, 0, 0.7071067811865476, 0.7071067811865476]
)");
    ASSERT_EQ(scene.obstacles.size(), 2u);
    const Shape &box = scene.obstacles[0].shape;
    const Shape &sphere = scene.obstacles[1].shape;
    // A quarter turn about z maps the primitive's local x offset onto world y.
    EXPECT_TRUE(box.pose.translation().isApprox(Eigen::Vector3d(1, 1, 0))) << box.pose.translation().transpose();
    EXPECT_TRUE(sameRotation(rotationOf(box), aboutZ(M_PI / 2)));
    EXPECT_TRUE(sphere.pose.translation().isApprox(Eigen::Vector3d(1, 0, 2)));
    EXPECT_TRUE(sameRotation(rotationOf(sphere), aboutZ(M_PI)));
    EXPECT_EQ(sphere.type, ShapeType::Sphere);
    EXPECT_DOUBLE_EQ(sphere.size.x(), 0.25);
}

TEST(SceneParsing, QuaternionsAreNormalised)
{
    const Scene scene = parseScene(R"(
world:
  collision_objects:
    - id: a
      primitives: [{type: box, dimensions: [1, 1, 1]}, {type: cylinder, dimensions: [2, 0.5]}]
      primitive_poses:
        - {position: [0, 0, 0], orientation: [0, 0, 3, 3]}
        - {position: {x: 1, y: 2, z: 3}, orientation: {x: 0, y: 0, z: 0, w: 5}}
)");
    ASSERT_EQ(scene.obstacles.size(), 2u);
    const Eigen::Matrix3d rotation = scene.obstacles[0].shape.pose.linear();
    EXPECT_TRUE((rotation * rotation.transpose()).isIdentity(1e-12)) << rotation;
    EXPECT_NEAR(rotation.determinant(), 1.0, 1e-12);
    EXPECT_TRUE(sameRotation(rotationOf(scene.obstacles[0].shape),
                             aboutZ(M_PI / 2)));
    EXPECT_TRUE(scene.obstacles[1].shape.pose.linear().isIdentity(1e-12));
    EXPECT_TRUE(scene.obstacles[1].shape.pose.translation().isApprox(Eigen::Vector3d(1, 2, 3)));
    EXPECT_DOUBLE_EQ(scene.obstacles[1].shape.size.x(), 0.5);
    EXPECT_DOUBLE_EQ(scene.obstacles[1].shape.size.y(), 2.0);
}

TEST(SceneParsing, AddReplacesAndAppendExtends)
{
    const Scene scene = parseScene(R"(
world:
  collision_objects:
    - {id: a, primitives: [{type: sphere, dimensions: [1]}], primitive_poses: [{}]}
    - {id: b, primitives: [{type: sphere, dimensions: [2]}], primitive_poses: [{position: [0, 0, 0]}]}
    - {id: a, operation: ADD, primitives: [{type: sphere, dimensions: [3]}], primitive_poses: [{}]}
    - {id: b, operation: APPEND, primitives: [{type: sphere, dimensions: [4]}], primitive_poses: [{}]}
)");
    std::vector<std::pair<std::string, double>> found;
    for (const Obstacle &obstacle : scene.obstacles)
        found.emplace_back(obstacle.id, obstacle.shape.size.x());
    const std::vector<std::pair<std::string, double>> expected = {{"b", 2.0}, {"a", 3.0}, {"b", 4.0}};
    EXPECT_EQ(found, expected);
}

TEST(SceneParsing, DefaultEntriesDecidePairsWithoutAnEntry)
{
    const Scene scene = parseScene(R"(
allowed_collision_matrix:
  entry_names: [a, b]
  entry_values:
    - [false, false]
    - enabled: [false, true]
  default_entry_names: [a, b, c]
  default_entry_values: [true, false, true]
)");
    EXPECT_FALSE(scene.acm.allowed("a", "b"));  // the explicit entry wins over both defaults
    EXPECT_TRUE(scene.acm.allowed("b", "b"));
    EXPECT_TRUE(scene.acm.allowed("a", "c"));   // both defaults allow
    EXPECT_FALSE(scene.acm.allowed("b", "c"));  // one default forbids
    EXPECT_TRUE(scene.acm.allowed("a", "x"));   // only a has a default
    EXPECT_FALSE(scene.acm.allowed("b", "x"));
    EXPECT_FALSE(scene.acm.allowed("x", "y"));  // no entry and no default
}

TEST(AllowedCollisionMatrix, AllowIsSymmetricAndCanBeRevoked)
{
    AllowedCollisionMatrix acm;
    EXPECT_TRUE(acm.empty());
    acm.allow("a", "b");
    EXPECT_FALSE(acm.empty());
    EXPECT_TRUE(acm.allowed("a", "b"));
    EXPECT_TRUE(acm.allowed("b", "a"));
    acm.allow("b", "a", false);
    EXPECT_FALSE(acm.allowed("a", "b"));
}

TEST(RequestFiles, PlanarHardRequest)
{
    const PlanRequest request = loadRequest((scenarios / "planar_2dof" / "request0003.yaml").string());
    EXPECT_EQ(request.group, "planar_arm");
    EXPECT_DOUBLE_EQ(request.allowedPlanningTime, 5.0);
    EXPECT_EQ(request.startNames, (std::vector<std::string>{"joint1", "joint2"}));
    EXPECT_EQ(request.startPositions, (std::vector<double>{0.2, -0.2}));
    EXPECT_EQ(request.workspace, (std::vector<double>{-1, -1, -1, 1, 1, 1}));
    ASSERT_EQ(request.goal.size(), 2u);
    EXPECT_EQ(request.goal[0].joint, "joint1");
    EXPECT_DOUBLE_EQ(request.goal[0].position, 3.1415);
    EXPECT_EQ(request.goal[1].joint, "joint2");
    EXPECT_DOUBLE_EQ(request.goal[1].position, 0.5);
    for (const JointGoal &goal : request.goal)
    {
        EXPECT_EQ(goal.toleranceAbove, 0.0);
        EXPECT_EQ(goal.toleranceBelow, 0.0);
    }
}

TEST(RequestFiles, MotionBenchMakerRequest)
{
    const PlanRequest request = loadRequest((scenarios / "mbm_panda" / "box_panda" / "request0001.yaml").string());
    EXPECT_EQ(request.group, "panda_arm");
    EXPECT_DOUBLE_EQ(request.allowedPlanningTime, 60.0);
    ASSERT_EQ(request.startNames.size(), 9u);
    EXPECT_EQ(request.startNames[0], "panda_joint1");
    EXPECT_EQ(request.startNames[8], "panda_finger_joint2");
    EXPECT_EQ(request.startPositions,
              (std::vector<double>{0, -0.785, 0, -2.356, 0, 1.571, 0.785, 0.065, 0.065}));
    const std::vector<double> goal = {0.4534448383669427,  1.7628, 0.1941262264518609, -0.8667848896139277,
                                      -0.3798524112731043, 2.606927984171601, -0.1898611792470702};
    ASSERT_EQ(request.goal.size(), goal.size());
    for (std::size_t i = 0; i < goal.size(); ++i)
    {
        EXPECT_EQ(request.goal[i].joint, "panda_joint" + std::to_string(i + 1));
        EXPECT_DOUBLE_EQ(request.goal[i].position, goal[i]);
    }
}

TEST(RequestParsing, TolerancesAndDefaults)
{
    const PlanRequest request = parseRequest(R"(
start_state: {joint_state: {name: [j], position: [0.5]}}
goal_constraints:
  - joint_constraints:
      - {joint_name: j, position: 1.0, tolerance_above: 0.1, tolerance_below: 0.2, weight: 1.0}
)");
    EXPECT_EQ(request.group, "");
    EXPECT_EQ(request.allowedPlanningTime, 0.0);
    EXPECT_TRUE(request.workspace.empty());
    ASSERT_EQ(request.goal.size(), 1u);
    EXPECT_DOUBLE_EQ(request.goal[0].toleranceAbove, 0.1);
    EXPECT_DOUBLE_EQ(request.goal[0].toleranceBelow, 0.2);
}

namespace
{
    enum class FileKind
    {
        Scene,
        Request
    };

    struct BadInput
    {
        std::string label;  ///< also names the temporary file
        FileKind kind;
        std::string yaml;
        std::vector<std::string> mentioned;  ///< what what() must contain besides the file name
    };

    const char *const goodStart = "start_state: {joint_state: {name: [a, b], position: [0, 1]}}\n";
    const char *const goodGoal = "goal_constraints: [{joint_constraints: [{joint_name: a, position: 0}]}]\n";

    std::string oneBox(const std::string &dimensions, const std::string &orientation = "[0, 0, 0, 1]",
                       const std::string &position = "[0, 0, 0]")
    {
        return "world:\n  collision_objects:\n    - id: box1\n      primitives: [{type: box, dimensions: " +
               dimensions + "}]\n      primitive_poses: [{position: " + position +
               ", orientation: " + orientation + "}]\n";
    }

    std::vector<BadInput> badInputs()
    {
        const std::string box = "world.collision_objects[0]";
        return {
            {"malformed_yaml", FileKind::Scene, "name: x\nworld:\n  collision_objects: [a, b\n",
             {"line ", "valid YAML"}},
            {"malformed_indentation", FileKind::Request, "group_name: a\n  allowed_planning_time: 1\n",
             {"line 2", "valid YAML"}},
            {"scene_not_a_map", FileKind::Scene, "- 1\n- 2\n", {"expected a MoveIt PlanningScene"}},
            {"empty_scene", FileKind::Scene, "", {"expected a MoveIt PlanningScene"}},
            {"string_dimension", FileKind::Scene, oneBox("[1, abc, 1]"),
             {box + ".primitives[0].dimensions[1]", "expected a number", "'abc'"}},
            {"map_as_dimensions", FileKind::Scene, oneBox("{x: 1}"),
             {box + ".primitives[0].dimensions", "list of 3"}},
            {"objects_not_a_list", FileKind::Scene, "world: {collision_objects: {id: a}}\n",
             {"world.collision_objects", "expected a list"}},
            {"zero_quaternion", FileKind::Scene, oneBox("[1, 1, 1]", "[0, 0, 0, 0]"),
             {box + ".primitive_poses[0].orientation", "non-zero"}},
            {"short_quaternion", FileKind::Scene, oneBox("[1, 1, 1]", "[0, 0, 1]"),
             {box + ".primitive_poses[0].orientation", "[x, y, z, w]"}},
            {"negative_size", FileKind::Scene, oneBox("[1, 1, -0.5]"),
             {box + ".primitives[0].dimensions[2]", "> 0"}},
            {"zero_size", FileKind::Scene, oneBox("[0, 1, 1]"), {box + ".primitives[0].dimensions[0]", "> 0"}},
            {"nan_size", FileKind::Scene, oneBox("[.nan, 1, 1]"),
             {box + ".primitives[0].dimensions[0]", "finite"}},
            {"infinite_position", FileKind::Scene, oneBox("[1, 1, 1]", "[0, 0, 0, 1]", "[0, .inf, 0]"),
             {box + ".primitive_poses[0].position[1]", "finite"}},
            {"nan_orientation", FileKind::Scene, oneBox("[1, 1, 1]", "[0, 0, .nan, 1]"),
             {box + ".primitive_poses[0].orientation[2]", "finite"}},
            {"fewer_poses_than_primitives", FileKind::Scene,
             "world:\n  collision_objects:\n    - id: a\n      primitives: [{type: sphere, dimensions: [1]}, "
             "{type: sphere, dimensions: [1]}]\n      primitive_poses: [{position: [0, 0, 0]}]\n",
             {box + ".primitive_poses", "2 primitives, 1 poses"}},
            {"cylinder_with_one_dimension", FileKind::Scene,
             "world: {collision_objects: [{id: c, primitives: [{type: cylinder, dimensions: [1]}], "
             "primitive_poses: [{}]}]}\n",
             {box + ".primitives[0].dimensions", "[height, radius]"}},
            {"cone", FileKind::Scene,
             "world: {collision_objects: [{id: c, primitives: [{type: cone, dimensions: [1, 1]}], "
             "primitive_poses: [{}]}]}\n",
             {box + ".primitives[0].type", "cones are not supported"}},
            {"unknown_primitive", FileKind::Scene,
             "world: {collision_objects: [{id: c, primitives: [{type: torus, dimensions: [1]}], "
             "primitive_poses: [{}]}]}\n",
             {box + ".primitives[0].type", "'torus'"}},
            {"empty mesh", FileKind::Scene,
             "world: {collision_objects: [{id: bunny, meshes: [{vertices: [], triangles: []}], "
             "mesh_poses: [{}]}]}\n",
             {box + ".meshes[0].triangles", "at least one triangle"}},
            {"plane", FileKind::Scene,
             "world: {collision_objects: [{id: floor, planes: [{coef: [0, 0, 1, 0]}], plane_poses: [{}]}]}\n",
             {box + ".planes", "floor", "planes are not supported"}},
            {"remove_operation", FileKind::Scene, "world: {collision_objects: [{id: a, operation: REMOVE}]}\n",
             {box + ".operation", "ADD or APPEND"}},
            {"object_without_id", FileKind::Scene,
             "world: {collision_objects: [{primitives: [{type: sphere, dimensions: [1]}], primitive_poses: [{}]}]}\n",
             {box + ".id", "expected a string"}},
            {"acm_short_row", FileKind::Scene,
             "allowed_collision_matrix: {entry_names: [a, b], entry_values: [[false, true], [true]]}\n",
             {"allowed_collision_matrix.entry_values[1]", "expected 2 values"}},
            {"acm_missing_row", FileKind::Scene,
             "allowed_collision_matrix: {entry_names: [a, b], entry_values: [[false, true]]}\n",
             {"allowed_collision_matrix.entry_values", "expected 2 rows"}},
            {"acm_not_a_bool", FileKind::Scene,
             "allowed_collision_matrix: {entry_names: [a], entry_values: [[maybe]]}\n",
             {"allowed_collision_matrix.entry_values[0][0]", "true or false"}},
            {"acm_default_lengths", FileKind::Scene,
             "allowed_collision_matrix: {default_entry_names: [a, b], default_entry_values: [true]}\n",
             {"allowed_collision_matrix.default_entry_values", "expected 2 values"}},

            {"request_not_a_map", FileKind::Request, "just text\n", {"expected a MoveIt MotionPlanRequest"}},
            {"workspace_two_numbers", FileKind::Request,
             std::string(goodStart) + goodGoal +
                 "workspace_parameters: {min_corner: [0, 0], max_corner: [1, 1, 1]}\n",
             {"workspace_parameters.min_corner", "3 numbers, got 2"}},
            {"workspace_inside_out", FileKind::Request,
             std::string(goodStart) + goodGoal +
                 "workspace_parameters: {min_corner: [0, 0, 2], max_corner: [1, 1, 1]}\n",
             {"workspace_parameters.max_corner", "above min_corner"}},
            {"start_lengths_differ", FileKind::Request,
             std::string("start_state: {joint_state: {name: [a, b], position: [0]}}\n") + goodGoal,
             {"start_state.joint_state.position", "2 names, 1 positions"}},
            {"start_missing", FileKind::Request, goodGoal, {"start_state.joint_state", "start joint state"}},
            {"start_names_a_map", FileKind::Request,
             std::string("start_state: {joint_state: {name: {a: 1}, position: [0]}}\n") + goodGoal,
             {"start_state.joint_state.name", "expected a list of joint names"}},
            {"start_position_text", FileKind::Request,
             std::string("start_state: {joint_state: {name: [a], position: [zero]}}\n") + goodGoal,
             {"start_state.joint_state.position[0]", "expected a number"}},
            {"start_joint_twice", FileKind::Request,
             std::string("start_state: {joint_state: {name: [a, a], position: [0, 1]}}\n") + goodGoal,
             {"start_state.joint_state.name[1]", "named twice"}},
            {"goal_missing", FileKind::Request, goodStart,
             {"goal_constraints", "expected at least one joint constraint"}},
            {"goal_empty", FileKind::Request, std::string(goodStart) + "goal_constraints: [{joint_constraints: []}]\n",
             {"goal_constraints", "expected at least one joint constraint"}},
            {"goal_pose", FileKind::Request,
             std::string(goodStart) +
                 "goal_constraints: [{position_constraints: [{link_name: tool, weight: 1}]}]\n",
             {"goal_constraints[0].position_constraints", "only joint-space goals are supported"}},
            {"goal_orientation", FileKind::Request,
             std::string(goodStart) +
                 "goal_constraints: [{joint_constraints: [{joint_name: a, position: 0}], "
                 "orientation_constraints: [{link_name: tool}]}]\n",
             {"goal_constraints[0].orientation_constraints", "only joint-space goals are supported"}},
            {"goal_joint_twice", FileKind::Request,
             std::string(goodStart) +
                 "goal_constraints: [{joint_constraints: [{joint_name: a, position: 0}, "
                 "{joint_name: a, position: 1}]}]\n",
             {"goal_constraints[0].joint_constraints[1].joint_name", "constrained twice"}},
            {"goal_position_missing", FileKind::Request,
             std::string(goodStart) + "goal_constraints: [{joint_constraints: [{joint_name: a}]}]\n",
             {"goal_constraints[0].joint_constraints[0].position", "expected a number"}},
            {"goal_negative_tolerance", FileKind::Request,
             std::string(goodStart) +
                 "goal_constraints: [{joint_constraints: [{joint_name: a, position: 0, tolerance_below: -1}]}]\n",
             {"goal_constraints[0].joint_constraints[0].tolerance_below", ">= 0"}},
            {"goal_nan_position", FileKind::Request,
             std::string(goodStart) + "goal_constraints: [{joint_constraints: [{joint_name: a, position: .nan}]}]\n",
             {"goal_constraints[0].joint_constraints[0].position", "finite"}},
            {"negative_planning_time", FileKind::Request,
             std::string(goodStart) + goodGoal + "allowed_planning_time: -1\n", {"allowed_planning_time", ">= 0"}},
            {"planning_time_list", FileKind::Request,
             std::string(goodStart) + goodGoal + "allowed_planning_time: [1]\n",
             {"allowed_planning_time", "expected a number"}},
        };
    }

    void expectInputError(const std::string &file, FileKind kind, const std::vector<std::string> &mentioned)
    {
        try
        {
            if (kind == FileKind::Scene)
                loadScene(file);
            else
                loadRequest(file);
            ADD_FAILURE() << file << ": expected an InputError";
        }
        catch (const InputError &error)
        {
            const std::string message = error.what();
            EXPECT_EQ(error.file(), file);
            EXPECT_NE(message.find(file), std::string::npos) << message;
            for (const std::string &part : mentioned)
                EXPECT_NE(message.find(part), std::string::npos) << "'" << part << "' not in: " << message;
        }
        catch (const std::exception &error)
        {
            ADD_FAILURE() << file << ": expected an InputError, got " << error.what();
        }
    }
}  // namespace

TEST(BadInputs, EachIsAnInputErrorNamingFileAndField)
{
    for (const BadInput &input : badInputs())
    {
        SCOPED_TRACE(input.label);
        expectInputError(writeTemporary(input.label, input.yaml).string(), input.kind, input.mentioned);
    }
}

TEST(BadInputs, MissingFileOrDirectory)
{
    const std::string missing = (fs::path(::testing::TempDir()) / "burstar_no_such_scene.yaml").string();
    expectInputError(missing, FileKind::Scene, {"cannot read file"});
    expectInputError(missing, FileKind::Request, {"cannot read file"});
    expectInputError(::testing::TempDir(), FileKind::Scene, {"cannot read file"});
}

TEST(BadInputs, ParsedTextIsNamedByItsLabel)
{
    try
    {
        parseScene("world: {collision_objects: [{id: a, primitives: [{type: sphere, dimensions: [-1]}], "
                   "primitive_poses: [{}]}]}",
                   "inline-scene");
        FAIL() << "expected an InputError";
    }
    catch (const InputError &error)
    {
        EXPECT_EQ(error.file(), "inline-scene");
        EXPECT_EQ(error.field(), "world.collision_objects[0].primitives[0].dimensions[0]");
        EXPECT_EQ(std::string(error.what()).rfind("inline-scene: world.collision_objects[0]", 0), 0u) << error.what();
    }
}
