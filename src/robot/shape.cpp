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
        }
        return "unknown";
    }
}  // namespace burstar
