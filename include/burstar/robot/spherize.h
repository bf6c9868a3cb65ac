#pragma once

#include <string>
#include <vector>

#include "burstar/robot/sphere_cover.h"
#include "burstar/robot/urdf_loader.h"

namespace burstar
{
    struct SpherizeOptions
    {
        SphereCoverOptions cover;  ///< per mesh collision element
        RobotLoadOptions loading;  ///< where the URDF's meshes are found
    };

    /// What became of one mesh collision element.
    struct SpherizedMesh
    {
        std::string link;
        std::size_t collision{0};  ///< its index among the link's <collision> elements
        std::string filename;      ///< as the URDF names it
        std::size_t triangles{0};
        SphereCover cover;  ///< spheres in the mesh's frame; the URDF has them in the link frame
    };

    struct SpherizedRobot
    {
        std::string urdf;  ///< the new URDF text
        std::vector<SpherizedMesh> meshes;
    };

    /// The URDF with every mesh <collision> element replaced by sphere collision elements whose union covers
    /// the mesh (coverMesh), everything else left as it was. The file must load with loadRobot (the same
    /// checks, the same mesh search); the spheres' text is rounded outwards, so the written radii still hold
    /// every point coverMesh covered. Throws InputError naming the file (and link) for what it cannot use.
    SpherizedRobot spherizeRobot(const std::string &urdfPath, const SpherizeOptions &options = {});
}  // namespace burstar
