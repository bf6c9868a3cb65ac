#include "robot_body.h"

#include <algorithm>
#include <limits>

#include "burstar/collision/fcl_geometry.h"

namespace burstar
{
    namespace
    {
        constexpr double kInfinity = std::numeric_limits<double>::infinity();

        // Links with more spheres than this are split into clusters of kClusterSize.
        constexpr std::size_t kSingleClusterLimit = 6;
        constexpr std::size_t kClusterSize = 4;

        struct Ball
        {
            Eigen::Vector3d centre;
            double radius;
        };

        // A sphere around the balls (not the smallest, but close for the elongated sets of a link).
        Ball enclose(const Ball *balls, std::size_t count)
        {
            Eigen::Vector3d low = Eigen::Vector3d::Constant(kInfinity);
            Eigen::Vector3d high = -low;
            for (std::size_t i = 0; i < count; ++i)
            {
                low = low.cwiseMin(balls[i].centre - Eigen::Vector3d::Constant(balls[i].radius));
                high = high.cwiseMax(balls[i].centre + Eigen::Vector3d::Constant(balls[i].radius));
            }
            Ball bound{0.5 * (low + high), 0.0};
            for (std::size_t i = 0; i < count; ++i)
                bound.radius = std::max(bound.radius, (balls[i].centre - bound.centre).norm() + balls[i].radius);
            return bound;
        }

        // Orders the balls along their longest extent, so that consecutive ones are neighbours.
        void sortAlongLongestExtent(std::vector<Ball> &balls)
        {
            Eigen::Vector3d low = Eigen::Vector3d::Constant(kInfinity), high = -low;
            for (const Ball &ball : balls)
            {
                low = low.cwiseMin(ball.centre);
                high = high.cwiseMax(ball.centre);
            }
            Eigen::Index axis = 0;
            (high - low).maxCoeff(&axis);
            std::stable_sort(balls.begin(), balls.end(),
                             [axis](const Ball &a, const Ball &b) { return a.centre[axis] < b.centre[axis]; });
        }
    }  // namespace

