#include "burstar/collision/collision_world.h"
#include "burstar/collision/fcl_geometry.h"
#include "burstar/error.h"

#include <algorithm>
#include <atomic>
#include <cassert>
#include <cmath>
#include <cstring>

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

        // A separating plane is recorded only for a point at least this far outside the obstacle, so that
        // rounding cannot tilt its normal (BurPrimitives takes 1e-8 m off every half-space bound).
        constexpr double kPlaneMinimumDistance = 1e-5;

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
        // Robots and scenes carry meshes before the distances to them exist (issue 17, phase 2): refuse them here.
        const std::string meshesNotYet = "mesh geometry is not supported by the collision checker yet (use spheres, "
                                         "boxes or cylinders";
        for (const Link &link : robot_->links())
            for (const Shape &shape : link.shapes)
                if (shape.type == ShapeType::Mesh)
                    throw InputError("robot '" + robot_->name() + "'", "link '" + link.name + "' collision",
                                     meshesNotYet + ", or make spheres of the meshes with burstar spherize)");
        for (const Obstacle &obstacle : scene.obstacles)
            if (obstacle.shape.type == ShapeType::Mesh)
                throw InputError(scene.name.empty() ? "scene" : "scene '" + scene.name + "'",
                                 "object '" + obstacle.id + "' meshes", meshesNotYet + ")");
        for (std::size_t i = 0; i < scene.obstacles.size(); ++i)
        {
            const Shape &shape = scene.obstacles[i].shape;
            ObstacleEntry entry{shape.type, 0, fclGeometry(shape), shape.pose};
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
                    solids_.push_back({fclGeometry(shape), shape.pose, shape.boundingRadius()});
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
                    sphereGeometry_.push_back(fclGeometry(Shape::sphere(sphereBalls[i].radius)));
                }
            }
            entry.sphereCount = static_cast<std::uint32_t>(spheres_.size()) - entry.firstSphere;
            entry.commonRadius = entry.sphereCount > 0 ? spheres_[entry.firstSphere].radius : -1.0;
            for (std::uint32_t i = entry.firstSphere; i < entry.firstSphere + entry.sphereCount; ++i)
                if (spheres_[i].radius != entry.commonRadius)
                    entry.commonRadius = -1.0;
            // The spheres that can be farthest from a joint axis. The distance to a line is convex, so among
            // equal spheres whose centres lie exactly on one segment (a planar arm's link) the ends decide.
            entry.firstFarthest = static_cast<std::uint32_t>(farthestCandidates_.size());
            std::uint32_t endA = entry.firstSphere, endB = entry.firstSphere;
            for (std::uint32_t i = entry.firstSphere; i < entry.firstSphere + entry.sphereCount; ++i)
                for (std::uint32_t k = i + 1; k < entry.firstSphere + entry.sphereCount; ++k)
                    if ((spheres_[i].centre - spheres_[k].centre).squaredNorm() >
                        (spheres_[endA].centre - spheres_[endB].centre).squaredNorm())
                    {
                        endA = i;
                        endB = k;
                    }
            bool onSegment = entry.commonRadius >= 0.0 && entry.sphereCount > 2;
            // A link without spheres has no valid sphere index to read.
            const Eigen::Vector3d along = onSegment ? Eigen::Vector3d(spheres_[endB].centre - spheres_[endA].centre)
                                                    : Eigen::Vector3d::Zero();
            for (std::uint32_t i = entry.firstSphere; i < entry.firstSphere + entry.sphereCount && onSegment; ++i)
            {
                const Eigen::Vector3d offset = spheres_[i].centre - spheres_[endA].centre;
                const double t = offset.dot(along);
                onSegment = offset.cross(along) == Eigen::Vector3d::Zero() && t >= 0.0 && t <= along.squaredNorm();
            }
            if (onSegment)
                farthestCandidates_.insert(farthestCandidates_.end(), {endA, endB});
            else
                for (std::uint32_t i = entry.firstSphere; i < entry.firstSphere + entry.sphereCount; ++i)
                    farthestCandidates_.push_back(i);
            entry.farthestCount = static_cast<std::uint32_t>(farthestCandidates_.size()) - entry.firstFarthest;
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

        const auto &joints = robot_->joints();
        chain_.resize(links.size());
        for (std::size_t k = 0; k < links.size(); ++k)
        {
            ChainLink &chainLink = chain_[k];
            chainLink.parent = links[k].parent;
            chainLink.joint = links[k].joint;
            chainLink.originRotation = links[k].origin.linear();
            chainLink.originTranslation = links[k].origin.translation();
            chainLink.motion = Motion::Fixed;
            chainLink.axisSign = 1.0;
            chainLink.axis = Eigen::Vector3d::UnitZ();
            if (chainLink.joint < 0)
                continue;
            const Joint &joint = joints[static_cast<std::size_t>(chainLink.joint)];
            chainLink.axis = joint.axis;
            if (joint.type == JointType::Prismatic)
                chainLink.motion = Motion::Translate;
            else if (joint.axis.x() == 0.0 && joint.axis.y() == 0.0)
            {
                chainLink.motion = Motion::RotateZ;
                chainLink.axisSign = joint.axis.z() > 0.0 ? 1.0 : -1.0;
            }
            else
                chainLink.motion = Motion::Rotate;
        }
        firstEntryFrom_.resize(links.size() + 1);
        for (std::size_t k = 0, e = 0; k <= links.size(); ++k)
        {
            while (e < links_.size() && static_cast<std::size_t>(links_[e].link) < k)
                ++e;
            firstEntryFrom_[k] = static_cast<std::uint32_t>(e);
        }

        std::vector<std::vector<std::pair<std::uint32_t, std::uint32_t>>> partners(links_.size());
        for (std::size_t p = 0; p < selfPairs_.size(); ++p)
        {
            const SelfPair &pair = selfPairs_[p];
            partners[static_cast<std::size_t>(pair.a)].emplace_back(pair.b, p);
            partners[static_cast<std::size_t>(pair.b)].emplace_back(pair.a, p);
        }
        for (const auto &list : partners)
        {
            partnerFirst_.push_back(static_cast<std::uint32_t>(partners_.size()));
            for (const auto &[partner, pair] : list)
            {
                partners_.push_back(partner);
                partnerPairs_.push_back(pair);
            }
        }
        partnerFirst_.push_back(static_cast<std::uint32_t>(partners_.size()));

        // Half-space slots of generalized burs: per link, every sphere and solid against every obstacle it is
        // checked against.
        firstHalfSpace_.resize(links_.size() + 1);
        for (std::size_t e = 0; e < links_.size(); ++e)
        {
            firstHalfSpace_[e] = static_cast<std::uint32_t>(halfSpaceCount_);
            halfSpaceCount_ += std::size_t(links_[e].sphereCount + links_[e].solidCount) * links_[e].obstacles.size();
        }
        firstHalfSpace_[links_.size()] = static_cast<std::uint32_t>(halfSpaceCount_);

        spheresOnly_ = solids_.empty();
        // Sweeps place spheres only; a robot with boxes or cylinders is checked state by state.
        canSweep_.assign(dof, !options_.fclOnly && spheresOnly_ ? 1 : 0);
    }

    CollisionWorld::~CollisionWorld() = default;

    CollisionScratch &CollisionWorld::threadScratch()
    {
        static thread_local CollisionScratch scratch;
        return scratch;
    }

    void CollisionWorld::resizeGeometry(RobotGeometry &geometry) const
    {
        // Grow only: several worlds may share one thread's scratch.
        if (geometry.poses.size() < robot_->linkCount())
            geometry.poses.resize(robot_->linkCount(), Eigen::Isometry3d::Identity());
        if (geometry.sphereCentres.size() < spheres_.size())
            geometry.sphereCentres.resize(spheres_.size());
        if (geometry.boundCentres.size() < links_.size())
            geometry.boundCentres.resize(links_.size());
        if (geometry.clusterCentres.size() < clusters_.size())
            geometry.clusterCentres.resize(clusters_.size());
        if (geometry.centresReady.size() < links_.size())
            geometry.centresReady.resize(links_.size(), 0);
        if (geometry.cosine.size() < robot_->dof())
        {
            geometry.cosine.resize(robot_->dof());
            geometry.sine.resize(robot_->dof());
        }
    }

    void CollisionWorld::resizeScratch(CollisionScratch &scratch) const
    {
        // Sizes only grow, and another world that grows them takes the scratch over.
        if (scratch.owner == id_)
            return;
        resizeGeometry(scratch.geometry);
        resizeGeometry(scratch.sweepBase);
        if (scratch.nearestObstacle.size() < links_.size())
            scratch.nearestObstacle.resize(links_.size());
        if (scratch.baseDistance.size() < links_.size())
        {
            scratch.baseDistance.resize(links_.size());
            scratch.baseDistanceCap.resize(links_.size());
        }
        if (scratch.sweepSpheres.size() < spheres_.size())
            scratch.sweepSpheres.resize(spheres_.size());
        if (scratch.sweepClusters.size() < clusters_.size())
            scratch.sweepClusters.resize(clusters_.size());
        if (scratch.basePairDistance.size() < selfPairs_.size())
        {
            scratch.basePairDistance.resize(selfPairs_.size());
            scratch.basePairCap.resize(selfPairs_.size());
        }
        if (scratch.baseReach.size() < links_.size() * robot_->dof())
            scratch.baseReach.resize(links_.size() * robot_->dof());
        if (scratch.baseUnmovedState.size() < robot_->dof())
            scratch.baseUnmovedState.resize(robot_->dof());
        if (scratch.stateJoints.size() < robot_->dof())
            scratch.stateJoints.resize(robot_->dof());
        // Nothing of another world's sweep base can be reused.
        scratch.sweepBase.jointValues.clear();
        std::fill(scratch.nearestObstacle.begin(), scratch.nearestObstacle.end(), -1);
        scratch.nearestLink = 0;
        // Another world's poses are no start for incremental kinematics.
        scratch.geometry.jointValues.clear();
        scratch.sweepBase.jointValues.clear();
        scratch.owner = id_;
    }

    namespace
    {
        bool sameValue(double a, double b)
        {
            // Bitwise, so that a NaN marks "unknown" and -0 is not taken for +0.
            return std::memcmp(&a, &b, sizeof(double)) == 0;
        }

        // out = parent * (rotation, translation), on the 3x4 part only (the last row stays 0 0 0 1).
        void compose(const Eigen::Isometry3d &parent, const Eigen::Matrix3d &rotation,
                     const Eigen::Vector3d &translation, Eigen::Isometry3d &out)
        {
            const double *p = parent.data();  // column-major 4x4
            const double *r = rotation.data();
            double *o = out.data();
            for (int column = 0; column < 3; ++column)
            {
                const double r0 = r[3 * column], r1 = r[3 * column + 1], r2 = r[3 * column + 2];
                o[4 * column] = p[0] * r0 + p[4] * r1 + p[8] * r2;
                o[4 * column + 1] = p[1] * r0 + p[5] * r1 + p[9] * r2;
                o[4 * column + 2] = p[2] * r0 + p[6] * r1 + p[10] * r2;
            }
            const double t0 = translation.x(), t1 = translation.y(), t2 = translation.z();
            o[12] = p[0] * t0 + p[4] * t1 + p[8] * t2 + p[12];
            o[13] = p[1] * t0 + p[5] * t1 + p[9] * t2 + p[13];
            o[14] = p[2] * t0 + p[6] * t1 + p[10] * t2 + p[14];
        }

        Eigen::Vector3d transformPoint(const Eigen::Isometry3d &pose, const Eigen::Vector3d &point)
        {
            const double *p = pose.data();
            const double x = point.x(), y = point.y(), z = point.z();
            return {p[0] * x + p[4] * y + p[8] * z + p[12], p[1] * x + p[5] * y + p[9] * z + p[13],
                    p[2] * x + p[6] * y + p[10] * z + p[14]};
        }
    }  // namespace

    std::size_t CollisionWorld::updateKinematics(const double *q, RobotGeometry &geometry) const
    {
        const std::size_t dof = robot_->dof();
        const auto &joints = robot_->joints();
        std::size_t firstLink = chain_.size();
        if (geometry.jointValues.size() != dof)
        {
            geometry.jointValues.assign(dof, std::numeric_limits<double>::quiet_NaN());
            firstLink = 0;
        }
        for (std::size_t j = 0; j < dof; ++j)
        {
            if (sameValue(q[j], geometry.jointValues[j]))
                continue;
            geometry.jointValues[j] = q[j];
            if (joints[j].type != JointType::Prismatic)
            {
                // Side by side, so that the compiler makes one sincos call of them.
                const double c = std::cos(q[j]), s = std::sin(q[j]);
                geometry.cosine[j] = c;
                geometry.sine[j] = s;
            }
            firstLink = std::min(firstLink, static_cast<std::size_t>(joints[j].link));
        }
        // Links are stored parents first, and a link below joint j comes after j's child link.
        for (std::size_t k = firstLink; k < chain_.size(); ++k)
        {
            const ChainLink &link = chain_[k];
            Eigen::Isometry3d &pose = geometry.poses[k];
            if (link.parent < 0)
            {
                pose.linear() = link.originRotation;
                pose.translation() = link.originTranslation;
            }
            else
                compose(geometry.poses[static_cast<std::size_t>(link.parent)], link.originRotation,
                        link.originTranslation, pose);
            if (link.motion == Motion::Fixed)
                continue;
            const auto j = static_cast<std::size_t>(link.joint);
            double *m = pose.data();
            switch (link.motion)
            {
                case Motion::RotateZ:
                {
                    // pose <- pose * Rot(+-z, q): the first two columns mix.
                    const double c = geometry.cosine[j], s = link.axisSign * geometry.sine[j];
                    for (int row = 0; row < 3; ++row)
                    {
                        const double x = m[row], y = m[4 + row];
                        m[row] = c * x + s * y;
                        m[4 + row] = c * y - s * x;
                    }
                    break;
                }
                case Motion::Rotate:
                {
                    // Rodrigues: Rot = c I + s [a]x + (1 - c) a a^T.
                    const double c = geometry.cosine[j], s = geometry.sine[j], t = 1.0 - c;
                    const double ax = link.axis.x(), ay = link.axis.y(), az = link.axis.z();
                    Eigen::Matrix3d rotation;
                    rotation << c + t * ax * ax, t * ax * ay - s * az, t * ax * az + s * ay,
                                t * ay * ax + s * az, c + t * ay * ay, t * ay * az - s * ax,
                                t * az * ax - s * ay, t * az * ay + s * ax, c + t * az * az;
                    const Eigen::Matrix3d linear = pose.linear() * rotation;
                    pose.linear() = linear;
                    break;
                }
                case Motion::Translate:
                    pose.translation() += pose.linear() * (q[j] * link.axis);
                    break;
                case Motion::Fixed:
                    break;
            }
        }
        return firstLink < chain_.size() ? firstEntryFrom_[firstLink] : links_.size();
    }

    void CollisionWorld::placeCentres(RobotGeometry &geometry, std::size_t index) const
    {
        const LinkEntry &entry = links_[index];
        const Eigen::Isometry3d &pose = geometry.poses[static_cast<std::size_t>(entry.link)];
        for (std::uint32_t c = entry.firstCluster; c < entry.firstCluster + entry.clusterCount; ++c)
            geometry.clusterCentres[c] = transformPoint(pose, clusters_[c].centre);
        for (std::uint32_t i = entry.firstSphere; i < entry.firstSphere + entry.sphereCount; ++i)
            geometry.sphereCentres[i] = transformPoint(pose, spheres_[i].centre);
        geometry.centresReady[index] = 1;
    }

    std::size_t CollisionWorld::firstChangedLink(const RobotGeometry &geometry, const double *q) const
    {
        if (geometry.jointValues.size() != robot_->dof())
            return 0;
        std::size_t first = chain_.size();
        for (std::size_t j = 0; j < robot_->dof(); ++j)
            if (!sameValue(q[j], geometry.jointValues[j]))
                first = std::min(first, static_cast<std::size_t>(robot_->joints()[j].link));
        return first;
    }

    void CollisionWorld::takeSweepBaseIfNearer(const double *q, CollisionScratch &scratch) const
    {
        // A search expands a child of the state it expanded last, more often than not: the sweep base still
        // holds that state, and then only the links below the changed joint move.
        if (firstChangedLink(scratch.sweepBase, q) > firstChangedLink(scratch.geometry, q))
        {
            std::swap(scratch.geometry, scratch.sweepBase);
            scratch.sweepBase.jointValues.clear();  // its distances belong to the geometry just taken
        }
    }

    void CollisionWorld::prepare(const double *q, CollisionScratch &scratch) const
    {
        resizeScratch(scratch);
        takeSweepBaseIfNearer(q, scratch);
        RobotGeometry &geometry = scratch.geometry;
        const std::size_t changed = updateKinematics(q, geometry);
        for (std::size_t e = 0; e < links_.size(); ++e)
        {
            if (e >= changed)
                geometry.boundCentres[e] =
                    transformPoint(geometry.poses[static_cast<std::size_t>(links_[e].link)], links_[e].boundCentre);
            else if (geometry.centresReady[e])
                continue;
            placeCentres(geometry, e);
        }
    }

    bool CollisionWorld::contact(const double *q, CollisionScratch &scratch, bool self) const
    {
        resizeScratch(scratch);
        RobotGeometry &geometry = scratch.geometry;
        const std::size_t changed = updateKinematics(q, geometry);
        for (std::size_t e = changed; e < links_.size(); ++e)
        {
            geometry.boundCentres[e] =
                transformPoint(geometry.poses[static_cast<std::size_t>(links_[e].link)], links_[e].boundCentre);
            geometry.centresReady[e] = 0;
        }
        if (worldContact(scratch))
            return true;
        return self && selfContact(scratch);
    }

    CollisionWorld::Part CollisionWorld::part(const RobotGeometry &geometry, const LinkEntry &entry,
                                              std::uint32_t k) const
    {
        if (k < entry.sphereCount)
        {
            const std::uint32_t i = entry.firstSphere + k;
            return {sphereGeometry_[i].get(), translation(geometry.sphereCentres[i]), spheres_[i].radius};
        }
        const RobotSolid &solid = solids_[entry.firstSolid + (k - entry.sphereCount)];
        return {solid.geometry.get(), geometry.poses[static_cast<std::size_t>(entry.link)] * solid.pose,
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

    template <class Visit>
    bool CollisionWorld::visitKernelObstacles(const LinkEntry &entry, std::int32_t guess, Visit &&visit) const
    {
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
        if (guess >= 0)
        {
            const ObstacleEntry &obstacle = obstacles_[static_cast<std::size_t>(guess)];
            const bool done = obstacle.type == ShapeType::Box    ? visitBox(obstacle.index) :
                              obstacle.type == ShapeType::Sphere ? visitSphere(obstacle.index) :
                                                                   visitCylinder(obstacle.index);
            if (done)
                return true;
        }
        for (const std::int32_t b : entry.boxes)
            if (boxes_[static_cast<std::size_t>(b)].obstacle != guess && visitBox(b))
                return true;
        for (const std::int32_t s : entry.spheres)
            if (sphereObstacles_[static_cast<std::size_t>(s)].obstacle != guess && visitSphere(s))
                return true;
        for (const std::int32_t c : entry.cylinders)
            if (cylinders_[static_cast<std::size_t>(c)].obstacle != guess && visitCylinder(c))
                return true;
        return false;
    }

    bool CollisionWorld::linkDistance(const CollisionScratch &scratch, std::size_t index, double cap,
                                      double stopBelow, double &best, Nearest &nearest) const
    {
        const LinkEntry &entry = links_[index];
        const Eigen::Vector3d &boundCentre = scratch.geometry.boundCentres[index];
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
                    if (squaredDistance(scratch.geometry.clusterCentres[c]) >= reach * reach)
                        continue;
                }
                const std::uint32_t end = cluster.firstSphere + cluster.sphereCount;
                for (std::uint32_t i = cluster.firstSphere; i < end; ++i)
                {
                    const double radius = spheres_[i].radius;
                    const double limit = std::min(best, cap) + radius;
                    const double squared = squaredDistance(scratch.geometry.sphereCentres[i]);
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
        if (sphereCount > 0 && visitKernelObstacles(entry, scratch.nearestObstacle[index], visit))
            return true;

        for (std::uint32_t k = sphereCount; k < sphereCount + entry.solidCount; ++k)
        {
            const Part solid = part(scratch.geometry, entry, k);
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
            const Part robotPart = part(scratch.geometry, entry, k);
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
                        const Eigen::Vector3d &centre =
                            scratch.geometry.sphereCentres[static_cast<std::size_t>(nearest.sphere)];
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
        RobotGeometry &geometry = scratch.geometry;
        if (options_.fclOnly)
        {
            if (!geometry.centresReady[index])
                placeCentres(geometry, index);
            for (std::uint32_t k = 0; k < entry.sphereCount + entry.solidCount; ++k)
            {
                const Part robotPart = part(scratch.geometry, entry, k);
                for (std::int32_t o : entry.obstacles)
                {
                    const ObstacleEntry &obstacle = obstacles_[static_cast<std::size_t>(o)];
                    if (fclContact(*robotPart.geometry, robotPart.pose, *obstacle.geometry, obstacle.pose))
                        return true;
                }
            }
            return false;
        }

        const Eigen::Vector3d &boundCentre = geometry.boundCentres[index];
        auto touches = [&](const auto &squaredDistance, std::int32_t obstacle) -> bool
        {
            if (squaredDistance(boundCentre) > entry.boundRadius * entry.boundRadius)
                return false;
            // Most links are nowhere near an obstacle: their spheres are placed only once one is.
            if (!geometry.centresReady[index])
                placeCentres(geometry, index);
            for (std::uint32_t c = entry.firstCluster; c < entry.firstCluster + entry.clusterCount; ++c)
            {
                const SphereCluster &cluster = clusters_[c];
                if (entry.clusterCount > 1 &&
                    squaredDistance(scratch.geometry.clusterCentres[c]) > cluster.radius * cluster.radius)
                    continue;
                for (std::uint32_t i = cluster.firstSphere; i < cluster.firstSphere + cluster.sphereCount; ++i)
                    if (squaredDistance(scratch.geometry.sphereCentres[i]) <= spheres_[i].radius * spheres_[i].radius)
                    {
                        scratch.nearestObstacle[index] = obstacle;
                        return true;
                    }
            }
            return false;
        };
        if (entry.sphereCount > 0 && visitKernelObstacles(entry, scratch.nearestObstacle[index], touches))
            return true;
        for (std::uint32_t k = entry.sphereCount; k < entry.sphereCount + entry.solidCount; ++k)
        {
            const Part solid = part(scratch.geometry, entry, k);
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
                    if ((scratch.geometry.clusterCentres[ca] - scratch.geometry.clusterCentres[cb]).squaredNorm() >=
                        reach * reach)
                        continue;
                    for (std::uint32_t i = clusterA.firstSphere; i < clusterA.firstSphere + clusterA.sphereCount; ++i)
                        for (std::uint32_t j = clusterB.firstSphere; j < clusterB.firstSphere + clusterB.sphereCount;
                             ++j)
                        {
                            const double radii = spheres_[i].radius + spheres_[j].radius;
                            const double limit = best + radii;
                            const double squared =
                                (scratch.geometry.sphereCentres[i] - scratch.geometry.sphereCentres[j]).squaredNorm();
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
            const Part partA = part(scratch.geometry, a, k);
            for (std::uint32_t l = firstB; l < partsB; ++l)
            {
                const Part partB = part(scratch.geometry, b, l);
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
                    (scratch.geometry.boundCentres[static_cast<std::size_t>(pair.a)] -
                     scratch.geometry.boundCentres[static_cast<std::size_t>(pair.b)])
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

    bool CollisionWorld::pairContact(CollisionScratch &scratch, const SelfPair &pair) const
    {
        const LinkEntry &a = links_[static_cast<std::size_t>(pair.a)];
        const LinkEntry &b = links_[static_cast<std::size_t>(pair.b)];
        for (const std::int32_t index : {pair.a, pair.b})
            if (!scratch.geometry.centresReady[static_cast<std::size_t>(index)])
                placeCentres(scratch.geometry, static_cast<std::size_t>(index));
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
                    if ((scratch.geometry.clusterCentres[ca] - scratch.geometry.clusterCentres[cb]).squaredNorm() >
                        reach * reach)
                        continue;
                    for (std::uint32_t i = clusterA.firstSphere; i < clusterA.firstSphere + clusterA.sphereCount; ++i)
                        for (std::uint32_t j = clusterB.firstSphere; j < clusterB.firstSphere + clusterB.sphereCount;
                             ++j)
                        {
                            const double radii = spheres_[i].radius + spheres_[j].radius;
                            if ((scratch.geometry.sphereCentres[i] - scratch.geometry.sphereCentres[j]).squaredNorm() <=
                                radii * radii)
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
            const Part partA = part(scratch.geometry, a, k);
            for (std::uint32_t l = firstB; l < partsB; ++l)
            {
                const Part partB = part(scratch.geometry, b, l);
                if (!options_.fclOnly && (partA.pose.translation() - partB.pose.translation()).norm() >
                                             partA.boundRadius + partB.boundRadius)
                    continue;
                if (fclContact(*partA.geometry, partA.pose, *partB.geometry, partB.pose))
                    return true;
            }
        }
        return false;
    }

    bool CollisionWorld::selfContact(CollisionScratch &scratch) const
    {
        assert(scratch.owner == id_ && "prepare() the scratch with this world first");
        for (const SelfPair &pair : selfPairs_)
        {
            if (!options_.fclOnly)
            {
                const LinkEntry &a = links_[static_cast<std::size_t>(pair.a)];
                const LinkEntry &b = links_[static_cast<std::size_t>(pair.b)];
                if ((scratch.geometry.boundCentres[static_cast<std::size_t>(pair.a)] -
                     scratch.geometry.boundCentres[static_cast<std::size_t>(pair.b)])
                        .norm() > a.boundRadius + b.boundRadius)
                    continue;
            }
            if (pairContact(scratch, pair))
                return true;
        }
        return false;
    }

    double CollisionWorld::linkHalfSpaceDistance(RobotGeometry &geometry, std::size_t index,
                                                 const Eigen::Vector4d *planes) const
    {
        placeCentres(geometry, index);
        const LinkEntry &entry = links_[index];
        const std::size_t obstacles = entry.obstacles.size();
        const Eigen::Vector4d *plane = planes + firstHalfSpace_[index];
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
            bound(geometry.sphereCentres[i], spheres_[i].radius);
        const Eigen::Isometry3d &pose = geometry.poses[static_cast<std::size_t>(entry.link)];
        for (std::uint32_t i = entry.firstSolid; i < entry.firstSolid + entry.solidCount; ++i)
            bound(transformPoint(pose, solids_[i].pose.translation()), solids_[i].boundRadius);
        return best;
    }

    void CollisionWorld::separatingHalfSpaces(const double *q, RobotGeometry &geometry, Eigen::Vector4d *planes,
                                              double *linkBound, double tightWithin) const
    {
        resizeGeometry(geometry);
        updateKinematics(q, geometry);
        std::fill(linkBound, linkBound + robot_->linkCount(), kInfinity);
        for (std::size_t e = 0; e < links_.size(); ++e)
        {
            placeCentres(geometry, e);
            const LinkEntry &entry = links_[e];
            const std::size_t obstacles = entry.obstacles.size();
            Eigen::Vector4d *first = planes + firstHalfSpace_[e];
            // The obstacle's point O nearest to c; the obstacle, convex, lies behind the plane through O normal
            // to c - O (the projection property of convex sets). A centre on or inside the obstacle (a solid's
            // bounding sphere may reach in) has no such plane. Inside, c - O is 0 or rounding noise (~1e-16 m);
            // beyond kPlaneMinimumDistance that noise tilts the normal by < 1e-10 rad, which moves the plane by
            // < 1e-9 m across an obstacle of 10 m, below the 1e-8 m that BurPrimitives takes off every bound.
            const auto plane = [&](const Eigen::Vector3d &c, std::int32_t o, double &distance) -> Eigen::Vector4d
            {
                const Eigen::Vector3d onObstacle = closestObstaclePoint(c, o);
                const Eigen::Vector3d away = c - onObstacle;
                distance = away.norm();
                if (!(distance > kPlaneMinimumDistance) || !std::isfinite(distance))
                    return Eigen::Vector4d(0.0, 0.0, 0.0, kInfinity);
                const Eigen::Vector3d n = away / distance;
                return Eigen::Vector4d(n.x(), n.y(), n.z(), n.dot(onObstacle));
            };
            const Eigen::Isometry3d &pose = geometry.poses[static_cast<std::size_t>(entry.link)];
            const std::uint32_t parts = entry.sphereCount + entry.solidCount;
            const auto centre = [&](std::uint32_t k) -> Eigen::Vector3d
            {
                if (k < entry.sphereCount)
                    return geometry.sphereCentres[entry.firstSphere + k];
                return transformPoint(pose, solids_[entry.firstSolid + (k - entry.sphereCount)].pose.translation());
            };
            geometry.boundCentres[e] = transformPoint(pose, entry.boundCentre);
            for (std::size_t slot = 0; slot < obstacles; ++slot)
            {
                const std::int32_t o = entry.obstacles[slot];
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
                            first[std::size_t(k) * obstacles + slot] = shared;
                        continue;
                    }
                }
                double distance = 0.0;
                for (std::uint32_t k = 0; k < parts; ++k)
                    first[std::size_t(k) * obstacles + slot] = plane(centre(k), o, distance);
            }
            linkBound[static_cast<std::size_t>(entry.link)] = linkHalfSpaceDistance(geometry, e, planes);
        }
    }

    double CollisionWorld::halfSpaceDistance(const double *q, const Eigen::Vector4d *planes, RobotGeometry &geometry,
                                             double *linkBound) const
    {
        resizeGeometry(geometry);
        const std::size_t changed = updateKinematics(q, geometry);
        double best = kInfinity;
        for (std::size_t e = 0; e < links_.size(); ++e)
        {
            double &bound = linkBound[static_cast<std::size_t>(links_[e].link)];
            if (e >= changed)
                bound = linkHalfSpaceDistance(geometry, e, planes);
            best = std::min(best, bound);
        }
        return best;
    }

    void CollisionWorld::enclosingRadii(const CollisionScratch &scratch, double *jointRadii, double *linkRadii) const
    {
        const RobotGeometry &geometry = scratch.geometry;
        if (!spheresOnly_)
        {
            robot_->enclosingRadii(geometry.poses.data(), jointRadii, linkRadii);
            return;
        }
        // The same bound as RobotModel's for sphere robots, from the sphere centres prepare() placed: each
        // sphere's farthest point from the axis is its centre's distance plus its radius.
        const auto &joints = robot_->joints();
        const std::size_t dof = joints.size();
        const std::size_t linkCount = robot_->linkCount();
        if (linkRadii)
            std::fill(linkRadii, linkRadii + dof * linkCount, 0.0);
        for (std::size_t j = 0; j < dof; ++j)
        {
            const Joint &joint = joints[j];
            const auto first = static_cast<std::size_t>(joint.link);
            if (joint.type == JointType::Prismatic)
            {
                jointRadii[j] = 1.0;
                if (linkRadii)
                    for (std::size_t k = first; k < linkCount; ++k)
                        linkRadii[j * linkCount + k] = robot_->moves(j, k) ? 1.0 : 0.0;
                continue;
            }
            const Eigen::Isometry3d &frame = geometry.poses[first];
            const Eigen::Vector3d point = frame.translation();
            const Eigen::Vector3d direction = frame.linear() * joint.axis;
            double jointRadius = 0.0;
            for (std::size_t e = firstEntryFrom_[first]; e < links_.size(); ++e)
            {
                const LinkEntry &entry = links_[e];
                if (!robot_->moves(j, static_cast<std::size_t>(entry.link)))
                    continue;
                double linkRadius = 0.0;
                const std::uint32_t *candidate = farthestCandidates_.data() + entry.firstFarthest;
                if (entry.commonRadius >= 0.0)
                {
                    // One square root per link: the farthest centre decides.
                    double farthest = 0.0;
                    for (std::uint32_t c = 0; c < entry.farthestCount; ++c)
                        farthest = std::max(
                            farthest, (geometry.sphereCentres[candidate[c]] - point).cross(direction).squaredNorm());
                    linkRadius = std::sqrt(farthest) + entry.commonRadius;
                }
                else
                    for (std::uint32_t c = 0; c < entry.farthestCount; ++c)
                        linkRadius = std::max(linkRadius,
                                              (geometry.sphereCentres[candidate[c]] - point).cross(direction).norm() +
                                                  spheres_[candidate[c]].radius);
                if (linkRadii)
                    linkRadii[j * linkCount + static_cast<std::size_t>(entry.link)] = linkRadius;
                jointRadius = std::max(jointRadius, linkRadius);
            }
            jointRadii[j] = jointRadius;
        }
    }

    namespace
    {
        // Certificates stop this far short of touching: far above rounding, far below any clearance that
        // matters.
        constexpr double kSweepSlack = 1e-9;
        constexpr double kTwoPi = 6.283185307179586476925286766559;
    }  // namespace

    double CollisionWorld::sweepDistance(std::size_t index, const Eigen::Vector3d &bound,
                                         const Eigen::Vector3d *clusterCentres, const Eigen::Vector3d *sphereCentres,
                                         double cap, bool world, const std::size_t *selfJoint,
                                         const CollisionScratch &scratch) const
    {
        const LinkEntry &entry = links_[index];
        double best = cap;
        // As in linkDistance: squared distances against (best + radius)^2, a square root only on improvement.
        auto visit = [&](const auto &squaredDistance, std::int32_t) -> bool
        {
            const double linkReach = best + entry.boundRadius;
            if (squaredDistance(bound) >= linkReach * linkReach)
                return false;
            for (std::uint32_t c = entry.firstCluster; c < entry.firstCluster + entry.clusterCount; ++c)
            {
                const SphereCluster &cluster = clusters_[c];
                if (entry.clusterCount > 1)
                {
                    const double reach = best + cluster.radius;
                    if (squaredDistance(clusterCentres[c]) >= reach * reach)
                        continue;
                }
                for (std::uint32_t i = cluster.firstSphere; i < cluster.firstSphere + cluster.sphereCount; ++i)
                {
                    const double radius = spheres_[i].radius;
                    const double limit = best + radius;
                    const double squared = squaredDistance(sphereCentres[i]);
                    if (squared < limit * limit)
                    {
                        best = std::max(std::sqrt(squared) - radius, 0.0);
                        if (best <= 0.0)
                            return true;
                    }
                }
            }
            return false;
        };
        // The obstacle the clearance queries found nearest to this link first: the bound it gives prunes most
        // others.
        if (world && visitKernelObstacles(entry, scratch.nearestObstacle[index], visit))
            return 0.0;
        if (!selfJoint)
            return best;

        // Partners the joint does not move stand still at the sweep base: obstacles made of spheres.
        const RobotGeometry &base = scratch.sweepBase;
        for (std::uint32_t p = partnerFirst_[index]; p < partnerFirst_[index + 1] && best > 0.0; ++p)
        {
            const std::uint32_t l = partners_[p];
            if (robot_->moves(*selfJoint, static_cast<std::size_t>(links_[l].link)))
                continue;
            best = spherePairDistance(index, bound, clusterCentres, sphereCentres, l, base.boundCentres[l],
                                      base.clusterCentres.data(), base.sphereCentres.data(), best);
        }
        return best;
    }

    double CollisionWorld::spherePairDistance(std::size_t a, const Eigen::Vector3d &boundA,
                                              const Eigen::Vector3d *clustersA, const Eigen::Vector3d *spheresA,
                                              std::size_t b, const Eigen::Vector3d &boundB,
                                              const Eigen::Vector3d *clustersB, const Eigen::Vector3d *spheresB,
                                              double best) const
    {
        const LinkEntry &entryA = links_[a];
        const LinkEntry &entryB = links_[b];
        const double pairReach = best + entryA.boundRadius + entryB.boundRadius;
        if ((boundA - boundB).squaredNorm() >= pairReach * pairReach)
            return best;
        for (std::uint32_t ca = entryA.firstCluster; ca < entryA.firstCluster + entryA.clusterCount; ++ca)
            for (std::uint32_t cb = entryB.firstCluster; cb < entryB.firstCluster + entryB.clusterCount; ++cb)
            {
                const SphereCluster &clusterA = clusters_[ca];
                const SphereCluster &clusterB = clusters_[cb];
                const double reach = best + clusterA.radius + clusterB.radius;
                if ((clustersA[ca] - clustersB[cb]).squaredNorm() >= reach * reach)
                    continue;
                for (std::uint32_t i = clusterA.firstSphere; i < clusterA.firstSphere + clusterA.sphereCount; ++i)
                    for (std::uint32_t k = clusterB.firstSphere; k < clusterB.firstSphere + clusterB.sphereCount; ++k)
                    {
                        const double radii = spheres_[i].radius + spheres_[k].radius;
                        const double limit = best + radii;
                        const double squared = (spheresA[i] - spheresB[k]).squaredNorm();
                        if (squared < limit * limit)
                        {
                            best = std::max(std::sqrt(squared) - radii, 0.0);
                            if (best <= 0.0)
                                return 0.0;
                        }
                    }
            }
        return best;
    }

    double CollisionWorld::basePairDistance(std::size_t pair, double cap, CollisionScratch &scratch) const
    {
        double &known = scratch.basePairDistance[pair];
        double &knownCap = scratch.basePairCap[pair];
        // As baseDistance: exact below the cap it was computed with, else only known to be at least that.
        if (known < knownCap || known >= cap)
            return known;
        const RobotGeometry &base = scratch.sweepBase;
        const auto a = static_cast<std::size_t>(selfPairs_[pair].a);
        const auto b = static_cast<std::size_t>(selfPairs_[pair].b);
        known = spherePairDistance(a, base.boundCentres[a], base.clusterCentres.data(), base.sphereCentres.data(), b,
                                   base.boundCentres[b], base.clusterCentres.data(), base.sphereCentres.data(), cap);
        knownCap = cap;
        return known;
    }

    double CollisionWorld::baseDistance(std::size_t index, std::size_t joint, double cap, bool self,
                                        CollisionScratch &scratch) const
    {
        const RobotGeometry &base = scratch.sweepBase;
        // A remembered value serves when it is exact (below the cap it was computed with) or already enough.
        double &world = scratch.baseDistance[index];
        double &worldCap = scratch.baseDistanceCap[index];
        if (!(world < worldCap || world >= cap))
        {
            world = sweepDistance(index, base.boundCentres[index], base.clusterCentres.data(),
                                  base.sphereCentres.data(), cap, true, nullptr, scratch);
            worldCap = cap;
        }
        double distance = world;
        if (!self)
            return distance;
        // And the self partners the joint does not move: pair by pair, remembered for every joint's edges.
        for (std::uint32_t p = partnerFirst_[index]; p < partnerFirst_[index + 1] && distance > 0.0; ++p)
            if (!robot_->moves(joint, static_cast<std::size_t>(links_[partners_[p]].link)))
                distance = std::min(distance, basePairDistance(partnerPairs_[p], std::min(distance, cap), scratch));
        return distance;
    }

    bool CollisionWorld::sweepBaseServes(const RobotGeometry &geometry, const double *q, std::size_t joint) const
    {
        if (geometry.jointValues.size() != robot_->dof())
            return false;
        for (std::size_t j = 0; j < robot_->dof(); ++j)
            if (j != joint && !sameValue(q[j], geometry.jointValues[j]))
                return false;
        return true;
    }

    std::size_t CollisionWorld::firstSweepContact(const double *from, std::size_t joint, const double *values,
                                                  std::size_t count, bool self, CollisionScratch &scratch) const
    {
        assert(canSweep(joint));
        resizeScratch(scratch);
        // The samples are offsets of the moving joint from the base, so any base that differs from `from` in
        // that joint alone serves: the edges out of one lattice state share one base, certified prefix or not.
        if (!sweepBaseServes(scratch.sweepBase, from, joint))
        {
            RobotGeometry &base = scratch.sweepBase;
            std::size_t changed = 0;
            RobotGeometry &current = scratch.geometry;
            const bool currentPlaced = std::all_of(current.centresReady.begin(),
                                                   current.centresReady.begin() + static_cast<long>(links_.size()),
                                                   [](char ready) { return ready != 0; });
            if (currentPlaced && sweepBaseServes(current, from, joint))
                std::swap(current, base);  // the clearance query of the state being expanded placed everything
            else
            {
                changed = updateKinematics(from, base);
                for (std::size_t e = changed; e < links_.size(); ++e)
                {
                    base.boundCentres[e] =
                        transformPoint(base.poses[static_cast<std::size_t>(links_[e].link)], links_[e].boundCentre);
                    placeCentres(base, e);
                }
            }
            std::fill(scratch.baseDistance.begin() + static_cast<long>(changed), scratch.baseDistance.end(),
                      -kInfinity);
            std::fill(scratch.baseDistanceCap.begin() + static_cast<long>(changed), scratch.baseDistanceCap.end(),
                      -kInfinity);
            std::fill(scratch.baseReach.begin(), scratch.baseReach.end(), -1.0);
            std::fill(scratch.baseUnmovedState.begin(), scratch.baseUnmovedState.end(), 0);
            std::fill(scratch.basePairDistance.begin(), scratch.basePairDistance.end(), -kInfinity);
            std::fill(scratch.basePairCap.begin(), scratch.basePairCap.end(), -kInfinity);
        }
        if (count == 0)
            return 0;

        const RobotGeometry &base = scratch.sweepBase;
        const Joint &moving = robot_->joints()[joint];
        const auto jointLink = static_cast<std::size_t>(moving.link);
        const Eigen::Vector3d point = base.poses[jointLink].translation();
        const Eigen::Vector3d direction = base.poses[jointLink].linear() * moving.axis;
        const bool translate = moving.type == JointType::Prismatic;
        const double baseValue = base.jointValues[joint];
        auto offsetOf = [&](double value)
        {
            const double offset = value - baseValue;
            return moving.wraps() ? std::remainder(offset, kTwoPi) : offset;
        };
        std::vector<double> &offsets = scratch.sweepOffsets;
        offsets.resize(count);
        double maxOffset = 0.0, lowest = kInfinity, highest = -kInfinity;
        for (std::size_t i = 0; i < count; ++i)
        {
            offsets[i] = offsetOf(values[i]);
            maxOffset = std::max(maxOffset, std::abs(offsets[i]));
            lowest = std::min(lowest, offsets[i]);
            highest = std::max(highest, offsets[i]);
        }

        // What the joint does not move is where it is at the base, at every sample: links against the world,
        // and the self pairs whose relative pose the joint does not change. Touching there, every sample does.
        char &unmoved = scratch.baseUnmovedState[joint];
        if (unmoved == 0)
        {
            unmoved = 1;
            for (std::size_t e = 0; e < links_.size() && unmoved == 1; ++e)
                if (!robot_->moves(joint, static_cast<std::size_t>(links_[e].link)) &&
                    baseDistance(e, joint, 2.0 * kSweepSlack, false, scratch) <= 0.0)
                    unmoved = 2;
            for (std::size_t p = 0; p < selfPairs_.size() && self && unmoved == 1; ++p)
            {
                const bool movesA = robot_->moves(joint, static_cast<std::size_t>(links_[selfPairs_[p].a].link));
                const bool movesB = robot_->moves(joint, static_cast<std::size_t>(links_[selfPairs_[p].b].link));
                if (movesA == movesB && basePairDistance(p, 2.0 * kSweepSlack, scratch) <= 0.0)
                    unmoved = 2;
            }
        }
        if (unmoved == 2)
            return 0;

        // Link by link: the first sample in the given order at which the link touches something. Samples later
        // than the earliest contact found so far no longer matter.
        const std::size_t *selfJoint = self ? &joint : nullptr;
        scratch.sweepTurnReady.assign(count, 0);
        if (scratch.sweepTurns.size() < count)
            scratch.sweepTurns.resize(count);
        std::size_t first = count;
        for (std::size_t e = firstEntryFrom_[jointLink]; e < links_.size() && first > 0; ++e)
        {
            const LinkEntry &entry = links_[e];
            if (!robot_->moves(joint, static_cast<std::size_t>(entry.link)))
                continue;
            // How far any of the link's points travels per unit of joint motion.
            double &reach = scratch.baseReach[e * robot_->dof() + joint];
            if (!(reach >= 0.0))
            {
                reach = translate ? 1.0 : 0.0;
                for (std::uint32_t c = entry.firstCluster; c < entry.firstCluster + entry.clusterCount && !translate;
                     ++c)
                    reach = std::max(reach, (base.clusterCentres[c] - point).cross(direction).norm() +
                                                clusters_[c].radius);
            }
            const double needed = reach * maxOffset + 2.0 * kSweepSlack;
            const double atBase = baseDistance(e, joint, needed, self, scratch);
            if (atBase >= needed)
                continue;  // free all along the motion
            // A certificate: the link is free within halfWidth of the offset it was measured at.
            auto halfWidth = [reach](double distance)
            { return reach > 0.0 ? (distance - kSweepSlack) / reach : (distance > kSweepSlack ? kInfinity : -1.0); };
            const double baseHalfWidth = halfWidth(atBase);
            scratch.certificateAt.clear();
            scratch.certificateRadius.clear();
            for (std::size_t i = 0; i < first; ++i)
            {
                const double offset = offsets[i];
                if (std::abs(offset) < baseHalfWidth)
                    continue;
                bool certified = false;
                for (std::size_t k = 0; k < scratch.certificateAt.size() && !certified; ++k)
                    certified = std::abs(offset - scratch.certificateAt[k]) < scratch.certificateRadius[k];
                if (certified)
                    continue;

                // Place the link at this sample: turned (or shifted) about the joint axis from the base.
                Eigen::Matrix3d &turn = scratch.sweepTurns[i];
                if (!translate && !scratch.sweepTurnReady[i])
                {
                    // Rodrigues: c I + s [u]x + (1 - c) u u^T.
                    const double c = std::cos(offset), s = std::sin(offset), t = 1.0 - c;
                    const double ux = direction.x(), uy = direction.y(), uz = direction.z();
                    turn << c + t * ux * ux, t * ux * uy - s * uz, t * ux * uz + s * uy,
                            t * uy * ux + s * uz, c + t * uy * uy, t * uy * uz - s * ux,
                            t * uz * ux - s * uy, t * uz * uy + s * ux, c + t * uz * uz;
                    scratch.sweepTurnReady[i] = 1;
                }
                auto place = [&](const Eigen::Vector3d &p) -> Eigen::Vector3d
                {
                    if (translate)
                        return p + offset * direction;
                    return point + turn * (p - point);
                };
                const Eigen::Vector3d bound = place(base.boundCentres[e]);
                for (std::uint32_t c = entry.firstCluster; c < entry.firstCluster + entry.clusterCount; ++c)
                    scratch.sweepClusters[c] = place(base.clusterCentres[c]);
                for (std::uint32_t k = entry.firstSphere; k < entry.firstSphere + entry.sphereCount; ++k)
                    scratch.sweepSpheres[k] = place(base.sphereCentres[k]);

                // Enough to certify the farthest sample from here, no more: a small cap prunes most pairs.
                const double cap = reach * std::max(offset - lowest, highest - offset) + 2.0 * kSweepSlack;
                const double distance = sweepDistance(e, bound, scratch.sweepClusters.data(),
                                                      scratch.sweepSpheres.data(), cap, true, selfJoint, scratch);
                if (distance <= 0.0)
                {
                    first = i;
                    break;
                }
                scratch.certificateAt.push_back(offset);
                scratch.certificateRadius.push_back(halfWidth(distance));
            }
        }
        return first;
    }
}  // namespace burstar
