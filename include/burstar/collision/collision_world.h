#pragma once

#include <cstdint>
#include <limits>
#include <memory>
#include <vector>

#include <Eigen/Geometry>

#include "burstar/collision/collision_scratch.h"
#include "burstar/robot/robot_model.h"
#include "burstar/scene/scene.h"

namespace burstar
{
    /// A robot and the obstacles of a scene, laid out for fast distance queries.
    ///
    /// Robot spheres against obstacle spheres, boxes and cylinders use exact closed-form distances. Every pair
    /// that involves a robot box or cylinder goes through FCL's distance()/collide() on shared const geometry
    /// (libccd, distance tolerance 1e-8). Distances are clamped at 0: any pair at distance <= 0 is in contact and
    /// counts as 0, since FCL without signed distance reports no depth.
    ///
    /// Pairs allowed by the scene's ACM are skipped, both link-obstacle (link name vs object id) and link-link.
    /// Immutable after construction; queries are thread-safe when every thread uses its own CollisionScratch.
    ///
    /// The parts behind it, one concern each, are in src/collision/: RobotBody (the robot's spheres, clusters and
    /// solids, placed at a configuration; enclosing_radii.cpp), ObstacleSet (the obstacles by kind), WorldPairs
    /// (robot-world distance and contact), SelfPairs (self-collision), HalfSpaces (generalized burs' bound) and
    /// JointSweep (single-joint motions).
    class CollisionWorld
    {
    public:
        struct Options
        {
            /// Compute every pair through FCL, without any pruning: the slow reference for tests.
            bool fclOnly{false};
            /// libccd's distance tolerance for GJK pairs.
            double gjkTolerance{1e-8};
            /// Cull obstacles by their bounds (a tree per link, for scenes of many obstacles); off, every query
            /// visits every obstacle. The answers are the same either way.
            bool broadphase{true};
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
        std::size_t halfSpaceCount() const;

        /// At configuration q (placed in the caller's geometry, not in any scratch): for every slot, with c the
        /// centre of the robot sphere (of a box's, cylinder's or mesh's bounding sphere) and O the point of the
        /// obstacle nearest to c, the plane through O with normal n = (c - O) / |c - O|. The obstacle is convex (a
        /// box, sphere or cylinder), so it lies in {x : n.x <= n.O}; for a mesh obstacle, convex or not, O is
        /// taken on the mesh's bounding box (in the mesh frame), which holds it. Stored as (n, n.O); a centre on or inside the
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
        bool canSweep(std::size_t joint) const;

        const RobotModel &robot() const { return *robot_; }
        const Options &options() const { return options_; }
        /// Unique per world (unlike its address): what a thread's remembered answers are keyed by.
        std::uint64_t id() const { return id_; }
        std::size_t obstacleCount() const;
        std::size_t selfPairCount() const;
        /// Robot-world pairs that are checked; those among them that FCL computes iteratively (GJK), whose
        /// distances may be slightly over-estimated.
        std::size_t worldPairCount() const;
        std::size_t gjkPairCount() const;
        bool hasGjkPairs() const { return gjkPairCount() > 0; }
        /// True for links that carry collision geometry.
        bool hasGeometry(std::size_t link) const;

        /// The calling thread's scratch, shared by all worlds (each prepare() overwrites it).
        static CollisionScratch &threadScratch();

    private:
        struct Parts;  // the robot's geometry, the obstacles and the queries' parts (src/collision/)

        // Sizes the scratch for this world and takes it over from another world.
        void resizeScratch(CollisionScratch &scratch) const;
        // Makes the sweep base the scratch's geometry when that is nearer to q.
        void takeSweepBaseIfNearer(const double *q, CollisionScratch &scratch) const;

        std::shared_ptr<const RobotModel> robot_;
        Options options_;
        std::uint64_t id_;  // unique per world, unlike its address, so stale hints are never taken for ours
        std::unique_ptr<const Parts> parts_;
    };
}  // namespace burstar
