#include "burstar/robot/robot_model.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace burstar
{
    namespace
    {
        std::invalid_argument modelError(const std::string &robot, const std::string &what)
        {
            return std::invalid_argument("burstar: robot model '" + robot + "': " + what);
        }

        /// Distance of point p from the line through a with unit direction u.
        inline double distanceToLine(const Eigen::Vector3d &p, const Eigen::Vector3d &a, const Eigen::Vector3d &u)
        {
            return (p - a).cross(u).norm();
        }

        /// Largest distance of any point of the shape from the line (a, u), the shape sitting in a link at
        /// linkPose. The distance to a line is convex, so over a box it peaks at a corner; a cylinder is bounded by
        /// its cap centres plus its radius (the distance is 1-Lipschitz), exact when the caps are perpendicular to
        /// the line.
        double farthestFromLine(const Shape &shape, const Eigen::Isometry3d &linkPose, const Eigen::Vector3d &a,
                                const Eigen::Vector3d &u)
        {
            const Eigen::Vector3d centre = linkPose * shape.pose.translation();
            if (shape.type == ShapeType::Sphere)
                return distanceToLine(centre, a, u) + shape.size.x();
            const Eigen::Matrix3d rotation = linkPose.linear() * shape.pose.linear();
            if (shape.type == ShapeType::Box)
            {
                // corner x u = centre x u +- hx x u +- hy x u +- hz x u (all relative to a)
                const Eigen::Vector3d base = (centre - a).cross(u);
                const Eigen::Vector3d hx = (rotation.col(0) * (0.5 * shape.size.x())).cross(u);
                const Eigen::Vector3d hy = (rotation.col(1) * (0.5 * shape.size.y())).cross(u);
                const Eigen::Vector3d hz = (rotation.col(2) * (0.5 * shape.size.z())).cross(u);
                double farthest = 0.0;
                for (int corner = 0; corner < 8; ++corner)
                {
                    const Eigen::Vector3d v = base + ((corner & 1) ? hx : -hx) + ((corner & 2) ? hy : -hy) +
                                              ((corner & 4) ? hz : -hz);
                    farthest = std::max(farthest, v.squaredNorm());
                }
                return std::sqrt(farthest);
            }
            const Eigen::Vector3d halfAxis = rotation.col(2) * (0.5 * shape.size.y());
            return std::max(distanceToLine(centre + halfAxis, a, u), distanceToLine(centre - halfAxis, a, u)) +
                   shape.size.x();
        }
    }  // namespace

    RobotModel::RobotModel(std::string name, std::vector<Link> links, std::vector<Joint> joints,
                           std::vector<std::pair<int, int>> disabledCollisions)
      : name_(std::move(name)), links_(std::move(links)), joints_(std::move(joints))
    {
        const int linkCount = static_cast<int>(links_.size());
        const int jointCount = static_cast<int>(joints_.size());
        if (linkCount == 0)
            throw modelError(name_, "it has no links");

        for (int k = 0; k < linkCount; ++k)
        {
            const Link &link = links_[k];
            if (link.parent >= k || link.parent < -1)
                throw modelError(name_, "link '" + link.name + "' has parent index " + std::to_string(link.parent) +
                                            ": links must be stored parents first");
            if (link.joint < -1 || link.joint >= jointCount)
                throw modelError(name_, "link '" + link.name + "' names joint index " + std::to_string(link.joint) +
                                            ", out of range");
            if (link.joint >= 0 && joints_[link.joint].link != k)
                throw modelError(name_, "link '" + link.name + "' is moved by joint '" + joints_[link.joint].name +
                                            "', whose child link is another one");
            if (!link.origin.matrix().allFinite())
                throw modelError(name_, "link '" + link.name + "' has a non-finite origin");
        }
        for (int j = 0; j < jointCount; ++j)
        {
            const Joint &joint = joints_[j];
            if (joint.link < 0 || joint.link >= linkCount || links_[joint.link].joint != j)
                throw modelError(name_, "joint '" + joint.name + "' and its child link must name each other");
            if (!joint.axis.allFinite() || std::abs(joint.axis.norm() - 1.0) > 1e-9)
                throw modelError(name_, "joint '" + joint.name + "' axis must be a unit vector");
            if (!std::isfinite(joint.lower) || !std::isfinite(joint.upper) || joint.lower > joint.upper)
                throw modelError(name_, "joint '" + joint.name + "' needs finite limits with lower <= upper");
        }

        // moves(j, k): k lies in the subtree of joint j's child link. Parents come first, so one pass suffices.
        moves_.assign(static_cast<std::size_t>(jointCount) * linkCount, 0);
        for (int j = 0; j < jointCount; ++j)
        {
            char *row = moves_.data() + static_cast<std::size_t>(j) * linkCount;
            for (int k = joints_[j].link; k < linkCount; ++k)
                row[k] = (k == joints_[j].link) || (links_[k].parent >= 0 && row[links_[k].parent]);
        }

        // Links joined only by fixed (or frozen) joints form one rigid body, named by its topmost link: either the
        // root or a link that a chain joint moves. Two links can only collide if some joint moves one relative to
        // the other, i.e. they lie on different bodies; bodies joined by a single joint touch by construction.
        std::vector<int> body(linkCount);
        for (int k = 0; k < linkCount; ++k)
            body[k] = (links_[k].parent < 0 || links_[k].joint >= 0) ? k : body[links_[k].parent];
        auto sameOrAdjacentBodies = [&](int a, int b)
        {
            const int rootA = body[a], rootB = body[b];
            if (rootA == rootB)
                return true;
            return (links_[rootB].parent >= 0 && body[links_[rootB].parent] == rootA) ||
                   (links_[rootA].parent >= 0 && body[links_[rootA].parent] == rootB);
        };

        std::vector<char> disabled(static_cast<std::size_t>(linkCount) * linkCount, 0);
        for (const auto &pair : disabledCollisions)
        {
            if (pair.first < 0 || pair.first >= linkCount || pair.second < 0 || pair.second >= linkCount)
                throw modelError(name_, "a disabled collision pair names a link index out of range");
            disabled[pair.first * linkCount + pair.second] = 1;
            disabled[pair.second * linkCount + pair.first] = 1;
        }

        for (int a = 0; a < linkCount; ++a)
        {
            if (links_[a].shapes.empty())
                continue;
            for (int b = a + 1; b < linkCount; ++b)
            {
                if (links_[b].shapes.empty() || disabled[a * linkCount + b] || sameOrAdjacentBodies(a, b))
                    continue;
                selfPairs_.emplace_back(a, b);
            }
        }
        chain_ = KinematicChain(links_, joints_);
    }

    int RobotModel::linkIndex(const std::string &name) const
    {
        for (std::size_t k = 0; k < links_.size(); ++k)
            if (links_[k].name == name)
                return static_cast<int>(k);
        return -1;
    }

    int RobotModel::jointIndex(const std::string &name) const
    {
        for (std::size_t j = 0; j < joints_.size(); ++j)
            if (joints_[j].name == name)
                return static_cast<int>(j);
        return -1;
    }

    std::vector<Eigen::Isometry3d> RobotModel::forwardKinematics(const std::vector<double> &q) const
    {
        if (q.size() != joints_.size())
            throw std::invalid_argument("burstar: robot model '" + name_ + "': forwardKinematics needs " +
                                        std::to_string(joints_.size()) + " joint values, got " +
                                        std::to_string(q.size()));
        std::vector<Eigen::Isometry3d> poses(links_.size());
        forwardKinematics(q.data(), poses.data());
        return poses;
    }

    void RobotModel::enclosingRadii(const Eigen::Isometry3d *poses, double *jointRadii, double *linkRadii) const
    {
        const std::size_t jointCount = joints_.size();
        const std::size_t linkCount = links_.size();
        if (linkRadii)
            std::fill(linkRadii, linkRadii + jointCount * linkCount, 0.0);

        for (std::size_t j = 0; j < jointCount; ++j)
        {
            const Joint &joint = joints_[j];
            const std::size_t first = static_cast<std::size_t>(joint.link);  // descendants come after it
            if (joint.type == JointType::Prismatic)
            {
                // A translation moves every point it carries by exactly the joint displacement.
                jointRadii[j] = 1.0;
                if (linkRadii)
                    for (std::size_t k = first; k < linkCount; ++k)
                        linkRadii[j * linkCount + k] = moves(j, k) ? 1.0 : 0.0;
                continue;
            }
            // The joint frame (the child link's frame) lies on the axis and is fixed by its own rotation.
            const Eigen::Isometry3d &frame = poses[joint.link];
            const Eigen::Vector3d point = frame.translation();
            const Eigen::Vector3d direction = frame.linear() * joint.axis;
            double jointRadius = 0.0;
            for (std::size_t k = first; k < linkCount; ++k)
            {
                if (!moves(j, k))
                    continue;
                double linkRadius = 0.0;
                for (const Shape &shape : links_[k].shapes)
                    linkRadius = std::max(linkRadius, farthestFromLine(shape, poses[k], point, direction));
                if (linkRadii)
                    linkRadii[j * linkCount + k] = linkRadius;
                jointRadius = std::max(jointRadius, linkRadius);
            }
            jointRadii[j] = jointRadius;
        }
    }
}  // namespace burstar
