#include "burstar/collision/fcl_geometry.h"

#include <fcl/geometry/shape/box.h>
#include <fcl/geometry/shape/cylinder.h>
#include <fcl/geometry/shape/sphere.h>

namespace burstar
{
    std::shared_ptr<fcl::CollisionGeometryd> fclGeometry(const Shape &shape)
    {
        std::shared_ptr<fcl::CollisionGeometryd> geometry;
        switch (shape.type)
        {
            case ShapeType::Sphere:
                geometry = std::make_shared<fcl::Sphered>(shape.size.x());
                break;
            case ShapeType::Box:
                geometry = std::make_shared<fcl::Boxd>(shape.size.x(), shape.size.y(), shape.size.z());
                break;
            case ShapeType::Cylinder:
                geometry = std::make_shared<fcl::Cylinderd>(shape.size.x(), shape.size.y());
                break;
        }
        geometry->computeLocalAABB();
        return geometry;
    }
}  // namespace burstar
