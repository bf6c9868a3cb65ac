#include "burstar/problem/waypoint_motion_validator.h"

#include <cmath>
#include <limits>

#include <boost/math/constants/constants.hpp>
#include <ompl/util/Exception.h>

#include <typeinfo>

#include "burstar/collision/sphere_hierarchy.h"
#include "burstar/collision/voxel_clearance_checker.h"

namespace ob = ompl::base;

namespace burstar
{
    namespace
    {
        constexpr double kPi = boost::math::constants::pi<double>();
        // SMPL samples a joint's range every 2 degrees to bound the motion of what it carries.
        constexpr double kSampleSpacing = 2.0 * kPi / 180.0;
        // SMPL checks every fifth waypoint first, to find a collision far along the motion early.
        constexpr std::size_t kInterleave = 5;

        struct Sample
        {
            Eigen::Vector3d centre;
            double radius;
        };
    }  // namespace

    struct WaypointMotionValidator::Work
    {
        std::vector<double> a, b, difference, values;
        ob::StateSpacePtr space;
        ob::State *state{nullptr};
        ~Work()
        {
            if (state)
                space->freeState(state);
        }
    };

    std::vector<double> WaypointMotionValidator::motionBounds(const RobotModel &robot)
    {
        const std::size_t n = robot.dof();
        std::vector<double> bounds(n, 0.0);
        std::vector<Eigen::Vector3d> centre(n, Eigen::Vector3d::Zero());
        std::vector<double> radius(n, 0.0);
        std::vector<double> q(n, 0.0);
        std::vector<Eigen::Isometry3d> poses(robot.linkCount());
        robot.forwardKinematics(q.data(), poses.data());
        const std::vector<Eigen::Isometry3d> rest = poses;

        for (std::size_t j = n; j-- > 0;)
        {
            const Joint &joint = robot.joints()[j];
            const Eigen::Isometry3d toJoint = rest[std::size_t(joint.link)].inverse();
            std::vector<Sample> samples;
            // The rigid body joint j turns: the root sphere of each of its links' sphere trees.
            for (std::size_t k = 0; k < robot.linkCount(); ++k)
            {
                if (!robot.moves(j, k) || (j + 1 < n && robot.moves(j + 1, k)) || robot.links()[k].shapes.empty())
                    continue;
                std::vector<Eigen::Vector3d> centres;
                std::vector<double> radii;
                for (const Shape &shape : robot.links()[k].shapes)
                {
                    centres.push_back(shape.pose.translation());
                    radii.push_back(shape.boundingRadius());
                }
                const SphereHierarchy tree(centres, radii);
                samples.push_back({toJoint * rest[k] * tree.root().centre, tree.root().radius});
            }
            // The next joint's sphere swept over that joint's range.
            if (j + 1 < n && radius[j + 1] > 0.0)
            {
                const Joint &next = robot.joints()[j + 1];
                const bool wraps = next.wraps();
                const double span = wraps ? 2.0 * kPi : next.upper - next.lower;
                int count = int(std::round(span / kSampleSpacing)) + (wraps ? 0 : 1);
                if (span <= 0.0)
                    count = 1;
                for (int i = 0; i < count; ++i)
                {
                    if (wraps)
                        q[j + 1] = i * (2.0 * kPi / count);
                    else if (count == 1)
                        q[j + 1] = next.lower;
                    else
                    {
                        const double alpha = double(i) / double(count - 1);
                        q[j + 1] = (1.0 - alpha) * next.lower + alpha * next.upper;
                    }
                    robot.forwardKinematics(q.data(), poses.data());
                    samples.push_back({toJoint * poses[std::size_t(next.link)] * centre[j + 1], radius[j + 1]});
                }
                q[j + 1] = 0.0;
            }
            if (samples.empty())
                continue;
            Eigen::Vector3d mean = Eigen::Vector3d::Zero();
            for (const Sample &s : samples)
                mean += s.centre;
            mean /= double(samples.size());
            double reach = 0.0;
            for (const Sample &s : samples)
                reach = std::max(reach, (s.centre - mean).norm() + s.radius);
            centre[j] = mean;
            radius[j] = reach;
            bounds[j] = joint.type == JointType::Prismatic ? 1.0 : mean.norm() + reach;
        }
        return bounds;
    }

    WaypointMotionValidator::WaypointMotionValidator(const ob::SpaceInformationPtr &si, const RobotModel &robot,
                                                     double step)
      : ob::MotionValidator(si), map_(si->getStateSpace()), bounds_(motionBounds(robot)), step_(step)
    {
        if (map_.size() != robot.dof())
            throw ompl::Exception("WaypointMotionValidator: the state space has " + std::to_string(map_.size()) +
                                  " dimensions but robot '" + robot.name() + "' has " +
                                  std::to_string(robot.dof()) + " chain joints");
        if (!(step > 0.0) || !std::isfinite(step))
            throw ompl::Exception("WaypointMotionValidator: the waypoint spacing must be positive and finite");
    }

