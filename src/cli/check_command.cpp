// burstar check: validity, clearance, per-link distances and enclosing radii of one configuration, as JSON.
#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <cstring>
#include <iostream>
#include <map>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include <ompl/base/ScopedState.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/util/Console.h>

#include "burstar/collision/clearance_checker.h"
#include "burstar/collision/collision_world.h"
#include "burstar/collision/skeleton_radii.h"
#include "burstar/collision/voxel_clearance_checker.h"
#include "burstar/error.h"
#include "burstar/problem/planning_problem.h"
#include "burstar/robot/urdf_loader.h"
#include "burstar/scene/scene.h"
#include "commands.h"
#include "json.h"
#include "options.h"

namespace burstar::cli
{
    namespace
    {
        const char *const kCheckUsage =
            "usage: burstar check --robot URDF [--srdf SRDF] --scene SCENE.yaml --state Q\n"
            "                     [--package-path DIR[:DIR...]]\n"
            "                     [--voxel [--request REQUEST.yaml | --workspace BOX] [--voxel-size M]]\n"
            "\n"
            "Checks one configuration: validity (joint limits, contact with the world, self-contact), exact\n"
            "clearance, each link's distance to the world and the joints' enclosing radii. Prints JSON:\n"
            "  {\"valid\": bool, \"clearance\": metres, \"links\": [{\"name\": ..., \"distance\": ...}],\n"
            "   \"radii\": [...], \"joints\": [...]}   (null stands for infinity)\n"
            "With --voxel also the authors' collision model (clearance_model = voxel):\n"
            "  \"voxel\": {\"valid\", \"clearance\" (field minus radius, before their 0.02 m), \"workspace\",\n"
            "             \"voxel_size\"}, \"authors_radii\": [...] (their planar skeleton radii)\n"
            "\n"
            "options:\n"
            "  --robot URDF      robot description (sphere, box and cylinder collision geometry)\n"
            "  --srdf SRDF       planning group and disabled self-collision pairs (optional)\n"
            "  --package-path DIR[:DIR...]\n"
            "                    directories to find the packages of package://NAME/... mesh names in\n"
            "                    (repeatable; searched before ROS_PACKAGE_PATH)\n"
            "  --scene FILE      MoveIt PlanningScene YAML\n"
            "  --state Q         joint values in chain order (rad, m), separated by commas or spaces\n"
            "  --voxel           also the authors' voxel distance field and radii\n"
            "  --request FILE    the field covers the request's workspace_parameters box\n"
            "  --workspace BOX   ... or this box, min_x,min_y,min_z,max_x,max_y,max_z (default: the robot's reach)\n"
            "  --voxel-size M    the field's cell side (default 0.02)\n"
            "  --help            this text\n";

        // Splits "a,b c" into numbers; anything else is an InputError on --state naming what is expected.
        std::vector<double> parseState(const std::string &text, const RobotModel &robot)
        {
            std::string expected = std::to_string(robot.dof()) + " joint values in chain order (";
            for (std::size_t j = 0; j < robot.dof(); ++j)
                expected += (j ? ", " : "") + robot.joints()[j].name;
            expected += ") separated by commas or spaces";

            std::vector<double> values;
            std::size_t position = 0;
            while (position < text.size())
            {
                const std::size_t begin = text.find_first_not_of(", \t\n", position);
                if (begin == std::string::npos)
                    break;
                std::size_t end = text.find_first_of(", \t\n", begin);
                if (end == std::string::npos)
                    end = text.size();
                const std::string token = text.substr(begin, end - begin);
                char *stop = nullptr;
                errno = 0;
                const double value = std::strtod(token.c_str(), &stop);
                if (stop != token.c_str() + token.size() || errno == ERANGE || !std::isfinite(value))
                    throw InputError("command line", "--state", expected + "; '" + token + "' is not a number");
                values.push_back(value);
                position = end;
            }
            if (values.size() != robot.dof())
                throw InputError("command line", "--state",
                                 expected + "; got " + std::to_string(values.size()) + " values");
            return values;
        }

        std::vector<double> parseBox(const std::string &text)
        {
            std::vector<double> box;
            std::string spaced = text;
            std::replace(spaced.begin(), spaced.end(), ',', ' ');
            std::istringstream in(spaced);
            std::string token;
            while (in >> token)
            {
                char *stop = nullptr;
                const double value = std::strtod(token.c_str(), &stop);
                if (stop != token.c_str() + token.size() || !std::isfinite(value))
                    throw InputError("command line", "--workspace", "numbers; '" + token + "' is not one");
                box.push_back(value);
            }
            if (box.size() != 6 || !(box[0] < box[3] && box[1] < box[4] && box[2] < box[5]))
                throw InputError("command line", "--workspace",
                                 "min_x,min_y,min_z,max_x,max_y,max_z with each minimum below its maximum");
            return box;
        }

        struct VoxelModel
        {
            bool valid{false};
            double clearance{0.0};
            std::vector<double> workspace;
            double voxelSize{0.0};
            std::vector<double> radii;
        };

