#pragma once

#include <atomic>
#include <memory>

#include <Eigen/Geometry>
#include <fcl/geometry/collision_geometry.h>
#include <ompl/base/StateValidityChecker.h>

#include "burstar/collision/clearance_provider.h"
#include "burstar/robot/mesh.h"

namespace burstar
{
    /// A rigid robot mesh among a static world mesh, as OMPL.app plans for it: the validity checker and the
    /// clearance extension on an SE2StateSpace (the robot posed at (x, y, 0) turned by theta about z) or an
    /// SE3StateSpace. Both meshes are FCL BVHModel<OBBRSS>; the robot's vertices are in its body frame (the
    /// caller shifts them, e.g. OMPL.app's vertex centroid to the origin), the world's in the world frame.
    ///
    /// Validity is OMPL.app's: within the space's bounds and no contact between the two surfaces. FCL sees
    /// surfaces only, so a robot entirely inside a closed part of the world is valid, as in OMPL.app.
    ///
    /// Joints, in JointVectorMap order: SE2 = [x, y, theta], SE3 = [x, y, z, yaw, pitch, roll] (euler_angles.h).
    /// Translations have radius 1; a rotation dimension the largest distance of a robot vertex from its axis
    /// through the body origin (exact: the distance to a line is convex, so it peaks at a vertex).
    /// Thread-safe: the geometry is const, FCL requests and results live on the stack of each call.
    class RigidBodyChecker : public ompl::base::StateValidityChecker, public ClearanceProvider
    {
    public:
        struct Options
        {
            /// Taken off every clearance. FCL 0.7's mesh-mesh distance is exact on triangles (no GJK), but it
            /// computes in doubles on coordinates of OMPL.app's size (hundreds): a margin of 1e-9 of the
            /// world's bounding-box diagonal covers its rounding. Negative: that default.
            double margin{-1.0};
        };

        /// The state space of si must be an SE2StateSpace or an SE3StateSpace (ompl::Exception otherwise).
        RigidBodyChecker(const ompl::base::SpaceInformationPtr &si, std::shared_ptr<const Mesh> robot,
                         std::shared_ptr<const Mesh> world);
        RigidBodyChecker(const ompl::base::SpaceInformationPtr &si, std::shared_ptr<const Mesh> robot,
                         std::shared_ptr<const Mesh> world, Options options);
        ~RigidBodyChecker() override;

        /// Within bounds and no robot-world contact.
        bool isValid(const ompl::base::State *state) const override;
        /// The robot-world surface distance minus margin(), 0 in contact (FCL reports no depth).
        double clearance(const ompl::base::State *state) const override;

        /// Never stops early (report.stoppedEarly stays false): one mesh-mesh distance gives the whole answer.
        /// Out of bounds the state is invalid with clearance 0.
        bool computeClearance(const ompl::base::State *state, ClearanceReport &report,
                              double stopBelow = -std::numeric_limits<double>::infinity()) const override;
        /// The rotation dimensions: SE2's theta, SE3's yaw, pitch and roll.
        bool isRevolute(std::size_t dimension) const override;
        /// SE2: true with no coupling (the radius about z through the body origin does not depend on any
        /// coordinate, and OMPL's SE2 interpolation is componentwise, so the straight line in (x, y, theta) is
        /// the motion OMPL checks). SE3: false (a straight line in Euler angles is not OMPL's slerp).
        bool jointCoupling(JointCoupling &coupling) const override;

        /// The robot's body-to-world transform at state.
        Eigen::Isometry3d pose(const ompl::base::State *state) const;
        bool planar() const { return planar_; }
        std::size_t dimensions() const { return planar_ ? 3 : 6; }
        double margin() const { return margin_; }
        const Mesh &robotMesh() const { return *robot_; }
        const Mesh &worldMesh() const { return *world_; }

        std::size_t collisionChecks() const { return collisionChecks_.load(std::memory_order_relaxed); }
        std::size_t distanceQueries() const { return distanceQueries_.load(std::memory_order_relaxed); }
        void resetCounters() const;

    private:
        bool contact(const Eigen::Isometry3d &pose) const;
        /// The surface distance at pose, 0 in contact; sets inContact.
        double distance(const Eigen::Isometry3d &pose, bool &inContact) const;
        void fillRadii(const Eigen::Isometry3d &pose, std::vector<double> &radii) const;

        std::shared_ptr<const Mesh> robot_;
        std::shared_ptr<const Mesh> world_;
        std::shared_ptr<const fcl::CollisionGeometryd> robotModel_;
        std::shared_ptr<const fcl::CollisionGeometryd> worldModel_;
        bool planar_{true};
        double margin_{0.0};
        double contactCheckBelow_{0.0};  ///< FCL's contact test decides distances below this (kContactCheck)
        double planarRadius_{0.0};  ///< SE2: the largest vertex distance from the body's z axis
        double bodyRadius_{0.0};  ///< the farthest robot vertex from the body origin
        mutable std::atomic<std::size_t> collisionChecks_{0};
        mutable std::atomic<std::size_t> distanceQueries_{0};
    };
}  // namespace burstar
