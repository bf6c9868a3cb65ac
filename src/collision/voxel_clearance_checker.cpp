#include "burstar/collision/voxel_clearance_checker.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>

#include <ompl/base/SpaceInformation.h>
#include <ompl/util/Exception.h>

namespace ob = ompl::base;

namespace burstar
{
    namespace
    {
        std::atomic<std::uint64_t> nextCheckerId{1};
    }  // namespace

    struct VoxelClearanceChecker::Work
    {
        std::uint64_t owner{0};
        ChainPoses chain;                   ///< the link poses of the last placement
        std::vector<char> clear;            ///< per entry of links_: its tree is clear at the current poses
        std::vector<double> q;              ///< the joint vector of the state being checked
        std::vector<int> stack;
    };

    VoxelClearanceChecker::VoxelClearanceChecker(const ob::SpaceInformationPtr &si,
                                                 std::shared_ptr<const RobotModel> robot, const Scene &scene,
                                                 const Eigen::Vector3d &minCorner, const Eigen::Vector3d &maxCorner,
                                                 const VoxelDistanceField::Options &field)
      : ob::StateValidityChecker(si)
      , robot_(std::move(robot))
      , map_(si->getStateSpace())
      , field_(scene.obstacles, minCorner, maxCorner, field)
      , id_(nextCheckerId.fetch_add(1, std::memory_order_relaxed))
    {
        if (!robot_)
            throw ompl::Exception("VoxelClearanceChecker: no robot model");
        if (map_.size() != robot_->dof())
            throw ompl::Exception("VoxelClearanceChecker: the state space has " + std::to_string(map_.size()) +
                                  " dimensions but robot '" + robot_->name() + "' has " +
                                  std::to_string(robot_->dof()) + " chain joints");
        for (std::size_t k = 0; k < robot_->linkCount(); ++k)
        {
            const Link &link = robot_->links()[k];
            if (link.shapes.empty())
                continue;
            LinkSpheres spheres;
            spheres.link = int(k);
            for (const Shape &shape : link.shapes)
            {
                spheres.centres.push_back(shape.pose.translation());
                spheres.radii.push_back(shape.boundingRadius());
            }
            spheres.tree = SphereHierarchy(spheres.centres, spheres.radii);
            links_.push_back(std::move(spheres));
        }
        specs_.clearanceComputationType = ob::StateValidityCheckerSpecs::APPROXIMATE;
    }

    VoxelClearanceChecker::~VoxelClearanceChecker() = default;

    std::pair<Eigen::Vector3d, Eigen::Vector3d>
    VoxelClearanceChecker::defaultWorkspace(const RobotModel &robot, const VoxelDistanceField::Options &field)
    {
        // How far from the root frame's origin any geometry can get, whatever the joint values: along the chain
        // of joint origins, plus prismatic travel, plus the geometry's offset in its link.
        std::vector<double> reach(robot.linkCount(), 0.0);
        double farthest = 0.0;
        for (std::size_t k = 0; k < robot.linkCount(); ++k)
        {
            const Link &link = robot.links()[k];
            double r = (link.parent >= 0 ? reach[std::size_t(link.parent)] : 0.0) + link.origin.translation().norm();
            if (link.joint >= 0)
            {
                const Joint &joint = robot.joints()[std::size_t(link.joint)];
                if (joint.type == JointType::Prismatic)
                    r += std::max(std::abs(joint.lower), std::abs(joint.upper));
            }
            reach[k] = r;
            for (const Shape &shape : link.shapes)
                farthest = std::max(farthest, r + shape.pose.translation().norm() + shape.boundingRadius());
        }
        const double half = field.resolution * std::ceil((farthest + field.maxDistance) / field.resolution);
        return {Eigen::Vector3d::Constant(-half), Eigen::Vector3d::Constant(half)};
    }

