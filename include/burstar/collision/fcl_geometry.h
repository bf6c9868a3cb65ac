#pragma once

#include <memory>

#include <fcl/geometry/collision_geometry.h>

#include "burstar/robot/shape.h"

namespace burstar
{
    /// The FCL primitive of a shape (sphere, box or cylinder; cylinders stay cylinders, not capsules), with its
    /// local AABB computed. Poses stay with the caller.
    std::shared_ptr<fcl::CollisionGeometryd> fclGeometry(const Shape &shape);
}  // namespace burstar
