#pragma once

#include <cstdint>
#include <limits>
#include <memory>
#include <vector>

#include <Eigen/Geometry>

#include "burstar/robot/robot_model.h"
#include "burstar/scene/scene.h"

namespace fcl
{
    template <typename S>
    class CollisionGeometry;
}

namespace burstar
{
    /// Working memory of one thread's queries: link poses and world sphere centres of the last prepare(),
    /// and the hints that order the next query. Sized on first use and reused, so queries allocate nothing.
    struct CollisionScratch
    {
        std::vector<Eigen::Isometry3d> poses;        ///< world pose of every robot link
        std::vector<Eigen::Vector3d> sphereCentres;  ///< world centre of every robot sphere
        std::vector<Eigen::Vector3d> boundCentres;   ///< world centre of every geometric link's bounding sphere
        std::vector<Eigen::Vector3d> clusterCentres; ///< world centre of every sphere cluster's bounding sphere
        std::vector<std::int32_t> nearestObstacle;   ///< per geometric link: the nearest obstacle last time
        std::int32_t nearestLink{0};                 ///< the geometric link nearest to the world last time
        std::uint64_t owner{0};                      ///< id of the world the hints belong to
    };

    /// A robot and the obstacles of a scene, laid out for fast distance queries.
    ///
    /// Robot spheres against obstacle spheres, boxes and cylinders use exact closed-form distances. Every pair
    /// that involves a robot box or cylinder goes through FCL's distance()/collide() on shared const geometry
    /// (libccd, distance tolerance 1e-8). Distances are clamped at 0: any pair at distance <= 0 is in contact and
    /// counts as 0, since FCL without signed distance reports no depth.
    ///
    /// Pairs allowed by the scene's ACM are skipped, both link-obstacle (link name vs object id) and link-link.
    /// Immutable after construction; queries are thread-safe when every thread uses its own CollisionScratch.
    class CollisionWorld
    {
    public:
        struct Options
        {
            /// Compute every pair through FCL, without any pruning: the slow reference for tests.
            bool fclOnly{false};
            /// libccd's distance tolerance for GJK pairs.
            double gjkTolerance{1e-8};
        };

        /// What worldDistance() should compute and where to put the per-link profile.
        struct DistanceQuery
        {
            /// Stop as soon as the minimum is known to be below this value.
            double stopBelow{-std::numeric_limits<double>::infinity()};
            /// When not null, one entry per robot link (RobotModel::linkCount()): the link's distance to the
            /// world (+inf for links without geometry or with nothing to check), and its nearest points when the
            /// point arrays are not null.
            double *linkDistance{nullptr};
            Eigen::Vector3d *nearestOnRobot{nullptr};
            Eigen::Vector3d *nearestOnWorld{nullptr};
        };

        struct DistanceOutcome
        {
            double distance{std::numeric_limits<double>::infinity()};  ///< 0 in contact
            /// The query stopped at a value below stopBelow; distance is then an upper bound, and the link
            /// entries not finished are set to 0.
            bool stoppedEarly{false};
        };

        CollisionWorld(std::shared_ptr<const RobotModel> robot, const Scene &scene);
        CollisionWorld(std::shared_ptr<const RobotModel> robot, const Scene &scene, Options options);
        ~CollisionWorld();

        CollisionWorld(const CollisionWorld &) = delete;
        CollisionWorld &operator=(const CollisionWorld &) = delete;

        /// Forward kinematics of q (dof() values) and the world positions of the robot's geometry. Every query
        /// below reads the scratch filled here, by this world (checked by assert).
        void prepare(const double *q, CollisionScratch &scratch) const;

        /// Minimum distance between robot and world; see DistanceQuery for the per-link profile.
        DistanceOutcome worldDistance(CollisionScratch &scratch, const DistanceQuery &query) const;
        DistanceOutcome worldDistance(CollisionScratch &scratch) const { return worldDistance(scratch, {}); }

        /// True when some robot-world pair is in contact; returns at the first one.
        bool worldContact(CollisionScratch &scratch) const;

        /// Minimum distance over the self-collision pairs (+inf without pairs). When perJoint is not null it
        /// receives, for every joint j, the minimum over the pairs whose relative pose joint j changes.
        double selfDistance(const CollisionScratch &scratch, double *perJoint = nullptr) const;

        /// True when some self-collision pair is in contact; returns at the first one.
        bool selfContact(const CollisionScratch &scratch) const;

        const RobotModel &robot() const { return *robot_; }
        const Options &options() const { return options_; }
        std::size_t obstacleCount() const { return obstacles_.size(); }
        std::size_t selfPairCount() const { return selfPairs_.size(); }
        /// Robot-world pairs that are checked; those among them that FCL computes iteratively (GJK), whose
        /// distances may be slightly over-estimated.
        std::size_t worldPairCount() const { return worldPairCount_; }
        std::size_t gjkPairCount() const { return gjkPairCount_; }
        bool hasGjkPairs() const { return gjkPairCount_ > 0; }
        /// True for links that carry collision geometry.
        bool hasGeometry(std::size_t link) const { return linkRecord_[link] >= 0; }

