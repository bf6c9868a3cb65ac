#include "burstar/collision/clearance_checker.h"

#include <algorithm>
#include <string>
#include <typeinfo>

#include <ompl/base/SpaceInformation.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/util/Exception.h>

#include "burstar/collision/collision_world.h"

namespace ob = ompl::base;

namespace burstar
{
    namespace
    {
        // Joint values of the state being checked; per thread so that checking allocates nothing.
        double *jointBuffer(std::size_t size)
        {
            // In the thread's collision scratch, which any query sizes: checks of either kind allocate nothing.
            // The world's queries only ever grow it to its robot's dof, which this size already is, so the
            // pointer stays valid through the query.
            std::vector<double> &buffer = CollisionWorld::threadScratch().stateJoints;
            if (buffer.size() < size)
                buffer.resize(size);
            return buffer.data();
        }

        template <typename T>
        void resizeIfNeeded(std::vector<T> &values, std::size_t size)
        {
            if (values.size() != size)
                values.resize(size);
        }

        // Taken off every half-space bound: far more than its rounding error, far less than any d_crit.
        constexpr double kHalfSpaceSlack = 1e-8;
        // Links within this many root clearances of an obstacle get one half-space per sphere, others one.
        constexpr double kTightFactor = 2.0;

        class HalfSpaceBound final : public ClearanceBound
        {
        public:
            explicit HalfSpaceBound(const CollisionWorld &world)
              : world_(world), planes_(world.halfSpaceCount()), linkBound_(world.robot().linkCount())
            {
            }

            void record(const double *root, const ClearanceReport &report) override
            {
                // Tangent planes per sphere where a link comes within twice the clearance of an obstacle;
                // farther pairs share one plane per link, which cannot limit a layer before that link has moved
                // by the clearance.
                world_.separatingHalfSpaces(root, geometry_, planes_.data(), linkBound_.data(),
                                            kTightFactor * std::max(report.clearance, 0.0));
            }

            double bound(const double *q, double *linkBound) override
            {
                // The world updates its per-link bounds where the links moved; the caller's copy gets the slack.
                const double bound = world_.halfSpaceDistance(q, planes_.data(), geometry_, linkBound_.data());
                if (linkBound)
                    for (std::size_t k = 0; k < linkBound_.size(); ++k)
                        linkBound[k] = linkBound_[k] - kHalfSpaceSlack;
                return bound - kHalfSpaceSlack;
            }

            bool linkProfile() const override { return true; }

        private:
            const CollisionWorld &world_;
            std::vector<Eigen::Vector4d> planes_;  // recorded at the root
            std::vector<double> linkBound_;        // per robot link, at geometry_'s configuration
            RobotGeometry geometry_;
        };
    }  // namespace

    ClearanceValidityChecker::ClearanceValidityChecker(const ob::SpaceInformationPtr &si,
                                                       std::shared_ptr<const RobotModel> robot,
                                                       const Scene &scene)
      : ClearanceValidityChecker(si, std::move(robot), scene, Options())
    {
    }

    ClearanceValidityChecker::ClearanceValidityChecker(const ob::SpaceInformationPtr &si,
                                                       std::shared_ptr<const RobotModel> robot,
                                                       const Scene &scene, Options options)
      : ob::StateValidityChecker(si)
      , robot_(std::move(robot))
      , map_(si->getStateSpace())
      , plainRealVector_(typeid(*si->getStateSpace()) == typeid(ob::RealVectorStateSpace))
      , options_(options)
      , scene_(scene)
    {
        if (!robot_)
            throw ompl::Exception("ClearanceValidityChecker: no robot model");
        if (map_.size() != robot_->dof())
            throw ompl::Exception("ClearanceValidityChecker: the state space has " + std::to_string(map_.size()) +
                                  " dimensions but robot '" + robot_->name() + "' has " +
                                  std::to_string(robot_->dof()) + " chain joints");
        CollisionWorld::Options worldOptions;
        worldOptions.fclOnly = options_.fclOnly;
        worldOptions.broadphase = options_.broadphase;
        world_ = std::make_unique<const CollisionWorld>(robot_, scene, worldOptions);

        if (!world_->hasGjkPairs())
            specs_.clearanceComputationType = ob::StateValidityCheckerSpecs::EXACT;
        else if (options_.gjkMargin > 0.0)
        {
            // A margin larger than GJK's worst over-estimate makes the clearance a lower bound.
            margin_ = options_.gjkMargin;
            specs_.clearanceComputationType = ob::StateValidityCheckerSpecs::BOUNDED_APPROXIMATE;
        }
        else
            specs_.clearanceComputationType = ob::StateValidityCheckerSpecs::APPROXIMATE;
    }

