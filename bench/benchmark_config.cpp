#include "benchmark_config.h"

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <map>
#include <sstream>

#include <boost/filesystem.hpp>

#include "burstar/error.h"
#include "burstar/planner_registry.h"
#include "burstar/problem/omplapp_problem.h"
#include "burstar/scene/ini_file.h"

namespace fs = boost::filesystem;

namespace burstar::bench
{
    namespace
    {
        constexpr double kDegree = 3.14159265358979323846 / 180.0;

        using Entry = IniFile::Entry;

        // An OMPL.app problem file as a benchmark config: its [benchmark] values (burstar's defaults where
        // absent) and the planners burstar has.
        BenchmarkConfig fromOmplApp(const std::string &text, const std::string &path)
        {
            const OmplAppConfig app = parseOmplAppConfig(text, path);
            BenchmarkConfig config;
            config.file = path;
            config.omplApp = true;
            config.name = app.name;
            config.timeLimit = app.timeLimit.value_or(config.timeLimit);
            config.memoryLimit = app.memoryLimit.value_or(config.memoryLimit);
            config.runCount = app.runCount.value_or(config.runCount);
            config.simplify = app.simplify.value_or(config.simplify);
            config.ignoredKeys = app.ignoredKeys;
            for (const OmplAppPlanner &planner : app.planners)
            {
                const std::string where = path + ":" + std::to_string(planner.line);
                if (planner.type.empty())
                {
                    const std::string named = planner.name.empty() ? "" : " (" + planner.name + ")";
                    config.skippedPlanners.push_back(where + ": planner." + planner.key + named +
                                                     ": skipped, burstar has no such planner");
                    continue;
                }
                PlannerInstance instance{planner.type, planner.name, "planner." + planner.key, planner.line, {}};
                for (const auto &[parameter, value, line] : planner.parameters)
                    instance.parameters.push_back({parameter, value, "planner." + planner.key + "." + parameter, line});
                config.planners.push_back(std::move(instance));
            }
            if (config.planners.empty())
                throw InputError(path, "planner", "at least one planner burstar has (the file's are all skipped)");
            return config;
        }

        bool isExperimentName(const std::string &name)
        {
            // The log format reads the experiment name as the last word of its line.
            return !name.empty() && std::all_of(name.begin(), name.end(), [](unsigned char c) {
                return std::isalnum(c) || c == '_' || c == '-' || c == '.' || c == '+';
            });
        }
    }  // namespace

    BenchmarkConfig::BenchmarkConfig() : edgeResolution(0.5 * kDegree)
    {
    }

    BenchmarkConfig loadBenchmarkConfig(const std::string &path)
    {
        return parseBenchmarkConfig(IniFile::readText(path, "benchmark config file"), path);
    }

