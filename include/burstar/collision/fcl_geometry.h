#pragma once

#include <memory>

#include <fcl/geometry/collision_geometry.h>

#include "burstar/robot/shape.h"

namespace burstar
{
    /// The FCL geometry of a shape, with its local AABB computed: a primitive (cylinders stay cylinders, not
    /// capsules) or, for a mesh, a BVHModel<OBBRSS> of its triangles. FCL sees a mesh as a surface only: whether
    /// one shape lies inside a closed mesh is the caller's test (Mesh::contains). Poses stay with the caller.
    std::shared_ptr<fcl::CollisionGeometryd> fclGeometry(const Shape &shape);
}  // namespace burstar
