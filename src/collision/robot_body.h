#pragma once

// The robot's collision geometry laid out for the queries, and its placement at a configuration.

#include <cstdint>
#include <memory>
#include <vector>

#include <Eigen/Geometry>

#include "burstar/collision/collision_scratch.h"
#include "burstar/robot/robot_model.h"
#include "fcl_pairs.h"

namespace burstar
{
    inline Eigen::Vector3d transformPoint(const Eigen::Isometry3d &pose, const Eigen::Vector3d &point)
    {
        const double *p = pose.data();
        const double x = point.x(), y = point.y(), z = point.z();
        return {p[0] * x + p[4] * y + p[8] * z + p[12], p[1] * x + p[5] * y + p[9] * z + p[13],
                p[2] * x + p[6] * y + p[10] * z + p[14]};
    }

    /// The links of a RobotModel that carry collision geometry ("geometric links", indexed e in link order),
    /// each with its spheres, grouped in clusters of neighbours under a bounding sphere, for the closed-form
    /// kernels, and its boxes, cylinders and meshes ("solids") for FCL; a sphere around all of a link's geometry;
    /// and the spheres the enclosing radii look at.
    /// Immutable; the placement functions write only the RobotGeometry they are given.
    class RobotBody
    {
    public:
        struct Sphere  // in its link's frame
        {
            Eigen::Vector3d centre;
            double radius;
        };
        // Neighbouring spheres of one link under a bounding sphere, so that links with many spheres (a hand) are
        // pruned part by part rather than all or nothing.
        struct Cluster
        {
            Eigen::Vector3d centre;  // in the link frame
            double radius;
            std::uint32_t firstSphere, sphereCount;
        };
        struct Solid
        {
            FclGeometry geometry;
            Eigen::Isometry3d pose;  // in the link frame
            double boundRadius;      // about pose.translation(); for a mesh, its farthest vertex
            const Mesh *mesh;        // a mesh's own (the robot model owns it), nullptr for a box or cylinder
        };
        struct GeometricLink
        {
            std::int32_t link;  // robot link index
            std::uint32_t firstSphere, sphereCount;
            std::uint32_t firstCluster, clusterCount;
            std::uint32_t firstSolid, solidCount;
            Eigen::Vector3d boundCentre;  // in the link frame: a sphere containing all of the link's geometry
            double boundRadius;
            double commonRadius;          // the radius all of its spheres share, or -1
            std::uint32_t firstFarthest, farthestCount;  // into farthestCandidates_

            std::uint32_t partCount() const { return sphereCount + solidCount; }
        };
        // A part as FCL sees it: part k < sphereCount is sphere k of the link, the others its solids.
        struct Part
        {
            const fcl::CollisionGeometryd *geometry;
            Eigen::Isometry3d pose;
            double boundRadius;  // about pose.translation()
            const Mesh *mesh;    // nullptr unless a mesh (containment: fcl_pairs.h)
        };

        explicit RobotBody(std::shared_ptr<const RobotModel> robot);

        const RobotModel &robot() const { return *robot_; }
        std::size_t linkCount() const { return links_.size(); }
        std::size_t sphereCount() const { return spheres_.size(); }
        std::size_t clusterCount() const { return clusters_.size(); }
        const GeometricLink &link(std::size_t e) const { return links_[e]; }
        const Sphere &sphere(std::size_t i) const { return spheres_[i]; }
        const Cluster &cluster(std::size_t c) const { return clusters_[c]; }
        const Solid &solid(std::size_t i) const { return solids_[i]; }
        /// Robot link -> geometric link, -1 without geometry.
        std::int32_t geometricLink(std::size_t robotLink) const { return geometricLink_[robotLink]; }
        /// The first geometric link whose robot link is robotLink or later (linkCount() past the last).
        std::size_t firstFrom(std::size_t robotLink) const { return firstFrom_[robotLink]; }
        /// True when no link carries a box, a cylinder or a mesh.
        bool spheresOnly() const { return solids_.empty(); }

        /// Sizes geometry for this body. Grow only: several worlds may share one thread's scratch.
        void resize(RobotGeometry &geometry) const;

        /// Forward kinematics of q into geometry (KinematicChain::update). Returns the first geometric link whose
        /// pose changed, linkCount() when none did. Places no centres.
        std::size_t updatePoses(const double *q, RobotGeometry &geometry) const
        {
            return firstFrom_[robot_->kinematics().update(q, geometry.chain)];
        }
        void placeBound(RobotGeometry &geometry, std::size_t e) const
        {
            geometry.boundCentres[e] = transformPoint(pose(geometry, e), links_[e].boundCentre);
        }
        /// The link's cluster and sphere centres, marked ready. Out of line: the contact checks that place centres
        /// only when a link comes near something keep their loops tight.
        void placeCentres(RobotGeometry &geometry, std::size_t e) const;
        const Eigen::Isometry3d &pose(const RobotGeometry &geometry, std::size_t e) const
        {
            return geometry.chain.poses[static_cast<std::size_t>(links_[e].link)];
        }
        /// Part k of link e where geometry placed it (its sphere centres must be placed).
        Part part(const RobotGeometry &geometry, std::size_t e, std::uint32_t k) const
        {
            const GeometricLink &link = links_[e];
            if (k < link.sphereCount)
            {
                const std::uint32_t i = link.firstSphere + k;
                Eigen::Isometry3d at = Eigen::Isometry3d::Identity();
                at.translation() = geometry.sphereCentres[i];
                return {sphereGeometry_[i].get(), at, spheres_[i].radius, nullptr};
            }
            const Solid &solid = solids_[link.firstSolid + (k - link.sphereCount)];
            return {solid.geometry.get(), pose(geometry, e) * solid.pose, solid.boundRadius, solid.mesh};
        }

        /// RobotModel::enclosingRadii at geometry's configuration, from the sphere centres placed there
        /// (enclosing_radii.cpp).
        void enclosingRadii(const RobotGeometry &geometry, double *jointRadii, double *linkRadii) const;

    private:
        std::shared_ptr<const RobotModel> robot_;
        std::vector<Sphere> spheres_;
        std::vector<FclGeometry> sphereGeometry_;  // the same spheres for FCL (mixed self pairs, fclOnly)
        std::vector<Cluster> clusters_;
        std::vector<Solid> solids_;
        std::vector<GeometricLink> links_;
        std::vector<std::int32_t> geometricLink_;       // per robot link
        std::vector<std::uint32_t> firstFrom_;          // per robot link, and one past the last
        std::vector<std::uint32_t> farthestCandidates_;  // per geometric link: the spheres the enclosing radii look at
    };
}  // namespace burstar
