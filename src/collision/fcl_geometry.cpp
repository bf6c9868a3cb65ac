#include "burstar/collision/fcl_geometry.h"

#include <fcl/geometry/bvh/BVH_model.h>
#include <fcl/geometry/shape/box.h>
#include <fcl/geometry/shape/cylinder.h>
#include <fcl/geometry/shape/sphere.h>
#include <fcl/math/bv/OBBRSS.h>

#include <stdexcept>
#include <vector>

namespace burstar
{
    namespace
    {
        // OBBRSS: FCL's mesh-shape and mesh-mesh distances have dedicated traversals for it (with other bounding
        // volumes the generic path copies the model on every query).
        std::shared_ptr<fcl::CollisionGeometryd> bvhModel(const Mesh &mesh)
        {
            auto model = std::make_shared<fcl::BVHModel<fcl::OBBRSSd>>();
            std::vector<fcl::Triangle> triangles;
            triangles.reserve(mesh.triangles().size());
            for (const Mesh::Triangle &t : mesh.triangles())
                triangles.emplace_back(t[0], t[1], t[2]);
            model->beginModel(static_cast<int>(triangles.size()), static_cast<int>(mesh.vertices().size()));
            model->addSubModel(mesh.vertices(), triangles);
            model->endModel();
            return model;
        }
    }  // namespace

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
            case ShapeType::Mesh:
                if (!shape.mesh)
                    throw std::invalid_argument("burstar::fclGeometry: a mesh shape without its mesh");
                geometry = bvhModel(*shape.mesh);
                break;
        }
        geometry->computeLocalAABB();
        return geometry;
    }
}  // namespace burstar
