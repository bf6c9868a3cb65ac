#pragma once

// Robot against world: which obstacles each geometric link is checked against, and the distance and contact
// queries over those pairs.

#include <cstdint>
#include <vector>

#include "burstar/collision/collision_world.h"
#include "obstacle_set.h"
#include "robot_body.h"

namespace burstar
{
    /// Per geometric link, the obstacles the scene's allowed collision matrix leaves it, with a broadphase over
    /// their bounds (ObstacleTree) once they are many: queries then visit only the obstacles whose bounds come
    /// within their reach, nearest first. Robot spheres against obstacle spheres, boxes
    /// and cylinders use the closed-form kernels, with the link's and its clusters' bounding spheres pruning
    /// whole groups; every pair with a robot box or cylinder goes through FCL, pruned by bounding spheres.
    /// Queries read the geometry the caller placed (CollisionWorld::prepare) and write only the scratch's hints.
    class WorldPairs
    {
    public:
        /// Below this many obstacles a link's queries loop over all of them: a tree would cost more than it culls.
        static constexpr std::size_t kBroadphaseMinimum = 32;

        /// fclOnly: every pair through FCL, without pruning (the slow reference); gjkTolerance: libccd's;
        /// broadphase: cull obstacles by their bounds (no effect with fclOnly).
        WorldPairs(const RobotBody &body, const ObstacleSet &obstacles, const Scene &scene, bool fclOnly,
                   double gjkTolerance, bool broadphase = true);

        /// The obstacles geometric link e is checked against.
        const ObstacleSet::Selection &obstaclesOf(std::size_t e) const { return selections_[e]; }
        /// Robot-world pairs checked (shape by obstacle), and those among them that FCL computes with GJK.
        std::size_t pairCount() const { return pairCount_; }
        std::size_t gjkPairCount() const { return gjkPairCount_; }

        /// Sizes the scratch's hints (grow only).
        void resize(CollisionScratch &scratch) const;

        CollisionWorld::DistanceOutcome distance(CollisionScratch &scratch,
                                                 const CollisionWorld::DistanceQuery &query) const;
        /// Places the sphere centres of the links whose bounding sphere touches something, as it goes.
        bool contact(CollisionScratch &scratch) const;

    private:
        struct Nearest;

        // Both return true when they stopped before checking every pair (contact or below stopBelow).
        // linkDistance and linkContact are the per-sphere loops: flattened (BURSTAR_FLATTEN), so that every
        // closed-form kernel is inlined into them however large they grow; what goes through FCL stays out of
        // line (BURSTAR_NOINLINE), or flattening would pull FCL's traversals in.
        bool linkDistance(const CollisionScratch &scratch, std::size_t e, double cap, double stopBelow,
                          double &best, Nearest &nearest) const;
        BURSTAR_NOINLINE bool linkDistanceFcl(const CollisionScratch &scratch, std::size_t e, double stopBelow,
                                              double &best, Nearest &nearest) const;
        bool linkContact(CollisionScratch &scratch, std::size_t e) const;
        BURSTAR_NOINLINE bool linkContactFcl(CollisionScratch &scratch, std::size_t e) const;
        /// One robot part against obstacle o through FCL: a nearer pair becomes best and nearest. True when that
        /// settles the query (contact or below stopBelow).
        BURSTAR_NOINLINE bool takeFclDistance(const RobotBody::Part &part, std::int32_t o, double stopBelow,
                                              double &best, Nearest &nearest) const;

        const RobotBody &body_;
        const ObstacleSet &obstacles_;
        std::vector<ObstacleSet::Selection> selections_;  // per geometric link
        bool fclOnly_;
        double gjkTolerance_;
        std::size_t pairCount_{0};
        std::size_t gjkPairCount_{0};
    };
}  // namespace burstar
