#pragma once

// The scene's obstacles laid out for the queries: per kind in flat arrays for the closed-form kernels, and as
// FCL geometry for the pairs the kernels do not cover. A mesh obstacle is a solid when it is closed: its point
// distance (Mesh::distanceToSolid, 0 inside) serves the per-sphere kernels; robot solids meet it through FCL,
// with the containment test of fcl_pairs.h.

#include <cstdint>
#include <limits>
#include <memory>
#include <vector>

#include <Eigen/Geometry>

#include "burstar/scene/scene.h"
#include "distance_kernels.h"
#include "fcl_pairs.h"
#include "obstacle_tree.h"

namespace burstar
{
    /// Obstacles are indexed o in the scene's order. A new obstacle kind gets its flat array and its cases in
    /// ballDistance and closestPoint here (and, with a closed form against a point, in visitKernels); an
    /// obstacle with no closed form at all is met through FCL with its entry's geometry.
    class ObstacleSet
    {
    public:
        // With the inverse rotation for the point-to-shape kernels.
        struct Box
        {
            Eigen::Matrix3d worldToLocal;
            Eigen::Vector3d centre;
            Eigen::Vector3d halfExtents;
            std::int32_t obstacle;
            bool axisAligned;  // worldToLocal is the identity
        };
        struct Sphere
        {
            Eigen::Vector3d centre;
            double radius;
            std::int32_t obstacle;
        };
        struct Cylinder
        {
            Eigen::Matrix3d worldToLocal;
            Eigen::Vector3d centre;
            double radius;
            double halfLength;
            std::int32_t obstacle;
        };
        // A triangle mesh placed in the world; its own bounding-volume tree answers point distances.
        struct MeshSolid
        {
            Eigen::Matrix3d worldToLocal;
            Eigen::Vector3d origin;  // of the mesh frame, in the world
            const Mesh *mesh;
            std::int32_t obstacle;

            Eigen::Vector3d local(const Eigen::Vector3d &p) const { return worldToLocal * (p - origin); }
        };
        struct Entry
        {
            ShapeType type;
            std::int32_t index;  // into the array of its kind
            FclGeometry geometry;
            Eigen::Isometry3d pose;
            std::shared_ptr<const Mesh> mesh;  // for a mesh obstacle only
        };
        /// Some of the obstacles: by kind (indices into the kind's array) for the kernels, and all of them
        /// (obstacle indices, in order) for FCL; with a broadphase over their bounds when there are many.
        struct Selection
        {
            std::vector<std::int32_t> boxes, spheres, cylinders, meshes;
            std::vector<std::int32_t> all;
            std::shared_ptr<const ObstacleTree> tree;  // null: the queries loop over all of them
        };

        explicit ObstacleSet(const Scene &scene);

        std::size_t size() const { return entries_.size(); }
        const Entry &entry(std::int32_t o) const { return entries_[static_cast<std::size_t>(o)]; }
        void select(std::int32_t o, Selection &selection) const;
        /// Builds selection's broadphase over the bounds of its obstacles.
        void buildTree(Selection &selection) const;
        /// An axis-aligned box around obstacle o (unbounded for a kind with no known bounds).
        const Eigen::AlignedBox3d &bounds(std::int32_t o) const { return bounds_[static_cast<std::size_t>(o)]; }

        /// The distance between the ball and obstacle o, or less: a lower bound (closed form; exact for a
        /// sphere, a box, a cylinder or a mesh, 0 or below where they meet).
        double ballDistance(const Eigen::Vector3d &centre, double radius, std::int32_t o) const;
        /// The point of obstacle o nearest to point (point itself inside).
        Eigen::Vector3d closestPoint(const Eigen::Vector3d &point, std::int32_t o) const;
        /// closestPoint's mesh case, out of line so that closestPoint stays small enough to inline.
        BURSTAR_NOINLINE Eigen::Vector3d meshClosestPoint(const Eigen::Vector3d &point, std::int32_t o) const;
        /// The point nearest to point of a convex set that holds obstacle o: the obstacle itself for the convex
        /// kinds, the mesh's bounding box (in the mesh frame) for a mesh. The separating planes of HalfSpaces
        /// need convexity.
        Eigen::Vector3d convexHullClosestPoint(const Eigen::Vector3d &point, std::int32_t o) const;

