#pragma once

// One FCL distance or contact query between two placed geometries: the pairs that the closed-form kernels
// (distance_kernels.h) do not cover. Request and result live on the stack, so that threads share nothing but
// the const geometry.

#include <algorithm>
#include <memory>

#include <Eigen/Geometry>
#include <fcl/narrowphase/collision.h>
#include <fcl/narrowphase/distance.h>

namespace burstar
{
    using FclGeometry = std::shared_ptr<const fcl::CollisionGeometry<double>>;

    /// Without signed distance FCL reports contact as -1, which is clamped to 0.
    inline double fclDistance(const fcl::CollisionGeometryd &a, const Eigen::Isometry3d &poseA,
                              const fcl::CollisionGeometryd &b, const Eigen::Isometry3d &poseB, double tolerance,
                              Eigen::Vector3d &onA, Eigen::Vector3d &onB)
    {
        const fcl::DistanceRequestd request(true, false, 0.0, 0.0, tolerance, fcl::GST_LIBCCD);
        fcl::DistanceResultd result;
        fcl::distance(&a, poseA, &b, poseB, request, result);
        onA = result.nearest_points[0];
        onB = result.nearest_points[1];
        return std::max(result.min_distance, 0.0);
    }

    inline bool fclContact(const fcl::CollisionGeometryd &a, const Eigen::Isometry3d &poseA,
                           const fcl::CollisionGeometryd &b, const Eigen::Isometry3d &poseB)
    {
        const fcl::CollisionRequestd request(1, false, 1, false, true, fcl::GST_LIBCCD);
        fcl::CollisionResultd result;
        return fcl::collide(&a, poseA, &b, poseB, request, result) > 0;
    }
}  // namespace burstar
