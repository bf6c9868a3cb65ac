#pragma once

#include <string>
#include <utility>
#include <vector>

#include <Eigen/Geometry>

#include "burstar/robot/kinematic_chain.h"
#include "burstar/robot/shape.h"

namespace burstar
{
    enum class JointType
    {
        Revolute,
        Continuous,
        Prismatic
    };

    /// One actuated joint of the planning chain, in chain order (root to tip).
    struct Joint
    {
        std::string name;
        JointType type{JointType::Revolute};
        Eigen::Vector3d axis{Eigen::Vector3d::UnitZ()};  ///< unit axis in the joint's own frame
        double lower{0.0};                               ///< position limits; +-pi for continuous joints
        double upper{0.0};
        int link{-1};  ///< index of the child link, whose frame is the joint frame after the joint's motion

        bool wraps() const { return type == JointType::Continuous; }
    };

    /// One rigid body: a URDF link. Its pose is pose(parent) * origin * motion(joint, q_joint), where origin is
    /// the URDF joint origin that attaches it to its parent. Links are stored parents first.
    struct Link
    {
        std::string name;
        int parent{-1};                                            ///< -1 for the root link
        Eigen::Isometry3d origin{Eigen::Isometry3d::Identity()};  ///< parent frame -> this link's joint frame
        int joint{-1};  ///< index into RobotModel::joints() of the joint that moves it, -1 if attached rigidly
        std::vector<Shape> shapes;  ///< collision geometry in this link's frame
    };

    /// A serial chain of actuated joints inside a tree of rigid links, loaded from URDF (and optionally SRDF).
    /// Links off the chain are carried along rigidly; joints off the chain are frozen at a default position.
    /// Immutable once built and safe to share between threads.
    class RobotModel
    {
    public:
        RobotModel(std::string name, std::vector<Link> links, std::vector<Joint> joints,
                   std::vector<std::pair<int, int>> disabledCollisions = {});

        const std::string &name() const { return name_; }
        const std::vector<Link> &links() const { return links_; }
        const std::vector<Joint> &joints() const { return joints_; }
        std::size_t dof() const { return joints_.size(); }
        std::size_t linkCount() const { return links_.size(); }

        /// Index of the link or joint with that name, -1 if there is none.
        int linkIndex(const std::string &name) const;
        int jointIndex(const std::string &name) const;

        /// World (root-frame) pose of every link at configuration q (dof() values). poses must hold
        /// linkCount() entries; nothing is allocated.
        void forwardKinematics(const double *q, Eigen::Isometry3d *poses) const { chain_.forward(q, poses); }
        std::vector<Eigen::Isometry3d> forwardKinematics(const std::vector<double> &q) const;
        /// The chain behind forwardKinematics, also incrementally (KinematicChain::update).
        const KinematicChain &kinematics() const { return chain_; }

        /// True when joint j's motion moves link k (k lies in the subtree below joint j).
        bool moves(std::size_t joint, std::size_t link) const { return moves_[joint * links_.size() + link]; }

        /// Link pairs whose self-collision is checked: both have geometry, the pair is not disabled, and they lie
        /// on different rigid bodies that are not parent and child. A rigid body is a set of links joined by fixed
        /// (or frozen) joints, so a pair is skipped when no chain joint moves one relative to the other, or when a
        /// single chain joint joins their bodies (those touch at the joint by construction).
        const std::vector<std::pair<int, int>> &selfCollisionPairs() const { return selfPairs_; }

        /// Per-joint enclosing radii at configuration q from link poses computed by forwardKinematics.
        /// jointRadii[j] bounds how far any point of the geometry joint j moves travels per unit of joint j's
        /// motion (revolute: its largest distance from joint j's axis; prismatic: 1). linkRadii, when not
        /// null, receives dof() x linkCount() values row-major: the same bound for link k alone (0 where joint
        /// j does not move link k).
        void enclosingRadii(const Eigen::Isometry3d *poses, double *jointRadii, double *linkRadii = nullptr) const;

    private:
        std::string name_;
        std::vector<Link> links_;
        std::vector<Joint> joints_;
        std::vector<char> moves_;
        std::vector<std::pair<int, int>> selfPairs_;
        KinematicChain chain_;  // made once the links and joints have passed their checks
    };
}  // namespace burstar
