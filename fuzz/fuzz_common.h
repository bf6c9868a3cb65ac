#pragma once

// Shared by the fuzz targets: the input as text, quiet libraries, and the robot the scene and request targets
// plan for.

#include <cstddef>
#include <cstdint>
#include <memory>
#include <string>

#include <ompl/util/Console.h>

#include "burstar/robot/urdf_loader.h"

namespace burstar::fuzz
{
    /// Separates the URDF from the SRDF in an input of fuzz_robot (scripts/fuzz.sh writes its seeds so).
    constexpr const char *kSrdfSeparator = "\n<!-- burstar-fuzz: srdf -->\n";

    inline std::string text(const std::uint8_t *data, std::size_t size)
    {
        return std::string(reinterpret_cast<const char *>(data), size);
    }

    /// Informational messages would flood the fuzzer's output; errors are what InputError already carries.
    inline void quietLibraries()
    {
        ompl::msg::setLogLevel(ompl::msg::LOG_NONE);
    }

    /// The paper's planar 2-DoF arm, loaded once.
    inline std::shared_ptr<const RobotModel> planarRobot()
    {
        static const auto robot =
            loadRobot(std::string(BURSTAR_SOURCE_DIR) + "/configs/robots/planar_2dof/planar_2dof.urdf");
        return robot;
    }
}  // namespace burstar::fuzz
