#pragma once

// Single-joint motions checked by conservative advancement: most of their configurations are never placed.

#include <cstdint>
#include <vector>

#include "obstacle_set.h"
#include "robot_body.h"
#include "self_pairs.h"
#include "world_pairs.h"

namespace burstar
{
    /// CollisionWorld::firstSweepContact: what it answers and how. Sphere robots only (the samples are placed by
    /// turning or shifting sphere centres about the joint axis); the scratch's SweepScratch keeps the sweep base.
    class JointSweep
    {
    public:
        /// fclOnly: no sweeps (every state is checked by the caller).
        JointSweep(const RobotBody &body, const ObstacleSet &obstacles, const WorldPairs &world,
                   const SelfPairs &self, bool fclOnly);

        bool canSweep(std::size_t joint) const { return canSweep_[joint] != 0; }
        /// Sizes the scratch's sweep memory (grow only).
        void resize(CollisionScratch &scratch) const;

        std::size_t firstContact(const double *from, std::size_t joint, const double *values, std::size_t count,
                                 bool self, CollisionScratch &scratch) const;

    private:
        // Makes the sweep base serve `from` for a sweep of `joint`, and forgets its distances where it moved.
        void takeBase(const double *from, std::size_t joint, CollisionScratch &scratch) const;
        // Whether what joint does not move touches something at the base (remembered per joint).
        bool unmovedTouches(std::size_t joint, bool self, CollisionScratch &scratch) const;
        // The distance of one sphere link, placed by the given centres (indexed like the body's clusters and
        // spheres), to the world when world is set and to its self partners that selfJoint does not move (at the
        // sweep base) when selfJoint is not null. Values at or above cap only say "at least cap".
        double distance(std::size_t e, const Eigen::Vector3d &bound, const Eigen::Vector3d *clusters,
                        const Eigen::Vector3d *spheres, double cap, bool world, const std::size_t *selfJoint,
                        const CollisionScratch &scratch) const;
        // The same at the sweep base (with the self partners that joint does not move when self is set),
        // remembered between sweeps from the same base.
        double baseDistance(std::size_t e, std::size_t joint, double cap, bool self, CollisionScratch &scratch) const;
        double basePairDistance(std::size_t pair, double cap, CollisionScratch &scratch) const;

        // Per joint, what it leaves in place, in the order the loops visit it (so that every sum and minimum is
        // taken as before): the self partners of each link (partner index i of SelfPairs), the links and the
        // self pairs. Tables instead of RobotModel::moves tests in the per-sample loops.
        struct Range
        {
            std::uint32_t begin, end;
        };
        const Range &unmovedPartners(std::size_t e, std::size_t joint) const
        {
            return unmovedPartners_[e * body_.robot().dof() + joint];
        }

        const RobotBody &body_;
        const ObstacleSet &obstacles_;
        const WorldPairs &world_;
        const SelfPairs &self_;
        std::vector<char> canSweep_;              // per joint
        std::vector<std::uint32_t> partnerIndex_; // partner indices i, grouped by (link, joint)
        std::vector<Range> unmovedPartners_;      // per (link, joint): into partnerIndex_
        std::vector<std::uint32_t> unmovedLinks_, unmovedPairs_;  // grouped by joint
        std::vector<Range> unmovedLinkRange_, unmovedPairRange_;  // per joint
    };
}  // namespace burstar
