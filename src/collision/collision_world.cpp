#include "burstar/collision/collision_world.h"

#include <algorithm>
#include <atomic>
#include <cassert>
#include <cmath>

#include <fcl/geometry/shape/box.h>
#include <fcl/geometry/shape/cylinder.h>
#include <fcl/geometry/shape/sphere.h>
#include <fcl/narrowphase/collision.h>
#include <fcl/narrowphase/distance.h>

#include "distance_kernels.h"

namespace burstar
{
    namespace
    {
        constexpr double kInfinity = std::numeric_limits<double>::infinity();

        std::atomic<std::uint64_t> nextWorldId{0};

        // Links with more spheres than this are split into clusters of kClusterSize.
        constexpr std::size_t kSingleClusterLimit = 6;
        constexpr std::size_t kClusterSize = 4;

        struct Ball
        {
            Eigen::Vector3d centre;
            double radius;
        };

        // A sphere around the balls (not the smallest, but close for the elongated sets of a link).
        Ball enclose(const Ball *balls, std::size_t count)
        {
            Eigen::Vector3d low = Eigen::Vector3d::Constant(kInfinity);
            Eigen::Vector3d high = -low;
            for (std::size_t i = 0; i < count; ++i)
            {
                low = low.cwiseMin(balls[i].centre - Eigen::Vector3d::Constant(balls[i].radius));
                high = high.cwiseMax(balls[i].centre + Eigen::Vector3d::Constant(balls[i].radius));
            }
            Ball bound{0.5 * (low + high), 0.0};
            for (std::size_t i = 0; i < count; ++i)
                bound.radius = std::max(bound.radius, (balls[i].centre - bound.centre).norm() + balls[i].radius);
            return bound;
        }

        std::shared_ptr<const fcl::CollisionGeometryd> makeGeometry(const Shape &shape)
        {
            std::shared_ptr<fcl::CollisionGeometryd> geometry;
            switch (shape.type)
            {
                case ShapeType::Sphere:
                    geometry = std::make_shared<fcl::Sphered>(shape.size.x());
                    break;
                case ShapeType::Box:
                    geometry = std::make_shared<fcl::Boxd>(shape.size.x(), shape.size.y(), shape.size.z());
                    break;
                case ShapeType::Cylinder:
                    geometry = std::make_shared<fcl::Cylinderd>(shape.size.x(), shape.size.y());
                    break;
            }
            geometry->computeLocalAABB();
            return geometry;
        }

        // One FCL distance; request and result live on the stack so that threads share nothing but the
        // const geometry. Without signed distance FCL reports contact as -1, which we clamp to 0.
        double fclDistance(const fcl::CollisionGeometryd &a, const Eigen::Isometry3d &poseA,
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

        bool fclContact(const fcl::CollisionGeometryd &a, const Eigen::Isometry3d &poseA,
                        const fcl::CollisionGeometryd &b, const Eigen::Isometry3d &poseB)
        {
            const fcl::CollisionRequestd request(1, false, 1, false, true, fcl::GST_LIBCCD);
            fcl::CollisionResultd result;
            return fcl::collide(&a, poseA, &b, poseB, request, result) > 0;
        }

        Eigen::Isometry3d translation(const Eigen::Vector3d &position)
        {
            Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
            pose.translation() = position;
            return pose;
        }
    }  // namespace

    struct CollisionWorld::Nearest
    {
        std::int32_t obstacle{-1};
        std::int32_t sphere{-1};  // the robot sphere of a closed-form pair; -1 when FCL gave the points
        Eigen::Vector3d onRobot{Eigen::Vector3d::Zero()};
        Eigen::Vector3d onWorld{Eigen::Vector3d::Zero()};
    };

    // Robot geometry as FCL sees it: spheres first, then solids, per link.
    struct CollisionWorld::Part
    {
        const fcl::CollisionGeometryd *geometry;
        Eigen::Isometry3d pose;
        double boundRadius;  // about pose.translation()
    };

    CollisionWorld::CollisionWorld(std::shared_ptr<const RobotModel> robot, const Scene &scene)
      : CollisionWorld(std::move(robot), scene, Options())
    {
    }

