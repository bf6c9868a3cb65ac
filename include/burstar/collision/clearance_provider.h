#pragma once

#include <limits>
#include <memory>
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

        /// Set by the caller before the query: false lets the provider leave linkNearestOnRobot and
        /// linkNearestOnWorld empty and skip finding them (burstar's planners read distances and radii only).
        bool nearestPoints{true};

        std::size_t linkCount() const { return linkDistance.size(); }
    };

    /// Lower bounds on the clearance near one root configuration, from what was recorded there: what the layers
    /// of generalized burs spend instead of new clearance queries (BurPrimitives with layers > 1). Made by
    /// ClearanceProvider::makeClearanceBound for one caller, which uses it from one thread at a time; it may keep
    /// any working memory of its own, and the provider must outlive it.
    ///
    /// Configurations are joint vectors: the state space's dimensions in JointVectorMap order, as in
    /// ClearanceReport.
    class ClearanceBound
    {
    public:
        virtual ~ClearanceBound() = default;

        /// Records at root what bound() needs. report is what computeClearance gave for root, in full (not
        /// stopped early), for a provider that takes something from it (burstar's checker: how near the robot
        /// is, to choose where the bound must be tight).
        virtual void record(const double *root, const ClearanceReport &report) = 0;

        /// A lower bound on the distance between robot and world at q, in the units of ClearanceReport::clearance
        /// and, like it, never above the true distance: over-estimating it lets the planner cut through
        /// obstacles. <= 0 where nothing can be said. When linkBound is not null and linkProfile() is true, it
        /// receives one lower bound per link (ClearanceReport::linkCount() entries) with the contract of
        /// ClearanceReport::linkDistance. Called many times per root: should not allocate.
        virtual double bound(const double *q, double *linkBound) = 0;

        /// Whether bound() gives the per-link bounds.
        virtual bool linkProfile() const = 0;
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
    /// Implementations must be thread-safe, like the checker itself. computeClearance is all a provider must
    /// give; the optional methods below let the search do more (docs/api.md).
    class ClearanceProvider
    {
    public:
        virtual ~ClearanceProvider() = default;

        /// Fills report for state and returns whether the state is valid. The query may stop as soon as the
        /// clearance is known to be below stopBelow (report.stoppedEarly is then set); pass -inf for the full
        /// profile.
        virtual bool computeClearance(const ompl::base::State *state, ClearanceReport &report,
                                      double stopBelow = -std::numeric_limits<double>::infinity()) const = 0;

        /// Optional: a new ClearanceBound for one caller, for generalized burs. The default, null, says the
        /// provider cannot bound the clearance away from the states it is asked about: burs then keep one layer.
        virtual std::unique_ptr<ClearanceBound> makeClearanceBound() const { return nullptr; }

        /// Optional: true when dimension j is a revolute joint: moving it alone turns everything it moves
        /// rigidly about one axis, so that points travel on circles and the iterated spine (spine_iterations)
        /// may be used. SO2 dimensions are known to be; the default says nothing of the others (false).
        virtual bool isRevolute(std::size_t /*dimension*/) const { return false; }

        /// Optional: fills coupling and returns true when the provider knows how its radii change along motions of several
        /// joints (JointCoupling). The default knows nothing: motions of several joints at once are then never
        /// certified from this provider's reports, only checked.
        virtual bool jointCoupling(JointCoupling & /*coupling*/) const { return false; }
    };
}  // namespace burstar
