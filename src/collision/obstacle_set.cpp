#include "obstacle_set.h"

#include <limits>

#include "burstar/collision/fcl_geometry.h"

namespace burstar
{
    namespace
    {
        // Tight for the kinds with a closed form; unbounded for the rest, which a broadphase then never culls.
        Eigen::AlignedBox3d boundsOf(const Shape &shape)
        {
            const Eigen::Matrix3d turn = shape.pose.rotation();
            const Eigen::Vector3d centre = shape.pose.translation();
            Eigen::Vector3d extent;
            switch (shape.type)
            {
                case ShapeType::Box:
                    extent = turn.cwiseAbs() * (0.5 * shape.size);
                    break;
                case ShapeType::Sphere:
                    extent = Eigen::Vector3d::Constant(shape.size.x());
                    break;
                case ShapeType::Cylinder:
                {
                    // The disc of each end face spans radius * sqrt(1 - a_i^2) along axis i.
                    const Eigen::Vector3d axis = turn.col(2);
                    const Eigen::Vector3d across =
                        (Eigen::Vector3d::Ones() - axis.cwiseAbs2()).cwiseMax(0.0).cwiseSqrt();
                    extent = 0.5 * shape.size.y() * axis.cwiseAbs() + shape.size.x() * across;
                    break;
                }
                default:
                    extent = Eigen::Vector3d::Constant(std::numeric_limits<double>::infinity());
                    return {-extent, extent};
            }
            return {centre - extent, centre + extent};
        }
    }  // namespace

    ObstacleSet::ObstacleSet(const Scene &scene)
    {
        for (std::size_t i = 0; i < scene.obstacles.size(); ++i)
        {
            const Shape &shape = scene.obstacles[i].shape;
            Entry entry{shape.type, 0, fclGeometry(shape), shape.pose, shape.mesh};
            const Eigen::Matrix3d worldToLocal = shape.pose.rotation().transpose();
            const Eigen::Vector3d centre = shape.pose.translation();
            const auto index = static_cast<std::int32_t>(i);
            switch (shape.type)
            {
                case ShapeType::Box:
                    entry.index = static_cast<std::int32_t>(boxes_.size());
                    boxes_.push_back(
                        {worldToLocal, centre, 0.5 * shape.size, index, worldToLocal == Eigen::Matrix3d::Identity()});
                    break;
                case ShapeType::Sphere:
                    entry.index = static_cast<std::int32_t>(spheres_.size());
                    spheres_.push_back({centre, shape.size.x(), index});
                    break;
                case ShapeType::Cylinder:
                    entry.index = static_cast<std::int32_t>(cylinders_.size());
                    cylinders_.push_back({worldToLocal, centre, shape.size.x(), 0.5 * shape.size.y(), index});
                    break;
                case ShapeType::Mesh:
                    entry.index = static_cast<std::int32_t>(meshes_.size());
                    meshes_.push_back({worldToLocal, centre, shape.mesh.get(), index});
                    break;
            }
            entries_.push_back(std::move(entry));
            bounds_.push_back(boundsOf(shape));
        }
    }

    void ObstacleSet::buildTree(Selection &selection) const
    {
        std::vector<Eigen::AlignedBox3d> boxes;
        boxes.reserve(selection.all.size());
        for (const std::int32_t o : selection.all)
            boxes.push_back(bounds(o));
        selection.tree = selection.all.empty() ? nullptr : std::make_shared<const ObstacleTree>(selection.all, boxes);
    }

    void ObstacleSet::select(std::int32_t o, Selection &selection) const
    {
        const Entry &obstacle = entry(o);
        selection.all.push_back(o);
        switch (obstacle.type)
        {
            case ShapeType::Box:
                selection.boxes.push_back(obstacle.index);
                break;
            case ShapeType::Sphere:
                selection.spheres.push_back(obstacle.index);
                break;
            case ShapeType::Cylinder:
                selection.cylinders.push_back(obstacle.index);
                break;
            case ShapeType::Mesh:
                selection.meshes.push_back(obstacle.index);
                break;
        }
    }
    Eigen::Vector3d ObstacleSet::meshClosestPoint(const Eigen::Vector3d &point, std::int32_t o) const
    {
        const Entry &obstacle = entry(o);
        const MeshSolid &solid = meshes_[static_cast<std::size_t>(obstacle.index)];
        const Eigen::Vector3d local = solid.local(point);
        if (solid.mesh->contains(local))
            return point;
        return obstacle.pose * solid.mesh->closestSurfacePoint(local);
    }
}  // namespace burstar
