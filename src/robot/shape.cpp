#include "burstar/robot/shape.h"

namespace burstar
{
    const char *shapeTypeName(ShapeType type)
    {
        switch (type)
        {
            case ShapeType::Sphere:
                return "sphere";
            case ShapeType::Box:
                return "box";
            case ShapeType::Cylinder:
                return "cylinder";
            case ShapeType::Mesh:
                return "mesh";
        }
        return "unknown";
    }
}  // namespace burstar