    CollisionWorld::CollisionWorld(std::shared_ptr<const RobotModel> robot, const Scene &scene, Options options)
      : robot_(std::move(robot)), options_(options), id_(nextWorldId.fetch_add(1) + 1)
    {
        for (std::size_t i = 0; i < scene.obstacles.size(); ++i)
        {
            const Shape &shape = scene.obstacles[i].shape;
            ObstacleEntry entry{shape.type, 0, makeGeometry(shape), shape.pose};
            const Eigen::Matrix3d worldToLocal = shape.pose.rotation().transpose();
            const Eigen::Vector3d centre = shape.pose.translation();
            const auto index = static_cast<std::int32_t>(i);
            switch (shape.type)
            {
                case ShapeType::Box:
                    entry.index = static_cast<std::int32_t>(boxes_.size());
                    boxes_.push_back(
                        {worldToLocal, centre, 0.5 * shape.size, index, worldToLocal == Eigen::Matrix3d::Identity()});
                    break;
                case ShapeType::Sphere:
                    entry.index = static_cast<std::int32_t>(sphereObstacles_.size());
                    sphereObstacles_.push_back({centre, shape.size.x(), index});
                    break;
                case ShapeType::Cylinder:
                    entry.index = static_cast<std::int32_t>(cylinders_.size());
                    cylinders_.push_back({worldToLocal, centre, shape.size.x(), 0.5 * shape.size.y(), index});
                    break;
            }
            obstacles_.push_back(std::move(entry));
        }

        const auto &links = robot_->links();
        linkRecord_.assign(links.size(), -1);
        for (std::size_t k = 0; k < links.size(); ++k)
        {
            const Link &link = links[k];
            if (link.shapes.empty())
                continue;
            LinkEntry entry;
            entry.link = static_cast<std::int32_t>(k);
            entry.firstSphere = static_cast<std::uint32_t>(spheres_.size());
            entry.firstCluster = static_cast<std::uint32_t>(clusters_.size());
            entry.firstSolid = static_cast<std::uint32_t>(solids_.size());
            std::vector<Ball> balls, sphereBalls;
            for (const Shape &shape : link.shapes)
            {
                balls.push_back({shape.pose.translation(), shape.boundingRadius()});
                if (shape.type == ShapeType::Sphere)
                    sphereBalls.push_back(balls.back());
                else
                    solids_.push_back({makeGeometry(shape), shape.pose, shape.boundingRadius()});
            }
            const Ball linkBound = enclose(balls.data(), balls.size());
            entry.boundCentre = linkBound.centre;
            entry.boundRadius = linkBound.radius;

            if (sphereBalls.size() > kSingleClusterLimit)
            {
                // Order along the longest extent so that consecutive spheres are neighbours.
                Eigen::Vector3d low = Eigen::Vector3d::Constant(kInfinity), high = -low;
                for (const Ball &ball : sphereBalls)
                {
                    low = low.cwiseMin(ball.centre);
                    high = high.cwiseMax(ball.centre);
                }
                Eigen::Index axis = 0;
                (high - low).maxCoeff(&axis);
                std::stable_sort(sphereBalls.begin(), sphereBalls.end(), [axis](const Ball &a, const Ball &b)
                                 { return a.centre[axis] < b.centre[axis]; });
            }
            const std::size_t clusterSize =
                sphereBalls.size() > kSingleClusterLimit ? kClusterSize : std::max<std::size_t>(sphereBalls.size(), 1);
            for (std::size_t first = 0; first < sphereBalls.size(); first += clusterSize)
            {
                const std::size_t count = std::min(clusterSize, sphereBalls.size() - first);
                const Ball bound = enclose(sphereBalls.data() + first, count);
                clusters_.push_back({bound.centre, bound.radius, static_cast<std::uint32_t>(spheres_.size()),
                                     static_cast<std::uint32_t>(count)});
                for (std::size_t i = first; i < first + count; ++i)
                {
                    spheres_.push_back({sphereBalls[i].centre, sphereBalls[i].radius});
                    sphereGeometry_.push_back(makeGeometry(Shape::sphere(sphereBalls[i].radius)));
                }
            }
            entry.sphereCount = static_cast<std::uint32_t>(spheres_.size()) - entry.firstSphere;
            entry.clusterCount = static_cast<std::uint32_t>(clusters_.size()) - entry.firstCluster;
            entry.solidCount = static_cast<std::uint32_t>(solids_.size()) - entry.firstSolid;

            for (std::size_t i = 0; i < scene.obstacles.size(); ++i)
            {
                if (scene.acm.allowed(link.name, scene.obstacles[i].id))
                    continue;
                const ObstacleEntry &obstacle = obstacles_[i];
                entry.obstacles.push_back(static_cast<std::int32_t>(i));
                switch (obstacle.type)
                {
                    case ShapeType::Box:
                        entry.boxes.push_back(obstacle.index);
                        break;
                    case ShapeType::Sphere:
                        entry.spheres.push_back(obstacle.index);
                        break;
                    case ShapeType::Cylinder:
                        entry.cylinders.push_back(obstacle.index);
                        break;
                }
                worldPairCount_ += link.shapes.size();
                // FCL's own sphere-box, sphere-cylinder and sphere-sphere are closed form; the rest is GJK.
                if (obstacle.type != ShapeType::Sphere)
                    gjkPairCount_ += entry.solidCount;
            }
            linkRecord_[k] = static_cast<std::int32_t>(links_.size());
            links_.push_back(std::move(entry));
        }

        const std::size_t dof = robot_->dof();
        for (const auto &[a, b] : robot_->selfCollisionPairs())
        {
            const std::int32_t entryA = linkRecord_[static_cast<std::size_t>(a)];
            const std::int32_t entryB = linkRecord_[static_cast<std::size_t>(b)];
            if (entryA < 0 || entryB < 0 || scene.acm.allowed(links[a].name, links[b].name))
                continue;
            SelfPair pair{entryA, entryB, static_cast<std::uint32_t>(selfPairJoints_.size()), 0};
            for (std::size_t j = 0; j < dof; ++j)
                if (robot_->moves(j, a) != robot_->moves(j, b))
                    selfPairJoints_.push_back(static_cast<std::uint32_t>(j));
            pair.jointCount = static_cast<std::uint32_t>(selfPairJoints_.size()) - pair.firstJoint;
            selfPairs_.push_back(pair);
        }
    }