    BenchmarkConfig parseBenchmarkConfig(const std::string &text, const std::string &path)
    {
        if (isOmplAppConfig(text))
            return fromOmplApp(text, path);
        const IniFile reader(path, {"problem", "benchmark", "planner"},
                             "a known section: [problem], [benchmark] or [planner]");
        BenchmarkConfig config;
        config.file = path;

        std::map<std::string, int> seen;  // problem and benchmark keys, which may be given once
        for (const Entry &entry : reader.entries(text))
        {
            if (entry.section != "planner")
            {
                const auto [previous, inserted] = seen.emplace(entry.qualifiedKey(), entry.line);
                if (!inserted)
                    reader.fail(entry, "the key only once (also on line " + std::to_string(previous->second) + ")");
            }

            if (entry.section == "problem")
            {
                if (entry.key == "name")
                {
                    if (!isExperimentName(entry.value))
                        reader.fail(entry, "a name of letters, digits and _ - . + (no spaces), got '" +
                                               entry.value + "'");
                    config.name = entry.value;
                }
                else if (entry.key == "robot")
                    config.robot = reader.existingFile(entry);
                else if (entry.key == "srdf")
                    config.srdf = entry.value.empty() ? "" : reader.existingFile(entry);
                else if (entry.key == "scene")
                    config.scene = reader.existingFile(entry);
                else if (entry.key == "request")
                    config.request = reader.existingFile(entry);
                else if (entry.key == "edge_resolution")
                    config.edgeResolution = reader.positive(entry);
                else if (entry.key == "dof")
                    config.dof = reader.count(entry, 1);
                else
                    reader.fail(entry, "a known [problem] key: name, robot, srdf, scene, request, "
                                       "edge_resolution, dof");
            }
            else if (entry.section == "benchmark")
            {
                if (entry.key == "time_limit")
                    config.timeLimit = reader.positive(entry);
                else if (entry.key == "mem_limit")
                    config.memoryLimit = reader.positive(entry);
                else if (entry.key == "run_count")
                    config.runCount = reader.count(entry, 1);
                else if (entry.key == "update_interval")
                    config.updateInterval = reader.positive(entry);
                else if (entry.key == "simplify")
                    config.simplify = reader.boolean(entry);
                else if (entry.key == "stop_at_first_solution")
                    config.stopAtFirstSolution = reader.boolean(entry);
                else if (entry.key == "output")
                    reader.fail(entry, "no output key: the directory is burstar bench --out DIR");
                else
                    reader.fail(entry, "a known [benchmark] key: time_limit, mem_limit, run_count, "
                                       "update_interval, simplify, stop_at_first_solution");
            }
            else  // planner
            {
                const auto dot = entry.key.find('.');
                const std::string plannerKey = entry.key.substr(0, dot);
                const std::string type = canonicalPlannerName(plannerKey);
                if (type.empty())
                {
                    std::string known;
                    for (const std::string &name : plannerNames())
                        known += (known.empty() ? "" : ", ") + IniFile::lowerCase(name);
                    reader.fail(entry, "a known planner (" + known + "), not '" + plannerKey + "'");
                }
                // OMPL.app's rule: "X =" adds an instance, "X.param = v" sets it on the last instance of X and
                // creates one if there is none yet.
                auto last = std::find_if(config.planners.rbegin(), config.planners.rend(),
                                         [&](const PlannerInstance &p) { return p.type == type; });
                const bool adds = dot == std::string::npos;
                if (adds || last == config.planners.rend())
                {
                    config.planners.push_back({type, "", entry.qualifiedKey(), entry.line, {}});
                    last = config.planners.rbegin();
                }
                if (adds)
                {
                    if (!entry.value.empty())
                        reader.fail(entry, "no value ('" + plannerKey + " =' adds an instance; set parameters "
                                           "with '" + plannerKey + ".PARAMETER = VALUE')");
                    continue;
                }
                const std::string parameter = entry.key.substr(dot + 1);
                if (parameter.empty())
                    reader.fail(entry, "a parameter name after '" + plannerKey + ".'");
                if (parameter == "name")
                {
                    if (entry.value.empty() || entry.value.find_first_of(",;\n") != std::string::npos)
                        reader.fail(entry, "a planner name without ',' or ';'");
                    last->name = entry.value;
                }
                else
                {
                    if (entry.value.empty())
                        reader.fail(entry, "a value for the parameter");
                    last->parameters.push_back({parameter, entry.value, entry.qualifiedKey(), entry.line});
                }
            }
        }

        if (config.name.empty())
        {
            config.name = fs::path(path).stem().string();
            if (!isExperimentName(config.name))
                throw InputError(path, "problem.name",
                                 "a name (the file name '" + config.name + "' has characters the log cannot hold)");
        }
        for (const char *required : {"robot", "scene", "request"})
            if (!seen.count(std::string("problem.") + required))
                throw InputError(path, std::string("problem.") + required, "the key (a file path)");
        if (config.planners.empty())
            throw InputError(path, "planner", "at least one planner, e.g. 'burarastar ='");
        return config;
    }
}  // namespace burstar::bench
