#pragma once

#include <cstddef>
#include <vector>

#include "burstar/robot/mesh.h"

namespace burstar
{
    struct SphereCoverOptions
    {
        /// At most this many spheres. With tolerance > 0 it is the largest count tried instead.
        std::size_t maxSpheres{16};
        /// When > 0: spheres whose certified slack is at most this many metres (at most maxSpheres of them).
        double tolerance{0.0};
    };

    /// Spheres whose union contains a mesh, and how far they reach beyond it.
    struct SphereCover
    {
        std::vector<BoundingSphere> spheres;  ///< in the mesh's frame
        /// Whether the spheres cover the solid (closed meshes) or the surface (open ones, which bound no solid).
        bool solid{false};
        /// The slack: the largest distance from a point of the union to the mesh (to its solid for a closed mesh,
        /// to its surface for an open one). It lies in [slackAtLeast, slackAtMost]: slackAtLeast is reached at a
        /// point of a sphere, slackAtMost holds for every point of every sphere.
        double slackAtLeast{0.0};
        double slackAtMost{0.0};
        double cellSize{0.0};  ///< edge of the grid cubes the covering is assembled from
    };

    /// Covers the mesh with spheres.
    ///
    /// Coverage is by construction: a grid of cubes cuts the mesh into convex pieces (each triangle clipped to
    /// each cube; for a closed mesh also the cubes inside the solid and, in each cube the surface crosses, the
    /// corners inside the solid), every piece goes whole into one sphere, and a sphere holds the convex hull of
    /// the points it holds. So every vertex, every point of every triangle and, for a closed mesh, every point of
    /// the solid lies in the union.
    ///
    /// The slack bound: the ball of radius depth(c) about a point c inside the solid (its distance to the
    /// surface) lies in the solid, so a sphere of radius r about c reaches at most r - depth(c) beyond it (for c
    /// outside, or an open mesh, at most r + its distance to the surface). Spheres are chosen by greedy set cover
    /// among candidate centres (the pieces' centroids), each covering the pieces within depth + epsilon: with
    /// options.tolerance, epsilon is the tolerance; otherwise the smallest epsilon (by bisection) whose cover
    /// takes at most options.maxSpheres spheres. Throws std::invalid_argument for maxSpheres 0 or a negative or
    /// non-finite tolerance, std::runtime_error when the tolerance takes more than maxSpheres spheres.
    SphereCover coverMesh(const Mesh &mesh, const SphereCoverOptions &options = {});
}  // namespace burstar
