#pragma once

#include <atomic>
#include <memory>

#include <ompl/base/StateValidityChecker.h>

#include "burstar/collision/clearance_provider.h"
#include "burstar/problem/joint_vector.h"
#include "burstar/robot/robot_model.h"
#include "burstar/scene/scene.h"

namespace burstar
{
    class CollisionWorld;  // the world's geometry, prepared for distance queries (collision/collision_world.h)

    /// An OMPL StateValidityChecker for a RobotModel in a Scene, answering collision and exact clearance queries.
    /// Sphere-against-primitive pairs use closed-form exact distances; every other pair goes through FCL with a
    /// tight GJK tolerance, and the clearance is then reduced by gjkMargin. Thread-safe: all state is const.
    class ClearanceValidityChecker : public ompl::base::StateValidityChecker, public ClearanceProvider
    {
    public:
        struct Options
        {
            bool checkSelfCollision{true};
            /// Subtracted from the clearance when any robot-world pair needs GJK, whose distances may be
            /// slightly over-estimated (FCL 0.7). Closed-form pairs are exact and get no margin.
            double gjkMargin{5e-4};
            /// Compute every pair through FCL without pruning: the slow reference the fast path is tested
            /// against.
            bool fclOnly{false};
            /// CollisionWorld::Options::broadphase.
            bool broadphase{true};
        };

        /// The state space of si must map to the robot's joints in chain order (see makeJointStateSpace).
        ClearanceValidityChecker(const ompl::base::SpaceInformationPtr &si,
                                 std::shared_ptr<const RobotModel> robot, const Scene &scene);
        ClearanceValidityChecker(const ompl::base::SpaceInformationPtr &si,
                                 std::shared_ptr<const RobotModel> robot, const Scene &scene, Options options);
        ~ClearanceValidityChecker() override;

        // OMPL interface. isValid: within bounds, no robot-world contact, no self-contact (when checked).
        // clearance: the robot-world distance minus margin(); contact counts as distance 0 (FCL reports no depth),
        // +inf without obstacles. Self-collision does not enter the clearance.
        bool isValid(const ompl::base::State *state) const override;
        bool isValid(const ompl::base::State *state, double &dist) const override;
        /// isValid, answered from memory when the state equals the last one this thread found valid: for the
        /// end state of motions checked again and again (a goal connection at every expansion). Counted as a
        /// check all the same.
        bool isValidRemembered(const ompl::base::State *state) const;
        double clearance(const ompl::base::State *state) const override;

        // The clearance extension. After an early stop, validity is still exact (a contact check finishes the
        // query), links not finished and selfClearance read 0 and the radii +inf, which no caller can over-trust.
        bool computeClearance(const ompl::base::State *state, ClearanceReport &report,
                              double stopBelow = -std::numeric_limits<double>::infinity()) const override;
        /// The bound from separating half-spaces (CollisionWorld::separatingHalfSpaces at the root,
        /// halfSpaceDistance elsewhere): per sphere where a link is within twice the root's clearance of an
        /// obstacle, per link farther away. Exact geometry, so without the GJK margin; 1e-8 m is taken off for
        /// rounding. With the per-link profile.
        std::unique_ptr<ClearanceBound> makeClearanceBound() const override;
        /// The robot's revolute and continuous joints.
        bool isRevolute(std::size_t dimension) const override;
        /// The robot model's chain: a revolute joint's radius changes with the joints whose links lie below it.
        bool jointCoupling(JointCoupling &coupling) const override;

        // The same on joint vectors in chain order (no bounds check).
        bool isCollisionFree(const double *q) const;

        /// For motion validators: the states of a motion along one joint, q with that joint set to values[0],
        /// values[1], ... in turn (all within bounds), checked in that order as isValid would check them.
        /// Returns the index of the first invalid state, count when all are valid, and counts the states up to
        /// it as collision checks, as isValid would. The answers are isValid's, but most states are decided by
        /// distance bounds instead of being placed (CollisionWorld::firstSweepContact). Only where
        /// canCheckAlongJoint(joint).
        std::size_t firstInvalidAlongJoint(const double *q, std::size_t joint, const double *values,
                                           std::size_t count) const;
        bool canCheckAlongJoint(std::size_t joint) const;
        bool computeClearance(const double *q, ClearanceReport &report,
                              double stopBelow = -std::numeric_limits<double>::infinity()) const;

        const RobotModel &robot() const { return *robot_; }
        const std::shared_ptr<const RobotModel> &robotModel() const { return robot_; }
        /// The scene the checker was made for (another checker of the same problem can be made from it).
        const Scene &scene() const { return scene_; }
        const Options &options() const { return options_; }
        const JointVectorMap &jointMap() const { return map_; }
        const CollisionWorld &world() const { return *world_; }
        /// What clearances are reduced by: gjkMargin when some robot-world pair needs GJK, else 0.
        double margin() const { return margin_; }

        /// Counters since construction or the last resetCounters(); safe to read while others query.
        std::size_t distanceQueries() const { return distanceQueries_.load(std::memory_order_relaxed); }
        std::size_t collisionChecks() const { return collisionChecks_.load(std::memory_order_relaxed); }
        void resetCounters() const;

    private:
        std::shared_ptr<const RobotModel> robot_;
        JointVectorMap map_;
        bool plainRealVector_;  ///< the space is exactly a RealVectorStateSpace: states hold the joint vector
        Options options_;
        Scene scene_;
        std::unique_ptr<const CollisionWorld> world_;
        double margin_{0.0};

        bool collisionFree(const double *q) const;
        bool fillReport(const double *q, ClearanceReport &report, double stopBelow) const;
        // The state's joint vector: its own values in a plain RealVectorStateSpace, else this thread's buffer.
        const double *jointVector(const ompl::base::State *state) const;
        // isValid on a state and its joint vector.
        bool checkState(const ompl::base::State *state, const double *q) const;
        mutable std::atomic<std::size_t> distanceQueries_{0};
        mutable std::atomic<std::size_t> collisionChecks_{0};
    };
}  // namespace burstar
