#include "burstar/problem/omplapp_problem.h"

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <set>
#include <sstream>

#include <ompl/base/samplers/BridgeTestValidStateSampler.h>
#include <ompl/base/samplers/GaussianValidStateSampler.h>
#include <ompl/base/samplers/MaximizeClearanceValidStateSampler.h>
#include <ompl/base/samplers/ObstacleBasedValidStateSampler.h>
#include <ompl/base/samplers/UniformValidStateSampler.h>
#include <ompl/base/ScopedState.h>
#include <ompl/base/objectives/MaximizeMinClearanceObjective.h>
#include <ompl/base/objectives/MechanicalWorkOptimizationObjective.h>
#include <ompl/base/objectives/PathLengthOptimizationObjective.h>
#include <ompl/base/spaces/SE2StateSpace.h>
#include <ompl/base/spaces/SE3StateSpace.h>

#include "burstar/error.h"
#include "burstar/planner_registry.h"
#include "burstar/robot/mesh_loader.h"
#include "burstar/scene/ini_file.h"

namespace fs = std::filesystem;
namespace ob = ompl::base;
namespace og = ompl::geometric;

namespace burstar
{
    namespace
    {
        using Entry = IniFile::Entry;

        IniFile omplAppFile(const std::string &path)
        {
            return IniFile(path, {"problem", "benchmark", "planner"},
                           "a section of OMPL.app's format: [problem], [benchmark] or [planner]");
        }

        // OMPL.app's keys for the planners the registry spells differently; the rest match in any case.
        const std::map<std::string, std::string> kOmplAppNames = {
            {"kpiece", "KPIECE1"}, {"bkpiece", "BKPIECE1"}, {"lbkpiece", "LBKPIECE1"}, {"spars2", "SPARStwo"}};

        void setPose(bool spatial, ob::State *state, const Eigen::Vector3d &position, double theta,
                     const Eigen::Vector3d &axis)
        {
            if (!spatial)
            {
                auto *s = state->as<ob::SE2StateSpace::StateType>();
                s->setXY(position.x(), position.y());
                s->setYaw(theta);
                return;
            }
            auto *s = state->as<ob::SE3StateSpace::StateType>();
            s->setXYZ(position.x(), position.y(), position.z());
            // OMPL's setAxisAngle normalizes the axis; a zero axis gives the identity.
            s->rotation().setAxisAngle(axis.x(), axis.y(), axis.z(), theta);
        }
    }  // namespace

    bool isOmplAppConfig(const std::string &text)
    {
        try
        {
            for (const Entry &entry : omplAppFile("").entries(text))
                if (entry.section == "problem" && entry.key == "world")
                    return true;
        }
        catch (const InputError &)
        {
        }
        return false;
    }

    std::string omplAppPlannerType(const std::string &key)
    {
        const auto renamed = kOmplAppNames.find(IniFile::lowerCase(key));
        return renamed != kOmplAppNames.end() ? renamed->second : canonicalPlannerName(key);
    }

    OmplAppConfig loadOmplAppConfig(const std::string &path)
    {
        return parseOmplAppConfig(IniFile::readText(path, "OMPL.app problem file"), path);
    }

