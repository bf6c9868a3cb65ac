#pragma once

#include <cmath>

#include <Eigen/Geometry>

namespace burstar
{
    /// A primitive solid as URDF and MoveIt describe them.
    enum class ShapeType
    {
        Sphere,
        Box,
        Cylinder
    };

    /// A primitive solid placed in some frame. For a sphere, size = (radius, 0, 0); for a box, the full side
    /// lengths (x, y, z); for a cylinder, (radius, length, 0) with its axis along local z, centred at the origin.
    struct Shape
    {
        ShapeType type{ShapeType::Sphere};
        Eigen::Vector3d size{Eigen::Vector3d::Zero()};
        Eigen::Isometry3d pose{Eigen::Isometry3d::Identity()};

        static Shape sphere(double radius, const Eigen::Isometry3d &pose = Eigen::Isometry3d::Identity())
        {
            return {ShapeType::Sphere, {radius, 0.0, 0.0}, pose};
        }
        static Shape box(const Eigen::Vector3d &sides, const Eigen::Isometry3d &pose = Eigen::Isometry3d::Identity())
        {
            return {ShapeType::Box, sides, pose};
        }
        static Shape cylinder(double radius, double length,
                              const Eigen::Isometry3d &pose = Eigen::Isometry3d::Identity())
        {
            return {ShapeType::Cylinder, {radius, length, 0.0}, pose};
        }

        /// Radius of the smallest sphere about pose.translation() that contains the shape.
        double boundingRadius() const
        {
            switch (type)
            {
                case ShapeType::Sphere:
                    return size.x();
                case ShapeType::Box:
                    return 0.5 * size.norm();
                case ShapeType::Cylinder:
                    return std::hypot(size.x(), 0.5 * size.y());
            }
            return 0.0;
        }
    };

    const char *shapeTypeName(ShapeType type);
}  // namespace burstar
