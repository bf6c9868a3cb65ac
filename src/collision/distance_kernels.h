#pragma once

// Closed-form distances from a point to solid primitives. A sphere's distance is the point's distance minus its
// radius, so these are the whole robot-sphere kernels. Inside a solid the distance is 0. The squared forms let the
// hot loops compare against (best + radius)^2 and take a square root only when a pair improves the best.

#include <algorithm>
#include <cmath>

#include <Eigen/Core>

// For the per-sphere loops: inlined, a closed-form kernel costs a few instructions per (sphere, obstacle), and
// GCC's heuristics alone leave some of them out of line once a caller grows. BURSTAR_FLATTEN on a loop inlines
// everything it calls that is not BURSTAR_NOINLINE.
#define BURSTAR_ALWAYS_INLINE __attribute__((always_inline))
#define BURSTAR_FLATTEN __attribute__((flatten))
#define BURSTAR_NOINLINE __attribute__((noinline))

namespace burstar::kernels
{
    /// Box given by the rotation that takes world vectors into its frame, its centre and half side lengths.
    inline double pointBoxSquaredDistance(const Eigen::Vector3d &point, const Eigen::Matrix3d &worldToLocal,
                                          const Eigen::Vector3d &centre, const Eigen::Vector3d &halfExtents)
    {
        const Eigen::Vector3d local = worldToLocal * (point - centre);
        return (local.cwiseAbs() - halfExtents).cwiseMax(0.0).squaredNorm();
    }

    /// The same for a box whose axes are the world's (common in hand-made scenes): no rotation to apply.
    inline double pointAlignedBoxSquaredDistance(const Eigen::Vector3d &point, const Eigen::Vector3d &centre,
                                                 const Eigen::Vector3d &halfExtents)
    {
        return ((point - centre).cwiseAbs() - halfExtents).cwiseMax(0.0).squaredNorm();
    }

    inline double pointBoxDistance(const Eigen::Vector3d &point, const Eigen::Matrix3d &worldToLocal,
                                   const Eigen::Vector3d &centre, const Eigen::Vector3d &halfExtents)
    {
        return std::sqrt(pointBoxSquaredDistance(point, worldToLocal, centre, halfExtents));
    }

    inline Eigen::Vector3d closestPointOnBox(const Eigen::Vector3d &point, const Eigen::Matrix3d &worldToLocal,
                                             const Eigen::Vector3d &centre, const Eigen::Vector3d &halfExtents)
    {
        const Eigen::Vector3d local = worldToLocal * (point - centre);
        const Eigen::Vector3d clamped = local.cwiseMax(-halfExtents).cwiseMin(halfExtents);
        return centre + worldToLocal.transpose() * clamped;
    }

    inline double pointSphereDistance(const Eigen::Vector3d &point, const Eigen::Vector3d &centre, double radius)
    {
        return std::max((point - centre).norm() - radius, 0.0);
    }

    inline double pointSphereSquaredDistance(const Eigen::Vector3d &point, const Eigen::Vector3d &centre,
                                             double radius)
    {
        const double distance = pointSphereDistance(point, centre, radius);
        return distance * distance;
    }

    inline Eigen::Vector3d closestPointOnSphere(const Eigen::Vector3d &point, const Eigen::Vector3d &centre,
                                                double radius)
    {
        const Eigen::Vector3d offset = point - centre;
        const double length = offset.norm();
        if (length <= radius)
            return point;
        return centre + offset * (radius / length);
    }

    /// Solid cylinder about its local z axis, centred at its origin.
    inline double pointCylinderSquaredDistance(const Eigen::Vector3d &point, const Eigen::Matrix3d &worldToLocal,
                                               const Eigen::Vector3d &centre, double radius, double halfLength)
    {
        const Eigen::Vector3d local = worldToLocal * (point - centre);
        const double radial = std::max(std::sqrt(local.x() * local.x() + local.y() * local.y()) - radius, 0.0);
        const double axial = std::max(std::abs(local.z()) - halfLength, 0.0);
        return radial * radial + axial * axial;
    }

    inline double pointCylinderDistance(const Eigen::Vector3d &point, const Eigen::Matrix3d &worldToLocal,
                                        const Eigen::Vector3d &centre, double radius, double halfLength)
    {
        return std::sqrt(pointCylinderSquaredDistance(point, worldToLocal, centre, radius, halfLength));
    }

    inline Eigen::Vector3d closestPointOnCylinder(const Eigen::Vector3d &point, const Eigen::Matrix3d &worldToLocal,
                                                  const Eigen::Vector3d &centre, double radius, double halfLength)
    {
        Eigen::Vector3d local = worldToLocal * (point - centre);
        const double radial = std::sqrt(local.x() * local.x() + local.y() * local.y());
        if (radial > radius)
        {
            local.x() *= radius / radial;
            local.y() *= radius / radial;
        }
        local.z() = std::clamp(local.z(), -halfLength, halfLength);
        return centre + worldToLocal.transpose() * local;
    }

    /// The point of a robot sphere nearest to the obstacle point closest to its centre.
    inline Eigen::Vector3d sphereSurfacePointTowards(const Eigen::Vector3d &centre, double radius,
                                                     const Eigen::Vector3d &target)
    {
        const Eigen::Vector3d offset = target - centre;
        const double length = offset.norm();
        if (length <= radius)
            return target;
        return centre + offset * (radius / length);
    }
}  // namespace burstar::kernels
