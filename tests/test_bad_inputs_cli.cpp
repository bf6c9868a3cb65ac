// Bad input through the command-line tool, table-driven: each row writes a broken file (or passes a broken option)
// into a scratch directory, runs the built tool there and asserts the exit code (1 bad input, 2 wrong usage, 3 an
// invalid start or goal, which is the planner's answer), that it ended by itself (no crash signal, no hang), and
// that stderr is one line of ours naming the file and the field. The same rows make the table of
// docs/reliability.md: with BURSTAR_BAD_INPUTS_TABLE=FILE the test writes it there (scripts/bad_inputs_table.sh),
// and DocumentedTableIsCurrent fails when the committed one differs from what the tool prints today.

#include <unistd.h>

#include <algorithm>
#include <cstdlib>
#include <fstream>
#include <functional>
#include <map>
#include <sstream>
#include <string>
#include <vector>

#include <boost/filesystem.hpp>
#include <gtest/gtest.h>

#include "cli_runner.h"
#include "temporary_directory.h"

namespace fs = boost::filesystem;
using namespace burstar_test;

namespace
{
    const std::string kConfigs = std::string(BURSTAR_SOURCE_DIR) + "/configs/";
    const std::string kDocument = std::string(BURSTAR_SOURCE_DIR) + "/docs/reliability.md";
    const std::string kTableBegin = "<!-- bad-inputs-table:begin (scripts/bad_inputs_table.sh writes this table) -->";
    const std::string kTableEnd = "<!-- bad-inputs-table:end -->";

    // The valid inputs every row starts from: the paper's planar 2-DoF arm in its first scene.
    const std::string kRobot = "robot.urdf";
    const std::string kSrdf = "robot.srdf";
    const std::string kScene = "scene.yaml";
    const std::string kRequest = "request.yaml";
    const std::string kConfig = "bench.cfg";

    const std::string kValidSrdf = "<?xml version=\"1.0\"?>\n"
                                   "<robot name=\"planar_2dof_mini\">\n"
                                   "  <group name=\"arm\">\n"
                                   "    <chain base_link=\"base_link\" tip_link=\"tool\"/>\n"
                                   "  </group>\n"
                                   "  <disable_collisions link1=\"base_link\" link2=\"link1\" reason=\"Adjacent\"/>\n"
                                   "</robot>\n";

    const std::string kValidConfig = "[problem]\n"
                                     "name = bad_inputs\n"
                                     "robot = robot.urdf\n"
                                     "scene = scene.yaml\n"
                                     "request = request.yaml\n"
                                     "[benchmark]\n"
                                     "time_limit = 1\n"
                                     "run_count = 1\n"
                                     "[planner]\n"
                                     "latticearastar =\n"
                                     "latticearastar.epsilon = 10\n";

    std::string readSource(const std::string &relative)
    {
        return readWholeFile(kConfigs + relative);
    }

    /// The valid files by name, and their text.
    std::map<std::string, std::string> validFiles()
    {
        return {{kRobot, readSource("robots/planar_2dof/planar_2dof.urdf")},
                {kSrdf, kValidSrdf},
                {kScene, readSource("scenarios/planar_2dof/scene0001.yaml")},
                {kRequest, readSource("scenarios/planar_2dof/request0001.yaml")},
                {kConfig, kValidConfig}};
    }

    /// One bad input: the files it writes on top of the valid ones, the command, and what must come back.
    struct BadInput
    {
        std::string what;                           ///< for the table: the bad input in a few words
        std::map<std::string, std::string> files;  ///< file name -> text, written into the scratch directory
        std::vector<std::string> arguments;
        int exitCode;
        std::vector<std::string> named;             ///< stderr must name each (file, field, value)
    };

    /// text with its one occurrence of from replaced by to; an edit that does not apply fails loudly rather
    /// than test the valid file.
    std::string replacedOnce(std::string text, const std::string &from, const std::string &to)
    {
        const std::size_t at = text.find(from);
        if (at == std::string::npos || text.find(from, at + 1) != std::string::npos)
            throw std::logic_error("the edit '" + from + "' does not apply once");
        return text.replace(at, from.size(), to);
    }

    /// The valid file name with one edit.
    std::string edited(const std::string &name, const std::string &from, const std::string &to)
    {
        return replacedOnce(validFiles().at(name), from, to);
    }

    std::vector<std::string> plan(const std::string &robot = kRobot, const std::string &scene = kScene,
                                  const std::string &request = kRequest)
    {
        return {"plan", "--robot", robot, "--scene", scene, "--request", request};
    }

    std::vector<std::string> plus(std::vector<std::string> arguments, const std::vector<std::string> &more)
    {
        arguments.insert(arguments.end(), more.begin(), more.end());
        return arguments;
    }

