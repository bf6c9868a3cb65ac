#include "self_pairs.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

namespace burstar
{
    SelfPairs::SelfPairs(const RobotBody &body, const Scene &scene, bool fclOnly, double gjkTolerance)
      : body_(body), fclOnly_(fclOnly), gjkTolerance_(gjkTolerance)
    {
        const RobotModel &robot = body.robot();
        const auto &links = robot.links();
        for (const auto &[a, b] : robot.selfCollisionPairs())
        {
            const std::int32_t entryA = body.geometricLink(static_cast<std::size_t>(a));
            const std::int32_t entryB = body.geometricLink(static_cast<std::size_t>(b));
            if (entryA < 0 || entryB < 0 || scene.acm.allowed(links[a].name, links[b].name))
                continue;
            Pair pair{entryA, entryB, static_cast<std::uint32_t>(joints_.size()), 0};
            for (std::size_t j = 0; j < robot.dof(); ++j)
                if (robot.moves(j, a) != robot.moves(j, b))
                    joints_.push_back(static_cast<std::uint32_t>(j));
            pair.jointCount = static_cast<std::uint32_t>(joints_.size()) - pair.firstJoint;
            pairs_.push_back(pair);
        }

        std::vector<std::vector<std::pair<std::uint32_t, std::uint32_t>>> partners(body.linkCount());
        for (std::size_t p = 0; p < pairs_.size(); ++p)
        {
            const Pair &pair = pairs_[p];
            partners[static_cast<std::size_t>(pair.a)].emplace_back(pair.b, p);
            partners[static_cast<std::size_t>(pair.b)].emplace_back(pair.a, p);
        }
        for (const auto &list : partners)
        {
            partnerFirst_.push_back(static_cast<std::uint32_t>(partners_.size()));
            for (const auto &[partner, pair] : list)
            {
                partners_.push_back(partner);
                partnerPairs_.push_back(pair);
            }
        }
        partnerFirst_.push_back(static_cast<std::uint32_t>(partners_.size()));
    }

    double SelfPairs::pairDistance(const RobotGeometry &geometry, const Pair &pair, double threshold) const
    {
        const RobotBody &body = body_;
        const auto ea = static_cast<std::size_t>(pair.a), eb = static_cast<std::size_t>(pair.b);
        const RobotBody::GeometricLink &a = body.link(ea);
        const RobotBody::GeometricLink &b = body.link(eb);
        // Only values below the threshold matter to the caller, so they are the starting bound.
        double best = threshold;
        std::uint32_t closedFormA = 0;  // parts of a handled in closed form against all spheres of b
        if (!fclOnly_)
        {
            closedFormA = a.sphereCount;
            for (std::uint32_t ca = a.firstCluster; ca < a.firstCluster + a.clusterCount; ++ca)
                for (std::uint32_t cb = b.firstCluster; cb < b.firstCluster + b.clusterCount; ++cb)
                {
                    const RobotBody::Cluster &clusterA = body.cluster(ca);
                    const RobotBody::Cluster &clusterB = body.cluster(cb);
                    const double reach = best + clusterA.radius + clusterB.radius;
                    if ((geometry.clusterCentres[ca] - geometry.clusterCentres[cb]).squaredNorm() >= reach * reach)
                        continue;
                    for (std::uint32_t i = clusterA.firstSphere; i < clusterA.firstSphere + clusterA.sphereCount; ++i)
                        for (std::uint32_t j = clusterB.firstSphere; j < clusterB.firstSphere + clusterB.sphereCount;
                             ++j)
                        {
                            const double radii = body.sphere(i).radius + body.sphere(j).radius;
                            const double limit = best + radii;
                            const double squared =
                                (geometry.sphereCentres[i] - geometry.sphereCentres[j]).squaredNorm();
                            if (squared < limit * limit)
                            {
                                best = std::sqrt(squared) - radii;
                                if (best <= 0.0)
                                    return 0.0;
                            }
                        }
                }
        }
        const std::uint32_t partsA = a.partCount();
        const std::uint32_t partsB = b.partCount();
        for (std::uint32_t k = 0; k < partsA; ++k)
        {
            // With the closed form, sphere-sphere is done: spheres of a meet only b's solids.
            const std::uint32_t firstB = k < closedFormA ? b.sphereCount : 0;
            if (firstB >= partsB)
                continue;
            const RobotBody::Part partA = body.part(geometry, ea, k);
            for (std::uint32_t l = firstB; l < partsB; ++l)
            {
                const RobotBody::Part partB = body.part(geometry, eb, l);
                if (!fclOnly_ && (partA.pose.translation() - partB.pose.translation()).norm() - partA.boundRadius -
                                         partB.boundRadius >=
                                     best)
                    continue;
                Eigen::Vector3d onA, onB;
                const double distance =
                    solidDistance(*partA.geometry, partA.pose, partA.mesh, *partB.geometry, partB.pose, partB.mesh,
                                  gjkTolerance_, onA, onB);
                if (distance < best)
                {
                    best = distance;
                    if (best <= 0.0)
                        return 0.0;
                }
            }
        }
        return best;
    }

