#pragma once

#include <limits>
#include <vector>

#include <Eigen/Core>
#include <ompl/base/State.h>

namespace burstar
{
    /// What a clearance provider knows about one state: everything a bur needs. The caller owns it and reuses
    /// it from one query to the next, so that a query allocates nothing once the vectors have their sizes.
    ///
    /// Joints are the dimensions of the planning state space, in its order (see JointVectorMap).
    struct ClearanceReport
    {
        /// Minimum distance between robot and world in metres, already reduced by any safety margin the
        /// provider applies; <= 0 in collision. +inf with nothing around.
        double clearance{std::numeric_limits<double>::infinity()};
        /// Set when the query stopped early because the clearance fell below the caller's threshold: clearance
        /// is then an upper bound below that threshold, and the per-link fields are incomplete.
        bool stoppedEarly{false};

        /// R_j: an upper bound on how far any robot point moved by joint j travels per unit of joint j's motion
        /// (revolute: its largest distance from the joint axis; prismatic: 1). One per joint.
        std::vector<double> jointRadii;

        /// Optional per-link distance profile (empty when the provider does not give one): each link's distance
        /// to the world, its nearest points, and the radii R_jk of link k alone (joints x links, row-major, 0
        /// where joint j does not move link k).
        std::vector<double> linkDistance;
        std::vector<Eigen::Vector3d> linkNearestOnRobot;
        std::vector<Eigen::Vector3d> linkNearestOnWorld;
        std::vector<double> linkRadii;

        /// Optional, per joint: the smallest distance between two links whose relative position joint j's
        /// motion changes, among the pairs that are checked for self-collision. Empty when self-collision is
        /// not checked; +inf for a joint that moves no checked pair.
        std::vector<double> selfClearance;

        std::size_t linkCount() const { return linkDistance.size(); }
    };

    /// How the radii of a ClearanceReport can change while several joints move at once: what certifying a
    /// straight joint-space motion of several joints from one report needs (docs/algorithm.md, "Spines of
    /// several joints"). For joint i write rho_i(p) for the speed at which joint i's motion moves robot point
    /// p per unit of joint motion (revolute: p's distance from joint i's axis; prismatic: 1), so that R_i bounds
    /// rho_i over the points joint i moves. distal[i * joints + j] != 0 says that joint j's motion can change
    /// rho_i, and then by at most its own speed: d rho_i(p) / dt <= sum over such j of |dq_j/dt| rho_j(p). A
    /// revolute joint of a chain has every joint beyond it there; a translation, or a dimension whose radius no
    /// other dimension changes (a point robot's coordinates), has a row of zeros.
    struct JointCoupling
    {
        std::size_t joints{0};
        std::vector<char> distal;  ///< joints x joints, row-major

        bool isDistal(std::size_t i, std::size_t j) const { return distal[i * joints + j] != 0; }
    };

    /// The clearance extension of a StateValidityChecker. BurARAstar finds it with dynamic_cast on the space
    /// information's validity checker; any application can implement it next to its own checker to get burs.
    /// Implementations must be thread-safe, like the checker itself.
    class ClearanceProvider
    {
    public:
        virtual ~ClearanceProvider() = default;

        /// Fills report for state and returns whether the state is valid. The query may stop as soon as the
        /// clearance is known to be below stopBelow (report.stoppedEarly is then set); pass -inf for the full
        /// profile.
        virtual bool computeClearance(const ompl::base::State *state, ClearanceReport &report,
                                      double stopBelow = -std::numeric_limits<double>::infinity()) const = 0;

        /// Fills coupling and returns true when the provider knows how its radii change along motions of several
        /// joints (JointCoupling). The default knows nothing: motions of several joints at once are then never
        /// certified from this provider's reports, only checked.
        virtual bool jointCoupling(JointCoupling & /*coupling*/) const { return false; }
    };
}  // namespace burstar
