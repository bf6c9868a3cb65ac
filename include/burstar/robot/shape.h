#pragma once

#include <cmath>
#include <memory>

#include <Eigen/Geometry>

#include "burstar/robot/mesh.h"

namespace burstar
{
    /// A collision shape as URDF and MoveIt describe them: three primitive solids and triangle meshes.
    enum class ShapeType
    {
        Sphere,
        Box,
        Cylinder,
        Mesh
    };

    /// A shape placed in some frame. For a sphere, size = (radius, 0, 0); for a box, the full side lengths
    /// (x, y, z); for a cylinder, (radius, length, 0) with its axis along local z, centred at the origin. A mesh
    /// has its vertices in metres in the shape's frame (any file scale already applied) and size zero; meshes
    /// are shared, so copying a Shape is cheap.
    struct Shape
    {
        ShapeType type{ShapeType::Sphere};
        Eigen::Vector3d size{Eigen::Vector3d::Zero()};
        Eigen::Isometry3d pose{Eigen::Isometry3d::Identity()};
        std::shared_ptr<const Mesh> mesh;  ///< set for ShapeType::Mesh only

        static Shape sphere(double radius, const Eigen::Isometry3d &pose = Eigen::Isometry3d::Identity())
        {
            return {ShapeType::Sphere, {radius, 0.0, 0.0}, pose, nullptr};
        }
        static Shape box(const Eigen::Vector3d &sides, const Eigen::Isometry3d &pose = Eigen::Isometry3d::Identity())
        {
            return {ShapeType::Box, sides, pose, nullptr};
        }
        static Shape cylinder(double radius, double length,
                              const Eigen::Isometry3d &pose = Eigen::Isometry3d::Identity())
        {
            return {ShapeType::Cylinder, {radius, length, 0.0}, pose, nullptr};
        }
        static Shape triangleMesh(std::shared_ptr<const Mesh> mesh,
                                  const Eigen::Isometry3d &pose = Eigen::Isometry3d::Identity())
        {
            return {ShapeType::Mesh, Eigen::Vector3d::Zero(), pose, std::move(mesh)};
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
                case ShapeType::Mesh:
                    return mesh ? mesh->originRadius() : 0.0;
            }
            return 0.0;
        }
    };

    const char *shapeTypeName(ShapeType type);
}  // namespace burstar
