#pragma once

#include <atomic>
#include <memory>
#include <utility>
#include <vector>

#include <ompl/base/StateValidityChecker.h>

#include "burstar/collision/clearance_provider.h"
#include "burstar/collision/sphere_hierarchy.h"
#include "burstar/collision/voxel_distance_field.h"
#include "burstar/problem/joint_vector.h"
#include "burstar/robot/robot_model.h"
#include "burstar/scene/scene.h"

namespace burstar
{
    /// The authors' collision model, emulated (docs/algorithm.md, `clearance_model = voxel`): the robot as
    /// spheres against a VoxelDistanceField of the scene, as their SMPL code checks it.
    ///
    /// - Robot geometry: every sphere of every link; a box or cylinder counts as its bounding sphere.
    /// - Validity (isValid): within bounds, and each link's sphere tree (SphereHierarchy) clear, SMPL's way: a
    ///   tree node is clear when the field at its centre is at least its radius; a node that is not clear is
    ///   looked into, down to the spheres, and a sphere that is not clear is a collision. Self-collision is
    ///   not checked (the authors' scenes allow every link pair).
    /// - Clearance (clearance, computeClearance): the minimum over all spheres, the fixed base's included, of
    ///   field(centre) - radius; 0 as soon as one sphere reads below its radius. Any further margin (the
    ///   authors' one voxel) is the caller's (BurARAstar's clearance_offset). The enclosing radii reported
    ///   are RobotModel's, distances to the joint axes; no per-link profile. A query costs one field lookup
    ///   per sphere and never stops early.
    ///
    /// Thread-safe: all state is const, work memory is per thread.
    class VoxelClearanceChecker : public ompl::base::StateValidityChecker, public ClearanceProvider
    {
    public:
        /// The state space of si must map to the robot's joints in chain order. The field covers the box
        /// [minCorner, maxCorner] of the robot's root frame.
        VoxelClearanceChecker(const ompl::base::SpaceInformationPtr &si, std::shared_ptr<const RobotModel> robot,
                              const Scene &scene, const Eigen::Vector3d &minCorner,
                              const Eigen::Vector3d &maxCorner, const VoxelDistanceField::Options &field = {});
        ~VoxelClearanceChecker() override;

        bool isValid(const ompl::base::State *state) const override;
        double clearance(const ompl::base::State *state) const override;
        bool computeClearance(const ompl::base::State *state, ClearanceReport &report,
                              double stopBelow = -std::numeric_limits<double>::infinity()) const override;

        /// The same on joint vectors in chain order (no bounds check).
        bool isCollisionFree(const double *q) const;
        double clearance(const double *q) const;

        const RobotModel &robot() const { return *robot_; }
        const VoxelDistanceField &field() const { return field_; }
        const JointVectorMap &jointMap() const { return map_; }

        /// The box a field covers when none is given: centred at the root frame's origin, every point the robot
        /// can reach grown by the field's distance cap, in whole cells (so that cell centres lie on multiples of
        /// the cell side, as in the authors' box [-1, 1]^3, and the field's border never counts). Min, max.
        static std::pair<Eigen::Vector3d, Eigen::Vector3d> defaultWorkspace(const RobotModel &robot,
                                                                           const VoxelDistanceField::Options &field);

        std::size_t distanceQueries() const { return distanceQueries_.load(std::memory_order_relaxed); }
        std::size_t collisionChecks() const { return collisionChecks_.load(std::memory_order_relaxed); }

    private:
        struct LinkSpheres
        {
            int link;
            std::vector<Eigen::Vector3d> centres;  ///< in the link's frame
            std::vector<double> radii;
            SphereHierarchy tree;
        };
        struct Work;  // a thread's robot placement: joint values, link poses, which links are known clear

        Work &work() const;
        const double *jointVector(const ompl::base::State *state) const;
        // Places the robot at q: forward kinematics of the links the joints that changed since the thread's
        // last placement move (the edges of a lattice move one joint), forgetting what is known of them.
        void place(const double *q) const;
        bool treesClear() const;
        double sphereClearance() const;

        std::shared_ptr<const RobotModel> robot_;
        JointVectorMap map_;
        VoxelDistanceField field_;
        std::vector<LinkSpheres> links_;
        std::uint64_t id_;  ///< tells this checker's work memory from another's in a thread
        mutable std::atomic<std::size_t> distanceQueries_{0};
        mutable std::atomic<std::size_t> collisionChecks_{0};
    };
}  // namespace burstar