    CollisionWorld::~CollisionWorld() = default;

    CollisionScratch &CollisionWorld::threadScratch()
    {
        static thread_local CollisionScratch scratch;
        return scratch;
    }

    void CollisionWorld::resizeScratch(CollisionScratch &scratch) const
    {
        // Grow only: several worlds may share one thread's scratch.
        if (scratch.poses.size() < robot_->linkCount())
            scratch.poses.resize(robot_->linkCount());
        if (scratch.sphereCentres.size() < spheres_.size())
            scratch.sphereCentres.resize(spheres_.size());
        if (scratch.boundCentres.size() < links_.size())
            scratch.boundCentres.resize(links_.size());
        if (scratch.clusterCentres.size() < clusters_.size())
            scratch.clusterCentres.resize(clusters_.size());
        if (scratch.nearestObstacle.size() < links_.size())
            scratch.nearestObstacle.resize(links_.size());
        if (scratch.owner != id_)
        {
            std::fill(scratch.nearestObstacle.begin(), scratch.nearestObstacle.end(), -1);
            scratch.nearestLink = 0;
            scratch.owner = id_;
        }
    }

    void CollisionWorld::prepare(const double *q, CollisionScratch &scratch) const
    {
        resizeScratch(scratch);
        robot_->forwardKinematics(q, scratch.poses.data());
        for (std::size_t e = 0; e < links_.size(); ++e)
        {
            const LinkEntry &entry = links_[e];
            const Eigen::Isometry3d &pose = scratch.poses[static_cast<std::size_t>(entry.link)];
            scratch.boundCentres[e] = pose * entry.boundCentre;
            for (std::uint32_t c = entry.firstCluster; c < entry.firstCluster + entry.clusterCount; ++c)
                scratch.clusterCentres[c] = pose * clusters_[c].centre;
            for (std::uint32_t i = entry.firstSphere; i < entry.firstSphere + entry.sphereCount; ++i)
                scratch.sphereCentres[i] = pose * spheres_[i].centre;
        }
    }

    CollisionWorld::Part CollisionWorld::part(const CollisionScratch &scratch, const LinkEntry &entry,
                                              std::uint32_t k) const
    {
        if (k < entry.sphereCount)
        {
            const std::uint32_t i = entry.firstSphere + k;
            return {sphereGeometry_[i].get(), translation(scratch.sphereCentres[i]), spheres_[i].radius};
        }
        const RobotSolid &solid = solids_[entry.firstSolid + (k - entry.sphereCount)];
        return {solid.geometry.get(), scratch.poses[static_cast<std::size_t>(entry.link)] * solid.pose,
                solid.boundRadius};
    }

    double CollisionWorld::obstacleLowerBound(const Eigen::Vector3d &centre, double radius,
                                              std::int32_t obstacle) const
    {
        const ObstacleEntry &entry = obstacles_[static_cast<std::size_t>(obstacle)];
        switch (entry.type)
        {
            case ShapeType::Box:
            {
                const BoxObstacle &box = boxes_[static_cast<std::size_t>(entry.index)];
                return kernels::pointBoxDistance(centre, box.worldToLocal, box.centre, box.halfExtents) - radius;
            }
            case ShapeType::Sphere:
            {
                const SphereObstacle &sphere = sphereObstacles_[static_cast<std::size_t>(entry.index)];
                return (centre - sphere.centre).norm() - sphere.radius - radius;
            }
            case ShapeType::Cylinder:
            {
                const CylinderObstacle &cylinder = cylinders_[static_cast<std::size_t>(entry.index)];
                return kernels::pointCylinderDistance(centre, cylinder.worldToLocal, cylinder.centre,
                                                      cylinder.radius, cylinder.halfLength) -
                       radius;
            }
        }
        return -kInfinity;
    }

