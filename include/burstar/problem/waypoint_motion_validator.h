#pragma once

#include <utility>
#include <vector>

#include <ompl/base/MotionValidator.h>
#include <ompl/base/SpaceInformation.h>

#include "burstar/problem/joint_vector.h"
#include "burstar/robot/robot_model.h"

namespace burstar
{
    class VoxelClearanceChecker;

    /// The authors' edge check, emulated (docs/algorithm.md, `edge_check = waypoint`): a motion is checked at
    /// ceil(sum_j c_j |dq_j| / step) + 1 evenly spaced waypoints, both ends included (at least 2; none for a
    /// motion of length 0), each with the space information's validity checker; c_j bounds how far the robot's
    /// spheres move per radian of joint j (per metre for a prismatic joint: 1). With step 0.05 m, as in the
    /// authors' SMPL code, no sphere moves more than 5 cm between two waypoints, whatever lies between them.
    ///
    /// c_j is SMPL's motion bound (motionBounds): |centre| + radius of the sphere MR_j, in joint j's frame,
    /// that holds the root sphere of joint j's link (its SphereHierarchy) and the MR sphere of the next joint
    /// swept over that joint's whole range (2-degree samples), the centroid of these as its centre.
    ///
    /// Waypoints are checked in SMPL's order: with more than five, every fifth from the first, then every
    /// fifth from the second, and so on; otherwise in order. The answer does not depend on the order.
    class WaypointMotionValidator : public ompl::base::MotionValidator
    {
    public:
        /// The state space of si must map to the robot's joints in chain order.
        WaypointMotionValidator(const ompl::base::SpaceInformationPtr &si, const RobotModel &robot,
                                double step = 0.05);

        bool checkMotion(const ompl::base::State *s1, const ompl::base::State *s2) const override;
        bool checkMotion(const ompl::base::State *s1, const ompl::base::State *s2,
                         std::pair<ompl::base::State *, double> &lastValid) const override;

        /// The number of waypoints the motion between joint vectors a and b (chain order) is checked at.
        std::size_t waypointCount(const double *a, const double *b) const;
        const std::vector<double> &jointBounds() const { return bounds_; }
        double step() const { return step_; }

        /// SMPL's per-joint sphere motion bounds c_j of a robot, chain order.
        static std::vector<double> motionBounds(const RobotModel &robot);

    private:
        struct Work;
        Work &work() const;
        // Joint values of waypoint i of count on the way from a by difference, into the thread's values.
        void waypoint(const double *a, const double *difference, std::size_t i, std::size_t count) const;
        // Whether that waypoint is valid: the voxel checker on the values when there is one, else isValid.
        bool waypointValid(const double *a, const double *difference, std::size_t i, std::size_t count,
                           const VoxelClearanceChecker *voxels) const;
        // The space information's checker when it is exactly a VoxelClearanceChecker, else null.
        const VoxelClearanceChecker *voxelChecker() const;

        JointVectorMap map_;
        std::vector<double> bounds_;
        double step_;
    };
}  // namespace burstar
