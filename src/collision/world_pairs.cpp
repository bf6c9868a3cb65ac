#include "world_pairs.h"

#include <algorithm>
#include <cmath>
#include <limits>

namespace burstar
{
    namespace
    {
        constexpr double kInfinity = std::numeric_limits<double>::infinity();
    }  // namespace

    struct WorldPairs::Nearest
    {
        std::int32_t obstacle{-1};
        std::int32_t sphere{-1};  // the robot sphere of a closed-form pair; -1 when FCL gave the points
        Eigen::Vector3d onRobot{Eigen::Vector3d::Zero()};
        Eigen::Vector3d onWorld{Eigen::Vector3d::Zero()};
    };

    WorldPairs::WorldPairs(const RobotBody &body, const ObstacleSet &obstacles, const Scene &scene, bool fclOnly,
                           double gjkTolerance, bool broadphase)
      : body_(body), obstacles_(obstacles), selections_(body.linkCount()), fclOnly_(fclOnly),
        gjkTolerance_(gjkTolerance)
    {
        for (std::size_t e = 0; e < body.linkCount(); ++e)
        {
            const RobotBody::GeometricLink &entry = body.link(e);
            const Link &link = body.robot().links()[static_cast<std::size_t>(entry.link)];
            for (std::size_t i = 0; i < scene.obstacles.size(); ++i)
            {
                if (scene.acm.allowed(link.name, scene.obstacles[i].id))
                    continue;
                const auto o = static_cast<std::int32_t>(i);
                obstacles.select(o, selections_[e]);
                pairCount_ += link.shapes.size();
                // FCL's own sphere-box, sphere-cylinder and sphere-sphere are closed form; the rest is GJK.
                if (obstacles.entry(o).type != ShapeType::Sphere)
                    gjkPairCount_ += entry.solidCount;
            }
        }
        if (!broadphase || fclOnly)
            return;
        // Links the ACM treats alike (most of them) share one tree.
        for (std::size_t e = 0; e < selections_.size(); ++e)
        {
            ObstacleSet::Selection &selection = selections_[e];
            if (selection.all.size() < kBroadphaseMinimum)
                continue;
            for (std::size_t other = 0; other < e && !selection.tree; ++other)
                if (selections_[other].tree && selections_[other].all == selection.all)
                    selection.tree = selections_[other].tree;
            if (!selection.tree)
                obstacles.buildTree(selection);
        }
    }

    void WorldPairs::resize(CollisionScratch &scratch) const
    {
        if (scratch.nearestObstacle.size() < body_.linkCount())
            scratch.nearestObstacle.resize(body_.linkCount());
    }

    BURSTAR_FLATTEN bool WorldPairs::linkDistance(const CollisionScratch &scratch, std::size_t e, double cap,
                                                  double stopBelow, double &best, Nearest &nearest) const
    {
        const RobotBody &body = body_;
        const ObstacleSet &obstacles = obstacles_;
        const RobotBody::GeometricLink &entry = body.link(e);
        const RobotGeometry &geometry = scratch.geometry;
        const Eigen::Vector3d &boundCentre = geometry.boundCentres[e];
        const double boundRadius = entry.boundRadius;
        const std::uint32_t sphereCount = entry.sphereCount;

        // All of the link's spheres against one obstacle, unless the link's bounding sphere shows that none
        // can beat the best so far. True once the link is settled (contact, or below stopBelow). Comparisons
        // are on squared distances: d - r < t  <=>  d^2 < (t + r)^2 for t >= 0.
        auto visit = [&](const auto &squaredDistance, std::int32_t obstacle) BURSTAR_ALWAYS_INLINE -> bool
        {
            const double linkReach = std::min(best, cap) + boundRadius;
            if (squaredDistance(boundCentre) >= linkReach * linkReach)
                return false;
            for (std::uint32_t c = entry.firstCluster; c < entry.firstCluster + entry.clusterCount; ++c)
            {
                const RobotBody::Cluster &cluster = body.cluster(c);
                if (entry.clusterCount > 1)
                {
                    const double reach = std::min(best, cap) + cluster.radius;
                    if (squaredDistance(geometry.clusterCentres[c]) >= reach * reach)
                        continue;
                }
                const std::uint32_t end = cluster.firstSphere + cluster.sphereCount;
                for (std::uint32_t i = cluster.firstSphere; i < end; ++i)
                {
                    const double radius = body.sphere(i).radius;
                    const double limit = std::min(best, cap) + radius;
                    const double squared = squaredDistance(geometry.sphereCentres[i]);
                    if (squared < limit * limit)
                    {
                        best = std::max(std::sqrt(squared) - radius, 0.0);
                        nearest.obstacle = obstacle;
                        nearest.sphere = static_cast<std::int32_t>(i);
                        if (best <= 0.0 || best < stopBelow)
                            return true;
                    }
                }
            }
            return false;
        };
        // Last time's nearest obstacle first: it usually is the nearest again, and the bound then prunes most
        // other obstacles.
        const auto linkReach = [&] { return std::min(best, cap) + boundRadius; };
        if (sphereCount > 0 &&
            obstacles.visitKernelsNear(selections_[e], scratch.nearestObstacle[e], boundCentre, linkReach, visit))
            return true;

        for (std::uint32_t k = sphereCount; k < sphereCount + entry.solidCount; ++k)
        {
            const RobotBody::Part solid = body.part(geometry, e, k);
            const auto solidReach = [&] { return std::min(best, cap) + solid.boundRadius; };
            const auto visitSolid = [&](std::int32_t o)
            {
                if (obstacles.ballDistance(solid.pose.translation(), solid.boundRadius, o) >= std::min(best, cap))
                    return false;
                return takeFclDistance(solid, o, stopBelow, best, nearest);
            };
            if (obstacles.visitNear(selections_[e], solid.pose.translation(), solidReach, visitSolid))
                return true;
        }
        return false;
    }

