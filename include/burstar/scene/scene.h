#pragma once

#include <map>
#include <string>
#include <vector>

#include "burstar/robot/shape.h"

namespace burstar
{
    /// One primitive or mesh of a world collision object, posed in the planning frame (the robot's root frame).
    struct Obstacle
    {
        std::string id;  ///< the collision object's id; several primitives may share it
        Shape shape;
    };

    /// MoveIt's allowed collision matrix: pairs of names (links or object ids) allowed to touch.
    class AllowedCollisionMatrix
    {
    public:
        /// Sets the entry of the pair in both orders.
        void allow(const std::string &a, const std::string &b, bool allowed = true);
        /// MoveIt's default entry for name: it decides the pairs with name that have no entry of their own.
        void setDefault(const std::string &name, bool allowed);
        /// The pair's entry when there is one. Otherwise the default entries decide as in MoveIt: the one default
        /// when only one name has one, both must allow when both have one; with neither, the pair is not allowed.
        bool allowed(const std::string &a, const std::string &b) const;
        bool empty() const { return entries_.empty() && defaults_.empty(); }

    private:
        std::map<std::pair<std::string, std::string>, bool> entries_;
        std::map<std::string, bool> defaults_;
    };

    /// A MoveIt PlanningScene as far as planning needs it: the world's obstacles and the ACM.
    struct Scene
    {
        std::string name;
        std::vector<Obstacle> obstacles;
        AllowedCollisionMatrix acm;
    };

    /// One joint of a joint-space goal: the goal region is position - below <= q <= position + above.
    struct JointGoal
    {
        std::string joint;
        double position{0.0};
        double toleranceAbove{0.0};
        double toleranceBelow{0.0};
    };

    /// A MoveIt MotionPlanRequest as far as planning needs it.
    struct PlanRequest
    {
        std::string group;
        std::vector<std::string> startNames;  ///< start_state.joint_state, in file order
        std::vector<double> startPositions;
        std::vector<JointGoal> goal;  ///< the first goal constraint's joint constraints
        double allowedPlanningTime{0.0};  ///< seconds; 0 when the file gives none
        /// workspace_parameters: min_corner x, y, z then max_corner x, y, z; empty when the file gives none.
        std::vector<double> workspace;
    };

    /// Read a MoveIt PlanningScene / MotionPlanRequest YAML file. Throws InputError naming the file and the field.
    Scene loadScene(const std::string &path);
    PlanRequest loadRequest(const std::string &path);
    Scene parseScene(const std::string &yaml, const std::string &name = "<scene>");
    PlanRequest parseRequest(const std::string &yaml, const std::string &name = "<request>");
}  // namespace burstar
