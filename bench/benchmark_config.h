#pragma once

#include <optional>
#include <string>
#include <vector>

namespace burstar::bench
{
    /// One "planner.X.param = value" line, kept with its origin so that a value the planner rejects can be
    /// reported against the line that gave it.
    struct PlannerParameter
    {
        std::string name;   ///< the planner parameter ("primitive_length")
        std::string value;
        std::string key;    ///< "planner.burarastar.primitive_length"
        int line{0};
    };

    /// One planner instance of the [planner] section.
    struct PlannerInstance
    {
        std::string type;   ///< canonical planner name as the registry spells it ("BurARAstar")
        std::string name;   ///< from "X.name = ..."; empty keeps the planner's own name
        std::string key;    ///< the key that created the instance, for messages
        int line{0};
        std::vector<PlannerParameter> parameters;  ///< in file order
    };

    /// A benchmark .cfg file in OMPL.app's INI layout (see docs/benchmark.md for every key).
    struct BenchmarkConfig
    {
        std::string file;   ///< the path the config was read from, as given

        // [problem]
        std::string name;   ///< experiment (scenario) name; defaults to the file's stem
        std::string robot;  ///< absolute or relative to the working directory (resolved against the cfg)
        std::string srdf;   ///< empty when none
        std::string scene;
        std::string request;
        double edgeResolution;     ///< joint-space distance between checked states of a motion [rad]
        std::optional<unsigned> dof;  ///< when given, the robot must have exactly this many joints

        // [benchmark]
        double timeLimit{5.0};       ///< seconds per run
        double memoryLimit{4096.0};  ///< MB per run, on top of the RSS at the run's start
        unsigned runCount{100};
        double updateInterval{0.05};  ///< seconds between progress samples
        bool simplify{true};
        /// Give the problem a path-length objective that any solution satisfies, so that OMPL's optimizing
        /// planners (RRTstar, BITstar, LazyPRM, ...) stop at their first solution as RRTConnect does.
        bool stopAtFirstSolution{false};

        // [planner]
        std::vector<PlannerInstance> planners;

        /// An OMPL.app problem file (its [problem] names a world mesh): the problem is read by
        /// burstar::loadOmplAppProblem from file, and robot, scene and request stay empty.
        bool omplApp{false};
        /// OMPL.app planner keys burstar has no planner for (aps, cforest, ...): skipped, one line each saying
        /// where, for the caller to print.
        std::vector<std::string> skippedPlanners;
        /// OMPL.app [benchmark] keys read but not acted on (OmplAppConfig::ignoredKeys).
        std::vector<std::string> ignoredKeys;

        BenchmarkConfig();
    };

    /// Reads and checks a config file. Every unknown section, key or planner, every malformed value and every
    /// missing required key is an InputError naming the file (with its line) and "section.key". An OMPL.app
    /// problem file (burstar::isOmplAppConfig) is read with burstar::parseOmplAppConfig instead, unchanged:
    /// its planners burstar does not have are skipped (skippedPlanners), and none left is an InputError.
    BenchmarkConfig loadBenchmarkConfig(const std::string &path);

    /// The same on the file's text; relative paths are resolved against the directory of path.
    BenchmarkConfig parseBenchmarkConfig(const std::string &text, const std::string &path);
}  // namespace burstar::bench