    bool WorldPairs::linkDistanceFcl(const CollisionScratch &scratch, std::size_t e, double stopBelow,
                                     double &best, Nearest &nearest) const
    {
        const RobotBody::GeometricLink &entry = body_.link(e);
        for (std::uint32_t k = 0; k < entry.partCount(); ++k)
        {
            const RobotBody::Part robotPart = body_.part(scratch.geometry, e, k);
            for (std::int32_t o : selections_[e].all)
                if (takeFclDistance(robotPart, o, stopBelow, best, nearest))
                    return true;
        }
        return false;
    }

    bool WorldPairs::takeFclDistance(const RobotBody::Part &part, std::int32_t o, double stopBelow, double &best,
                                     Nearest &nearest) const
    {
        const ObstacleSet::Entry &obstacle = obstacles_.entry(o);
        Eigen::Vector3d onRobot, onWorld;
        const double distance = solidDistance(*part.geometry, part.pose, part.mesh, *obstacle.geometry, obstacle.pose,
                                              obstacle.mesh.get(), gjkTolerance_, onRobot, onWorld);
        if (!(distance < best))
            return false;
        best = distance;
        nearest = {o, -1, onRobot, onWorld};
        return best <= 0.0 || best < stopBelow;
    }

    CollisionWorld::DistanceOutcome WorldPairs::distance(CollisionScratch &scratch,
                                                         const CollisionWorld::DistanceQuery &query) const
    {
        const RobotBody &body = body_;
        const ObstacleSet &obstacles = obstacles_;
        CollisionWorld::DistanceOutcome outcome;
        const bool profile = query.linkDistance != nullptr;
        if (profile)
            for (std::size_t k = 0; k < body.robot().linkCount(); ++k)
            {
                query.linkDistance[k] = kInfinity;
                if (query.nearestOnRobot)
                    query.nearestOnRobot[k].setZero();
                if (query.nearestOnWorld)
                    query.nearestOnWorld[k].setZero();
            }

        const std::size_t count = body.linkCount();
        if (count == 0)
            return outcome;
        // Start with the link that was nearest last time, so that a threshold query stops sooner.
        const std::size_t start = static_cast<std::size_t>(scratch.nearestLink) < count ?
                                      static_cast<std::size_t>(scratch.nearestLink) :
                                      0;
        std::size_t nearestLink = start;
        for (std::size_t step = 0; step < count; ++step)
        {
            const std::size_t e = (start + step) % count;
            double best = kInfinity;
            Nearest nearest;
            // Without a profile only the overall minimum matters: prune against it, not the link's own best.
            const bool settled = fclOnly_ ? linkDistanceFcl(scratch, e, query.stopBelow, best, nearest) :
                                            linkDistance(scratch, e, profile ? kInfinity : outcome.distance,
                                                         query.stopBelow, best, nearest);
            if (nearest.obstacle >= 0)
                scratch.nearestObstacle[e] = nearest.obstacle;
            if (best < outcome.distance)
            {
                outcome.distance = best;
                nearestLink = e;
            }
            const bool stop = outcome.distance < query.stopBelow;
            if (profile)
            {
                const auto link = static_cast<std::size_t>(body.link(e).link);
                // A link cut short is not known; 0 is the value no caller can over-trust.
                query.linkDistance[link] = settled && best > 0.0 ? 0.0 : best;
                if (nearest.obstacle >= 0 && (query.nearestOnRobot || query.nearestOnWorld))
                {
                    if (nearest.sphere >= 0)
                    {
                        const auto sphere = static_cast<std::size_t>(nearest.sphere);
                        const Eigen::Vector3d &centre = scratch.geometry.sphereCentres[sphere];
                        nearest.onWorld = obstacles.closestPoint(centre, nearest.obstacle);
                        nearest.onRobot =
                            kernels::sphereSurfacePointTowards(centre, body.sphere(sphere).radius, nearest.onWorld);
                    }
                    if (query.nearestOnRobot)
                        query.nearestOnRobot[link] = nearest.onRobot;
                    if (query.nearestOnWorld)
                        query.nearestOnWorld[link] = nearest.onWorld;
                }
                if (stop)
                    for (std::size_t rest = step + 1; rest < count; ++rest)
                        query.linkDistance[static_cast<std::size_t>(body.link((start + rest) % count).link)] = 0.0;
            }
            if (stop)
            {
                outcome.stoppedEarly = true;
                break;
            }
            if (!profile && outcome.distance <= 0.0)
                break;  // contact: nothing can be nearer
        }
        scratch.nearestLink = static_cast<std::int32_t>(nearestLink);
        return outcome;
    }

