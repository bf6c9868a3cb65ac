#pragma once

// Internal to src/robot: the clean-ups Mesh applies to the triangles it is given.

#include <vector>

#include <Eigen/Core>

#include "burstar/robot/mesh.h"

namespace burstar::detail
{
    /// Keeps one triangle of each set of triangles with the same three vertices: double-sided files (OMPL.app's
    /// COLLADA worlds, SketchUp exports) list every face twice, once per side.
    void removeDuplicateTriangles(std::vector<Mesh::Triangle> &triangles);

    /// Turns triangles so that each edge two triangles share is traversed once each way (breadth first over
    /// those edges), then turns each connected part whose enclosed volume comes out negative inside out, so that
    /// a watertight part faces outwards. Parts that cannot be oriented (a Moebius strip) keep what they had.
    void orientConsistently(const std::vector<Eigen::Vector3d> &vertices, std::vector<Mesh::Triangle> &triangles);
}  // namespace burstar::detail
