// burstar spherize: a URDF whose mesh collision elements are replaced by spheres covering each mesh.
#include <algorithm>
#include <cmath>
#include <fstream>
#include <iostream>
#include <sstream>

#include "burstar/error.h"
#include "burstar/robot/spherize.h"
#include "commands.h"
#include "options.h"

namespace burstar::cli
{
    namespace
    {
        const char *const kSpherizeUsage =
            "usage: burstar spherize URDF [--out FILE] [--max-spheres N] [--tolerance M]\n"
            "                        [--package-path DIR[:DIR...]]\n"
            "\n"
            "Writes URDF with every mesh collision element replaced by sphere collision elements whose union\n"
            "holds the mesh: every vertex and every point of every triangle, and for a closed mesh (every edge\n"
            "shared by two triangles) its whole solid. Spheres check faster than meshes; the price is the slack,\n"
            "how far the spheres reach beyond the mesh, which is measured and reported for each mesh: it lies\n"
            "between the two figures given, the second certified for every point of the spheres.\n"
            "The new URDF goes to FILE (default: stdout), one line per mesh to stdout (stderr without --out).\n"
            "\n"
            "options:\n"
            "  --out FILE        where to write the URDF; keep it beside URDF so that relative <visual> mesh\n"
            "                    names stay valid (they are copied as they are)\n"
            "  --max-spheres N   at most N spheres per mesh (default 16; with --tolerance, default 256)\n"
            "  --tolerance M     the fewest spheres per mesh whose certified slack is at most M metres\n"
            "  --package-path D  directories to find the packages of package://NAME/... mesh names in\n"
            "                    (colon-separated, repeatable; searched before ROS_PACKAGE_PATH)\n"
            "  --help            this text\n";

        std::size_t parseSphereCount(const std::string &text)
        {
            const double value = parseNumber(text, "--max-spheres", "a whole number >= 1");
            if (!(value >= 1.0) || value != std::floor(value) || value > 1e6)
                throw InputError("command line", "--max-spheres",
                                 "a whole number from 1 to 1000000, got '" + text + "'");
            return static_cast<std::size_t>(value);
        }

        std::string metres(double value)
        {
            std::ostringstream out;
            out.precision(4);
            out << value;
            return out.str();
        }
    }  // namespace

    int runSpherize(int argc, char **argv)
    {
        Options options;
        if (!options.parse(argc, argv, {{"--out"}, {"--max-spheres"}, {"--tolerance"}, {"--package-path", true}},
                           "spherize"))
        {
            std::cout << kSpherizeUsage;
            return kExitOk;
        }
        if (options.positional().size() != 1)
            throw UsageError(options.positional().empty() ? "missing the URDF (try burstar spherize --help)"
                                                          : "one URDF only, got '" + options.positional()[1] + "'");
        SpherizeOptions spherize;
        spherize.loading = robotLoadOptions(options.all("--package-path"));
        if (options.has("--tolerance"))
        {
            const double tolerance = parseNumber(options.get("--tolerance"), "--tolerance", "a length in metres > 0");
            if (!(tolerance > 0.0) || !std::isfinite(tolerance))
                throw InputError("command line", "--tolerance",
                                 "a length in metres > 0, got '" + options.get("--tolerance") + "'");
            spherize.cover.tolerance = tolerance;
            spherize.cover.maxSpheres = 256;
        }
        if (options.has("--max-spheres"))
            spherize.cover.maxSpheres = parseSphereCount(options.get("--max-spheres"));

        const std::string urdf = options.positional().front();
        const SpherizedRobot result = spherizeRobot(urdf, spherize);
        if (options.has("--out"))
        {
            std::ofstream out(options.get("--out"), std::ios::binary);
            if (!(out << result.urdf) || !out.flush())
                throw InputError(options.get("--out"), "--out", "a writable file");
        }
        else
            std::cout << result.urdf;

        std::ostream &report = options.has("--out") ? std::cout : std::cerr;
        std::size_t spheres = 0;
        double worst = 0.0;
        for (const SpherizedMesh &mesh : result.meshes)
        {
            double smallest = 1e300, largest = 0.0;
            for (const BoundingSphere &sphere : mesh.cover.spheres)
            {
                smallest = std::min(smallest, sphere.radius);
                largest = std::max(largest, sphere.radius);
            }
            report << "link '" << mesh.link << "' collision " << mesh.collision << " '" << mesh.filename << "' ("
                   << mesh.triangles << " triangles, " << (mesh.cover.solid ? "closed: solid" : "open: surface")
                   << " covered): " << mesh.cover.spheres.size() << " spheres, radius " << metres(smallest) << " to "
                   << metres(largest) << " m, slack " << metres(mesh.cover.slackAtLeast) << " to "
                   << metres(mesh.cover.slackAtMost) << " m\n";
            spheres += mesh.cover.spheres.size();
            worst = std::max(worst, mesh.cover.slackAtMost);
        }
        report << urdf << ": " << result.meshes.size() << " meshes replaced by " << spheres
               << " spheres; largest certified slack " << metres(worst) << " m\n";
        return kExitOk;
    }
}  // namespace burstar::cli
