#pragma once

#include <cstdint>
#include <vector>

#include <Eigen/Geometry>

#include "burstar/robot/kinematic_chain.h"

namespace burstar
{
    /// World positions of the robot's geometry at one configuration: the link poses, and the centres placed on
    /// them, so that the next configuration recomputes only the links below the first joint that changed.
    struct RobotGeometry
    {
        ChainPoses chain;                            ///< every robot link's pose, and the configuration
        std::vector<Eigen::Vector3d> sphereCentres;  ///< world centre of every robot sphere
        std::vector<Eigen::Vector3d> boundCentres;   ///< world centre of every geometric link's bounding sphere
        std::vector<Eigen::Vector3d> clusterCentres; ///< world centre of every sphere cluster's bounding sphere
        /// Per geometric link: its cluster and sphere centres are up to date. A contact check fills them only
        /// for the links whose bounding sphere comes near something.
        std::vector<char> centresReady;
    };

    /// What single-joint sweeps (CollisionWorld::firstSweepContact) keep from one call to the next: the start of
    /// the last sweep and, per geometric link, its distances there, which consecutive edges out of one lattice
    /// state share; and their work arrays.
    struct SweepScratch
    {
        RobotGeometry base;
        std::vector<double> baseDistance;            ///< exact when below baseDistanceCap, else only >= it
        std::vector<double> baseDistanceCap;
        std::vector<double> basePairDistance;        ///< per self pair, remembered like baseDistance
        std::vector<double> basePairCap;
        std::vector<double> baseReach;               ///< per link and joint, how far it moves per radian; < 0 unknown
        /// Per joint: what it does not move, 0 unknown, 1 free, 2 touching.
        std::vector<char> baseUnmovedState;
        // Per-sweep work arrays.
        std::vector<Eigen::Vector3d> clusters, spheres;
        std::vector<double> offsets;                 ///< per sample, the joint's motion from the base
        std::vector<Eigen::Matrix3d> turns;          ///< per sample, the rotation about the joint axis
        std::vector<char> turnReady;
        std::vector<double> certificateAt, certificateRadius;  ///< one link's: offset and half width, radians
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
        SweepScratch sweep;

        /// The joint vector of the OMPL state a checker is looking at.
        std::vector<double> stateJoints;
        /// A state the checker found valid last, for end states checked again and again (goal connections);
        /// keyed by the world that answered.
        std::vector<double> rememberedValid;
        std::uint64_t rememberedWorld{0};
    };
}  // namespace burstar
