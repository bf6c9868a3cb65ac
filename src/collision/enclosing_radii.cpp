// The enclosing radii R_j and R_jk of the burs at a placed configuration.

#include <algorithm>
#include <cmath>

#include "robot_body.h"

namespace burstar
{
    void RobotBody::enclosingRadii(const RobotGeometry &geometry, double *jointRadii, double *linkRadii) const
    {
        const std::vector<Eigen::Isometry3d> &poses = geometry.chain.poses;
        if (!spheresOnly())
        {
            robot_->enclosingRadii(poses.data(), jointRadii, linkRadii);
            return;
        }
        // The same bound as RobotModel's for sphere robots, from the sphere centres already placed: each
        // sphere's farthest point from the axis is its centre's distance plus its radius.
        const auto &joints = robot_->joints();
        const std::size_t dof = joints.size();
        const std::size_t linkCount = robot_->linkCount();
        if (linkRadii)
            std::fill(linkRadii, linkRadii + dof * linkCount, 0.0);
        for (std::size_t j = 0; j < dof; ++j)
        {
            const Joint &joint = joints[j];
            const auto first = static_cast<std::size_t>(joint.link);
            if (joint.type == JointType::Prismatic)
            {
                jointRadii[j] = 1.0;
                if (linkRadii)
                    for (std::size_t k = first; k < linkCount; ++k)
                        linkRadii[j * linkCount + k] = robot_->moves(j, k) ? 1.0 : 0.0;
                continue;
            }
            const Eigen::Isometry3d &frame = poses[first];
            const Eigen::Vector3d point = frame.translation();
            const Eigen::Vector3d direction = frame.linear() * joint.axis;
            double jointRadius = 0.0;
            for (std::size_t e = firstFrom_[first]; e < links_.size(); ++e)
            {
                const GeometricLink &entry = links_[e];
                if (!robot_->moves(j, static_cast<std::size_t>(entry.link)))
                    continue;
                double linkRadius = 0.0;
                const std::uint32_t *candidate = farthestCandidates_.data() + entry.firstFarthest;
                if (entry.commonRadius >= 0.0)
                {
                    // One square root per link: the farthest centre decides.
                    double farthest = 0.0;
                    for (std::uint32_t c = 0; c < entry.farthestCount; ++c)
                        farthest = std::max(
                            farthest, (geometry.sphereCentres[candidate[c]] - point).cross(direction).squaredNorm());
                    linkRadius = std::sqrt(farthest) + entry.commonRadius;
                }
                else
                    for (std::uint32_t c = 0; c < entry.farthestCount; ++c)
                        linkRadius = std::max(linkRadius,
                                              (geometry.sphereCentres[candidate[c]] - point).cross(direction).norm() +
                                                  spheres_[candidate[c]].radius);
                if (linkRadii)
                    linkRadii[j * linkCount + static_cast<std::size_t>(entry.link)] = linkRadius;
                jointRadius = std::max(jointRadius, linkRadius);
            }
            jointRadii[j] = jointRadius;
        }
    }
}  // namespace burstar
