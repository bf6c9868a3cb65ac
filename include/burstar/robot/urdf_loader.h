#pragma once

#include <memory>
#include <string>

#include "burstar/robot/robot_model.h"

namespace burstar
{
    /// Loads a robot from a URDF file and, when srdfPath is not empty, an SRDF file: the SRDF's first planning
    /// group (a <chain> or a list of <joint>s) picks the chain, and its <disable_collisions> pairs are not
    /// self-checked. Without SRDF the chain is the longest path of movable joints from the root.
    /// Throws InputError naming the file and the element for anything it cannot use (meshes among them).
    std::shared_ptr<const RobotModel> loadRobot(const std::string &urdfPath, const std::string &srdfPath = "");

    /// The same from URDF and SRDF text; the names are used in error messages.
    std::shared_ptr<const RobotModel> parseRobot(const std::string &urdfXml, const std::string &srdfXml,
                                                 const std::string &urdfName = "<urdf>",
                                                 const std::string &srdfName = "<srdf>");
}  // namespace burstar
