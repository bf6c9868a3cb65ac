#pragma once

#include <memory>
#include <string>
#include <vector>

#include "burstar/robot/robot_model.h"

namespace burstar
{
    /// Where the mesh files a URDF names are found.
    struct RobotLoadOptions
    {
        /// Directories searched, in order, for the NAME of package://NAME/PATH: DIR/NAME, DIR itself when it is
        /// called NAME or its package.xml names it, then the folders below DIR (a few levels, breadth first) for
        /// a package.xml whose <name> is NAME, as rospack finds packages.
        std::vector<std::string> packagePath;
        /// Search the entries of the ROS_PACKAGE_PATH environment variable too, after packagePath.
        bool useRosPackagePath{true};
        /// parseRobot only: the directory that relative mesh filenames start from (empty: the current one).
        /// loadRobot starts them from the URDF's own directory.
        std::string baseDirectory;
    };

    /// Loads a robot from a URDF file and, when srdfPath is not empty, an SRDF file: the SRDF's first planning
    /// group (a <chain> or a list of <joint>s) picks the chain, and its <disable_collisions> pairs are not
    /// self-checked. Without SRDF the chain is the longest path of movable joints from the root.
    /// Collision meshes (<mesh filename scale>) are read with loadMesh: a filename relative to the URDF,
    /// absolute, file:// or package://. Throws InputError naming the file and the element for anything it cannot
    /// use, and naming the link and the mesh for a mesh missing, unreadable, empty, with a non-finite vertex or an
    /// index out of range.
    std::shared_ptr<const RobotModel> loadRobot(const std::string &urdfPath, const std::string &srdfPath = "",
                                                const RobotLoadOptions &options = {});

    /// The same from URDF and SRDF text; the names are used in error messages.
    std::shared_ptr<const RobotModel> parseRobot(const std::string &urdfXml, const std::string &srdfXml,
                                                 const std::string &urdfName = "<urdf>",
                                                 const std::string &srdfName = "<srdf>",
                                                 const RobotLoadOptions &options = {});

    /// "a:b" -> {"a", "b"}: a colon-separated list of directories such as ROS_PACKAGE_PATH, empty entries dropped.
    std::vector<std::string> splitPackagePath(const std::string &text);
}  // namespace burstar