    RobotBody::RobotBody(std::shared_ptr<const RobotModel> robot) : robot_(std::move(robot))
    {
        const auto &links = robot_->links();
        geometricLink_.assign(links.size(), -1);
        for (std::size_t k = 0; k < links.size(); ++k)
        {
            const Link &link = links[k];
            if (link.shapes.empty())
                continue;
            GeometricLink entry;
            entry.link = static_cast<std::int32_t>(k);
            entry.firstSphere = static_cast<std::uint32_t>(spheres_.size());
            entry.firstCluster = static_cast<std::uint32_t>(clusters_.size());
            entry.firstSolid = static_cast<std::uint32_t>(solids_.size());
            std::vector<Ball> balls, sphereBalls;
            for (const Shape &shape : link.shapes)
            {
                balls.push_back({shape.pose.translation(), shape.boundingRadius()});
                if (shape.type == ShapeType::Sphere)
                    sphereBalls.push_back(balls.back());
                else
                    solids_.push_back({fclGeometry(shape), shape.pose, shape.boundingRadius(), shape.mesh.get()});
            }
            const Ball linkBound = enclose(balls.data(), balls.size());
            entry.boundCentre = linkBound.centre;
            entry.boundRadius = linkBound.radius;

            if (sphereBalls.size() > kSingleClusterLimit)
                sortAlongLongestExtent(sphereBalls);
            const std::size_t clusterSize =
                sphereBalls.size() > kSingleClusterLimit ? kClusterSize : std::max<std::size_t>(sphereBalls.size(), 1);
            for (std::size_t first = 0; first < sphereBalls.size(); first += clusterSize)
            {
                const std::size_t count = std::min(clusterSize, sphereBalls.size() - first);
                const Ball bound = enclose(sphereBalls.data() + first, count);
                clusters_.push_back({bound.centre, bound.radius, static_cast<std::uint32_t>(spheres_.size()),
                                     static_cast<std::uint32_t>(count)});
                for (std::size_t i = first; i < first + count; ++i)
                {
                    spheres_.push_back({sphereBalls[i].centre, sphereBalls[i].radius});
                    sphereGeometry_.push_back(fclGeometry(Shape::sphere(sphereBalls[i].radius)));
                }
            }
            entry.sphereCount = static_cast<std::uint32_t>(spheres_.size()) - entry.firstSphere;
            entry.commonRadius = entry.sphereCount > 0 ? spheres_[entry.firstSphere].radius : -1.0;
            for (std::uint32_t i = entry.firstSphere; i < entry.firstSphere + entry.sphereCount; ++i)
                if (spheres_[i].radius != entry.commonRadius)
                    entry.commonRadius = -1.0;
            // The spheres that can be farthest from a joint axis. The distance to a line is convex, so among
            // equal spheres whose centres lie exactly on one segment (a planar arm's link) the ends decide.
            entry.firstFarthest = static_cast<std::uint32_t>(farthestCandidates_.size());
            std::uint32_t endA = entry.firstSphere, endB = entry.firstSphere;
            for (std::uint32_t i = entry.firstSphere; i < entry.firstSphere + entry.sphereCount; ++i)
                for (std::uint32_t k = i + 1; k < entry.firstSphere + entry.sphereCount; ++k)
                    if ((spheres_[i].centre - spheres_[k].centre).squaredNorm() >
                        (spheres_[endA].centre - spheres_[endB].centre).squaredNorm())
                    {
                        endA = i;
                        endB = k;
                    }
            bool onSegment = entry.commonRadius >= 0.0 && entry.sphereCount > 2;
            // A link without spheres has no valid sphere index to read.
            const Eigen::Vector3d along = onSegment ? Eigen::Vector3d(spheres_[endB].centre - spheres_[endA].centre)
                                                    : Eigen::Vector3d::Zero();
            for (std::uint32_t i = entry.firstSphere; i < entry.firstSphere + entry.sphereCount && onSegment; ++i)
            {
                const Eigen::Vector3d offset = spheres_[i].centre - spheres_[endA].centre;
                const double t = offset.dot(along);
                onSegment = offset.cross(along) == Eigen::Vector3d::Zero() && t >= 0.0 && t <= along.squaredNorm();
            }
            if (onSegment)
                farthestCandidates_.insert(farthestCandidates_.end(), {endA, endB});
            else
                for (std::uint32_t i = entry.firstSphere; i < entry.firstSphere + entry.sphereCount; ++i)
                    farthestCandidates_.push_back(i);
            entry.farthestCount = static_cast<std::uint32_t>(farthestCandidates_.size()) - entry.firstFarthest;
            entry.clusterCount = static_cast<std::uint32_t>(clusters_.size()) - entry.firstCluster;
            entry.solidCount = static_cast<std::uint32_t>(solids_.size()) - entry.firstSolid;

            geometricLink_[k] = static_cast<std::int32_t>(links_.size());
            links_.push_back(entry);
        }

        firstFrom_.resize(links.size() + 1);
        for (std::size_t k = 0, e = 0; k <= links.size(); ++k)
        {
            while (e < links_.size() && static_cast<std::size_t>(links_[e].link) < k)
                ++e;
            firstFrom_[k] = static_cast<std::uint32_t>(e);
        }
    }

    void RobotBody::placeCentres(RobotGeometry &geometry, std::size_t e) const
    {
        const GeometricLink &link = links_[e];
        const Eigen::Isometry3d &linkPose = pose(geometry, e);
        for (std::uint32_t c = link.firstCluster; c < link.firstCluster + link.clusterCount; ++c)
            geometry.clusterCentres[c] = transformPoint(linkPose, clusters_[c].centre);
        for (std::uint32_t i = link.firstSphere; i < link.firstSphere + link.sphereCount; ++i)
            geometry.sphereCentres[i] = transformPoint(linkPose, spheres_[i].centre);
        geometry.centresReady[e] = 1;
    }

    void RobotBody::resize(RobotGeometry &geometry) const
    {
        if (geometry.chain.poses.size() < robot_->linkCount())
            geometry.chain.poses.resize(robot_->linkCount(), Eigen::Isometry3d::Identity());
        if (geometry.sphereCentres.size() < spheres_.size())
            geometry.sphereCentres.resize(spheres_.size());
        if (geometry.boundCentres.size() < links_.size())
            geometry.boundCentres.resize(links_.size());
        if (geometry.clusterCentres.size() < clusters_.size())
            geometry.clusterCentres.resize(clusters_.size());
        if (geometry.centresReady.size() < links_.size())
            geometry.centresReady.resize(links_.size(), 0);
        if (geometry.chain.cosine.size() < robot_->dof())
        {
            geometry.chain.cosine.resize(robot_->dof());
            geometry.chain.sine.resize(robot_->dof());
        }
    }
}  // namespace burstar
