#include "half_spaces.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace burstar
{
    namespace
    {
        constexpr double kInfinity = std::numeric_limits<double>::infinity();

        // A separating plane is recorded only for a point at least this far outside the obstacle, so that
        // rounding cannot tilt its normal (the bound's users take 1e-8 m off it).
        constexpr double kPlaneMinimumDistance = 1e-5;
    }  // namespace

    HalfSpaces::HalfSpaces(const RobotBody &body, const ObstacleSet &obstacles, const WorldPairs &pairs)
      : body_(body), obstacles_(obstacles), pairs_(pairs), first_(body.linkCount() + 1)
    {
        // Per link, every sphere and solid against every obstacle it is checked against.
        std::size_t count = 0;
        for (std::size_t e = 0; e < body.linkCount(); ++e)
        {
            first_[e] = static_cast<std::uint32_t>(count);
            count += std::size_t(body.link(e).partCount()) * pairs.obstaclesOf(e).all.size();
        }
        first_[body.linkCount()] = static_cast<std::uint32_t>(count);
    }

    double HalfSpaces::linkDistance(RobotGeometry &geometry, std::size_t e, const Eigen::Vector4d *planes) const
    {
        const RobotBody &body = body_;
        const WorldPairs &pairs = pairs_;
        body.placeCentres(geometry, e);
        const RobotBody::GeometricLink &entry = body.link(e);
        const std::size_t obstacles = pairs.obstaclesOf(e).all.size();
        const Eigen::Vector4d *plane = planes + first_[e];
        double best = kInfinity;
        const auto bound = [&](const Eigen::Vector3d &c, double radius)
        {
            for (std::size_t o = 0; o < obstacles; ++o, ++plane)
            {
                const Eigen::Vector4d &h = *plane;
                best = std::min(best, h[0] * c.x() + h[1] * c.y() + h[2] * c.z() - h[3] - radius);
            }
        };
        for (std::uint32_t i = entry.firstSphere; i < entry.firstSphere + entry.sphereCount; ++i)
            bound(geometry.sphereCentres[i], body.sphere(i).radius);
        const Eigen::Isometry3d &pose = body.pose(geometry, e);
        for (std::uint32_t i = entry.firstSolid; i < entry.firstSolid + entry.solidCount; ++i)
            bound(transformPoint(pose, body.solid(i).pose.translation()), body.solid(i).boundRadius);
        return best;
    }

    void HalfSpaces::separate(const double *q, RobotGeometry &geometry, Eigen::Vector4d *planes, double *linkBound,
                              double tightWithin) const
    {
        const RobotBody &body = body_;
        const ObstacleSet &obstacles = obstacles_;
        const WorldPairs &pairs = pairs_;
        body.resize(geometry);
        body.updatePoses(q, geometry);
        std::fill(linkBound, linkBound + body.robot().linkCount(), kInfinity);
        for (std::size_t e = 0; e < body.linkCount(); ++e)
        {
            body.placeCentres(geometry, e);
            const RobotBody::GeometricLink &entry = body.link(e);
            const std::vector<std::int32_t> &against = pairs.obstaclesOf(e).all;
            const std::size_t count = against.size();
            Eigen::Vector4d *first = planes + first_[e];
            // The obstacle's point O nearest to c; the obstacle, convex, lies behind the plane through O normal
            // to c - O (the projection property of convex sets). A mesh, convex or not, lies in its bounding box,
            // whose plane serves (a lower bound still, only looser). A centre on or inside the obstacle (a solid's
            // bounding sphere may reach in) has no such plane. Inside, c - O is 0 or rounding noise (~1e-16 m);
            // beyond kPlaneMinimumDistance that noise tilts the normal by < 1e-10 rad, which moves the plane by
            // < 1e-9 m across an obstacle of 10 m, below the 1e-8 m taken off every bound.
            const auto plane = [&](const Eigen::Vector3d &c, std::int32_t o, double &distance) -> Eigen::Vector4d
            {
                const Eigen::Vector3d onObstacle = obstacles.convexHullClosestPoint(c, o);
                const Eigen::Vector3d away = c - onObstacle;
                distance = away.norm();
                if (!(distance > kPlaneMinimumDistance) || !std::isfinite(distance))
                    return Eigen::Vector4d(0.0, 0.0, 0.0, kInfinity);
                const Eigen::Vector3d n = away / distance;
                return Eigen::Vector4d(n.x(), n.y(), n.z(), n.dot(onObstacle));
            };
            const Eigen::Isometry3d &pose = body.pose(geometry, e);
            const std::uint32_t parts = entry.partCount();
            const auto centre = [&](std::uint32_t k) -> Eigen::Vector3d
            {
                if (k < entry.sphereCount)
                    return geometry.sphereCentres[entry.firstSphere + k];
                return transformPoint(pose, body.solid(entry.firstSolid + (k - entry.sphereCount)).pose.translation());
            };
            body.placeBound(geometry, e);
            for (std::size_t slot = 0; slot < count; ++slot)
            {
                const std::int32_t o = against[slot];
                // Far from the link's bounding sphere, one plane for the whole link: any plane with the obstacle
                // behind it bounds every part, and this one keeps every part at least the bounding sphere's
                // distance away at q.
                if (tightWithin < kInfinity && parts > 1)
                {
                    double distance = 0.0;
                    const Eigen::Vector4d shared = plane(geometry.boundCentres[e], o, distance);
                    if (distance - entry.boundRadius > tightWithin && shared[3] < kInfinity)
                    {
                        for (std::uint32_t k = 0; k < parts; ++k)
                            first[std::size_t(k) * count + slot] = shared;
                        continue;
                    }
                }
                double distance = 0.0;
                for (std::uint32_t k = 0; k < parts; ++k)
                    first[std::size_t(k) * count + slot] = plane(centre(k), o, distance);
            }
            linkBound[static_cast<std::size_t>(entry.link)] = linkDistance(geometry, e, planes);
        }
    }

    double HalfSpaces::distance(const double *q, const Eigen::Vector4d *planes, RobotGeometry &geometry,
                                double *linkBound) const
    {
        const RobotBody &body = body_;
        body.resize(geometry);
        const std::size_t changed = body.updatePoses(q, geometry);
        double best = kInfinity;
        for (std::size_t e = 0; e < body.linkCount(); ++e)
        {
            double &bound = linkBound[static_cast<std::size_t>(body.link(e).link)];
            if (e >= changed)
                bound = linkDistance(geometry, e, planes);
            best = std::min(best, bound);
        }
        return best;
    }
}  // namespace burstar