    WaypointMotionValidator::Work &WaypointMotionValidator::work() const
    {
        static thread_local Work work;
        if (work.space != si_->getStateSpace())
        {
            if (work.state)
                work.space->freeState(work.state);
            work.space = si_->getStateSpace();
            work.state = work.space->allocState();
        }
        const std::size_t n = map_.size();
        work.a.resize(n);
        work.b.resize(n);
        work.difference.resize(n);
        work.values.resize(n);
        return work;
    }

    std::size_t WaypointMotionValidator::waypointCount(const double *a, const double *b) const
    {
        double motion = 0.0;
        for (std::size_t j = 0; j < map_.size(); ++j)
        {
            double d = b[j] - a[j];
            if (map_.wraps(j))
                d = std::remainder(d, 2.0 * kPi);
            motion += bounds_[j] * std::abs(d);
        }
        if (motion == 0.0)
            return 0;
        return std::max<std::size_t>(2, std::size_t(std::ceil(motion / step_)) + 1);
    }

    bool WaypointMotionValidator::waypointValid(const double *a, const double *difference, std::size_t i,
                                                std::size_t count, const VoxelClearanceChecker *voxels) const
    {
        waypoint(a, difference, i, count);
        if (!voxels)
        {
            Work &w = work();
            map_.fromVector(w.values.data(), w.state);
            return si_->isValid(w.state);
        }
        // The voxel checker on the joint vector itself: isValid's answer without the state's round trip.
        // OMPL's bounds test (RealVectorStateSpace::satisfiesBounds), with its tolerance of one epsilon.
        constexpr double kSlack = std::numeric_limits<double>::epsilon();
        const Work &w = work();
        for (std::size_t j = 0; j < map_.size(); ++j)
            if (!map_.wraps(j) && !(w.values[j] - kSlack <= map_.upper()[j] && w.values[j] + kSlack >= map_.lower()[j]))
                return false;
        return voxels->isCollisionFree(w.values.data());
    }

    const VoxelClearanceChecker *WaypointMotionValidator::voxelChecker() const
    {
        const ob::StateValidityChecker *checker = si_->getStateValidityChecker().get();
        return checker && typeid(*checker) == typeid(VoxelClearanceChecker) ?
                   static_cast<const VoxelClearanceChecker *>(checker) :
                   nullptr;
    }

    void WaypointMotionValidator::waypoint(const double *a, const double *difference, std::size_t i,
                                           std::size_t count) const
    {
        Work &w = work();
        const double alpha = double(i) * (1.0 / double(count - 1));
        for (std::size_t j = 0; j < map_.size(); ++j)
        {
            double v = a[j] + alpha * difference[j];
            if (map_.wraps(j))
                v = std::remainder(v, 2.0 * kPi);
            w.values[j] = v;
        }
    }

    bool WaypointMotionValidator::checkMotion(const ob::State *s1, const ob::State *s2) const
    {
        Work &w = work();
        map_.toVector(s1, w.a.data());
        map_.toVector(s2, w.b.data());
        for (std::size_t j = 0; j < map_.size(); ++j)
        {
            w.difference[j] = w.b[j] - w.a[j];
            if (map_.wraps(j))
                w.difference[j] = std::remainder(w.difference[j], 2.0 * kPi);
        }
        const std::size_t count = waypointCount(w.a.data(), w.b.data());
        const std::size_t stride = count > kInterleave ? kInterleave : 1;
        const VoxelClearanceChecker *voxels = voxelChecker();
        for (std::size_t first = 0; first < stride; ++first)
            for (std::size_t i = first; i < count; i += stride)
            {
                if (!waypointValid(w.a.data(), w.difference.data(), i, count, voxels))
                {
                    ++invalid_;
                    return false;
                }
            }
        ++valid_;
        return true;
    }

    bool WaypointMotionValidator::checkMotion(const ob::State *s1, const ob::State *s2,
                                              std::pair<ob::State *, double> &lastValid) const
    {
        Work &w = work();
        map_.toVector(s1, w.a.data());
        map_.toVector(s2, w.b.data());
        for (std::size_t j = 0; j < map_.size(); ++j)
        {
            w.difference[j] = w.b[j] - w.a[j];
            if (map_.wraps(j))
                w.difference[j] = std::remainder(w.difference[j], 2.0 * kPi);
        }
        const std::size_t count = waypointCount(w.a.data(), w.b.data());
        // In order, so that the waypoint before the first invalid one is the last valid state.
        const VoxelClearanceChecker *voxels = voxelChecker();
        for (std::size_t i = 0; i < count; ++i)
        {
            if (waypointValid(w.a.data(), w.difference.data(), i, count, voxels))
                continue;
            const std::size_t last = i == 0 ? 0 : i - 1;
            if (lastValid.first)
            {
                if (i == 0)
                    si_->copyState(lastValid.first, s1);
                else
                {
                    waypoint(w.a.data(), w.difference.data(), last, count);
                    map_.fromVector(w.values.data(), lastValid.first);
                }
            }
            lastValid.second = double(last) / double(count - 1);
            ++invalid_;
            return false;
        }
        ++valid_;
        return true;
    }
}  // namespace burstar