    ClearanceValidityChecker::~ClearanceValidityChecker() = default;

    void ClearanceValidityChecker::resetCounters() const
    {
        distanceQueries_.store(0, std::memory_order_relaxed);
        collisionChecks_.store(0, std::memory_order_relaxed);
    }

    bool ClearanceValidityChecker::collisionFree(const double *q) const
    {
        return !world_->contact(q, CollisionWorld::threadScratch(), options_.checkSelfCollision);
    }

    const double *ClearanceValidityChecker::jointVector(const ob::State *state) const
    {
        // In a plain RealVectorStateSpace the state's values are the joint vector already.
        if (plainRealVector_)
            return state->as<ob::RealVectorStateSpace::StateType>()->values;
        double *q = jointBuffer(map_.size());
        map_.toVector(state, q);
        return q;
    }

    bool ClearanceValidityChecker::checkState(const ob::State *state, const double *q) const
    {
        collisionChecks_.fetch_add(1, std::memory_order_relaxed);
        return si_->satisfiesBounds(state) && collisionFree(q);
    }

    bool ClearanceValidityChecker::isValid(const ob::State *state) const
    {
        return checkState(state, jointVector(state));
    }

    bool ClearanceValidityChecker::isValidRemembered(const ob::State *state) const
    {
        CollisionScratch &scratch = CollisionWorld::threadScratch();
        const double *q = jointVector(state);
        std::vector<double> &remembered = scratch.rememberedValid;
        if (scratch.rememberedWorld == world_->id() && remembered.size() == map_.size() &&
            std::equal(remembered.begin(), remembered.end(), q))
        {
            collisionChecks_.fetch_add(1, std::memory_order_relaxed);
            return true;
        }
        const bool valid = checkState(state, q);
        if (valid)
        {
            remembered.assign(q, q + map_.size());
            scratch.rememberedWorld = world_->id();
        }
        return valid;
    }

    bool ClearanceValidityChecker::isValid(const ob::State *state, double &dist) const
    {
        collisionChecks_.fetch_add(1, std::memory_order_relaxed);
        distanceQueries_.fetch_add(1, std::memory_order_relaxed);
        const double *q = jointVector(state);
        CollisionScratch &scratch = CollisionWorld::threadScratch();
        world_->prepare(q, scratch);
        const double distance = world_->worldDistance(scratch).distance;
        dist = distance - margin_;
        if (distance <= 0.0 || !si_->satisfiesBounds(state))
            return false;
        return !options_.checkSelfCollision || !world_->selfContact(scratch);
    }

    double ClearanceValidityChecker::clearance(const ob::State *state) const
    {
        distanceQueries_.fetch_add(1, std::memory_order_relaxed);
        const double *q = jointVector(state);
        CollisionScratch &scratch = CollisionWorld::threadScratch();
        world_->prepare(q, scratch);
        return world_->worldDistance(scratch).distance - margin_;
    }

    bool ClearanceValidityChecker::computeClearance(const ob::State *state, ClearanceReport &report,
                                                    double stopBelow) const
    {
        distanceQueries_.fetch_add(1, std::memory_order_relaxed);
        const bool free = fillReport(jointVector(state), report, stopBelow);
        return free && si_->satisfiesBounds(state);
    }

    std::unique_ptr<ClearanceBound> ClearanceValidityChecker::makeClearanceBound() const
    {
        return std::make_unique<HalfSpaceBound>(*world_);
    }

    bool ClearanceValidityChecker::isRevolute(std::size_t dimension) const
    {
        return dimension < robot_->dof() && robot_->joints()[dimension].type != JointType::Prismatic;
    }

