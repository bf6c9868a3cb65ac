#pragma once

// Shared by the fuzz targets: the input as text, quiet libraries, and the robot the scene and request targets
// plan for.

#include <cstddef>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <fstream>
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

    /// A directory of small meshes that fuzz inputs may name, made once: box.stl (ASCII), box_binary.stl, box.dae
    /// (millimetres) and fuzz_meshes/block.obj (a package on the search path). scripts/fuzz.sh seeds with
    /// fuzz/seeds/robot_meshes.urdf, which names them.
    inline const std::string &meshDirectory()
    {
        static const std::string directory = []
        {
            char pattern[] = "/tmp/burstar_fuzz_meshes_XXXXXX";
            const std::string made = ::mkdtemp(pattern) ? pattern : "/tmp";
            std::filesystem::create_directories(made + "/fuzz_meshes");
            // A tetrahedron, one facet per line.
            std::string box = "solid b\n";
            for (const char *corners : {"0 0 0\nvertex 0 1 0\nvertex 1 0 0", "0 0 0\nvertex 1 0 0\nvertex 0 0 1",
                                        "0 0 0\nvertex 0 0 1\nvertex 0 1 0", "1 0 0\nvertex 0 1 0\nvertex 0 0 1"})
                box += std::string("facet normal 0 0 0\nouter loop\nvertex ") + corners + "\nendloop\nendfacet\n";
            box += "endsolid b\n";
            std::ofstream(made + "/box.stl") << box;
            std::ofstream binary(made + "/box_binary.stl", std::ios::binary);
            const std::string header(80, ' ');
            binary.write(header.data(), 80);
            const std::uint32_t count = 1;
            binary.write(reinterpret_cast<const char *>(&count), 4);
            const float triangle[12] = {0, 0, 1, 0, 0, 0, 1, 0, 0, 0, 1, 0};
            binary.write(reinterpret_cast<const char *>(triangle), sizeof(triangle));
            binary.write("\0\0", 2);
            std::ofstream(made + "/fuzz_meshes/block.obj") << "v 0 0 0\nv 2 0 0\nv 0 1 0\nv 0 0 1\n"
                                                              "f 1 3 2\nf 1 2 4\nf 1 4 3\nf 2 3 4\n";
            std::ofstream(made + "/box.dae")
                << "<?xml version=\"1.0\"?><COLLADA xmlns=\"http://www.collada.org/2005/11/COLLADASchema\" "
                   "version=\"1.4.1\"><asset><unit meter=\"0.001\"/><up_axis>Y_UP</up_axis></asset>"
                   "<library_geometries><geometry id=\"g\"><mesh><source id=\"p\"><float_array id=\"a\" "
                   "count=\"9\">0 0 0 100 0 0 0 100 0</float_array><technique_common><accessor source=\"#a\" "
                   "count=\"3\" stride=\"3\"><param name=\"X\" type=\"float\"/><param name=\"Y\" type=\"float\"/>"
                   "<param name=\"Z\" type=\"float\"/></accessor></technique_common></source><vertices id=\"v\">"
                   "<input semantic=\"POSITION\" source=\"#p\"/></vertices><triangles count=\"1\"><input "
                   "semantic=\"VERTEX\" source=\"#v\" offset=\"0\"/><p>0 1 2</p></triangles></mesh></geometry>"
                   "</library_geometries><library_visual_scenes><visual_scene id=\"s\"><node id=\"n\">"
                   "<instance_geometry url=\"#g\"/></node></visual_scene></library_visual_scenes><scene>"
                   "<instance_visual_scene url=\"#s\"/></scene></COLLADA>\n";
            return made;
        }();
        return directory;
    }

    /// The paper's planar 2-DoF arm, loaded once.
    inline std::shared_ptr<const RobotModel> planarRobot()
    {
        static const auto robot =
            loadRobot(std::string(BURSTAR_SOURCE_DIR) + "/configs/robots/planar_2dof/planar_2dof.urdf");
        return robot;
    }
}  // namespace burstar::fuzz