    double SelfPairs::distance(const RobotGeometry &geometry, double *perJoint) const
    {
        constexpr double kInfinity = std::numeric_limits<double>::infinity();
        if (perJoint)
            std::fill(perJoint, perJoint + body_.robot().dof(), kInfinity);
        double minimum = kInfinity;
        for (const Pair &pair : pairs_)
        {
            // A pair matters only if it can lower some value it contributes to.
            double threshold = minimum;
            if (perJoint)
            {
                threshold = 0.0;
                for (std::uint32_t k = pair.firstJoint; k < pair.firstJoint + pair.jointCount; ++k)
                    threshold = std::max(threshold, perJoint[joints_[k]]);
            }
            if (!fclOnly_)
            {
                const auto a = static_cast<std::size_t>(pair.a), b = static_cast<std::size_t>(pair.b);
                const double bound = (geometry.boundCentres[a] - geometry.boundCentres[b]).norm() -
                                     body_.link(a).boundRadius - body_.link(b).boundRadius;
                if (bound >= threshold)
                    continue;
            }
            const double distance = pairDistance(geometry, pair, threshold);
            minimum = std::min(minimum, distance);
            if (perJoint)
                for (std::uint32_t k = pair.firstJoint; k < pair.firstJoint + pair.jointCount; ++k)
                    perJoint[joints_[k]] = std::min(perJoint[joints_[k]], distance);
        }
        return minimum;
    }