        /// Calls visit(squaredDistance, o) for each obstacle of the selection, guess (an obstacle index, or -1)
        /// first, until a call returns true; squaredDistance(p) is the closed-form squared distance from point p
        /// to the obstacle (0 inside). True when a call did. Give visit BURSTAR_ALWAYS_INLINE.
        template <class Visit>
        bool visitKernels(const Selection &selection, std::int32_t guess, Visit &&visit) const
        {
            auto visitBox = [&](std::int32_t b) BURSTAR_ALWAYS_INLINE
            {
                const Box &box = boxes_[static_cast<std::size_t>(b)];
                if (box.axisAligned)
                    return visit([&box](const Eigen::Vector3d &p)
                                 { return kernels::pointAlignedBoxSquaredDistance(p, box.centre, box.halfExtents); },
                                 box.obstacle);
                return visit(
                    [&box](const Eigen::Vector3d &p)
                    { return kernels::pointBoxSquaredDistance(p, box.worldToLocal, box.centre, box.halfExtents); },
                    box.obstacle);
            };
            auto visitSphere = [&](std::int32_t s) BURSTAR_ALWAYS_INLINE
            {
                const Sphere &sphere = spheres_[static_cast<std::size_t>(s)];
                return visit([&sphere](const Eigen::Vector3d &p)
                             { return kernels::pointSphereSquaredDistance(p, sphere.centre, sphere.radius); },
                             sphere.obstacle);
            };
            auto visitCylinder = [&](std::int32_t c) BURSTAR_ALWAYS_INLINE
            {
                const Cylinder &cylinder = cylinders_[static_cast<std::size_t>(c)];
                return visit(
                    [&cylinder](const Eigen::Vector3d &p)
                    {
                        return kernels::pointCylinderSquaredDistance(p, cylinder.worldToLocal, cylinder.centre,
                                                                     cylinder.radius, cylinder.halfLength);
                    },
                    cylinder.obstacle);
            };
            if (guess >= 0)
            {
                const Entry &obstacle = entry(guess);
                const bool done = obstacle.type == ShapeType::Box      ? visitBox(obstacle.index) :
                                  obstacle.type == ShapeType::Sphere   ? visitSphere(obstacle.index) :
                                  obstacle.type == ShapeType::Cylinder ? visitCylinder(obstacle.index) :
                                                                         false;  // a mesh: visitMeshes
                if (done)
                    return true;
            }
            for (const std::int32_t b : selection.boxes)
                if (boxes_[static_cast<std::size_t>(b)].obstacle != guess && visitBox(b))
                    return true;
            for (const std::int32_t s : selection.spheres)
                if (spheres_[static_cast<std::size_t>(s)].obstacle != guess && visitSphere(s))
                    return true;
            for (const std::int32_t c : selection.cylinders)
                if (cylinders_[static_cast<std::size_t>(c)].obstacle != guess && visitCylinder(c))
                    return true;
            return !selection.meshes.empty() && visitMeshes(selection, guess, visit);
        }

        /// visitKernels' part for mesh obstacles, out of line: the loops of scenes without meshes stay as they
        /// were (each inlined copy of a visitor grows its caller, and GCC then inlines less of the rest).
        template <class Visit>
        __attribute__((noinline)) bool visitMeshes(const Selection &selection, std::int32_t guess, Visit &visit) const
        {
            auto visitMesh = [&](std::int32_t m) BURSTAR_ALWAYS_INLINE
            {
                const MeshSolid &solid = meshes_[static_cast<std::size_t>(m)];
                return visit(
                    [&solid](const Eigen::Vector3d &p)
                    {
                        const double distance = solid.mesh->distanceToSolid(solid.local(p));
                        return distance * distance;
                    },
                    solid.obstacle);
            };
            const bool guessIsMesh = guess >= 0 && entry(guess).type == ShapeType::Mesh;
            if (guessIsMesh && visitMesh(entry(guess).index))
                return true;
            for (const std::int32_t m : selection.meshes)
                if (meshes_[static_cast<std::size_t>(m)].obstacle != guess && visitMesh(m))
                    return true;
            return false;
        }

        /// visitKernels for a query that is settled by obstacles nearer to point than reach(): with the
        /// selection's broadphase, only obstacles whose bounds come that near are visited (guess first, then
        /// the nearest bounds first), reach() asked again before each. Without one, visitKernels. visit must
        /// reject an obstacle whose squared distance from point is reach()^2 or more, so that both agree.
        template <class Reach, class Visit>
        bool visitKernelsNear(const Selection &selection, std::int32_t guess, const Eigen::Vector3d &point,
                              Reach &&reach, Visit &&visit) const
        {
            if (!selection.tree)
                return visitKernels(selection, guess, visit);
            if (guess >= 0 && visitKernel(guess, visit))
                return true;
            if (selection.tree->visit(point, guess, reach,
                                      [&](std::int32_t o) BURSTAR_ALWAYS_INLINE { return visitKernel(o, visit); }))
                return true;
            // Mesh obstacles have no closed form in visitKernel: their own trees answer, for every query.
            return !selection.meshes.empty() && visitMeshes(selection, guess, visit);
        }

        /// Calls visit(o) for each obstacle of the selection that may be nearer to point than reach() (all of
        /// them without a broadphase) until a call returns true. True when a call did.
        template <class Reach, class Visit>
        bool visitNear(const Selection &selection, const Eigen::Vector3d &point, Reach &&reach, Visit &&visit) const
        {
            if (selection.tree)
                return selection.tree->visit(point, -1, reach, visit);
            for (const std::int32_t o : selection.all)
                if (visit(o))
                    return true;
            return false;
        }

