#include "burstar/collision/rigid_body_checker.h"

#include <algorithm>
#include <cmath>

#include <ompl/base/SpaceInformation.h>
#include <ompl/base/spaces/SE2StateSpace.h>
#include <ompl/base/spaces/SE3StateSpace.h>
#include <ompl/util/Exception.h>

#include "burstar/collision/fcl_geometry.h"
#include "burstar/problem/euler_angles.h"
#include "fcl_pairs.h"

namespace ob = ompl::base;

namespace burstar
{
    namespace
    {
        // FCL 0.7 reports intersecting meshes as a tiny positive distance, not a negative one (fcl_pairs.h);
        // below this fraction of the world's size its collision test decides.
        constexpr double kContactCheck = 1e-9;
        // Rounding in the radii (a rotation and a square root per vertex) is covered by this relative factor.
        constexpr double kRadiusSlack = 1.0 + 1e-12;
        // |cos(pitch)| below this is near gimbal lock for fillRadii (the recovered yaw may be off by 1e-9 rad).
        constexpr double kGimbalLock = 1e-3;
    }  // namespace

    RigidBodyChecker::RigidBodyChecker(const ob::SpaceInformationPtr &si, std::shared_ptr<const Mesh> robot,
                                       std::shared_ptr<const Mesh> world)
      : RigidBodyChecker(si, std::move(robot), std::move(world), Options{})
    {
    }

    RigidBodyChecker::RigidBodyChecker(const ob::SpaceInformationPtr &si, std::shared_ptr<const Mesh> robot,
                                       std::shared_ptr<const Mesh> world, Options options)
      : ob::StateValidityChecker(si), robot_(std::move(robot)), world_(std::move(world))
    {
        if (!robot_ || !world_)
            throw ompl::Exception("RigidBodyChecker: a robot mesh and a world mesh are needed");
        const ob::StateSpace &space = *si->getStateSpace();
        if (dynamic_cast<const ob::SE2StateSpace *>(&space))
            planar_ = true;
        else if (dynamic_cast<const ob::SE3StateSpace *>(&space))
            planar_ = false;
        else
            throw ompl::Exception("RigidBodyChecker: state space '" + space.getName() +
                                  "' is neither an SE2StateSpace nor an SE3StateSpace");
        robotModel_ = fclGeometry(Shape::triangleMesh(robot_));
        worldModel_ = fclGeometry(Shape::triangleMesh(world_));
        const double worldSize = world_->bounds().diagonal().norm();
        margin_ = options.margin >= 0.0 ? options.margin : 1e-9 * worldSize;
        contactCheckBelow_ = kContactCheck * worldSize;
        for (const Eigen::Vector3d &v : robot_->vertices())
        {
            planarRadius_ = std::max(planarRadius_, std::hypot(v.x(), v.y()));
            bodyRadius_ = std::max(bodyRadius_, v.norm());
        }
        planarRadius_ *= kRadiusSlack;
        bodyRadius_ *= kRadiusSlack;
        // Exact up to rounding, which the margin covers: a lower bound on the true distance.
        specs_.clearanceComputationType = ob::StateValidityCheckerSpecs::BOUNDED_APPROXIMATE;
    }

    RigidBodyChecker::~RigidBodyChecker() = default;

    void RigidBodyChecker::resetCounters() const
    {
        collisionChecks_.store(0, std::memory_order_relaxed);
        distanceQueries_.store(0, std::memory_order_relaxed);
    }

    Eigen::Isometry3d RigidBodyChecker::pose(const ob::State *state) const
    {
        Eigen::Isometry3d result = Eigen::Isometry3d::Identity();
        if (planar_)
        {
            const auto *s = state->as<ob::SE2StateSpace::StateType>();
            result.translation() = Eigen::Vector3d(s->getX(), s->getY(), 0.0);
            result.linear() = Eigen::AngleAxisd(s->getYaw(), Eigen::Vector3d::UnitZ()).toRotationMatrix();
        }
        else
        {
            const auto *s = state->as<ob::SE3StateSpace::StateType>();
            const ob::SO3StateSpace::StateType &r = s->rotation();
            result.translation() = Eigen::Vector3d(s->getX(), s->getY(), s->getZ());
            // OMPL keeps the quaternion unit up to rounding; normalizing keeps the pose rigid.
            result.linear() = Eigen::Quaterniond(r.w, r.x, r.y, r.z).normalized().toRotationMatrix();
        }
        return result;
    }