    bool WorldPairs::linkContactFcl(CollisionScratch &scratch, std::size_t e) const
    {
        RobotGeometry &geometry = scratch.geometry;
        if (!geometry.centresReady[e])
            body_.placeCentres(geometry, e);
        for (std::uint32_t k = 0; k < body_.link(e).partCount(); ++k)
        {
            const RobotBody::Part robotPart = body_.part(geometry, e, k);
            for (std::int32_t o : selections_[e].all)
            {
                const ObstacleSet::Entry &obstacle = obstacles_.entry(o);
                if (solidContact(*robotPart.geometry, robotPart.pose, robotPart.mesh, *obstacle.geometry,
                                 obstacle.pose, obstacle.mesh.get()))
                    return true;
            }
        }
        return false;
    }

    BURSTAR_FLATTEN bool WorldPairs::linkContact(CollisionScratch &scratch, std::size_t e) const
    {
        if (fclOnly_)
            return linkContactFcl(scratch, e);
        const RobotBody &body = body_;
        const ObstacleSet &obstacles = obstacles_;
        const RobotBody::GeometricLink &entry = body.link(e);
        RobotGeometry &geometry = scratch.geometry;

        const Eigen::Vector3d &boundCentre = geometry.boundCentres[e];
        auto touches = [&](const auto &squaredDistance, std::int32_t obstacle) BURSTAR_ALWAYS_INLINE -> bool
        {
            if (squaredDistance(boundCentre) > entry.boundRadius * entry.boundRadius)
                return false;
            // Most links are nowhere near an obstacle: their spheres are placed only once one is.
            if (!geometry.centresReady[e])
                body.placeCentres(geometry, e);
            for (std::uint32_t c = entry.firstCluster; c < entry.firstCluster + entry.clusterCount; ++c)
            {
                const RobotBody::Cluster &cluster = body.cluster(c);
                if (entry.clusterCount > 1 &&
                    squaredDistance(geometry.clusterCentres[c]) > cluster.radius * cluster.radius)
                    continue;
                for (std::uint32_t i = cluster.firstSphere; i < cluster.firstSphere + cluster.sphereCount; ++i)
                {
                    const double radius = body.sphere(i).radius;
                    if (squaredDistance(geometry.sphereCentres[i]) <= radius * radius)
                    {
                        scratch.nearestObstacle[e] = obstacle;
                        return true;
                    }
                }
            }
            return false;
        };
        // The broadphase culls bounds at the radius or beyond where the visitor rejects only what is strictly
        // beyond: the same, since the tree's bounds are widened past rounding.
        const auto linkReach = [&] { return entry.boundRadius; };
        if (entry.sphereCount > 0 &&
            obstacles.visitKernelsNear(selections_[e], scratch.nearestObstacle[e], boundCentre, linkReach, touches))
            return true;
        for (std::uint32_t k = entry.sphereCount; k < entry.partCount(); ++k)
        {
            const RobotBody::Part solid = body.part(geometry, e, k);
            const auto solidReach = [&] { return solid.boundRadius; };
            const auto touchesSolid = [&](std::int32_t o)
            {
                if (obstacles.ballDistance(solid.pose.translation(), solid.boundRadius, o) > 0.0)
                    return false;
                const ObstacleSet::Entry &obstacle = obstacles.entry(o);
                if (!solidContact(*solid.geometry, solid.pose, solid.mesh, *obstacle.geometry, obstacle.pose,
                                  obstacle.mesh.get()))
                    return false;
                scratch.nearestObstacle[e] = o;
                return true;
            };
            if (obstacles.visitNear(selections_[e], solid.pose.translation(), solidReach, touchesSolid))
                return true;
        }
        return false;
    }

    bool WorldPairs::contact(CollisionScratch &scratch) const
    {
        const std::size_t count = body_.linkCount();
        if (count == 0)
            return false;
        const std::size_t start = static_cast<std::size_t>(scratch.nearestLink) < count ?
                                      static_cast<std::size_t>(scratch.nearestLink) :
                                      0;
        for (std::size_t step = 0; step < count; ++step)
        {
            const std::size_t e = (start + step) % count;
            if (linkContact(scratch, e))
            {
                scratch.nearestLink = static_cast<std::int32_t>(e);
                return true;
            }
        }
        return false;
    }
}  // namespace burstar