    private:
        // visitKernels' visit for obstacle o alone; false for a kind without a closed form.
        template <class Visit>
        bool visitKernel(std::int32_t o, Visit &&visit) const
        {
            const Entry &obstacle = entry(o);
            switch (obstacle.type)
            {
                case ShapeType::Box:
                {
                    const Box &box = boxes_[static_cast<std::size_t>(obstacle.index)];
                    if (box.axisAligned)
                        return visit(
                            [&box](const Eigen::Vector3d &p)
                            { return kernels::pointAlignedBoxSquaredDistance(p, box.centre, box.halfExtents); },
                            o);
                    return visit(
                        [&box](const Eigen::Vector3d &p)
                        { return kernels::pointBoxSquaredDistance(p, box.worldToLocal, box.centre, box.halfExtents); },
                        o);
                }
                case ShapeType::Sphere:
                {
                    const Sphere &sphere = spheres_[static_cast<std::size_t>(obstacle.index)];
                    return visit([&sphere](const Eigen::Vector3d &p)
                                 { return kernels::pointSphereSquaredDistance(p, sphere.centre, sphere.radius); },
                                 o);
                }
                case ShapeType::Cylinder:
                {
                    const Cylinder &cylinder = cylinders_[static_cast<std::size_t>(obstacle.index)];
                    return visit(
                        [&cylinder](const Eigen::Vector3d &p)
                        {
                            return kernels::pointCylinderSquaredDistance(p, cylinder.worldToLocal, cylinder.centre,
                                                                         cylinder.radius, cylinder.halfLength);
                        },
                        o);
                }
                default:
                    return false;
            }
        }

        std::vector<Box> boxes_;
        std::vector<Sphere> spheres_;
        std::vector<Cylinder> cylinders_;
        std::vector<MeshSolid> meshes_;
        std::vector<Entry> entries_;
        std::vector<Eigen::AlignedBox3d> bounds_;  // per obstacle
    };

    inline double ObstacleSet::ballDistance(const Eigen::Vector3d &centre, double radius, std::int32_t o) const
    {
        const Entry &obstacle = entry(o);
        switch (obstacle.type)
        {
            case ShapeType::Box:
            {
                const Box &box = boxes_[static_cast<std::size_t>(obstacle.index)];
                return kernels::pointBoxDistance(centre, box.worldToLocal, box.centre, box.halfExtents) - radius;
            }
            case ShapeType::Sphere:
            {
                const Sphere &sphere = spheres_[static_cast<std::size_t>(obstacle.index)];
                return (centre - sphere.centre).norm() - sphere.radius - radius;
            }
            case ShapeType::Cylinder:
            {
                const Cylinder &cylinder = cylinders_[static_cast<std::size_t>(obstacle.index)];
                return kernels::pointCylinderDistance(centre, cylinder.worldToLocal, cylinder.centre,
                                                      cylinder.radius, cylinder.halfLength) -
                       radius;
            }
            case ShapeType::Mesh:
            {
                const MeshSolid &solid = meshes_[static_cast<std::size_t>(obstacle.index)];
                return solid.mesh->distanceToSolid(solid.local(centre)) - radius;
            }
        }
        return -std::numeric_limits<double>::infinity();
    }

    inline Eigen::Vector3d ObstacleSet::closestPoint(const Eigen::Vector3d &point, std::int32_t o) const
    {
        const Entry &obstacle = entry(o);
        switch (obstacle.type)
        {
            case ShapeType::Box:
            {
                const Box &box = boxes_[static_cast<std::size_t>(obstacle.index)];
                return kernels::closestPointOnBox(point, box.worldToLocal, box.centre, box.halfExtents);
            }
            case ShapeType::Sphere:
            {
                const Sphere &sphere = spheres_[static_cast<std::size_t>(obstacle.index)];
                return kernels::closestPointOnSphere(point, sphere.centre, sphere.radius);
            }
            case ShapeType::Cylinder:
            {
                const Cylinder &cylinder = cylinders_[static_cast<std::size_t>(obstacle.index)];
                return kernels::closestPointOnCylinder(point, cylinder.worldToLocal, cylinder.centre,
                                                       cylinder.radius, cylinder.halfLength);
            }
            case ShapeType::Mesh:
                return meshClosestPoint(point, o);
        }
        return point;
    }

    inline Eigen::Vector3d ObstacleSet::convexHullClosestPoint(const Eigen::Vector3d &point, std::int32_t o) const
    {
        const Entry &obstacle = entry(o);
        if (obstacle.type != ShapeType::Mesh)
            return closestPoint(point, o);
        const MeshSolid &solid = meshes_[static_cast<std::size_t>(obstacle.index)];
        const Eigen::AlignedBox3d &bounds = solid.mesh->bounds();
        return kernels::closestPointOnBox(point, solid.worldToLocal, obstacle.pose * bounds.center(),
                                          0.5 * bounds.sizes());
    }
}  // namespace burstar
