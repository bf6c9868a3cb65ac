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
    /// World positions of the robot's geometry at one configuration, and what they were computed from, so
    /// that the next configuration recomputes only the links below the first joint that changed.
    struct RobotGeometry
    {
        std::vector<Eigen::Isometry3d> poses;        ///< world pose of every robot link
        std::vector<Eigen::Vector3d> sphereCentres;  ///< world centre of every robot sphere
        std::vector<Eigen::Vector3d> boundCentres;   ///< world centre of every geometric link's bounding sphere
        std::vector<Eigen::Vector3d> clusterCentres; ///< world centre of every sphere cluster's bounding sphere
        /// Per geometric link: its cluster and sphere centres are up to date. A contact check fills them only
        /// for the links whose bounding sphere comes near something.
        std::vector<char> centresReady;
        std::vector<double> jointValues;             ///< what poses were computed for; NaN: unknown
        std::vector<double> cosine, sine;            ///< of jointValues, per joint
    };

    /// Working memory of one thread's queries: the geometry of the last prepare(), the hints that order the
    /// next query, and what single-joint sweeps reuse. Sized on first use and reused, so queries allocate
    /// nothing.
    struct CollisionScratch
    {
        RobotGeometry geometry;                      ///< the configuration of the last prepare()
        std::vector<std::int32_t> nearestObstacle;   ///< per geometric link: the nearest obstacle last time
        std::int32_t nearestLink{0};                 ///< the geometric link nearest to the world last time
        std::uint64_t owner{0};                      ///< id of the world everything here belongs to

        /// The start of the last single-joint sweep, and per geometric link its distance to the world there:
        /// consecutive edges out of one lattice state share them.
        RobotGeometry sweepBase;
        std::vector<double> baseDistance;            ///< exact when below baseDistanceCap, else only >= it
        std::vector<double> baseDistanceCap;
        std::vector<double> basePairDistance;        ///< per self pair, remembered like baseDistance
        std::vector<double> basePairCap;
        std::vector<double> baseReach;               ///< per link and joint, how far it moves per radian; < 0 unknown
        /// Per joint: what it does not move, 0 unknown, 1 free, 2 touching.
        std::vector<char> baseUnmovedState;
        // Per-sweep work arrays.
        std::vector<Eigen::Vector3d> sweepBound, sweepClusters, sweepSpheres;
        std::vector<double> sweepOffsets;            ///< per sample, the joint's motion from the base
        std::vector<Eigen::Matrix3d> sweepTurns;     ///< per sample, the rotation about the joint axis
        std::vector<char> sweepTurnReady;
        std::vector<double> certificateAt, certificateRadius;  ///< one link's: offset and half width, radians

        /// The joint vector of the OMPL state a checker is looking at.
        std::vector<double> stateJoints;
        /// A state the checker found valid last, for end states checked again and again (goal connections);
        /// keyed by the world that answered.
        std::vector<double> rememberedValid;
        std::uint64_t rememberedWorld{0};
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
        /// below reads the scratch filled here, by this world (checked by assert). Only the links below the
        /// first joint whose value differs from the last prepared configuration are recomputed.
        void prepare(const double *q, CollisionScratch &scratch) const;

        /// prepare(), worldContact() and, when self is set, selfContact() in one, placing only the geometry
        /// that comes near something: the state check.
        bool contact(const double *q, CollisionScratch &scratch, bool self) const;

        /// Minimum distance between robot and world; see DistanceQuery for the per-link profile.
        DistanceOutcome worldDistance(CollisionScratch &scratch, const DistanceQuery &query) const;
        DistanceOutcome worldDistance(CollisionScratch &scratch) const { return worldDistance(scratch, {}); }

        /// True when some robot-world pair is in contact; returns at the first one.
        bool worldContact(CollisionScratch &scratch) const;

        /// Minimum distance over the self-collision pairs (+inf without pairs). When perJoint is not null it
        /// receives, for every joint j, the minimum over the pairs whose relative pose joint j changes.
        double selfDistance(const CollisionScratch &scratch, double *perJoint = nullptr) const;

        /// True when some self-collision pair is in contact; returns at the first one.
        bool selfContact(CollisionScratch &scratch) const;

        /// Separating half-spaces for generalized burs. One slot per (robot sphere, obstacle its link is checked
        /// against) and per (robot box or cylinder, obstacle), in a fixed order: halfSpaceCount() slots in all.
        std::size_t halfSpaceCount() const { return halfSpaceCount_; }

        /// At configuration q (placed in the caller's geometry, not in any scratch): for every slot, with c the
        /// centre of the robot sphere (of a box's or cylinder's bounding sphere) and O the point of the obstacle
        /// nearest to c, the plane through O with normal n = (c - O) / |c - O|. The obstacle is convex (a box,
        /// sphere or cylinder), so it lies in {x : n.x <= n.O}. Stored as (n, n.O); a centre on or inside the
        /// obstacle gives no plane, (0, +inf). Where a link's bounding sphere is farther than tightWithin from
        /// an obstacle, all of the link's slots for it share the plane taken at the bounding sphere's centre
        /// (valid for every part, looser, one closest point instead of one per part). linkBound (robot link
        /// count entries) receives each link's halfSpaceDistance at q; pass the same geometry and linkBound to
        /// halfSpaceDistance afterwards.
        void separatingHalfSpaces(const double *q, RobotGeometry &geometry, Eigen::Vector4d *planes,
                                  double *linkBound,
                                  double tightWithin = std::numeric_limits<double>::infinity()) const;

        /// A lower bound on the robot's distance to the world at q from half-spaces recorded at another
        /// configuration: per link, the minimum over its spheres s and the obstacles o it is checked against of
        /// n.c_s(q) - n.O - r_s (bounding spheres for boxes and cylinders). Never above the true distance (the
        /// obstacle lies behind its plane); -inf where a slot has no plane. linkBound (per robot link, +inf for
        /// links without geometry or obstacles) is updated for the links whose pose differs from the geometry's
        /// last configuration; the others keep their values. Returns the minimum over all links. Allocates
        /// nothing once geometry has its sizes.
        double halfSpaceDistance(const double *q, const Eigen::Vector4d *planes, RobotGeometry &geometry,
                                 double *linkBound) const;

        /// RobotModel::enclosingRadii at the prepared configuration, from the world positions already computed.
        void enclosingRadii(const CollisionScratch &scratch, double *jointRadii, double *linkRadii) const;

        /// A motion of one joint from the configuration `from`: the joint takes values[0], values[1], ... in
        /// turn while the others keep their values. Returns the index of the first of these configurations at
        /// which the robot touches the world, or itself when self is set (as contact() would find); count
        /// when none does.
        ///
        /// The answer is the configuration-by-configuration check's, but most configurations are never placed.
        /// What the joint does not move is checked once, at `from`. A link the joint moves is, at every angle
        /// within its distance (to all it can touch) divided by how far it moves per radian, free: distances at
        /// `from` and at the configurations that must be placed decide the others (conservative advancement).
        /// Consecutive motions from the same `from` share its distances. Only for joints that canSweep().
        std::size_t firstSweepContact(const double *from, std::size_t joint, const double *values, std::size_t count,
                                      bool self, CollisionScratch &scratch) const;
        /// True when the robot is made of spheres only (and the world is not fclOnly).
        bool canSweep(std::size_t joint) const { return canSweep_[joint] != 0; }

        const RobotModel &robot() const { return *robot_; }
        const Options &options() const { return options_; }
        /// Unique per world (unlike its address): what a thread's remembered answers are keyed by.
        std::uint64_t id() const { return id_; }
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
            double commonRadius;          // the radius all of its spheres share, or -1
            std::uint32_t firstFarthest, farthestCount;  // into farthestCandidates_
            std::vector<std::int32_t> boxes, spheres, cylinders;  // typed indices
            std::vector<std::int32_t> obstacles;                  // global indices, for the FCL pairs
        };
        struct SelfPair
        {
            std::int32_t a, b;  // LinkEntry indices
            std::uint32_t firstJoint, jointCount;  // into selfPairJoints_: the joints that change the pair's pose
        };
        // A link of the kinematic chain, laid out for forward kinematics.
        enum class Motion : std::uint8_t
        {
            Fixed,
            RotateZ,     // revolute about +z or -z, the common case: two columns mix
            Rotate,      // revolute about another axis
            Translate
        };
        struct ChainLink
        {
            std::int32_t parent;
            std::int32_t joint;
            Motion motion;
            double axisSign;  // RotateZ: +1 or -1
            Eigen::Vector3d axis;
            Eigen::Matrix3d originRotation;
            Eigen::Vector3d originTranslation;
        };
        struct Nearest;
        struct Part;
        struct SweepFrame;

        // Forward kinematics from the first joint whose value changed; returns the first geometric link entry
        // whose geometry moved (links_.size() when nothing changed).
        std::size_t updateKinematics(const double *q, RobotGeometry &geometry) const;
        void placeCentres(RobotGeometry &geometry, std::size_t index) const;
        // One link's half-space bound at the geometry's configuration; places its centres.
        double linkHalfSpaceDistance(RobotGeometry &geometry, std::size_t index, const Eigen::Vector4d *planes) const;
        // The first robot link whose pose differs between the geometry's configuration and q.
        std::size_t firstChangedLink(const RobotGeometry &geometry, const double *q) const;
        // Makes scratch.geometry the sweep base when that is nearer to q.
        void takeSweepBaseIfNearer(const double *q, CollisionScratch &scratch) const;
        void resizeGeometry(RobotGeometry &geometry) const;
        Part part(const RobotGeometry &geometry, const LinkEntry &entry, std::uint32_t k) const;
        double obstacleLowerBound(const Eigen::Vector3d &centre, double radius, std::int32_t obstacle) const;
        Eigen::Vector3d closestObstaclePoint(const Eigen::Vector3d &point, std::int32_t obstacle) const;
        // Both return true when they stopped before checking every pair (contact or below stopBelow).
        bool linkDistance(const CollisionScratch &scratch, std::size_t index, double cap, double stopBelow,
                          double &best, Nearest &nearest) const;
        bool linkDistanceFcl(const CollisionScratch &scratch, std::size_t index, double stopBelow, double &best,
                             Nearest &nearest) const;
        bool linkContact(CollisionScratch &scratch, std::size_t index) const;
        // Calls visit(squaredDistance, obstacle) for each sphere, box and cylinder obstacle the link can touch,
        // guess (an obstacle id, or -1) first, until a call returns true; squaredDistance(p) is the closed-form
        // squared distance from point p to the obstacle (0 inside). True when a call did.
        template <class Visit>
        bool visitKernelObstacles(const LinkEntry &entry, std::int32_t guess, Visit &&visit) const;
        double pairDistance(const CollisionScratch &scratch, const SelfPair &pair, double threshold) const;
        bool pairContact(CollisionScratch &scratch, const SelfPair &pair) const;
        void resizeScratch(CollisionScratch &scratch) const;
        // The sweep's distance of one sphere link, placed by the given centres (indexed like the world's
        // clusters and spheres), to the world when world is set and to its self partners that selfJoint does not
        // move (at the sweep base) when selfJoint is not null. Values at or above cap only say "at least cap".
        double sweepDistance(std::size_t index, const Eigen::Vector3d &bound, const Eigen::Vector3d *clusters,
                             const Eigen::Vector3d *spheres, double cap, bool world, const std::size_t *selfJoint,
                             const CollisionScratch &scratch) const;
        // The same at the sweep base (with the self partners that joint does not move when self is set),
        // remembered between sweeps from the same base.
        double baseDistance(std::size_t index, std::size_t joint, double cap, bool self,
                            CollisionScratch &scratch) const;
        // True when the geometry's configuration differs from q in that joint at most.
        bool sweepBaseServes(const RobotGeometry &geometry, const double *q, std::size_t joint) const;
        double basePairDistance(std::size_t pair, double cap, CollisionScratch &scratch) const;
        // The smallest of best and the sphere-sphere distances between two sphere links, each placed by its own
        // centres; returns at contact (0).
        double spherePairDistance(std::size_t a, const Eigen::Vector3d &boundA, const Eigen::Vector3d *clustersA,
                                  const Eigen::Vector3d *spheresA, std::size_t b, const Eigen::Vector3d &boundB,
                                  const Eigen::Vector3d *clustersB, const Eigen::Vector3d *spheresB,
                                  double best) const;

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
        std::vector<ChainLink> chain_;              // one per robot link
        std::vector<std::uint32_t> firstEntryFrom_;  // robot link k -> first LinkEntry whose link is >= k
        std::vector<std::uint32_t> partnerFirst_;    // LinkEntry -> its self partners in partners_
        std::vector<std::uint32_t> partners_;       // partner LinkEntry indices
        std::vector<std::uint32_t> partnerPairs_;   // and the SelfPair each forms with its link
        std::vector<char> canSweep_;                // per joint
        std::vector<std::uint32_t> farthestCandidates_;  // per LinkEntry: the spheres the enclosing radii look at
        bool spheresOnly_{true};                    // no robot link carries a box or cylinder
        std::vector<std::uint32_t> firstHalfSpace_;  // per LinkEntry: its first half-space slot
        std::size_t halfSpaceCount_{0};
        std::size_t worldPairCount_{0};
        std::size_t gjkPairCount_{0};
    };
}  // namespace burstar