    bool SelfPairs::pairContact(RobotGeometry &geometry, const Pair &pair) const
    {
        const RobotBody &body = body_;
        const auto ea = static_cast<std::size_t>(pair.a), eb = static_cast<std::size_t>(pair.b);
        const RobotBody::GeometricLink &a = body.link(ea);
        const RobotBody::GeometricLink &b = body.link(eb);
        for (const std::size_t e : {ea, eb})
            if (!geometry.centresReady[e])
                body.placeCentres(geometry, e);
        std::uint32_t closedFormA = 0;
        if (!fclOnly_)
        {
            closedFormA = a.sphereCount;
            for (std::uint32_t ca = a.firstCluster; ca < a.firstCluster + a.clusterCount; ++ca)
                for (std::uint32_t cb = b.firstCluster; cb < b.firstCluster + b.clusterCount; ++cb)
                {
                    const RobotBody::Cluster &clusterA = body.cluster(ca);
                    const RobotBody::Cluster &clusterB = body.cluster(cb);
                    const double reach = clusterA.radius + clusterB.radius;
                    if ((geometry.clusterCentres[ca] - geometry.clusterCentres[cb]).squaredNorm() > reach * reach)
                        continue;
                    for (std::uint32_t i = clusterA.firstSphere; i < clusterA.firstSphere + clusterA.sphereCount; ++i)
                        for (std::uint32_t j = clusterB.firstSphere; j < clusterB.firstSphere + clusterB.sphereCount;
                             ++j)
                        {
                            const double radii = body.sphere(i).radius + body.sphere(j).radius;
                            if ((geometry.sphereCentres[i] - geometry.sphereCentres[j]).squaredNorm() <= radii * radii)
                                return true;
                        }
                }
        }
        const std::uint32_t partsA = a.partCount();
        const std::uint32_t partsB = b.partCount();
        for (std::uint32_t k = 0; k < partsA; ++k)
        {
            const std::uint32_t firstB = k < closedFormA ? b.sphereCount : 0;
            if (firstB >= partsB)
                continue;
            const RobotBody::Part partA = body.part(geometry, ea, k);
            for (std::uint32_t l = firstB; l < partsB; ++l)
            {
                const RobotBody::Part partB = body.part(geometry, eb, l);
                if (!fclOnly_ && (partA.pose.translation() - partB.pose.translation()).norm() >
                                     partA.boundRadius + partB.boundRadius)
                    continue;
                if (solidContact(*partA.geometry, partA.pose, partA.mesh, *partB.geometry, partB.pose, partB.mesh))
                    return true;
            }
        }
        return false;
    }

    bool SelfPairs::contact(RobotGeometry &geometry) const
    {
        for (const Pair &pair : pairs_)
        {
            if (!fclOnly_)
            {
                const auto a = static_cast<std::size_t>(pair.a), b = static_cast<std::size_t>(pair.b);
                if ((geometry.boundCentres[a] - geometry.boundCentres[b]).norm() >
                    body_.link(a).boundRadius + body_.link(b).boundRadius)
                    continue;
            }
            if (pairContact(geometry, pair))
                return true;
        }
        return false;
    }

    double SelfPairs::sphereDistance(std::size_t a, const Eigen::Vector3d &boundA, const Eigen::Vector3d *clustersA,
                                     const Eigen::Vector3d *spheresA, std::size_t b, const Eigen::Vector3d &boundB,
                                     const Eigen::Vector3d *clustersB, const Eigen::Vector3d *spheresB,
                                     double best) const
    {
        const RobotBody &body = body_;
        const RobotBody::GeometricLink &entryA = body.link(a);
        const RobotBody::GeometricLink &entryB = body.link(b);
        const double pairReach = best + entryA.boundRadius + entryB.boundRadius;
        if ((boundA - boundB).squaredNorm() >= pairReach * pairReach)
            return best;
        for (std::uint32_t ca = entryA.firstCluster; ca < entryA.firstCluster + entryA.clusterCount; ++ca)
            for (std::uint32_t cb = entryB.firstCluster; cb < entryB.firstCluster + entryB.clusterCount; ++cb)
            {
                const RobotBody::Cluster &clusterA = body.cluster(ca);
                const RobotBody::Cluster &clusterB = body.cluster(cb);
                const double reach = best + clusterA.radius + clusterB.radius;
                if ((clustersA[ca] - clustersB[cb]).squaredNorm() >= reach * reach)
                    continue;
                for (std::uint32_t i = clusterA.firstSphere; i < clusterA.firstSphere + clusterA.sphereCount; ++i)
                    for (std::uint32_t k = clusterB.firstSphere; k < clusterB.firstSphere + clusterB.sphereCount; ++k)
                    {
                        const double radii = body.sphere(i).radius + body.sphere(k).radius;
                        const double limit = best + radii;
                        const double squared = (spheresA[i] - spheresB[k]).squaredNorm();
                        if (squared < limit * limit)
                        {
                            best = std::max(std::sqrt(squared) - radii, 0.0);
                            if (best <= 0.0)
                                return 0.0;
                        }
                    }
            }
        return best;
    }
}  // namespace burstar