    OmplAppConfig parseOmplAppConfig(const std::string &text, const std::string &path)
    {
        const IniFile reader = omplAppFile(path);
        OmplAppConfig config;
        config.file = path;
        std::map<std::string, Entry> problem;  // problem and benchmark keys, once each
        for (const Entry &entry : reader.entries(text))
        {
            if (entry.section != "planner")
            {
                const auto [previous, fresh] = problem.emplace(entry.qualifiedKey(), entry);
                if (!fresh)
                    reader.fail(entry, "the key only once (also on line " + std::to_string(previous->second.line) +
                                           ")");
                config.lines[entry.qualifiedKey()] = entry.line;
                continue;
            }
            // OMPL.app's rule: "X =" adds an instance of X, "X.param = v" sets it on the last instance of X
            // (making one when there is none).
            const auto dot = entry.key.find('.');
            const std::string plannerKey = entry.key.substr(0, dot);
            auto last = std::find_if(config.planners.rbegin(), config.planners.rend(),
                                     [&](const OmplAppPlanner &p) { return p.key == plannerKey; });
            if (dot == std::string::npos || last == config.planners.rend())
            {
                config.planners.push_back({plannerKey, omplAppPlannerType(plannerKey), "", entry.line, {}});
                last = config.planners.rbegin();
            }
            if (dot == std::string::npos)
            {
                if (!entry.value.empty())
                    reader.fail(entry, "no value ('" + plannerKey + " =' adds an instance; set parameters with '" +
                                           plannerKey + ".PARAMETER = VALUE')");
                continue;
            }
            const std::string parameter = entry.key.substr(dot + 1);
            if (parameter.empty() || entry.value.empty())
                reader.fail(entry, "'" + plannerKey + ".PARAMETER = VALUE'");
            if (parameter.compare(0, 8, "problem.") == 0)
                reader.fail(entry, "no per-planner problem settings (OMPL.app's planner.X.problem.* context): "
                                   "burstar runs every planner on the same problem");
            if (parameter == "name")
                last->name = entry.value;
            else
                last->parameters.emplace_back(parameter, entry.value, entry.line);
        }

        const auto has = [&](const std::string &key) { return problem.count("problem." + key) != 0; };
        const auto get = [&](const std::string &key) -> const Entry & { return problem.at("problem." + key); };
        const auto require = [&](const std::string &key, const std::string &what) -> const Entry & {
            if (!has(key))
                throw InputError(path, "problem." + key, "the key (" + what + ")");
            return get(key);
        };

        for (const char *refused : {"control", "statespace", "turningradius"})
            if (has(refused))
                reader.fail(get(refused), std::string("a geometric rigid-body problem: burstar plans OMPL.app's "
                                                      "SE(2) and SE(3) problems only, not control-based or car-like "
                                                      "ones (problem.") +
                                              refused + ")");

        // OMPL.app's isSE2Problem / isSE3Problem: the 3D keys all present, or none of them.
        static const char *const k3dKeys[] = {"start.z", "start.axis.x", "start.axis.y", "start.axis.z",
                                             "goal.z",  "goal.axis.x",  "goal.axis.y",  "goal.axis.z"};
        std::vector<std::string> present, missing;
        for (const char *key : k3dKeys)
            (has(key) ? present : missing).push_back(key);
        if (!present.empty() && !missing.empty())
        {
            std::string names;
            for (const std::string &key : missing)
                names += (names.empty() ? "problem." : ", problem.") + key;
            throw InputError(path, names,
                             "the key, since problem." + present.front() +
                                 " is given (OMPL.app reads an SE(3) problem only with start.z, start.axis.x/y/z, "
                                 "goal.z and goal.axis.x/y/z all given, an SE(2) problem with none of them)");
        }
        config.spatial = missing.empty();

        config.name = has("name") ? get("name").value : fs::path(path).stem().string();
        const bool nameOk =
            !config.name.empty() && std::all_of(config.name.begin(), config.name.end(), [](unsigned char c) {
                return std::isalnum(c) || c == '_' || c == '-' || c == '.' || c == '+';
            });
        if (!nameOk)
            throw InputError(has("name") ? reader.at(get("name").line) : path, "problem.name",
                             "a name of letters, digits and _ - . + (the benchmark log reads it as one word), got '" +
                                 config.name + "'");
        config.robot = reader.existingFile(require("robot", "the robot's mesh file"), "mesh file");
        config.world = reader.existingFile(require("world", "the environment's mesh file"), "mesh file");

        const auto pose = [&](const std::string &which, Eigen::Vector3d &position, double &theta,
                              Eigen::Vector3d &axis) {
            position.x() = reader.number(require(which + ".x", "a number"));
            position.y() = reader.number(require(which + ".y", "a number"));
            theta = reader.number(require(which + ".theta", config.spatial ? "the angle about the axis, radians"
                                                                            : "the yaw, radians"));
            if (!config.spatial)
                return;
            position.z() = reader.number(get(which + ".z"));
            axis = Eigen::Vector3d(reader.number(get(which + ".axis.x")), reader.number(get(which + ".axis.y")),
                                   reader.number(get(which + ".axis.z")));
        };
        pose("start", config.startPosition, config.startTheta, config.startAxis);
        pose("goal", config.goalPosition, config.goalTheta, config.goalAxis);

        std::vector<std::string> volumeKeys;
        for (const char *bound : {"min", "max"})
            for (const char *axis : {"x", "y", "z"})
                if (config.spatial || std::string(axis) != "z")
                    volumeKeys.push_back(std::string("volume.") + bound + "." + axis);
        const auto given = std::count_if(volumeKeys.begin(), volumeKeys.end(), has);
        if (given > 0)
        {
            Eigen::Vector3d low = Eigen::Vector3d::Zero(), high = Eigen::Vector3d::Zero();
            for (std::size_t i = 0; i < volumeKeys.size(); ++i)
            {
                const Entry &entry = require(volumeKeys[i], "a number: the volume is given by all its bounds or "
                                                            "none (then the world's, as OMPL.app infers it)");
                const std::size_t axis = i % (volumeKeys.size() / 2);
                (i < volumeKeys.size() / 2 ? low : high)[axis] = reader.number(entry);
            }
            for (int axis = 0; axis < (config.spatial ? 3 : 2); ++axis)
                if (!(low[axis] < high[axis]))
                    reader.fail(get(volumeKeys[volumeKeys.size() / 2 + axis]),
                                "a bound above volume.min's (" + std::to_string(low[axis]) + ")");
            config.volumeMin = low;
            config.volumeMax = high;
        }
        if (has("objective"))
        {
            // OMPL.app matches the objective's name by its beginning.
            const std::string value = IniFile::lowerCase(get("objective").value);
            for (const char *known : {"length", "max_min_clearance", "mechanical_work"})
                if (value.compare(0, std::string(known).size(), known) == 0)
                    config.objective = known;
            if (config.objective.empty())
                reader.fail(get("objective"), "length, max_min_clearance or mechanical_work, got '" +
                                                  get("objective").value + "'");
        }
        if (has("objective.threshold"))
            config.objectiveThreshold = reader.number(get("objective.threshold"));
        if (has("threshold"))
            config.goalThreshold = reader.positive(get("threshold"));

        static const std::set<std::string> kProblemKeys = {
            "name", "robot", "world", "objective", "objective.threshold", "threshold", "start.x", "start.y",
            "start.z", "start.theta", "start.axis.x", "start.axis.y", "start.axis.z", "goal.x", "goal.y", "goal.z",
            "goal.theta", "goal.axis.x", "goal.axis.y", "goal.axis.z", "volume.min.x", "volume.min.y",
            "volume.min.z", "volume.max.x", "volume.max.y", "volume.max.z"};
        for (const auto &[qualified, entry] : problem)
        {
            if (entry.section == "problem")
            {
                if (kProblemKeys.count(entry.key))
                {
                    if (!config.spatial && (entry.key == "volume.min.z" || entry.key == "volume.max.z"))
                        reader.fail(entry, "no z bound in an SE(2) problem (the robot moves in the plane z = 0)");
                    continue;
                }
                if (entry.key == "sampler")
                {
                    // OMPL.app's valid state samplers (CFGBenchmark::allocValidStateSampler).
                    static const char *const kSamplers[] = {"uniform", "gaussian", "obstacle_based",
                                                            "max_clearance", "bridge_test"};
                    if (std::find(std::begin(kSamplers), std::end(kSamplers), entry.value) == std::end(kSamplers))
                        reader.fail(entry, "uniform, gaussian, obstacle_based, max_clearance or bridge_test, got '" +
                                               entry.value + "'");
                    config.sampler = entry.value;
                    continue;
                }
                if (entry.key == "solution_length")
                    reader.fail(entry, "a key burstar reads (problem." + entry.key + " is not supported)");
                // What OMPL.app does with any other [problem] key: a SpaceInformation parameter.
                config.spaceParameters.emplace_back(entry.key, entry.value);
                continue;
            }
            if (entry.key == "time_limit")
                config.timeLimit = reader.positive(entry);
            else if (entry.key == "mem_limit")
                config.memoryLimit = reader.positive(entry);
            else if (entry.key == "run_count")
                config.runCount = reader.count(entry, 1);
            else if (entry.key == "simplify")
                config.simplify = reader.boolean(entry);
            else if (entry.key == "output" || entry.key == "save_paths")
                config.ignoredKeys.push_back(config.file + ":" + std::to_string(entry.line) + ": benchmark." +
                                             entry.key + ": ignored (burstar bench writes its log, database and "
                                             "report into --out DIR and keeps no paths)");
            else
                reader.fail(entry, "a [benchmark] key OMPL.app reads: time_limit, mem_limit, run_count, simplify");
        }
        return config;
    }