    std::vector<std::string> bench(const std::string &config = kConfig)
    {
        return {"bench", config, "--out", "out", "--no-report"};
    }

    std::vector<BadInput> badInputs()
    {
        // The first collision sphere of link1.
        const std::string firstSphere =
            "<collision name=\"l101\">\n      <geometry>\n        <sphere radius=\"0.05\"/>";
        const auto firstSphereAs = [](const std::string &geometry) {
            return "<collision name=\"l101\">\n      <geometry>\n        " + geometry;
        };
        const auto robotWith = [&](const std::string &from, const std::string &to) {
            return std::map<std::string, std::string>{{"bad.urdf", edited(kRobot, from, to)}};
        };
        const auto sceneWith = [&](const std::string &from, const std::string &to) {
            return std::map<std::string, std::string>{{"bad.yaml", edited(kScene, from, to)}};
        };
        const auto requestWith = [&](const std::string &from, const std::string &to) {
            return std::map<std::string, std::string>{{"bad.yaml", edited(kRequest, from, to)}};
        };
        const auto configWith = [&](const std::string &from, const std::string &to) {
            return std::map<std::string, std::string>{{"bad.cfg", edited(kConfig, from, to)}};
        };
        const std::string joint1Limit =
            "<limit effort=\"30\" velocity=\"1.0\" lower=\"-3.14159\" upper=\"3.14159\" />\n"
            "    <parent link=\"base_link\"/>";
        const std::string joint1Axis = "<child link=\"link1\"/>\n    <origin xyz=\"0 0 0\" rpy=\"0 0 0\" />\n"
                                       "    <axis xyz=\"0 0 1\" />";
        const std::string boxDimensions = "dimensions: [0.065, 0.065, 0.5]";
        const std::string boxPosition = "position: [0.0, 0.3, 0.25]";
        const std::string boxOrientation = "orientation: [0, 0, 0, 1]";
        const std::string startPositions = "position: [0.5, -0.3]";
        const std::string startNames = "name: [joint1, joint2]\n    header";
        const std::string goalJoint2 = "position: 0.3";
        const std::string longName(5000, 'a');
        // A closed tetrahedron, and meshes broken in the ways a file can be.
        const std::string tetrahedronStl =
            "solid t\n"
            "facet normal 0 0 0\nouter loop\nvertex 0 0 0\nvertex 0 0.05 0\nvertex 0.05 0 0\nendloop\nendfacet\n"
            "facet normal 0 0 0\nouter loop\nvertex 0 0 0\nvertex 0.05 0 0\nvertex 0 0 0.05\nendloop\nendfacet\n"
            "facet normal 0 0 0\nouter loop\nvertex 0 0 0\nvertex 0 0 0.05\nvertex 0 0.05 0\nendloop\nendfacet\n"
            "facet normal 0 0 0\nouter loop\nvertex 0.05 0 0\nvertex 0 0.05 0\nvertex 0 0 0.05\nendloop\nendfacet\n"
            "endsolid t\n";
        const auto robotWithMesh = [&](const std::string &mesh, const std::string &name, const std::string &text) {
            auto files = robotWith(firstSphere, firstSphereAs(mesh));
            if (!name.empty())
                files[name] = text;
            return files;
        };
        const std::string meshObject = "id: box1\n      meshes:\n        - vertices: [[0, 0, 0], [0.1, 0, 0], "
                                       "[0, 0.1, 0]]\n          triangles: [[0, 1, 2]]\n";

        return {
            // ---- files that are not there or cannot be read
            {"robot file missing", {}, plan("missing.urdf"), 1, {"missing.urdf", "cannot read"}},
            {"robot path is a directory", {}, plan("."), 1, {"cannot read"}},
            {"scene path is a directory", {}, plan(kRobot, "."), 1, {"directory"}},
            {"request file missing", {}, plan(kRobot, kScene, "missing.yaml"), 1, {"missing.yaml"}},
            {"SRDF file missing", {}, plus(plan(), {"--srdf", "missing.srdf"}), 1, {"missing.srdf"}},
            {"name too long for the system", {}, plan(longName + ".urdf"), 1, {"cannot read"}},

            // ---- URDF
            {"URDF: empty file", {{"bad.urdf", ""}}, plan("bad.urdf"), 1, {"bad.urdf", "not a valid URDF"}},
            {"URDF: malformed XML (cut short)",
             {{"bad.urdf", validFiles().at(kRobot).substr(0, 400)}}, plan("bad.urdf"), 1,
             {"bad.urdf", "not a valid URDF", "urdfdom"}},
            {"URDF: no movable joint (no chain)",
             {{"bad.urdf", "<robot name=\"rigid\"><link name=\"a\"/><link name=\"b\"/><joint name=\"j\" "
                           "type=\"fixed\"><parent link=\"a\"/><child link=\"b\"/></joint></robot>"}},
             plan("bad.urdf"), 1, {"bad.urdf", "robot 'rigid'", "revolute"}},
            {"URDF: negative sphere radius", robotWith(firstSphere, firstSphereAs("<sphere radius=\"-0.05\"/>")),
             plan("bad.urdf"), 1, {"bad.urdf", "link 'link1' collision sphere radius", "-0.05"}},
            {"URDF: sphere radius NaN", robotWith(firstSphere, firstSphereAs("<sphere radius=\"nan\"/>")),
             plan("bad.urdf"), 1, {"bad.urdf", "link 'link1' collision", "nan"}},
            {"URDF: sphere without radius", robotWith(firstSphere, firstSphereAs("<sphere/>")), plan("bad.urdf"), 1,
             {"bad.urdf", "link 'link1' collision", "radius"}},
            {"URDF: mesh file missing", robotWith(firstSphere, firstSphereAs("<mesh filename=\"link1.stl\"/>")),
             plan("bad.urdf"), 1, {"bad.urdf", "link 'link1' collision mesh 'link1.stl'", "cannot read file"}},
            {"URDF: mesh file that is no mesh", robotWithMesh("<mesh filename=\"link1.stl\"/>", "link1.stl", "hello"),
             plan("bad.urdf"), 1, {"bad.urdf", "link 'link1' collision mesh 'link1.stl'", "assimp"}},
            {"URDF: empty mesh file", robotWithMesh("<mesh filename=\"link1.stl\"/>", "link1.stl", ""),
             plan("bad.urdf"), 1, {"bad.urdf", "link 'link1' collision mesh 'link1.stl'", "empty"}},
            {"URDF: mesh with a NaN vertex",
             robotWithMesh("<mesh filename=\"link1.obj\"/>", "link1.obj", "v 0 0 0\nv nan 0 0\nv 0 1 0\nf 1 2 3\n"),
             plan("bad.urdf"), 1, {"bad.urdf", "link 'link1' collision mesh 'link1.obj'", "vertex 1", "finite"}},
            {"URDF: mesh face index out of range",
             robotWithMesh("<mesh filename=\"link1.obj\"/>", "link1.obj", "v 0 0 0\nv 1 0 0\nv 0 1 0\nf 1 2 7\n"),
             plan("bad.urdf"), 1, {"bad.urdf", "link 'link1' collision mesh 'link1.obj'", "index out of range"}},
            {"URDF: zero mesh scale",
             robotWithMesh("<mesh filename=\"link1.stl\" scale=\"1 0 1\"/>", "link1.stl", tetrahedronStl),
             plan("bad.urdf"), 1, {"bad.urdf", "link 'link1' collision mesh 'link1.stl' scale", "non-zero"}},
            {"URDF: mesh package not found",
             robotWith(firstSphere, firstSphereAs("<mesh filename=\"package://arm_meshes/link1.stl\"/>")),
             plus(plan("bad.urdf"), {"--package-path", "nowhere"}), 1,
             {"bad.urdf", "link 'link1' collision mesh 'package://arm_meshes/link1.stl'", "package 'arm_meshes'",
              "nowhere"}},
            {"URDF: joint lower limit above upper",
             robotWith(joint1Limit, "<limit effort=\"30\" velocity=\"1.0\" lower=\"1\" upper=\"-1\" />\n"
                                    "    <parent link=\"base_link\"/>"),
             plan("bad.urdf"), 1, {"bad.urdf", "joint 'joint1' limit", "lower < upper"}},
            {"URDF: infinite joint limit",
             robotWith(joint1Limit, "<limit effort=\"30\" velocity=\"1.0\" lower=\"-inf\" upper=\"3.14159\" />\n"
                                    "    <parent link=\"base_link\"/>"),
             plan("bad.urdf"), 1, {"bad.urdf", "not a valid URDF", "-inf"}},
            {"URDF: revolute joint without limits",
             robotWith(joint1Limit, "<parent link=\"base_link\"/>"), plan("bad.urdf"), 1,
             {"bad.urdf", "joint1"}},
            {"URDF: zero joint axis",
             robotWith(joint1Axis, "<child link=\"link1\"/>\n    <origin xyz=\"0 0 0\" rpy=\"0 0 0\" />\n"
                                   "    <axis xyz=\"0 0 0\" />"),
             plan("bad.urdf"), 1, {"bad.urdf", "joint 'joint1' axis", "non-zero"}},
            {"URDF: NaN in a joint origin",
             robotWith("<origin xyz=\"0.20 0 0\" rpy=\"0 0 0\" />", "<origin xyz=\"0.20 nan 0\" rpy=\"0 0 0\" />"),
             plan("bad.urdf"), 1, {"bad.urdf", "not a valid URDF", "nan"}},
            {"URDF: origin vector of the wrong length",
             robotWith("<origin xyz=\"0.20 0 0\" rpy=\"0 0 0\" />", "<origin xyz=\"0.20 0\" rpy=\"0 0 0\" />"),
             plan("bad.urdf"), 1, {"bad.urdf", "not a valid URDF", "3 expected"}},
            {"URDF: joint whose child is its parent",
             robotWith("<parent link=\"link1\"/>\n    <child link=\"link2\"/>",
                       "<parent link=\"link2\"/>\n    <child link=\"link2\"/>"),
             plan("bad.urdf"), 1, {"bad.urdf", "joint 'joint2'", "other than its parent link 'link2'"}},
            {"URDF: ring of links", robotWith("<parent link=\"base_link\"/>", "<parent link=\"link2\"/>"),
             plan("bad.urdf"), 1, {"bad.urdf", "link 'link1'", "loop"}},
            {"URDF: link that is the child of two joints",
             robotWith("</robot>", "  <joint name=\"joint3\" type=\"fixed\">\n    <parent link=\"link2\"/>\n"
                                   "    <child link=\"link1\"/>\n  </joint>\n</robot>"),
             plan("bad.urdf"), 1, {"bad.urdf", "link 'link1'", "joints 'joint1' and 'joint3'"}},
            {"URDF: floating joint",
             robotWith("<joint name=\"joint2\" type=\"revolute\">", "<joint name=\"joint2\" type=\"floating\">"),
             plan("bad.urdf"), 1, {"bad.urdf", "joint 'joint2'", "floating"}},

            // ---- SRDF
            {"SRDF: malformed XML", {{"bad.srdf", "<robot name=\"planar_2dof_mini\"><group name=\"arm\">"}},
             plus(plan(), {"--srdf", "bad.srdf"}), 1, {"bad.srdf", "not a valid SRDF"}},
            {"SRDF: group names an unknown joint",
             {{"bad.srdf", "<robot name=\"x\"><group name=\"arm\"><joint name=\"joint9\"/></group></robot>"}},
             plus(plan(), {"--srdf", "bad.srdf"}), 1, {"bad.srdf", "group 'arm' joint 'joint9'", "robot.urdf"}},
            {"SRDF: disabled pair names an unknown link",
             {{"bad.srdf", "<robot name=\"x\"><disable_collisions link1=\"base_link\" link2=\"link7\"/></robot>"}},
             plus(plan(), {"--srdf", "bad.srdf"}), 1, {"bad.srdf", "link2 'link7'"}},

            // ---- scene YAML
            {"scene: malformed YAML", {{"bad.yaml", "world:\n  collision_objects: [a, b\n"}},
             plan(kRobot, "bad.yaml"), 1, {"bad.yaml", "line", "YAML"}},
            {"scene: a list, not a map", {{"bad.yaml", "- 1\n- 2\n"}}, plan(kRobot, "bad.yaml"), 1,
             {"bad.yaml", "PlanningScene"}},
            {"scene: zero quaternion", sceneWith(boxOrientation, "orientation: [0, 0, 0, 0]"),
             plan(kRobot, "bad.yaml"), 1,
             {"bad.yaml", "world.collision_objects[0].primitive_poses[0].orientation", "non-zero"}},
            {"scene: negative box size", sceneWith(boxDimensions, "dimensions: [0.065, -0.065, 0.5]"),
             plan(kRobot, "bad.yaml"), 1, {"bad.yaml", "primitives[0].dimensions[1]", "> 0"}},
            {"scene: zero box size", sceneWith(boxDimensions, "dimensions: [0.065, 0, 0.5]"),
             plan(kRobot, "bad.yaml"), 1, {"bad.yaml", "primitives[0].dimensions[1]", "> 0"}},
            {"scene: box dimensions missing", sceneWith(boxDimensions, ""), plan(kRobot, "bad.yaml"), 1,
             {"bad.yaml", "primitives[0].dimensions", "3 side lengths"}},
            {"scene: box dimensions of the wrong length", sceneWith(boxDimensions, "dimensions: [0.065, 0.5]"),
             plan(kRobot, "bad.yaml"), 1, {"bad.yaml", "primitives[0].dimensions", "got a list of 2"}},
            {"scene: NaN position", sceneWith(boxPosition, "position: [.nan, 0.3, 0.25]"),
             plan(kRobot, "bad.yaml"), 1, {"bad.yaml", "primitive_poses[0].position[0]", "finite"}},
            {"scene: infinite position", sceneWith(boxPosition, "position: [0.0, .inf, 0.25]"),
             plan(kRobot, "bad.yaml"), 1, {"bad.yaml", "primitive_poses[0].position[1]", "finite"}},
            {"scene: number out of range", sceneWith(boxPosition, "position: [0.0, 1e400, 0.25]"),
             plan(kRobot, "bad.yaml"), 1, {"bad.yaml", "primitive_poses[0].position[1]", "1e400"}},
            {"scene: position of the wrong length", sceneWith(boxPosition, "position: [0.0, 0.3]"),
             plan(kRobot, "bad.yaml"), 1, {"bad.yaml", "primitive_poses[0].position", "[x, y, z]"}},
            {"scene: unknown primitive type", sceneWith("type: box", "type: blob"), plan(kRobot, "bad.yaml"), 1,
             {"bad.yaml", "primitives[0].type", "blob"}},
            {"scene: mesh without its pose", sceneWith("id: box1\n", meshObject), plan(kRobot, "bad.yaml"), 1,
             {"bad.yaml", "collision_objects[0].mesh_poses", "one pose per mesh"}},
            {"scene: mesh triangle index out of range",
             sceneWith("id: box1\n", replacedOnce(meshObject, "[[0, 1, 2]]", "[{vertex_indices: [0, 1, 3]}]") +
                                         "      mesh_poses: [{position: [0, 0, 0]}]\n"),
             plan(kRobot, "bad.yaml"), 1,
             {"bad.yaml", "collision_objects[0].meshes[0].triangles[0].vertex_indices[2]", "got 3"}},
            {"scene: mesh vertex NaN",
             sceneWith("id: box1\n", replacedOnce(meshObject, "[0.1, 0, 0]", "[0.1, .nan, 0]") +
                                         "      mesh_poses: [{position: [0, 0, 0]}]\n"),
             plan(kRobot, "bad.yaml"), 1, {"bad.yaml", "collision_objects[0].meshes[0].vertices[1][1]", "finite"}},
            {"scene: one pose for no primitive",
             sceneWith("primitives: \n        - type: box\n          " + boxDimensions + "\n", "primitives: []\n"),
             plan(kRobot, "bad.yaml"), 1, {"bad.yaml", "primitive_poses", "one pose per primitive"}},
            {"scene: collision-matrix row of the wrong length",
             sceneWith("- [true, false, true]", "- [true, false]"), plan(kRobot, "bad.yaml"), 1,
             {"bad.yaml", "allowed_collision_matrix.entry_values[1]", "3 values"}},

            // ---- request YAML
            {"request: malformed YAML", {{"bad.yaml", "start_state: {joint_state: [\n"}},
             plan(kRobot, kScene, "bad.yaml"), 1, {"bad.yaml", "YAML"}},
            {"request: goal missing",
             requestWith("goal_constraints:\n  - joint_constraints:\n      - joint_name: joint1\n        position: "
                         "2.6415 # 1.570796326794896619231321691639\n      - joint_name: joint2 \n        "
                         "position: 0.3\n",
                         ""),
             plan(kRobot, kScene, "bad.yaml"), 1, {"bad.yaml", "goal_constraints", "joint constraint"}},
            {"request: start missing",
             requestWith("start_state:\n  joint_state:\n    " + startPositions + "\n    " + startNames +
                             ":\n      frame_id: base_link\n",
                         ""),
             plan(kRobot, kScene, "bad.yaml"), 1, {"bad.yaml", "start_state.joint_state", "start joint state"}},
            {"request: unknown joint name in the start", requestWith(startNames, "name: [joint1, jointX]\n    header"),
             plan(kRobot, kScene, "bad.yaml"), 1, {"bad.yaml", "start_state.joint_state.name", "joint2"}},
            {"request: unknown joint name in the goal", requestWith("joint_name: joint2 ", "joint_name: jointZ"),
             plan(kRobot, kScene, "bad.yaml"), 1, {"bad.yaml", "goal_constraints[0].joint_constraints", "joint2"}},
            {"request: joint named twice", requestWith(startNames, "name: [joint1, joint1]\n    header"),
             plan(kRobot, kScene, "bad.yaml"), 1, {"bad.yaml", "start_state.joint_state.name[1]", "twice"}},
            {"request: fewer positions than names", requestWith(startPositions, "position: [0.5]"),
             plan(kRobot, kScene, "bad.yaml"), 1,
             {"bad.yaml", "start_state.joint_state.position", "one position per joint name"}},
            {"request: NaN start position", requestWith(startPositions, "position: [.nan, -0.3]"),
             plan(kRobot, kScene, "bad.yaml"), 1, {"bad.yaml", "start_state.joint_state.position[0]", "finite"}},
            {"request: infinite goal position", requestWith(goalJoint2, "position: -.inf"),
             plan(kRobot, kScene, "bad.yaml"), 1,
             {"bad.yaml", "goal_constraints[0].joint_constraints[1].position", "finite"}},
            {"request: negative goal tolerance",
             requestWith(goalJoint2, goalJoint2 + "\n        tolerance_above: -0.1"),
             plan(kRobot, kScene, "bad.yaml"), 1, {"bad.yaml", "tolerance_above", ">= 0"}},
            {"request: negative planning time",
             requestWith("allowed_planning_time: 5.00", "allowed_planning_time: -1"),
             plan(kRobot, kScene, "bad.yaml"), 1, {"bad.yaml", "allowed_planning_time", ">= 0"}},

            // ---- start and goal the planner cannot use: its answer (exit 3), with the reason in one line
            {"start outside the joint limits", requestWith(startPositions, "position: [5.0, -0.3]"),
             plan(kRobot, kScene, "bad.yaml"), 3, {"bad.yaml", "start_state.joint_state", "joint 'joint1' = 5"}},
            {"start in collision", requestWith(startPositions, "position: [1.5707963, 0.0]"),
             plan(kRobot, kScene, "bad.yaml"), 3, {"bad.yaml", "start_state.joint_state", "in contact"}},
            {"goal outside the joint limits", requestWith(goalJoint2, "position: 7.3"),
             plan(kRobot, kScene, "bad.yaml"), 3, {"bad.yaml", "goal_constraints", "joint 'joint2' = 7.3"}},
            {"goal in collision",
             requestWith("position: 2.6415 # 1.570796326794896619231321691639", "position: 1.5707963"),
             plan(kRobot, kScene, "bad.yaml"), 3, {"bad.yaml", "goal_constraints", "in contact"}},
            {"goal region outside the joint limits",
             requestWith(goalJoint2, "position: 4.0\n        tolerance_above: 0.1\n        tolerance_below: 0.1"),
             plan(kRobot, kScene, "bad.yaml"), 3,
             {"bad.yaml", "goal_constraints", "joint 'joint2' asks for [3.9, 4.1]"}},

            // ---- planners and their parameters
            {"unknown planner", {}, plus(plan(), {"--planner", "FastPlanner"}), 1, {"FastPlanner", "BurARAstar"}},
            {"unknown planner parameter", {}, plus(plan(), {"--planner", "RRTConnect", "--set", "speed=11"}), 1,
             {"--set speed", "a parameter of RRTConnect"}},
            {"epsilon < 1", {}, plus(plan(), {"--set", "epsilon=0.5"}), 1, {"--set epsilon", ">= 1", "0.5"}},
            {"epsilon NaN", {}, plus(plan(), {"--set", "epsilon=nan"}), 1, {"--set epsilon", "nan"}},
            {"zero primitive length", {}, plus(plan(), {"--set", "primitive_length=0"}), 1,
             {"--set primitive_length", "> 0"}},
            {"negative primitive length", {}, plus(plan(), {"--set", "primitive_length=-0.1"}), 1,
             {"--set primitive_length", "-0.1"}},
            {"negative state budget", {}, plus(plan(), {"--set", "max_states=-5"}), 1,
             {"--set max_states", "whole number", "-5"}},
            {"fractional goal sample count", {}, plus(plan(), {"--set", "goal_samples=2.5"}), 1,
             {"--set goal_samples", "whole number", "2.5"}},
            {"true/false parameter given a word", {}, plus(plan(), {"--set", "goal_connection=maybe"}), 1,
             {"--set goal_connection", "true or false", "maybe"}},
            {"zero planning time", {}, plus(plan(), {"--set", "planning_time=0"}), 1,
             {"--set planning_time", "> 0"}},
            {"negative repair time", {}, plus(plan(), {"--set", "repair_time=-1"}), 1, {"--set repair_time", ">= 0"}},
            {"OMPL planner parameter not a number", {}, plus(plan(), {"--planner", "RRTConnect", "--set", "range=far"}),
             1, {"--set range", "far"}},

            // ---- the command line
            {"time limit 0", {}, plus(plan(), {"--time", "0"}), 1, {"--time", "> 0"}},
            {"negative time limit", {}, plus(plan(), {"--time", "-1"}), 1, {"--time", "-1"}},
            {"infinite time limit", {}, plus(plan(), {"--time", "inf"}), 1, {"--time", "inf"}},
            {"time limit not a number", {}, plus(plan(), {"--time", "soon"}), 1, {"--time", "soon"}},
            {"--set without KEY=VALUE", {}, plus(plan(), {"--set", "epsilon"}), 2, {"--set", "KEY=VALUE"}},
            {"unknown option", {}, plus(plan(), {"--fast"}), 2, {"--fast"}},
            {"required option missing", {}, {"plan", "--robot", kRobot, "--scene", kScene}, 2, {"--request"}},
            {"unknown command", {}, {"solve"}, 2, {"solve"}},
            {"check: state of the wrong length", {}, {"check", "--robot", kRobot, "--scene", kScene, "--state", "0.5"},
             1, {"--state", "2 joint values", "got 1"}},
            {"check: NaN in the state", {}, {"check", "--robot", kRobot, "--scene", kScene, "--state", "0.5,nan"}, 1,
             {"--state", "'nan' is not a number"}},
            {"check: infinite joint value", {}, {"check", "--robot", kRobot, "--scene", kScene, "--state", "inf,0"},
             1, {"--state", "'inf'"}},

            // ---- benchmark configs
            {"bench: config file missing", {}, bench("missing.cfg"), 1, {"missing.cfg", "readable"}},
            {"bench: config path is a directory", {}, bench("."), 1, {"directory"}},
            {"bench: malformed line", configWith("[benchmark]\n", "[benchmark]\ntime limit\n"), bench("bad.cfg"), 1,
             {"bad.cfg:7", "key = value"}},
            {"bench: time limit 0", configWith("time_limit = 1", "time_limit = 0"), bench("bad.cfg"), 1,
             {"bad.cfg:7", "benchmark.time_limit", "> 0"}},
            {"bench: negative time limit", configWith("time_limit = 1", "time_limit = -2"), bench("bad.cfg"), 1,
             {"bad.cfg:7", "benchmark.time_limit", "-2"}},
            {"bench: memory limit NaN", configWith("run_count = 1", "run_count = 1\nmem_limit = nan"),
             bench("bad.cfg"), 1, {"bad.cfg:9", "benchmark.mem_limit", "finite"}},
            {"bench: zero runs", configWith("run_count = 1", "run_count = 0"), bench("bad.cfg"), 1,
             {"bad.cfg:8", "benchmark.run_count", ">= 1"}},
            {"bench: robot key missing", configWith("robot = robot.urdf\n", ""), bench("bad.cfg"), 1,
             {"bad.cfg", "problem.robot"}},
            {"bench: robot file missing", configWith("robot = robot.urdf", "robot = missing.urdf"), bench("bad.cfg"),
             1, {"bad.cfg:3", "problem.robot", "does not exist"}},
            {"bench: robot path too long", configWith("robot = robot.urdf", "robot = " + longName),
             bench("bad.cfg"), 1, {"bad.cfg:3", "problem.robot", "File name too long"}},
            {"bench: robot path is a directory", configWith("robot = robot.urdf", "robot = ."), bench("bad.cfg"), 1,
             {"bad.cfg:3", "problem.robot", "is a directory"}},
            {"bench: no planner", configWith("latticearastar =\nlatticearastar.epsilon = 10\n", ""),
             bench("bad.cfg"), 1, {"bad.cfg", "planner", "at least one planner"}},
            {"bench: unknown planner", configWith("latticearastar =", "fastplanner ="), bench("bad.cfg"), 1,
             {"bad.cfg:10", "planner.fastplanner"}},
            {"bench: unknown planner parameter", configWith("latticearastar.epsilon = 10", "rrtconnect.speed = 10"),
             bench("bad.cfg"), 1, {"bad.cfg:11", "planner.rrtconnect.speed", "range"}},
            {"bench: epsilon < 1", configWith("latticearastar.epsilon = 10", "latticearastar.epsilon = 0.9"),
             bench("bad.cfg"), 1, {"bad.cfg:11", "planner.latticearastar.epsilon", ">= 1"}},
            {"bench: bad scene behind a config",
             {{"bad.cfg", edited(kConfig, "scene = scene.yaml", "scene = bad.yaml")}, {"bad.yaml", "world: 3\n"}},
             bench("bad.cfg"), 1, {"bad.yaml", "world", "collision_objects"}},
            {"bench: runs not a number", {}, {"bench", kConfig, "--runs", "many"}, 2, {"--runs", "many"}},
            {"bench: output directory cannot be made", {}, {"bench", kConfig, "--out", kRobot + "/out"}, 1,
             {"robot.urdf/out", "--out"}},
            {"report: not a directory", {}, {"report", kRobot}, 1, {"robot.urdf", "directory"}},
        };
    }

