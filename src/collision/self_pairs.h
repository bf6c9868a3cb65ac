#pragma once

// Robot against itself: the link pairs checked for self-collision, and their distance and contact queries.

#include <cstdint>
#include <vector>

#include "burstar/scene/scene.h"
#include "robot_body.h"

namespace burstar
{
    /// The RobotModel's self-collision pairs between geometric links, less those the scene's allowed collision
    /// matrix allows, each with the joints that change its relative pose. Sphere against sphere in closed form
    /// (pruned by cluster bounds), every pair with a box or cylinder through FCL (pruned by bounding spheres).
    class SelfPairs
    {
    public:
        struct Pair
        {
            std::int32_t a, b;                     // geometric links
            std::uint32_t firstJoint, jointCount;  // into joints_: the joints that change the pair's pose
        };

        /// fclOnly: every pair through FCL, without pruning (the slow reference); gjkTolerance: libccd's.
        SelfPairs(const RobotBody &body, const Scene &scene, bool fclOnly, double gjkTolerance);

        std::size_t size() const { return pairs_.size(); }
        const Pair &pair(std::size_t p) const { return pairs_[p]; }
        /// Geometric link e's partners: for i in [partnersBegin(e), partnersEnd(e)), partner(i) and the pair
        /// partnerPair(i) it forms with e.
        std::uint32_t partnersBegin(std::size_t e) const { return partnerFirst_[e]; }
        std::uint32_t partnersEnd(std::size_t e) const { return partnerFirst_[e + 1]; }
        std::uint32_t partner(std::uint32_t i) const { return partners_[i]; }
        std::uint32_t partnerPair(std::uint32_t i) const { return partnerPairs_[i]; }

        /// Minimum distance over the pairs at the placed geometry (+inf without pairs); perJoint, when not null,
        /// receives for every joint j the minimum over the pairs whose relative pose joint j changes.
        double distance(const RobotGeometry &geometry, double *perJoint) const;
        /// True at the first pair in contact; places the centres of the links it looks at.
        bool contact(RobotGeometry &geometry) const;

        /// The smallest of best and the sphere-sphere distances between sphere links a and b, each placed by its
        /// own centres (indexed like the body's clusters and spheres); returns at contact (0).
        double sphereDistance(std::size_t a, const Eigen::Vector3d &boundA, const Eigen::Vector3d *clustersA,
                              const Eigen::Vector3d *spheresA, std::size_t b, const Eigen::Vector3d &boundB,
                              const Eigen::Vector3d *clustersB, const Eigen::Vector3d *spheresB, double best) const;

    private:
        double pairDistance(const RobotGeometry &geometry, const Pair &pair, double threshold) const;
        bool pairContact(RobotGeometry &geometry, const Pair &pair) const;

        const RobotBody &body_;
        bool fclOnly_;
        double gjkTolerance_;
        std::vector<Pair> pairs_;
        std::vector<std::uint32_t> joints_;
        std::vector<std::uint32_t> partnerFirst_;  // per geometric link, and one past the last
        std::vector<std::uint32_t> partners_;      // partner geometric links
        std::vector<std::uint32_t> partnerPairs_;  // and the pair each forms with its link
    };
}  // namespace burstar