    bool RigidBodyChecker::contact(const Eigen::Isometry3d &pose) const
    {
        return fclContact(*robotModel_, pose, *worldModel_, Eigen::Isometry3d::Identity());
    }

    double RigidBodyChecker::distance(const Eigen::Isometry3d &pose, bool &inContact) const
    {
        // Surfaces only, as OMPL.app sees them (no containment test): fclDistance, not solidDistance. Its
        // tolerance is GJK's, which mesh-mesh pairs do not use: every candidate triangle pair is measured.
        constexpr double kUnusedGjkTolerance = 1e-9;
        Eigen::Vector3d onRobot, onWorld;
        const double d = fclDistance(*robotModel_, pose, *worldModel_, Eigen::Isometry3d::Identity(),
                                     kUnusedGjkTolerance, onRobot, onWorld);
        inContact = d < contactCheckBelow_ && contact(pose);
        return inContact ? 0.0 : d;
    }

    bool RigidBodyChecker::isValid(const ob::State *state) const
    {
        collisionChecks_.fetch_add(1, std::memory_order_relaxed);
        return si_->satisfiesBounds(state) && !contact(pose(state));
    }

    double RigidBodyChecker::clearance(const ob::State *state) const
    {
        distanceQueries_.fetch_add(1, std::memory_order_relaxed);
        bool inContact = false;
        const double d = distance(pose(state), inContact);
        return inContact ? 0.0 : d - margin_;
    }

    void RigidBodyChecker::fillRadii(const Eigen::Isometry3d &pose, std::vector<double> &radii) const
    {
        radii.resize(dimensions());
        if (planar_)
        {
            radii[0] = radii[1] = 1.0;
            radii[2] = planarRadius_;
            return;
        }
        radii[0] = radii[1] = radii[2] = 1.0;
        double angles[3];
        euler::fromRotation(pose.linear(), angles);
        Eigen::Vector3d axes[3];
        euler::axes(angles, axes[0], axes[1], axes[2]);
        // The vertices relative to the body origin, turned as in the world: only the rotation matters.
        Eigen::Isometry3d turned = Eigen::Isometry3d::Identity();
        turned.linear() = pose.linear();
        for (int k = 0; k < 3; ++k)
            radii[3 + k] = kRadiusSlack * robot_->farthestFromLine(turned, Eigen::Vector3d::Zero(), axes[k]);
        // The pitch axis is Rz(yaw) y, and near pitch +-pi/2 the yaw of the planner's Euler triple is not the one
        // recovered here (only yaw -+ roll is defined there, and rounding moves the rest): any horizontal axis may
        // be the one it turns about, so the farthest vertex from the origin bounds its radius.
        if (std::abs(std::cos(angles[1])) < kGimbalLock)
            radii[4] = bodyRadius_;
    }

    bool RigidBodyChecker::computeClearance(const ob::State *state, ClearanceReport &report,
                                            double /*stopBelow*/) const
    {
        distanceQueries_.fetch_add(1, std::memory_order_relaxed);
        report.stoppedEarly = false;
        report.linkDistance.clear();
        report.linkNearestOnRobot.clear();
        report.linkNearestOnWorld.clear();
        report.linkRadii.clear();
        report.selfClearance.clear();
        const Eigen::Isometry3d placed = pose(state);
        fillRadii(placed, report.jointRadii);
        if (!si_->satisfiesBounds(state))
        {
            report.clearance = 0.0;
            return false;
        }
        bool inContact = false;
        const double d = distance(placed, inContact);
        report.clearance = inContact ? 0.0 : d - margin_;
        return !inContact;
    }

    bool RigidBodyChecker::isRevolute(std::size_t dimension) const
    {
        return planar_ ? dimension == 2 : dimension >= 3 && dimension < 6;
    }

    bool RigidBodyChecker::jointCoupling(JointCoupling &coupling) const
    {
        if (!planar_)
            return false;
        coupling.joints = 3;
        coupling.distal.assign(9, 0);
        return true;
    }
}  // namespace burstar
