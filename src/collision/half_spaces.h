#pragma once

// Separating half-spaces between the robot's parts and the obstacles: the clearance bound of generalized burs.

#include <cstdint>
#include <vector>

#include <Eigen/Geometry>

#include "obstacle_set.h"
#include "robot_body.h"
#include "world_pairs.h"

namespace burstar
{
    /// One slot per (robot sphere, obstacle its link is checked against) and per (robot box or cylinder,
    /// obstacle), link by link, each link's parts by obstacle: CollisionWorld::separatingHalfSpaces and
    /// halfSpaceDistance describe what a slot holds and the bound taken from them.
    class HalfSpaces
    {
    public:
        HalfSpaces(const RobotBody &body, const ObstacleSet &obstacles, const WorldPairs &pairs);

        std::size_t count() const { return first_.back(); }

        void separate(const double *q, RobotGeometry &geometry, Eigen::Vector4d *planes, double *linkBound,
                      double tightWithin) const;
        double distance(const double *q, const Eigen::Vector4d *planes, RobotGeometry &geometry,
                        double *linkBound) const;

    private:
        // Geometric link e's bound at the geometry's configuration; places its centres.
        double linkDistance(RobotGeometry &geometry, std::size_t e, const Eigen::Vector4d *planes) const;

        const RobotBody &body_;
        const ObstacleSet &obstacles_;
        const WorldPairs &pairs_;
        std::vector<std::uint32_t> first_;  // per geometric link its first slot, and the count past the last
    };
}  // namespace burstar