    bool ClearanceValidityChecker::jointCoupling(JointCoupling &coupling) const
    {
        // A point's distance from a revolute axis changes only by the motion of the joints between that axis and
        // the point (those below it in the tree); a translation moves every point it carries at speed 1 whatever
        // the other joints do.
        const auto &joints = robot_->joints();
        const std::size_t dof = joints.size();
        coupling.joints = dof;
        coupling.distal.assign(dof * dof, 0);
        for (std::size_t i = 0; i < dof; ++i)
        {
            if (joints[i].type == JointType::Prismatic)
                continue;
            for (std::size_t j = 0; j < dof; ++j)
                coupling.distal[i * dof + j] =
                    j != i && robot_->moves(i, static_cast<std::size_t>(joints[j].link)) ? 1 : 0;
        }
        return true;
    }

    bool ClearanceValidityChecker::isCollisionFree(const double *q) const
    {
        collisionChecks_.fetch_add(1, std::memory_order_relaxed);
        return collisionFree(q);
    }

    bool ClearanceValidityChecker::canCheckAlongJoint(std::size_t joint) const
    {
        return joint < robot_->dof() && world_->canSweep(joint);
    }

    std::size_t ClearanceValidityChecker::firstInvalidAlongJoint(const double *q, std::size_t joint,
                                                                 const double *values, std::size_t count) const
    {
        const std::size_t first = world_->firstSweepContact(q, joint, values, count, options_.checkSelfCollision,
                                                            CollisionWorld::threadScratch());
        // As many checks as isValid, state by state, would have made before it stopped.
        collisionChecks_.fetch_add(first < count ? first + 1 : count, std::memory_order_relaxed);
        return first;
    }

    bool ClearanceValidityChecker::computeClearance(const double *q, ClearanceReport &report,
                                                    double stopBelow) const
    {
        distanceQueries_.fetch_add(1, std::memory_order_relaxed);
        return fillReport(q, report, stopBelow);
    }

    bool ClearanceValidityChecker::fillReport(const double *q, ClearanceReport &report, double stopBelow) const
    {
        const std::size_t dof = robot_->dof();
        const std::size_t links = robot_->linkCount();
        resizeIfNeeded(report.jointRadii, dof);
        resizeIfNeeded(report.linkDistance, links);
        resizeIfNeeded(report.linkNearestOnRobot, report.nearestPoints ? links : 0);
        resizeIfNeeded(report.linkNearestOnWorld, report.nearestPoints ? links : 0);
        resizeIfNeeded(report.linkRadii, dof * links);
        const bool checkSelf = options_.checkSelfCollision && world_->selfPairCount() > 0;
        resizeIfNeeded(report.selfClearance, checkSelf ? dof : 0);

        CollisionScratch &scratch = CollisionWorld::threadScratch();
        world_->prepare(q, scratch);

        CollisionWorld::DistanceQuery query;
        query.stopBelow = stopBelow + margin_;
        query.linkDistance = report.linkDistance.data();
        query.nearestOnRobot = report.nearestPoints ? report.linkNearestOnRobot.data() : nullptr;
        query.nearestOnWorld = report.nearestPoints ? report.linkNearestOnWorld.data() : nullptr;
        const CollisionWorld::DistanceOutcome outcome = world_->worldDistance(scratch, query);
        double distance = outcome.distance;
        // After an early stop the pairs not visited may still touch; validity must not depend on the threshold.
        if (outcome.stoppedEarly && distance > 0.0 && world_->worldContact(scratch))
            distance = 0.0;
        report.clearance = distance - margin_;
        report.stoppedEarly = outcome.stoppedEarly;
        if (margin_ > 0.0)
            for (double &linkDistance : report.linkDistance)
                linkDistance -= margin_;

        // After an early stop the caller falls back on fixed primitives: the radii would go unused. +inf is the
        // value no caller can over-trust.
        if (outcome.stoppedEarly)
        {
            std::fill(report.jointRadii.begin(), report.jointRadii.end(), std::numeric_limits<double>::infinity());
            std::fill(report.linkRadii.begin(), report.linkRadii.end(), std::numeric_limits<double>::infinity());
        }
        else
            world_->enclosingRadii(scratch, report.jointRadii.data(), report.linkRadii.data());

        bool selfFree = true;
        if (checkSelf)
        {
            if (outcome.stoppedEarly)
            {
                // The caller falls back on plain collision checks; the profile is not needed, only validity.
                std::fill(report.selfClearance.begin(), report.selfClearance.end(), 0.0);
                selfFree = !world_->selfContact(scratch);
            }
            else
                selfFree = world_->selfDistance(scratch, report.selfClearance.data()) > 0.0;
        }
        return distance > 0.0 && selfFree;
    }
}  // namespace burstar
