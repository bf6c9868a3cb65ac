#include "burstar/collision/skeleton_radii.h"

#include <algorithm>

namespace burstar
{
    namespace
    {
        // A link's first and last sphere in file order; a link of boxes or cylinders only gives its first or
        // last shape, null a link without geometry.
        const Shape *firstSphere(const Link &link)
        {
            for (const Shape &shape : link.shapes)
                if (shape.type == ShapeType::Sphere)
                    return &shape;
            return link.shapes.empty() ? nullptr : &link.shapes.front();
        }

        const Shape *lastSphere(const Link &link)
        {
            for (auto it = link.shapes.rbegin(); it != link.shapes.rend(); ++it)
                if (it->type == ShapeType::Sphere)
                    return &*it;
            return link.shapes.empty() ? nullptr : &link.shapes.back();
        }
    }  // namespace

    SkeletonRadii::SkeletonRadii(const RobotModel &robot)
    {
        const std::size_t n = robot.dof();
        for (std::size_t j = 0; j < n; ++j)
        {
            const int link = robot.joints()[j].link;
            const Shape *first = firstSphere(robot.links()[std::size_t(link)]);
            points_.push_back({link, first ? Eigen::Vector3d(first->pose.translation()) : Eigen::Vector3d::Zero()});
            radius_.push_back(first ? first->boundingRadius() : 0.0);
        }
        if (n > 0)
        {
            const int link = robot.joints()[n - 1].link;
            const Shape *last = lastSphere(robot.links()[std::size_t(link)]);
            points_.push_back({link, last ? Eigen::Vector3d(last->pose.translation()) : Eigen::Vector3d::Zero()});
        }
    }

    void SkeletonRadii::compute(const Eigen::Isometry3d *poses, double *radii) const
    {
        const std::size_t n = radius_.size();
        for (std::size_t i = 0; i < n; ++i)
        {
            const Eigen::Vector3d from = poses[std::size_t(points_[i].link)] * points_[i].local;
            double r = 0.0;
            for (std::size_t j = i + 1; j <= n; ++j)
                r = std::max(r, (poses[std::size_t(points_[j].link)] * points_[j].local - from).norm() +
                                    radius_[j - 1]);
            radii[i] = r;
        }
    }

    SkeletonRadiiProvider::SkeletonRadiiProvider(const ClearanceProvider &inner,
                                                 std::shared_ptr<const RobotModel> robot,
                                                 const ompl::base::StateSpacePtr &space)
      : inner_(inner), robot_(std::move(robot)), map_(space), radii_(*robot_)
    {
    }

    bool SkeletonRadiiProvider::computeClearance(const ompl::base::State *state, ClearanceReport &report,
                                                 double stopBelow) const
    {
        const bool valid = inner_.computeClearance(state, report, stopBelow);
        if (report.stoppedEarly)
            return valid;
        static thread_local std::vector<double> q;
        static thread_local std::vector<Eigen::Isometry3d> poses;
        q.resize(map_.size());
        poses.resize(robot_->linkCount());
        map_.toVector(state, q.data());
        robot_->forwardKinematics(q.data(), poses.data());
        report.jointRadii.resize(robot_->dof());
        radii_.compute(poses.data(), report.jointRadii.data());
        // The per-link radii belong to the inner provider's bound; without them the link profile is off.
        report.linkRadii.clear();
        report.linkDistance.clear();
        return valid;
    }
}  // namespace burstar