    VoxelClearanceChecker::Work &VoxelClearanceChecker::work() const
    {
        static thread_local Work work;
        if (work.owner != id_)
        {
            work.owner = id_;
            work.chain.invalidate();
            work.clear.assign(links_.size(), 0);
            work.q.resize(robot_->dof());
        }
        return work;
    }

    const double *VoxelClearanceChecker::jointVector(const ob::State *state) const
    {
        Work &w = work();
        map_.toVector(state, w.q.data());
        return w.q.data();
    }

    void VoxelClearanceChecker::place(const double *q) const
    {
        Work &w = work();
        const std::size_t n = robot_->dof();
        const bool known = !w.chain.jointValues.empty();
        std::size_t first = 0;
        while (known && first < n && w.chain.jointValues[first] == q[first])
            ++first;
        if (known && first == n)
            return;
        robot_->kinematics().update(q, w.chain);
        for (std::size_t i = 0; i < links_.size(); ++i)
            if (!known || robot_->moves(first, std::size_t(links_[i].link)))
                w.clear[i] = 0;
    }

    bool VoxelClearanceChecker::treesClear() const
    {
        Work &w = work();
        for (std::size_t i = 0; i < links_.size(); ++i)
        {
            if (w.clear[i])
                continue;
            const LinkSpheres &spheres = links_[i];
            const Eigen::Isometry3d &pose = w.chain.poses[std::size_t(spheres.link)];
            w.stack.assign(1, spheres.tree.rootIndex());
            while (!w.stack.empty())
            {
                const SphereHierarchy::Node &node = spheres.tree.node(w.stack.back());
                w.stack.pop_back();
                const double d = field_.distance(pose * node.centre);
                if (d * d >= node.radius * node.radius)
                    continue;
                if (node.leaf())
                    return false;
                w.stack.push_back(node.right);
                w.stack.push_back(node.left);
            }
            w.clear[i] = 1;
        }
        return true;
    }

    double VoxelClearanceChecker::sphereClearance() const
    {
        const Work &w = work();
        double nearest = std::numeric_limits<double>::infinity();
        for (const LinkSpheres &spheres : links_)
        {
            const Eigen::Isometry3d &pose = w.chain.poses[std::size_t(spheres.link)];
            for (std::size_t s = 0; s < spheres.centres.size(); ++s)
            {
                const double d = field_.distance(pose * spheres.centres[s]) - spheres.radii[s];
                if (d < 0.0)
                    return 0.0;
                nearest = std::min(nearest, d);
            }
        }
        return nearest;
    }

    bool VoxelClearanceChecker::isCollisionFree(const double *q) const
    {
        collisionChecks_.fetch_add(1, std::memory_order_relaxed);
        place(q);
        return treesClear();
    }

    double VoxelClearanceChecker::clearance(const double *q) const
    {
        distanceQueries_.fetch_add(1, std::memory_order_relaxed);
        place(q);
        return sphereClearance();
    }

    bool VoxelClearanceChecker::isValid(const ob::State *state) const
    {
        if (!si_->satisfiesBounds(state))
        {
            collisionChecks_.fetch_add(1, std::memory_order_relaxed);
            return false;
        }
        return isCollisionFree(jointVector(state));
    }

    double VoxelClearanceChecker::clearance(const ob::State *state) const
    {
        return clearance(jointVector(state));
    }

    bool VoxelClearanceChecker::computeClearance(const ob::State *state, ClearanceReport &report, double) const
    {
        const double *q = jointVector(state);
        distanceQueries_.fetch_add(1, std::memory_order_relaxed);
        place(q);
        report.clearance = sphereClearance();
        report.stoppedEarly = false;
        report.jointRadii.resize(robot_->dof());
        robot_->enclosingRadii(work().chain.poses.data(), report.jointRadii.data());
        report.linkDistance.clear();
        report.linkNearestOnRobot.clear();
        report.linkNearestOnWorld.clear();
        report.linkRadii.clear();
        report.selfClearance.clear();
        return si_->satisfiesBounds(state) && treesClear();
    }
}  // namespace burstar