    std::string markdownCell(std::string text)
    {
        std::string cell;
        for (const char c : text)
            cell += c == '|' ? std::string("\\|") : std::string(1, c);
        return cell;
    }

    std::string shown(const std::vector<std::string> &arguments)
    {
        std::string command = "burstar";
        for (const std::string &argument : arguments)
            command += " " + (argument.size() > 40 ? argument.substr(0, 12) + "...(" +
                                                        std::to_string(argument.size()) + " chars)"
                                                  : argument);
        return command;
    }

    /// Cuts very long messages (the list of every planner) for the table; the test itself sees them whole.
    std::string shortened(const std::string &line)
    {
        const std::size_t limit = 260;
        return line.size() <= limit ? line : line.substr(0, limit) + " ...";
    }

    class BadInputsCli : public burstar_test::TemporaryDirectoryTest
    {
    protected:
        /// Runs every row in a directory of its own; returns the table of docs/reliability.md.
        std::string runTable()
        {
            std::ostringstream table;
            table << "| # | bad input | command | exit | stderr |\n|---|---|---|---|---|\n";
            const std::vector<BadInput> rows = badInputs();
            for (std::size_t i = 0; i < rows.size(); ++i)
            {
                const BadInput &row = rows[i];
                SCOPED_TRACE("row " + std::to_string(i + 1) + ": " + row.what);
                const fs::path rowDir = dir_ / ("row" + std::to_string(i + 1));
                fs::create_directories(rowDir);
                std::map<std::string, std::string> files = validFiles();
                for (const auto &[name, text] : row.files)
                    files[name] = text;
                for (const auto &[name, text] : files)
                {
                    fs::create_directories((rowDir / name).parent_path());
                    std::ofstream((rowDir / name).string(), std::ios::binary) << text;
                }

                const CliResult result = runCliIn(rowDir.string(), row.arguments, 120.0);
                EXPECT_FALSE(result.hung) << "still running after 120 s";
                EXPECT_EQ(result.signal, 0) << "ended by signal " << result.signal << "\n" << result.err;
                EXPECT_NE(result.exitCode, 0);
                EXPECT_EQ(result.exitCode, row.exitCode) << result.err;

                const std::vector<std::string> lines = linesOf(result.err);
                const std::string command = row.arguments.empty() ? "" : row.arguments.front();
                const std::string ours = "burstar " + command + ": ";
                const auto ourLines = std::count_if(lines.begin(), lines.end(), [&](const std::string &line) {
                    return line.rfind(ours, 0) == 0 || line.rfind("burstar: ", 0) == 0;
                });
                EXPECT_EQ(lines.size(), 1u) << "stderr is not one line:\n" << result.err;
                EXPECT_EQ(ourLines, 1) << "no line of ours on stderr:\n" << result.err;
                const std::string message = lines.empty() ? "" : lines.front();
                for (const std::string &name : row.named)
                    EXPECT_NE(message.find(name), std::string::npos) << "does not name '" << name << "': " << message;
                if (row.exitCode == 3)
                    EXPECT_NE(result.out.find(row.what.rfind("start", 0) == 0 ? "\"Invalid start\""
                                                                             : "\"Invalid goal\""),
                              std::string::npos)
                        << result.out;

                std::string documented = message;
                for (std::size_t at; (at = documented.find(rowDir.string())) != std::string::npos;)
                    documented.replace(at, rowDir.string().size(), "$DIR");
                table << "| " << i + 1 << " | " << markdownCell(row.what) << " | `"
                      << markdownCell(shown(row.arguments)) << "` | " << result.exitCode << " | `"
                      << markdownCell(shortened(documented)) << "` |\n";
            }
            return table.str();
        }

    };

    std::string documentedTable()
    {
        const std::string text = readWholeFile(kDocument);
        const std::size_t begin = text.find(kTableBegin);
        const std::size_t end = text.find(kTableEnd);
        if (begin == std::string::npos || end == std::string::npos || end < begin)
            return "";
        const std::size_t first = text.find('\n', begin) + 1;
        return text.substr(first, end - first);
    }
}  // namespace

TEST_F(BadInputsCli, EachExitsWithItsCodeAndOneLineNamingFileAndField)
{
    const std::string table = runTable();
    if (const char *path = std::getenv("BURSTAR_BAD_INPUTS_TABLE"))
    {
        std::ofstream(path) << table;
        return;
    }
    // The committed table shows what the tool prints today (scripts/bad_inputs_table.sh writes it anew).
    EXPECT_EQ(documentedTable(), table) << "docs/reliability.md's table of bad inputs is out of date: run "
                                           "scripts/bad_inputs_table.sh";
}
