// URDF + SRDF loader (parseRobot). An input is a URDF, optionally followed by kSrdfSeparator and an SRDF; relative
// mesh names and package://fuzz_meshes/ resolve to the small meshes of fuzz::meshDirectory(). A robot that loads is
// also put through forward kinematics and the enclosing radii, which take every number the file gave (every mesh
// vertex among them), and each mesh through its inside test. InputError is the expected answer to a bad file;
// anything else escaping, or any sanitizer report, is a bug.
#include <vector>

#include <Eigen/Geometry>

#include "burstar/error.h"
#include "burstar/robot/robot_model.h"
#include "fuzz_common.h"

extern "C" int LLVMFuzzerInitialize(int *, char ***)
{
    burstar::fuzz::quietLibraries();
    burstar::fuzz::meshDirectory();
    return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t *data, std::size_t size)
{
    const std::string input = burstar::fuzz::text(data, size);
    const std::string separatorText = burstar::fuzz::kSrdfSeparator;
    const std::size_t separator = input.find(separatorText);
    const std::string urdf = input.substr(0, separator);
    const std::string srdf = separator == std::string::npos ? "" : input.substr(separator + separatorText.size());
    std::shared_ptr<const burstar::RobotModel> robot;
    try
    {
        burstar::RobotLoadOptions options;
        options.baseDirectory = burstar::fuzz::meshDirectory();
        options.packagePath = {burstar::fuzz::meshDirectory()};
        options.useRosPackagePath = false;
        robot = burstar::parseRobot(urdf, srdf, "fuzz.urdf", "fuzz.srdf", options);
    }
    catch (const burstar::InputError &)
    {
        return 0;
    }
    std::vector<double> middle;
    for (const burstar::Joint &joint : robot->joints())
        middle.push_back(joint.wraps() ? 0.0 : 0.5 * (joint.lower + joint.upper));
    const std::vector<Eigen::Isometry3d> poses = robot->forwardKinematics(middle);
    std::vector<double> jointRadii(robot->dof());
    std::vector<double> linkRadii(robot->dof() * robot->linkCount());
    robot->enclosingRadii(poses.data(), jointRadii.data(), linkRadii.data());
    for (const burstar::Link &link : robot->links())
        for (const burstar::Shape &shape : link.shapes)
            if (shape.mesh)
                shape.mesh->distanceToSolid(shape.mesh->boundingSphere().centre);
    return 0;
}