    OmplAppProblem makeOmplAppProblem(OmplAppConfig config)
    {
        OmplAppProblem problem;
        const auto at = [&](const std::string &key) {
            const auto line = config.lines.find(key);
            return line == config.lines.end() ? config.file : config.file + ":" + std::to_string(line->second);
        };
        // assimp's frame, in which OMPL.app's poses and volumes are given (COLLADA's up axis turned to +y).
        MeshFileOptions meshOptions;
        meshOptions.colladaUpAxisToY = true;
        std::shared_ptr<const Mesh> robotFile;
        try
        {
            robotFile = loadMesh(config.robot, meshOptions);
            problem.robotCentre = omplAppVertexCentre(config.robot, meshOptions);
            problem.world = loadMesh(config.world, meshOptions);
        }
        catch (const InputError &e)
        {
            const bool robot = e.file() == config.robot;
            throw InputError(at(robot ? "problem.robot" : "problem.world"), robot ? "problem.robot" : "problem.world",
                             std::string("a mesh file burstar can read: ") + e.what());
        }
        if (!config.spatial)
            problem.robotCentre.z() = 0.0;  // OMPL.app's 2D robots keep their height
        std::vector<Eigen::Vector3d> vertices = robotFile->vertices();
        for (Eigen::Vector3d &v : vertices)
            v -= problem.robotCentre;
        problem.robot = std::make_shared<const Mesh>(std::move(vertices), robotFile->triangles());

        Eigen::Vector3d low, high;
        if (config.volumeMin)
        {
            low = *config.volumeMin;
            high = *config.volumeMax;
        }
        else
        {
            // OMPL.app's inferEnvironmentBounds: the world's vertices' box, widened by its size on each side.
            const Eigen::AlignedBox3d &box = problem.world->bounds();
            low = box.min() - box.sizes();
            high = box.max() + box.sizes();
        }
        const int translations = config.spatial ? 3 : 2;
        ob::RealVectorBounds bounds(translations);
        for (int i = 0; i < translations; ++i)
        {
            bounds.setLow(i, low[i]);
            bounds.setHigh(i, high[i]);
        }
        ob::StateSpacePtr space;
        if (config.spatial)
        {
            auto se3 = std::make_shared<ob::SE3StateSpace>();
            se3->setBounds(bounds);
            space = se3;
        }
        else
        {
            auto se2 = std::make_shared<ob::SE2StateSpace>();
            se2->setBounds(bounds);
            space = se2;
        }
        problem.setup = std::make_shared<og::SimpleSetup>(space);
        const ob::SpaceInformationPtr &si = problem.setup->getSpaceInformation();
        problem.checker = std::make_shared<RigidBodyChecker>(si, problem.robot, problem.world);
        problem.setup->setStateValidityChecker(problem.checker);
        // OMPL's default, which OMPL.app keeps: a motion is checked every 1% of the space's maximum extent.
        si->setStateValidityCheckingResolution(0.01);
        // The valid state sampler the sampling-based planners draw from; burstar's own planners do not sample.
        if (!config.sampler.empty())
        {
            const std::string type = config.sampler;
            si->setValidStateSamplerAllocator(
                [type](const ob::SpaceInformation *information) -> ob::ValidStateSamplerPtr
                {
                    if (type == "gaussian")
                        return std::make_shared<ob::GaussianValidStateSampler>(information);
                    if (type == "obstacle_based")
                        return std::make_shared<ob::ObstacleBasedValidStateSampler>(information);
                    if (type == "max_clearance")
                        return std::make_shared<ob::MaximizeClearanceValidStateSampler>(information);
                    if (type == "bridge_test")
                        return std::make_shared<ob::BridgeTestValidStateSampler>(information);
                    return std::make_shared<ob::UniformValidStateSampler>(information);
                });
        }
        for (const auto &[key, value] : config.spaceParameters)
        {
            if (!si->params().hasParam(key))
            {
                std::vector<std::string> names;
                si->params().getParamNames(names);
                std::string known;
                for (const std::string &name : names)
                    known += (known.empty() ? "" : ", ") + name;
                throw InputError(at("problem." + key), "problem." + key,
                                 "a [problem] key of OMPL.app's format or a SpaceInformation parameter (" + known +
                                     ")");
            }
            if (!si->params().setParam(key, value))
                throw InputError(at("problem." + key), "problem." + key, "a valid value, got '" + value + "'");
        }

        ob::ScopedState<> start(space), goal(space);
        setPose(config.spatial, start.get(), config.startPosition, config.startTheta, config.startAxis);
        setPose(config.spatial, goal.get(), config.goalPosition, config.goalTheta, config.goalAxis);
        problem.setup->setStartAndGoalStates(start, goal, config.goalThreshold);
        if (!config.objective.empty())
        {
            ob::OptimizationObjectivePtr objective;
            if (config.objective == "length")
                objective = std::make_shared<ob::PathLengthOptimizationObjective>(si);
            else if (config.objective == "max_min_clearance")
                objective = std::make_shared<ob::MaximizeMinClearanceObjective>(si);
            else
                objective = std::make_shared<ob::MechanicalWorkOptimizationObjective>(si);
            if (config.objectiveThreshold)
                objective->setCostThreshold(ob::Cost(*config.objectiveThreshold));
            problem.setup->setOptimizationObjective(objective);
        }
        problem.config = std::move(config);
        return problem;
    }

    OmplAppProblem loadOmplAppProblem(const std::string &path)
    {
        return makeOmplAppProblem(loadOmplAppConfig(path));
    }
}  // namespace burstar
