#pragma once

// One FCL distance or contact query between two placed geometries: the pairs that the closed-form kernels
// (distance_kernels.h) do not cover. Request and result live on the stack, so that threads share nothing but
// the const geometry.

#include <algorithm>
#include <memory>

#include <Eigen/Geometry>
#include <fcl/narrowphase/collision.h>
#include <fcl/narrowphase/distance.h>

#include "burstar/robot/mesh.h"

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

    /// FCL sees a mesh as its surface only. Two shapes whose surfaces do not meet still overlap when one lies
    /// inside the other; with a closed mesh outside, one point of each connected part of the inner shape decides
    /// (its origin for a primitive, which is connected and holds its origin; Mesh::partVertices for a mesh).
    /// outer, inner: the shapes' meshes, nullptr for primitives. An open mesh holds nothing: a shape within an
    /// open mesh is free until it touches a triangle.
    inline bool holds(const Mesh *outer, const Eigen::Isometry3d &outerPose, const Mesh *inner,
                      const Eigen::Isometry3d &innerPose, Eigen::Vector3d &witness)
    {
        if (!outer || !outer->closed())
            return false;
        const Eigen::Isometry3d innerToOuter = outerPose.inverse() * innerPose;
        if (!inner)
        {
            witness = innerPose.translation();
            return outer->contains(innerToOuter.translation());
        }
        for (const std::uint32_t v : inner->partVertices())
            if (outer->contains(innerToOuter * inner->vertices()[v]))
            {
                witness = innerPose * inner->vertices()[v];
                return true;
            }
        return false;
    }

    /// Either shape inside the other (see holds); only pairs with a mesh need asking.
    inline bool nested(const Mesh *meshA, const Eigen::Isometry3d &poseA, const Mesh *meshB,
                       const Eigen::Isometry3d &poseB, Eigen::Vector3d &witness)
    {
        return (meshA || meshB) &&
               (holds(meshA, poseA, meshB, poseB, witness) || holds(meshB, poseB, meshA, poseA, witness));
    }

    /// fclDistance for shapes that may be meshes: 0 when they touch or one lies inside the other, never a
    /// positive clearance inside a solid. FCL 0.7 gives intersecting meshes no negative distance, only a tiny
    /// positive one (1e-322 has been seen): below kMeshContactCheck its collision test decides.
    inline double solidDistance(const fcl::CollisionGeometryd &a, const Eigen::Isometry3d &poseA, const Mesh *meshA,
                                const fcl::CollisionGeometryd &b, const Eigen::Isometry3d &poseB, const Mesh *meshB,
                                double tolerance, Eigen::Vector3d &onA, Eigen::Vector3d &onB)
    {
        constexpr double kMeshContactCheck = 1e-6;
        const double distance = fclDistance(a, poseA, b, poseB, tolerance, onA, onB);
        if (distance <= 0.0 || (!meshA && !meshB))
            return distance;
        if (distance < kMeshContactCheck && fclContact(a, poseA, b, poseB))
            return 0.0;
        if (nested(meshA, poseA, meshB, poseB, onA))
        {
            onB = onA;
            return 0.0;
        }
        return distance;
    }

    /// fclContact for shapes that may be meshes: contact also when one lies inside the other.
    inline bool solidContact(const fcl::CollisionGeometryd &a, const Eigen::Isometry3d &poseA, const Mesh *meshA,
                             const fcl::CollisionGeometryd &b, const Eigen::Isometry3d &poseB, const Mesh *meshB)
    {
        Eigen::Vector3d witness;
        return fclContact(a, poseA, b, poseB) || nested(meshA, poseA, meshB, poseB, witness);
    }
}  // namespace burstar
