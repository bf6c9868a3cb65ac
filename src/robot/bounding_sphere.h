#pragma once

// Internal to src/robot: the smallest ball around a point set, for Mesh and for the sphere covering.

#include <vector>

#include <Eigen/Core>

#include "burstar/robot/mesh.h"

namespace burstar::detail
{
    /// Welzl's smallest enclosing ball (randomised incremental, a fixed seed so results repeat). Its radius is
    /// then set to the largest distance of a point from the centre found, so the ball holds every point whatever
    /// rounding did to the support sets; with degenerate supports (coplanar, collinear) the ball may come out a
    /// little larger than the smallest one. An empty set gives radius 0 at the origin.
    BoundingSphere smallestEnclosingBall(std::vector<Eigen::Vector3d> points);

    /// The largest distance of a point from centre: the radius that makes a ball about centre hold them all.
    double coveringRadius(const Eigen::Vector3d &centre, const std::vector<Eigen::Vector3d> &points);
}  // namespace burstar::detail