        /// The calling thread's scratch, shared by all worlds (each prepare() overwrites it).
        static CollisionScratch &threadScratch();

    private:
        using Geometry = std::shared_ptr<const fcl::CollisionGeometry<double>>;

        // A robot sphere in its link's frame; the closed-form kernels' operand.
        struct RobotSphere
        {
            Eigen::Vector3d centre;
            double radius;
        };
        // Neighbouring spheres of one link under a bounding sphere, so that links with many spheres (a hand) are
        // pruned part by part rather than all or nothing.
        struct SphereCluster
        {
            Eigen::Vector3d centre;  // in the link frame
            double radius;
            std::uint32_t firstSphere, sphereCount;
        };
        // A robot box or cylinder: FCL handles it.
        struct RobotSolid
        {
            Geometry geometry;
            Eigen::Isometry3d pose;  // in the link frame
            double boundRadius;      // about pose.translation()
        };
        // Obstacles in flat arrays per type, with the inverse rotation for the point-to-shape kernels.
        struct BoxObstacle
        {
            Eigen::Matrix3d worldToLocal;
            Eigen::Vector3d centre;
            Eigen::Vector3d halfExtents;
            std::int32_t obstacle;
            bool axisAligned;  // worldToLocal is the identity
        };
        struct SphereObstacle
        {
            Eigen::Vector3d centre;
            double radius;
            std::int32_t obstacle;
        };
        struct CylinderObstacle
        {
            Eigen::Matrix3d worldToLocal;
            Eigen::Vector3d centre;
            double radius;
            double halfLength;
            std::int32_t obstacle;
        };
        struct ObstacleEntry
        {
            ShapeType type;
            std::int32_t index;  // into the array of its type
            Geometry geometry;
            Eigen::Isometry3d pose;
        };
        // A link with geometry, and the obstacles it is checked against (ACM applied), per type.
        struct LinkEntry
        {
            std::int32_t link;
            std::uint32_t firstSphere, sphereCount;
            std::uint32_t firstCluster, clusterCount;
            std::uint32_t firstSolid, solidCount;
            Eigen::Vector3d boundCentre;  // in the link frame: a sphere containing all of the link's geometry
            double boundRadius;
            std::vector<std::int32_t> boxes, spheres, cylinders;  // typed indices
            std::vector<std::int32_t> obstacles;                  // global indices, for the FCL pairs
        };
        struct SelfPair
        {
            std::int32_t a, b;  // LinkEntry indices
            std::uint32_t firstJoint, jointCount;  // into selfPairJoints_: the joints that change the pair's pose
        };
        struct Nearest;
        struct Part;

        Part part(const CollisionScratch &scratch, const LinkEntry &entry, std::uint32_t k) const;
        double obstacleLowerBound(const Eigen::Vector3d &centre, double radius, std::int32_t obstacle) const;
        Eigen::Vector3d closestObstaclePoint(const Eigen::Vector3d &point, std::int32_t obstacle) const;
        // Both return true when they stopped before checking every pair (contact or below stopBelow).
        bool linkDistance(const CollisionScratch &scratch, std::size_t index, double cap, double stopBelow,
                          double &best, Nearest &nearest) const;
        bool linkDistanceFcl(const CollisionScratch &scratch, std::size_t index, double stopBelow, double &best,
                             Nearest &nearest) const;
        bool linkContact(CollisionScratch &scratch, std::size_t index) const;
        double pairDistance(const CollisionScratch &scratch, const SelfPair &pair, double threshold) const;
        bool pairContact(const CollisionScratch &scratch, const SelfPair &pair) const;
        void resizeScratch(CollisionScratch &scratch) const;

        std::shared_ptr<const RobotModel> robot_;
        Options options_;
        std::uint64_t id_;  // unique per world, unlike its address, so stale hints are never taken for ours
        std::vector<RobotSphere> spheres_;
        std::vector<Geometry> sphereGeometry_;  // the same spheres for FCL (mixed self pairs, fclOnly)
        std::vector<SphereCluster> clusters_;
        std::vector<RobotSolid> solids_;
        std::vector<LinkEntry> links_;
        std::vector<std::int32_t> linkRecord_;  // robot link -> LinkEntry index, -1 without geometry
        std::vector<BoxObstacle> boxes_;
        std::vector<SphereObstacle> sphereObstacles_;
        std::vector<CylinderObstacle> cylinders_;
        std::vector<ObstacleEntry> obstacles_;
        std::vector<SelfPair> selfPairs_;
        std::vector<std::uint32_t> selfPairJoints_;
        std::size_t worldPairCount_{0};
        std::size_t gjkPairCount_{0};
    };
}  // namespace burstar