    Eigen::Vector3d CollisionWorld::closestObstaclePoint(const Eigen::Vector3d &point, std::int32_t obstacle) const
    {
        const ObstacleEntry &entry = obstacles_[static_cast<std::size_t>(obstacle)];
        switch (entry.type)
        {
            case ShapeType::Box:
            {
                const BoxObstacle &box = boxes_[static_cast<std::size_t>(entry.index)];
                return kernels::closestPointOnBox(point, box.worldToLocal, box.centre, box.halfExtents);
            }
            case ShapeType::Sphere:
            {
                const SphereObstacle &sphere = sphereObstacles_[static_cast<std::size_t>(entry.index)];
                return kernels::closestPointOnSphere(point, sphere.centre, sphere.radius);
            }
            case ShapeType::Cylinder:
            {
                const CylinderObstacle &cylinder = cylinders_[static_cast<std::size_t>(entry.index)];
                return kernels::closestPointOnCylinder(point, cylinder.worldToLocal, cylinder.centre,
                                                       cylinder.radius, cylinder.halfLength);
            }
        }
        return point;
    }

    bool CollisionWorld::linkDistance(const CollisionScratch &scratch, std::size_t index, double cap,
                                      double stopBelow, double &best, Nearest &nearest) const
    {
        const LinkEntry &entry = links_[index];
        const Eigen::Vector3d &boundCentre = scratch.boundCentres[index];
        const double boundRadius = entry.boundRadius;
        const std::uint32_t sphereCount = entry.sphereCount;

        // All of the link's spheres against one obstacle, unless the link's bounding sphere shows that none
        // can beat the best so far. True once the link is settled (contact, or below stopBelow). Comparisons
        // are on squared distances: d - r < t  <=>  d^2 < (t + r)^2 for t >= 0.
        auto visit = [&](const auto &squaredDistance, std::int32_t obstacle) -> bool
        {
            const double linkReach = std::min(best, cap) + boundRadius;
            if (squaredDistance(boundCentre) >= linkReach * linkReach)
                return false;
            for (std::uint32_t c = entry.firstCluster; c < entry.firstCluster + entry.clusterCount; ++c)
            {
                const SphereCluster &cluster = clusters_[c];
                if (entry.clusterCount > 1)
                {
                    const double reach = std::min(best, cap) + cluster.radius;
                    if (squaredDistance(scratch.clusterCentres[c]) >= reach * reach)
                        continue;
                }
                const std::uint32_t end = cluster.firstSphere + cluster.sphereCount;
                for (std::uint32_t i = cluster.firstSphere; i < end; ++i)
                {
                    const double radius = spheres_[i].radius;
                    const double limit = std::min(best, cap) + radius;
                    const double squared = squaredDistance(scratch.sphereCentres[i]);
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
        auto visitBox = [&](std::int32_t b)
        {
            const BoxObstacle &box = boxes_[static_cast<std::size_t>(b)];
            if (box.axisAligned)
                return visit([&box](const Eigen::Vector3d &p)
                             { return kernels::pointAlignedBoxSquaredDistance(p, box.centre, box.halfExtents); },
                             box.obstacle);
            return visit(
                [&box](const Eigen::Vector3d &p)
                { return kernels::pointBoxSquaredDistance(p, box.worldToLocal, box.centre, box.halfExtents); },
                box.obstacle);
        };
        auto visitSphere = [&](std::int32_t s)
        {
            const SphereObstacle &sphere = sphereObstacles_[static_cast<std::size_t>(s)];
            return visit([&sphere](const Eigen::Vector3d &p)
                         { return kernels::pointSphereSquaredDistance(p, sphere.centre, sphere.radius); },
                         sphere.obstacle);
        };
        auto visitCylinder = [&](std::int32_t c)
        {
            const CylinderObstacle &cylinder = cylinders_[static_cast<std::size_t>(c)];
            return visit(
                [&cylinder](const Eigen::Vector3d &p)
                {
                    return kernels::pointCylinderSquaredDistance(p, cylinder.worldToLocal, cylinder.centre,
                                                                 cylinder.radius, cylinder.halfLength);
                },
                cylinder.obstacle);
        };

        if (sphereCount > 0)
        {
            // Last time's nearest obstacle first: it usually is the nearest again, and the bound then
            // prunes most other obstacles.
            const std::int32_t guess = scratch.nearestObstacle[index];
            if (guess >= 0)
            {
                const ObstacleEntry &obstacle = obstacles_[static_cast<std::size_t>(guess)];
                const bool settled = obstacle.type == ShapeType::Box      ? visitBox(obstacle.index) :
                                     obstacle.type == ShapeType::Sphere   ? visitSphere(obstacle.index) :
                                                                            visitCylinder(obstacle.index);
                if (settled)
                    return true;
            }
            for (std::int32_t b : entry.boxes)
                if (boxes_[static_cast<std::size_t>(b)].obstacle != guess && visitBox(b))
                    return true;
            for (std::int32_t s : entry.spheres)
                if (sphereObstacles_[static_cast<std::size_t>(s)].obstacle != guess && visitSphere(s))
                    return true;
            for (std::int32_t c : entry.cylinders)
                if (cylinders_[static_cast<std::size_t>(c)].obstacle != guess && visitCylinder(c))
                    return true;
        }

        for (std::uint32_t k = sphereCount; k < sphereCount + entry.solidCount; ++k)
        {
            const Part solid = part(scratch, entry, k);
            for (std::int32_t o : entry.obstacles)
            {
                if (obstacleLowerBound(solid.pose.translation(), solid.boundRadius, o) >= std::min(best, cap))
                    continue;
                const ObstacleEntry &obstacle = obstacles_[static_cast<std::size_t>(o)];
                Eigen::Vector3d onRobot, onWorld;
                const double distance = fclDistance(*solid.geometry, solid.pose, *obstacle.geometry, obstacle.pose,
                                                    options_.gjkTolerance, onRobot, onWorld);
                if (distance < best)
                {
                    best = distance;
                    nearest = {o, -1, onRobot, onWorld};
                    if (best <= 0.0 || best < stopBelow)
                        return true;
                }
            }
        }
        return false;
    }

    bool CollisionWorld::linkDistanceFcl(const CollisionScratch &scratch, std::size_t index, double stopBelow,
                                         double &best, Nearest &nearest) const
    {
        const LinkEntry &entry = links_[index];
        for (std::uint32_t k = 0; k < entry.sphereCount + entry.solidCount; ++k)
        {
            const Part robotPart = part(scratch, entry, k);
            for (std::int32_t o : entry.obstacles)
            {
                const ObstacleEntry &obstacle = obstacles_[static_cast<std::size_t>(o)];
                Eigen::Vector3d onRobot, onWorld;
                const double distance = fclDistance(*robotPart.geometry, robotPart.pose, *obstacle.geometry,
                                                    obstacle.pose, options_.gjkTolerance, onRobot, onWorld);
                if (distance < best)
                {
                    best = distance;
                    nearest = {o, -1, onRobot, onWorld};
                    if (best <= 0.0 || best < stopBelow)
                        return true;
                }
            }
        }
        return false;
    }

    CollisionWorld::DistanceOutcome CollisionWorld::worldDistance(CollisionScratch &scratch,
                                                                  const DistanceQuery &query) const
    {
        assert(scratch.owner == id_ && "prepare() the scratch with this world first");
        DistanceOutcome outcome;
        const bool profile = query.linkDistance != nullptr;
        if (profile)
            for (std::size_t k = 0; k < robot_->linkCount(); ++k)
            {
                query.linkDistance[k] = kInfinity;
                if (query.nearestOnRobot)
                    query.nearestOnRobot[k].setZero();
                if (query.nearestOnWorld)
                    query.nearestOnWorld[k].setZero();
            }

        const std::size_t count = links_.size();
        if (count == 0)
            return outcome;
        // Start with the link that was nearest last time, so that a threshold query stops sooner.
        const std::size_t start = static_cast<std::size_t>(scratch.nearestLink) < count ?
                                      static_cast<std::size_t>(scratch.nearestLink) :
                                      0;
        std::size_t nearestLink = start;
        for (std::size_t step = 0; step < count; ++step)
        {
            const std::size_t index = (start + step) % count;
            double best = kInfinity;
            Nearest nearest;
            // Without a profile only the overall minimum matters: prune against it, not the link's own best.
            const bool settled = options_.fclOnly ?
                                     linkDistanceFcl(scratch, index, query.stopBelow, best, nearest) :
                                     linkDistance(scratch, index, profile ? kInfinity : outcome.distance,
                                                  query.stopBelow, best, nearest);
            if (nearest.obstacle >= 0)
                scratch.nearestObstacle[index] = nearest.obstacle;
            if (best < outcome.distance)
            {
                outcome.distance = best;
                nearestLink = index;
            }
            const bool stop = outcome.distance < query.stopBelow;
            if (profile)
            {
                const auto link = static_cast<std::size_t>(links_[index].link);
                // A link cut short is not known; 0 is the value no caller can over-trust.
                query.linkDistance[link] = settled && best > 0.0 ? 0.0 : best;
                if (nearest.obstacle >= 0 && (query.nearestOnRobot || query.nearestOnWorld))
                {
                    if (nearest.sphere >= 0)
                    {
                        const Eigen::Vector3d &centre = scratch.sphereCentres[static_cast<std::size_t>(nearest.sphere)];
                        nearest.onWorld = closestObstaclePoint(centre, nearest.obstacle);
                        nearest.onRobot = kernels::sphereSurfacePointTowards(
                            centre, spheres_[static_cast<std::size_t>(nearest.sphere)].radius, nearest.onWorld);
                    }
                    if (query.nearestOnRobot)
                        query.nearestOnRobot[link] = nearest.onRobot;
                    if (query.nearestOnWorld)
                        query.nearestOnWorld[link] = nearest.onWorld;
                }
                if (stop)
                    for (std::size_t rest = step + 1; rest < count; ++rest)
                        query.linkDistance[static_cast<std::size_t>(links_[(start + rest) % count].link)] = 0.0;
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

    bool CollisionWorld::linkContact(CollisionScratch &scratch, std::size_t index) const
    {
        const LinkEntry &entry = links_[index];
        if (options_.fclOnly)
        {
            for (std::uint32_t k = 0; k < entry.sphereCount + entry.solidCount; ++k)
            {
                const Part robotPart = part(scratch, entry, k);
                for (std::int32_t o : entry.obstacles)
                {
                    const ObstacleEntry &obstacle = obstacles_[static_cast<std::size_t>(o)];
                    if (fclContact(*robotPart.geometry, robotPart.pose, *obstacle.geometry, obstacle.pose))
                        return true;
                }
            }
            return false;
        }

        const Eigen::Vector3d &boundCentre = scratch.boundCentres[index];
        auto touches = [&](const auto &squaredDistance, std::int32_t obstacle) -> bool
        {
            if (squaredDistance(boundCentre) > entry.boundRadius * entry.boundRadius)
                return false;
            for (std::uint32_t c = entry.firstCluster; c < entry.firstCluster + entry.clusterCount; ++c)
            {
                const SphereCluster &cluster = clusters_[c];
                if (entry.clusterCount > 1 && squaredDistance(scratch.clusterCentres[c]) > cluster.radius * cluster.radius)
                    continue;
                for (std::uint32_t i = cluster.firstSphere; i < cluster.firstSphere + cluster.sphereCount; ++i)
                    if (squaredDistance(scratch.sphereCentres[i]) <= spheres_[i].radius * spheres_[i].radius)
                    {
                        scratch.nearestObstacle[index] = obstacle;
                        return true;
                    }
            }
            return false;
        };
        auto touchesBox = [&](std::int32_t b)
        {
            const BoxObstacle &box = boxes_[static_cast<std::size_t>(b)];
            if (box.axisAligned)
                return touches([&box](const Eigen::Vector3d &p)
                               { return kernels::pointAlignedBoxSquaredDistance(p, box.centre, box.halfExtents); },
                               box.obstacle);
            return touches(
                [&box](const Eigen::Vector3d &p)
                { return kernels::pointBoxSquaredDistance(p, box.worldToLocal, box.centre, box.halfExtents); },
                box.obstacle);
        };
        auto touchesSphere = [&](std::int32_t s)
        {
            const SphereObstacle &sphere = sphereObstacles_[static_cast<std::size_t>(s)];
            return touches([&sphere](const Eigen::Vector3d &p)
                           { return kernels::pointSphereSquaredDistance(p, sphere.centre, sphere.radius); },
                           sphere.obstacle);
        };
        auto touchesCylinder = [&](std::int32_t c)
        {
            const CylinderObstacle &cylinder = cylinders_[static_cast<std::size_t>(c)];
            return touches(
                [&cylinder](const Eigen::Vector3d &p)
                {
                    return kernels::pointCylinderSquaredDistance(p, cylinder.worldToLocal, cylinder.centre,
                                                                 cylinder.radius, cylinder.halfLength);
                },
                cylinder.obstacle);
        };

        if (entry.sphereCount > 0)
        {
            const std::int32_t guess = scratch.nearestObstacle[index];
            if (guess >= 0)
            {
                const ObstacleEntry &obstacle = obstacles_[static_cast<std::size_t>(guess)];
                const bool hit = obstacle.type == ShapeType::Box    ? touchesBox(obstacle.index) :
                                 obstacle.type == ShapeType::Sphere ? touchesSphere(obstacle.index) :
                                                                      touchesCylinder(obstacle.index);
                if (hit)
                    return true;
            }
            for (std::int32_t b : entry.boxes)
                if (boxes_[static_cast<std::size_t>(b)].obstacle != guess && touchesBox(b))
                    return true;
            for (std::int32_t s : entry.spheres)
                if (sphereObstacles_[static_cast<std::size_t>(s)].obstacle != guess && touchesSphere(s))
                    return true;
            for (std::int32_t c : entry.cylinders)
                if (cylinders_[static_cast<std::size_t>(c)].obstacle != guess && touchesCylinder(c))
                    return true;
        }
        for (std::uint32_t k = entry.sphereCount; k < entry.sphereCount + entry.solidCount; ++k)
        {
            const Part solid = part(scratch, entry, k);
            for (std::int32_t o : entry.obstacles)
            {
                if (obstacleLowerBound(solid.pose.translation(), solid.boundRadius, o) > 0.0)
                    continue;
                const ObstacleEntry &obstacle = obstacles_[static_cast<std::size_t>(o)];
                if (fclContact(*solid.geometry, solid.pose, *obstacle.geometry, obstacle.pose))
                {
                    scratch.nearestObstacle[index] = o;
                    return true;
                }
            }
        }
        return false;
    }

    bool CollisionWorld::worldContact(CollisionScratch &scratch) const
    {
        assert(scratch.owner == id_ && "prepare() the scratch with this world first");
        const std::size_t count = links_.size();
        if (count == 0)
            return false;
        const std::size_t start = static_cast<std::size_t>(scratch.nearestLink) < count ?
                                      static_cast<std::size_t>(scratch.nearestLink) :
                                      0;
        for (std::size_t step = 0; step < count; ++step)
        {
            const std::size_t index = (start + step) % count;
            if (linkContact(scratch, index))
            {
                scratch.nearestLink = static_cast<std::int32_t>(index);
                return true;
            }
        }
        return false;
    }

    double CollisionWorld::pairDistance(const CollisionScratch &scratch, const SelfPair &pair,
                                        double threshold) const
    {
        const LinkEntry &a = links_[static_cast<std::size_t>(pair.a)];
        const LinkEntry &b = links_[static_cast<std::size_t>(pair.b)];
        // Only values below the threshold matter to the caller, so they are the starting bound.
        double best = threshold;
        std::uint32_t closedFormA = 0;  // parts of a handled in closed form against all spheres of b
        if (!options_.fclOnly)
        {
            closedFormA = a.sphereCount;
            for (std::uint32_t ca = a.firstCluster; ca < a.firstCluster + a.clusterCount; ++ca)
                for (std::uint32_t cb = b.firstCluster; cb < b.firstCluster + b.clusterCount; ++cb)
                {
                    const SphereCluster &clusterA = clusters_[ca];
                    const SphereCluster &clusterB = clusters_[cb];
                    const double reach = best + clusterA.radius + clusterB.radius;
                    if ((scratch.clusterCentres[ca] - scratch.clusterCentres[cb]).squaredNorm() >= reach * reach)
                        continue;
                    for (std::uint32_t i = clusterA.firstSphere; i < clusterA.firstSphere + clusterA.sphereCount; ++i)
                        for (std::uint32_t j = clusterB.firstSphere; j < clusterB.firstSphere + clusterB.sphereCount;
                             ++j)
                        {
                            const double radii = spheres_[i].radius + spheres_[j].radius;
                            const double limit = best + radii;
                            const double squared = (scratch.sphereCentres[i] - scratch.sphereCentres[j]).squaredNorm();
                            if (squared < limit * limit)
                            {
                                best = std::sqrt(squared) - radii;
                                if (best <= 0.0)
                                    return 0.0;
                            }
                        }
                }
        }
        const std::uint32_t partsA = a.sphereCount + a.solidCount;
        const std::uint32_t partsB = b.sphereCount + b.solidCount;
        for (std::uint32_t k = 0; k < partsA; ++k)
        {
            // With the closed form, sphere-sphere is done: spheres of a meet only b's solids.
            const std::uint32_t firstB = k < closedFormA ? b.sphereCount : 0;
            if (firstB >= partsB)
                continue;
            const Part partA = part(scratch, a, k);
            for (std::uint32_t l = firstB; l < partsB; ++l)
            {
                const Part partB = part(scratch, b, l);
                if (!options_.fclOnly && (partA.pose.translation() - partB.pose.translation()).norm() -
                                                 partA.boundRadius - partB.boundRadius >=
                                             best)
                    continue;
                Eigen::Vector3d onA, onB;
                const double distance = fclDistance(*partA.geometry, partA.pose, *partB.geometry, partB.pose,
                                                    options_.gjkTolerance, onA, onB);
                if (distance < best)
                {
                    best = distance;
                    if (best <= 0.0)
                        return 0.0;
                }
            }
        }
        return best;
    }

    double CollisionWorld::selfDistance(const CollisionScratch &scratch, double *perJoint) const
    {
        assert(scratch.owner == id_ && "prepare() the scratch with this world first");
        if (perJoint)
            std::fill(perJoint, perJoint + robot_->dof(), kInfinity);
        double minimum = kInfinity;
        for (const SelfPair &pair : selfPairs_)
        {
            // A pair matters only if it can lower some value it contributes to.
            double threshold = minimum;
            if (perJoint)
            {
                threshold = 0.0;
                for (std::uint32_t k = pair.firstJoint; k < pair.firstJoint + pair.jointCount; ++k)
                    threshold = std::max(threshold, perJoint[selfPairJoints_[k]]);
            }
            if (!options_.fclOnly)
            {
                const LinkEntry &a = links_[static_cast<std::size_t>(pair.a)];
                const LinkEntry &b = links_[static_cast<std::size_t>(pair.b)];
                const double bound =
                    (scratch.boundCentres[static_cast<std::size_t>(pair.a)] -
                     scratch.boundCentres[static_cast<std::size_t>(pair.b)])
                        .norm() -
                    a.boundRadius - b.boundRadius;
                if (bound >= threshold)
                    continue;
            }
            const double distance = pairDistance(scratch, pair, threshold);
            minimum = std::min(minimum, distance);
            if (perJoint)
                for (std::uint32_t k = pair.firstJoint; k < pair.firstJoint + pair.jointCount; ++k)
                    perJoint[selfPairJoints_[k]] = std::min(perJoint[selfPairJoints_[k]], distance);
        }
        return minimum;
    }

    bool CollisionWorld::pairContact(const CollisionScratch &scratch, const SelfPair &pair) const
    {
        const LinkEntry &a = links_[static_cast<std::size_t>(pair.a)];
        const LinkEntry &b = links_[static_cast<std::size_t>(pair.b)];
        std::uint32_t closedFormA = 0;
        if (!options_.fclOnly)
        {
            closedFormA = a.sphereCount;
            for (std::uint32_t ca = a.firstCluster; ca < a.firstCluster + a.clusterCount; ++ca)
                for (std::uint32_t cb = b.firstCluster; cb < b.firstCluster + b.clusterCount; ++cb)
                {
                    const SphereCluster &clusterA = clusters_[ca];
                    const SphereCluster &clusterB = clusters_[cb];
                    const double reach = clusterA.radius + clusterB.radius;
                    if ((scratch.clusterCentres[ca] - scratch.clusterCentres[cb]).squaredNorm() > reach * reach)
                        continue;
                    for (std::uint32_t i = clusterA.firstSphere; i < clusterA.firstSphere + clusterA.sphereCount; ++i)
                        for (std::uint32_t j = clusterB.firstSphere; j < clusterB.firstSphere + clusterB.sphereCount;
                             ++j)
                        {
                            const double radii = spheres_[i].radius + spheres_[j].radius;
                            if ((scratch.sphereCentres[i] - scratch.sphereCentres[j]).squaredNorm() <= radii * radii)
                                return true;
                        }
                }
        }
        const std::uint32_t partsA = a.sphereCount + a.solidCount;
        const std::uint32_t partsB = b.sphereCount + b.solidCount;
        for (std::uint32_t k = 0; k < partsA; ++k)
        {
            const std::uint32_t firstB = k < closedFormA ? b.sphereCount : 0;
            if (firstB >= partsB)
                continue;
            const Part partA = part(scratch, a, k);
            for (std::uint32_t l = firstB; l < partsB; ++l)
            {
                const Part partB = part(scratch, b, l);
                if (!options_.fclOnly && (partA.pose.translation() - partB.pose.translation()).norm() >
                                             partA.boundRadius + partB.boundRadius)
                    continue;
                if (fclContact(*partA.geometry, partA.pose, *partB.geometry, partB.pose))
                    return true;
            }
        }
        return false;
    }

    bool CollisionWorld::selfContact(const CollisionScratch &scratch) const
    {
        assert(scratch.owner == id_ && "prepare() the scratch with this world first");
        for (const SelfPair &pair : selfPairs_)
        {
            if (!options_.fclOnly)
            {
                const LinkEntry &a = links_[static_cast<std::size_t>(pair.a)];
                const LinkEntry &b = links_[static_cast<std::size_t>(pair.b)];
                if ((scratch.boundCentres[static_cast<std::size_t>(pair.a)] -
                     scratch.boundCentres[static_cast<std::size_t>(pair.b)])
                        .norm() > a.boundRadius + b.boundRadius)
                    continue;
            }
            if (pairContact(scratch, pair))
                return true;
        }
        return false;
    }
}  // namespace burstar
