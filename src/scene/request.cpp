#include <set>

#include "burstar/error.h"
#include "burstar/scene/scene.h"
#include "yaml_field.h"

namespace burstar
{
    namespace
    {
        using yaml_input::Field;

        std::string readJointName(const Field &field)
        {
            const std::string name = field.text();
            if (name.empty())
                field.expected("a joint name");
            return name;
        }

        void readStartState(const Field &document, PlanRequest &request)
        {
            // MoveIt would fall back to the current robot state; a file-based planner has none, so the start
            // must be spelled out.
            const Field jointState = document["start_state"]["joint_state"];
            if (!jointState.present())
                jointState.expected("the start joint state (a map with name and position lists)");
            jointState.requireMap("the start joint state (a map with name and position lists)");

            const Field namesField = jointState["name"];
            const Field positionsField = jointState["position"];
            const std::vector<Field> names = namesField.elements("a list of joint names");
            const std::vector<Field> positions = positionsField.elements("a list of joint positions");
            if (names.empty())
                namesField.expected("at least one joint name");
            if (positions.size() != names.size())
                positionsField.fail("expected one position per joint name (" + std::to_string(names.size()) +
                                    " names, " + std::to_string(positions.size()) + " positions)");

            std::set<std::string> seen;
            for (std::size_t index = 0; index < names.size(); ++index)
            {
                const std::string name = readJointName(names[index]);
                if (!seen.insert(name).second)
                    names[index].fail("joint '" + name + "' is named twice (expected each joint once)");
                request.startNames.push_back(name);
                request.startPositions.push_back(positions[index].number());
            }
        }

        void rejectNonJointConstraints(const Field &goal)
        {
            for (const char *key : {"position_constraints", "orientation_constraints", "visibility_constraints"})
                if (!goal[key].optionalElements("a list of constraints").empty())
                    goal[key].fail("only joint-space goals are supported (expected joint_constraints only)");
        }

        void readGoal(const Field &document, PlanRequest &request)
        {
            const Field goalsField = document["goal_constraints"];
            const std::vector<Field> goals = goalsField.optionalElements("a list of goal constraints");
            for (const Field &goal : goals)
            {
                goal.requireMap("a goal constraint (a map with joint_constraints)");
                rejectNonJointConstraints(goal);
            }
            const std::vector<Field> joints =
                goals.empty() ? std::vector<Field>{}
                              : goals.front()["joint_constraints"].optionalElements("a list of joint constraints");
            if (joints.empty())
                goalsField.fail("expected at least one joint constraint");

            // MoveIt accepts any one of several goal constraints; planning to the first is a valid answer.
            std::set<std::string> seen;
            for (const Field &joint : joints)
            {
                joint.requireMap("a joint constraint (a map with joint_name and position)");
                JointGoal goal;
                goal.joint = readJointName(joint["joint_name"]);
                if (!seen.insert(goal.joint).second)
                    joint["joint_name"].fail("joint '" + goal.joint +
                                             "' is constrained twice (expected each joint once)");
                goal.position = joint["position"].number();
                const Field above = joint["tolerance_above"];
                const Field below = joint["tolerance_below"];
                goal.toleranceAbove = above.present() ? above.nonNegativeNumber() : 0.0;
                goal.toleranceBelow = below.present() ? below.nonNegativeNumber() : 0.0;
                request.goal.push_back(goal);
            }
        }

        // The workspace box, which the authors' voxel distance field covers (ARA* planners' `workspace`).
        void readWorkspace(const Field &document, PlanRequest &request)
        {
            const Field workspace = document["workspace_parameters"];
            if (!workspace.present())
                return;
            workspace.requireMap("workspace parameters (a map with min_corner and max_corner)");
            std::vector<double> box;
            for (const char *key : {"min_corner", "max_corner"})
            {
                const std::vector<Field> corner = workspace[key].elements("a corner [x, y, z]");
                if (corner.size() != 3)
                    workspace[key].fail("expected a corner [x, y, z] (3 numbers, got " +
                                        std::to_string(corner.size()) + ")");
                for (const Field &value : corner)
                    box.push_back(value.number());
            }
            for (int axis = 0; axis < 3; ++axis)
                if (!(box[std::size_t(axis)] < box[std::size_t(axis) + 3]))
                    workspace["max_corner"].fail("expected max_corner above min_corner on every axis");
            request.workspace = box;
        }

        // planner_id, num_planning_attempts, the scaling factors, path_constraints and trajectory_constraints
        // are not read: the planner has no use for them.
        PlanRequest readRequest(const Field &document)
        {
            document.requireMap("a MoveIt MotionPlanRequest (a map with start_state and goal_constraints)");
            PlanRequest request;
            request.group = document["group_name"].textOr("");
            const Field time = document["allowed_planning_time"];
            request.allowedPlanningTime = time.present() ? time.nonNegativeNumber() : 0.0;
            readStartState(document, request);
            readGoal(document, request);
            readWorkspace(document, request);
            return request;
        }
    }  // namespace

    PlanRequest loadRequest(const std::string &path)
    {
        return yaml_input::withInputErrors(
            path, [&] { return readRequest(Field(yaml_input::loadFile(path), path, "")); });
    }

    PlanRequest parseRequest(const std::string &yaml, const std::string &name)
    {
        return yaml_input::withInputErrors(
            name, [&] { return readRequest(Field(yaml_input::parseText(yaml, name), name, "")); });
    }
}  // namespace burstar
