#pragma once

#include <memory>
#include <vector>

#include <Eigen/Geometry>
#include <ompl/base/SpaceInformation.h>

#include "burstar/collision/clearance_provider.h"
#include "burstar/problem/joint_vector.h"
#include "burstar/robot/robot_model.h"

namespace burstar
{
    /// The authors' enclosing radii (their planar formula, as RPMPLv2's; docs/algorithm.md, `radii = authors`):
    /// skeleton points p_1 .. p_n, the centre of the first sphere of each chain joint's link (its origin when
    /// it has none), and p_n+1, the centre of the last sphere of the last link; r_k the radius of the first
    /// sphere of link k (0 without one). Then
    ///
    ///   R_i = max over j = i+1 .. n+1 of ( |p_j - p_i| + r_(j-1) ).
    ///
    /// Point distances between skeleton points, not distances to the joint axes: a valid bound for arms whose
    /// axes are parallel and whose geometry lies on the skeleton (the paper's planar arms, where they equal
    /// burstar's axis radii), not in general (offset geometry is missed).
    class SkeletonRadii
    {
    public:
        explicit SkeletonRadii(const RobotModel &robot);

        /// radii[j] for every chain joint, from link poses made by RobotModel::forwardKinematics.
        void compute(const Eigen::Isometry3d *poses, double *radii) const;

    private:
        struct Point
        {
            int link;
            Eigen::Vector3d local;  ///< in the link's frame
        };
        std::vector<Point> points_;   ///< n + 1 skeleton points
        std::vector<double> radius_;  ///< per chain link: the radius of its first sphere
    };

    /// A ClearanceProvider that answers as another one but reports SkeletonRadii as the joint radii.
    class SkeletonRadiiProvider : public ClearanceProvider
    {
    public:
        /// inner and robot must outlive this provider; map maps the inner provider's states to joint vectors.
        SkeletonRadiiProvider(const ClearanceProvider &inner, std::shared_ptr<const RobotModel> robot,
                              const ompl::base::StateSpacePtr &space);

        bool computeClearance(const ompl::base::State *state, ClearanceReport &report,
                              double stopBelow = -std::numeric_limits<double>::infinity()) const override;

    private:
        const ClearanceProvider &inner_;
        std::shared_ptr<const RobotModel> robot_;
        JointVectorMap map_;
        SkeletonRadii radii_;
    };
}  // namespace burstar
