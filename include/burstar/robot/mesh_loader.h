#pragma once

#include <memory>
#include <string>

#include <Eigen/Core>

#include "burstar/robot/mesh.h"

namespace burstar
{
    struct MeshFileOptions
    {
        /// Factors on the x, y and z coordinates after the file's own units (URDF's <mesh scale>); non-zero and
        /// finite. A mirroring scale (an odd number of negative factors) keeps the triangles facing outwards.
        Eigen::Vector3d scale{Eigen::Vector3d::Ones()};
        /// COLLADA's <up_axis>: false takes the file's coordinates as they stand, as RViz and MoveIt do (a ROS
        /// link frame is z up whatever the authoring tool called up); true turns the file's up axis into +y as
        /// assimp does by default, which is the frame OMPL.app's problem files give their poses in.
        bool colladaUpAxisToY{false};
    };

    /// Reads a triangle mesh with assimp: binary and ASCII STL, OBJ, COLLADA (.dae) and the other formats assimp
    /// knows. Every mesh of the file's node tree is taken with its node transforms; COLLADA's <unit meter> is
    /// applied, so the result is in metres. Faces are triangulated; points and lines are ignored.
    /// Throws InputError naming path (and the vertex or face) when the file cannot be read, holds no triangle,
    /// has a non-finite vertex or a face index out of range.
    std::shared_ptr<const Mesh> loadMesh(const std::string &path, const MeshFileOptions &options = {});

    /// The mean of the file's vertices as OMPL.app computes a robot's centre (scene::sceneCenter): assimp's
    /// vertex list after its own clean-up (normals generated, triangulated, identical vertices joined, which
    /// keeps a corner once per distinct normal), every mesh with its node transforms, in the frame of options
    /// (scale, up axis). OMPL.app moves the robot so that this point is its body origin; it is not the mean
    /// of Mesh::vertices(), which holds each corner once. Throws InputError as loadMesh does.
    Eigen::Vector3d omplAppVertexCentre(const std::string &path, const MeshFileOptions &options = {});
}  // namespace burstar
