#include "burstar/collision/collision_world.h"

#include <atomic>
#include <cassert>

#include "half_spaces.h"
#include "joint_sweep.h"
#include "obstacle_set.h"
#include "robot_body.h"
#include "self_pairs.h"
#include "world_pairs.h"

namespace burstar
{
    namespace
    {
        std::atomic<std::uint64_t> nextWorldId{0};
    }  // namespace

    // Built in this order, each part on those before it; they refer to each other, so they stay where they are.
    struct CollisionWorld::Parts
    {
        Parts(std::shared_ptr<const RobotModel> robot, const Scene &scene, const Options &options)
          : body(std::move(robot)), obstacles(scene),
            world(body, obstacles, scene, options.fclOnly, options.gjkTolerance, options.broadphase),
            self(body, scene, options.fclOnly, options.gjkTolerance), halfSpaces(body, obstacles, world),
            sweep(body, obstacles, world, self, options.fclOnly)
        {
        }
        Parts(const Parts &) = delete;
        Parts &operator=(const Parts &) = delete;

        RobotBody body;
        ObstacleSet obstacles;
        WorldPairs world;
        SelfPairs self;
        HalfSpaces halfSpaces;
        JointSweep sweep;
    };

    CollisionWorld::CollisionWorld(std::shared_ptr<const RobotModel> robot, const Scene &scene)
      : CollisionWorld(std::move(robot), scene, Options())
    {
    }

    CollisionWorld::CollisionWorld(std::shared_ptr<const RobotModel> robot, const Scene &scene, Options options)
      : robot_(robot), options_(options), id_(nextWorldId.fetch_add(1) + 1),
        parts_(std::make_unique<const Parts>(std::move(robot), scene, options))
    {
    }

    CollisionWorld::~CollisionWorld() = default;

    CollisionScratch &CollisionWorld::threadScratch()
    {
        static thread_local CollisionScratch scratch;
        return scratch;
    }

    void CollisionWorld::resizeScratch(CollisionScratch &scratch) const
    {
        // Sizes only grow, and another world that grows them takes the scratch over.
        if (scratch.owner == id_)
            return;
        parts_->body.resize(scratch.geometry);
        parts_->world.resize(scratch);
        parts_->sweep.resize(scratch);
        if (scratch.stateJoints.size() < robot_->dof())
            scratch.stateJoints.resize(robot_->dof());
        std::fill(scratch.nearestObstacle.begin(), scratch.nearestObstacle.end(), -1);
        scratch.nearestLink = 0;
        // Another world's poses are no start for incremental kinematics.
        scratch.geometry.chain.invalidate();
        scratch.owner = id_;
    }

    void CollisionWorld::takeSweepBaseIfNearer(const double *q, CollisionScratch &scratch) const
    {
        // A search expands a child of the state it expanded last, more often than not: the sweep base still
        // holds that state, and then only the links below the changed joint move.
        const KinematicChain &chain = robot_->kinematics();
        if (chain.firstChangedLink(scratch.sweep.base.chain, q) > chain.firstChangedLink(scratch.geometry.chain, q))
        {
            std::swap(scratch.geometry, scratch.sweep.base);
            scratch.sweep.base.chain.invalidate();  // its distances belong to the geometry just taken
        }
    }

    void CollisionWorld::prepare(const double *q, CollisionScratch &scratch) const
    {
        resizeScratch(scratch);
        takeSweepBaseIfNearer(q, scratch);
        const RobotBody &body = parts_->body;
        RobotGeometry &geometry = scratch.geometry;
        const std::size_t changed = body.updatePoses(q, geometry);
        for (std::size_t e = 0; e < body.linkCount(); ++e)
        {
            if (e >= changed)
                body.placeBound(geometry, e);
            else if (geometry.centresReady[e])
                continue;
            body.placeCentres(geometry, e);
        }
    }

    bool CollisionWorld::contact(const double *q, CollisionScratch &scratch, bool self) const
    {
        resizeScratch(scratch);
        const RobotBody &body = parts_->body;
        RobotGeometry &geometry = scratch.geometry;
        const std::size_t changed = body.updatePoses(q, geometry);
        for (std::size_t e = changed; e < body.linkCount(); ++e)
        {
            body.placeBound(geometry, e);
            geometry.centresReady[e] = 0;
        }
        if (parts_->world.contact(scratch))
            return true;
        return self && parts_->self.contact(geometry);
    }

    CollisionWorld::DistanceOutcome CollisionWorld::worldDistance(CollisionScratch &scratch,
                                                                  const DistanceQuery &query) const
    {
        assert(scratch.owner == id_ && "prepare() the scratch with this world first");
        return parts_->world.distance(scratch, query);
    }

    bool CollisionWorld::worldContact(CollisionScratch &scratch) const
    {
        assert(scratch.owner == id_ && "prepare() the scratch with this world first");
        return parts_->world.contact(scratch);
    }

    double CollisionWorld::selfDistance(const CollisionScratch &scratch, double *perJoint) const
    {
        assert(scratch.owner == id_ && "prepare() the scratch with this world first");
        return parts_->self.distance(scratch.geometry, perJoint);
    }

    bool CollisionWorld::selfContact(CollisionScratch &scratch) const
    {
        assert(scratch.owner == id_ && "prepare() the scratch with this world first");
        return parts_->self.contact(scratch.geometry);
    }

    std::size_t CollisionWorld::halfSpaceCount() const
    {
        return parts_->halfSpaces.count();
    }

    void CollisionWorld::separatingHalfSpaces(const double *q, RobotGeometry &geometry, Eigen::Vector4d *planes,
                                              double *linkBound, double tightWithin) const
    {
        parts_->halfSpaces.separate(q, geometry, planes, linkBound, tightWithin);
    }

    double CollisionWorld::halfSpaceDistance(const double *q, const Eigen::Vector4d *planes, RobotGeometry &geometry,
                                             double *linkBound) const
    {
        return parts_->halfSpaces.distance(q, planes, geometry, linkBound);
    }

    void CollisionWorld::enclosingRadii(const CollisionScratch &scratch, double *jointRadii, double *linkRadii) const
    {
        parts_->body.enclosingRadii(scratch.geometry, jointRadii, linkRadii);
    }

    std::size_t CollisionWorld::firstSweepContact(const double *from, std::size_t joint, const double *values,
                                                  std::size_t count, bool self, CollisionScratch &scratch) const
    {
        resizeScratch(scratch);
        return parts_->sweep.firstContact(from, joint, values, count, self, scratch);
    }

    bool CollisionWorld::canSweep(std::size_t joint) const
    {
        return parts_->sweep.canSweep(joint);
    }

    std::size_t CollisionWorld::obstacleCount() const
    {
        return parts_->obstacles.size();
    }

    std::size_t CollisionWorld::selfPairCount() const
    {
        return parts_->self.size();
    }

    std::size_t CollisionWorld::worldPairCount() const
    {
        return parts_->world.pairCount();
    }

    std::size_t CollisionWorld::gjkPairCount() const
    {
        return parts_->world.gjkPairCount();
    }

    bool CollisionWorld::hasGeometry(std::size_t link) const
    {
        return parts_->body.geometricLink(link) >= 0;
    }
}  // namespace burstar