        // The authors' collision model at q: their voxel field's validity and clearance, their radii. Made before
        // any output, so that a bad option leaves no half-written JSON.
        VoxelModel voxelModel(const std::map<std::string, std::string> &values,
                              const std::shared_ptr<const RobotModel> &robot, const Scene &scene,
                              const ompl::base::SpaceInformationPtr &si, const ompl::base::State *state,
                              const std::vector<double> &q)
        {
            VoxelDistanceField::Options field;
            if (values.count("--voxel-size"))
            {
                field.resolution = parseNumber(values.at("--voxel-size"), "--voxel-size", "a cell side in metres > 0");
                if (!(field.resolution > 0.0) || !std::isfinite(field.resolution))
                    throw InputError("command line", "--voxel-size", "a cell side in metres > 0");
            }
            auto [low, high] = VoxelClearanceChecker::defaultWorkspace(*robot, field);
            std::vector<double> box;
            if (values.count("--workspace"))
                box = parseBox(values.at("--workspace"));
            else if (values.count("--request"))
            {
                box = loadRequest(values.at("--request")).workspace;
                if (box.empty())
                    throw InputError(values.at("--request"), "workspace_parameters",
                                     "a workspace box (min_corner, max_corner) for --voxel");
            }
            if (!box.empty())
            {
                low = Eigen::Vector3d(box[0], box[1], box[2]);
                high = Eigen::Vector3d(box[3], box[4], box[5]);
            }
            std::unique_ptr<VoxelClearanceChecker> voxels;
            try
            {
                voxels = std::make_unique<VoxelClearanceChecker>(si, robot, scene, low, high, field);
            }
            catch (const std::invalid_argument &e)
            {
                throw InputError("command line", "--voxel", std::string("a field it can make: ") + e.what());
            }
            VoxelModel model;
            model.valid = voxels->isValid(state);
            model.clearance = voxels->clearance(state);
            model.workspace = {low.x(), low.y(), low.z(), high.x(), high.y(), high.z()};
            model.voxelSize = field.resolution;
            model.radii.resize(robot->dof());
            SkeletonRadii(*robot).compute(robot->forwardKinematics(q).data(), model.radii.data());
            return model;
        }
    }  // namespace

    int runCheck(int argc, char **argv)
    {
        std::map<std::string, std::string> values;
        const std::vector<std::string> known = {"--robot",   "--srdf",      "--scene",      "--state",
                                                "--request", "--workspace", "--voxel-size", "--package-path"};
        bool voxel = false;
        std::vector<std::string> packagePaths;
        for (int i = 1; i < argc; ++i)
        {
            std::string argument = argv[i];
            if (argument == "--help" || argument == "-h")
            {
                std::cout << kCheckUsage;
                return kExitOk;
            }
            if (argument == "--voxel")
            {
                voxel = true;
                continue;
            }
            std::string value;
            bool inlineValue = false;
            const std::size_t equals = argument.find('=');
            if (argument.rfind("--", 0) == 0 && equals != std::string::npos)
            {
                value = argument.substr(equals + 1);
                argument = argument.substr(0, equals);
                inlineValue = true;
            }
            if (argument.rfind("--", 0) != 0)
                throw UsageError("unexpected argument '" + argument + "' (try burstar check --help)");
            if (std::find(known.begin(), known.end(), argument) == known.end())
                throw UsageError("unknown option '" + argument + "' (try burstar check --help)");
            if (!inlineValue)
            {
                // Take the next word whatever it looks like: a state may start with a minus sign.
                if (i + 1 >= argc)
                    throw UsageError("option " + argument + " needs a value");
                value = argv[++i];
            }
            if (argument == "--package-path")
                packagePaths.push_back(value);
            values[argument] = value;
        }
        for (const char *required : {"--robot", "--scene", "--state"})
            if (values.count(required) == 0)
                throw UsageError(std::string("missing option ") + required + " (try burstar check --help)");
        if (!voxel && (values.count("--request") || values.count("--workspace") || values.count("--voxel-size")))
            throw UsageError("--request, --workspace and --voxel-size go with --voxel (try burstar check --help)");
        if (values.count("--request") && values.count("--workspace"))
            throw UsageError("give --request or --workspace, not both");

        // Library chatter would mix with the JSON on stdout.
        ompl::msg::setLogLevel(ompl::msg::LOG_WARN);

        const auto robot = loadRobot(values["--robot"], values.count("--srdf") ? values["--srdf"] : "",
                                     robotLoadOptions(packagePaths));
        const Scene scene = loadScene(values["--scene"]);
        const std::vector<double> q = parseState(values["--state"], *robot);

        auto si = std::make_shared<ompl::base::SpaceInformation>(makeJointStateSpace(*robot));
        auto checker = std::make_shared<ClearanceValidityChecker>(si, robot, scene);
        si->setStateValidityChecker(checker);
        ompl::base::ScopedState<> state(si->getStateSpace());
        checker->jointMap().fromVector(q.data(), state.get());

        const bool valid = checker->isValid(state.get());
        ClearanceReport report;
        checker->computeClearance(state.get(), report);
        const VoxelModel voxels = voxel ? voxelModel(values, robot, scene, si, state.get(), q) : VoxelModel();

        JsonWriter json(std::cout, 2);
        json.beginObject();
        json.member("valid", valid);
        json.member("clearance", report.clearance);
        json.key("links").beginArray();
        for (std::size_t k = 0; k < robot->linkCount(); ++k)
        {
            if (!checker->world().hasGeometry(k))
                continue;
            json.beginObject();
            json.member("name", robot->links()[k].name);
            json.member("distance", report.linkDistance[k]);
            json.endObject();
        }
        json.endArray();
        json.key("radii").numbers(report.jointRadii);
        json.key("joints").beginArray();
        for (const Joint &joint : robot->joints())
            json.value(joint.name);
        json.endArray();
        if (voxel)
        {
            json.key("voxel").beginObject();
            json.member("valid", voxels.valid);
            json.member("clearance", voxels.clearance);
            json.key("workspace").numbers(voxels.workspace);
            json.member("voxel_size", voxels.voxelSize);
            json.endObject();
            json.key("authors_radii").numbers(voxels.radii);
        }
        json.endObject();
        return kExitOk;
    }
}  // namespace burstar::cli
