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

namespace fs = boost::filesystem;

namespace burstar::bench
{
    namespace
    {
        constexpr double kDegree = 3.14159265358979323846 / 180.0;

        std::string trim(const std::string &text)
        {
            const auto begin = text.find_first_not_of(" \t\r\n");
            if (begin == std::string::npos)
                return "";
            const auto end = text.find_last_not_of(" \t\r\n");
            return text.substr(begin, end - begin + 1);
        }

        std::string lower(std::string text)
        {
            std::transform(text.begin(), text.end(), text.begin(),
                           [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
            return text;
        }

        // One "key = value" line of the file.
        struct Entry
        {
            std::string section;
            std::string key;  ///< lower-cased, without the section
            std::string value;
            int line;

            std::string qualifiedKey() const
            {
                return section + "." + key;
            }
        };

        class Reader
        {
        public:
            explicit Reader(std::string path) : path_(std::move(path))
            {
            }

            [[noreturn]] void fail(const Entry &entry, const std::string &expected) const
            {
                throw InputError(at(entry.line), entry.qualifiedKey(), expected);
            }

            std::string at(int line) const
            {
                return path_ + ":" + std::to_string(line);
            }

            // Splits the text into entries; sections and syntax are checked here, keys by the caller.
            std::vector<Entry> entries(const std::string &text) const
            {
                static const char *const kSections[] = {"problem", "benchmark", "planner"};
                std::vector<Entry> result;
                std::istringstream lines(text);
                std::string raw;
                std::string section;
                int number = 0;
                while (std::getline(lines, raw))
                {
                    ++number;
                    // '#' starts a comment anywhere, as in boost::program_options, which OMPL.app reads with.
                    std::string line = trim(raw.substr(0, raw.find('#')));
                    if (line.empty() || line[0] == ';')
                        continue;
                    if (line.front() == '[')
                    {
                        if (line.back() != ']')
                            throw InputError(at(number), "", "a section header '[name]', got '" + line + "'");
                        section = lower(trim(line.substr(1, line.size() - 2)));
                        if (std::find(std::begin(kSections), std::end(kSections), section) == std::end(kSections))
                            throw InputError(at(number), "[" + section + "]",
                                             "a known section: [problem], [benchmark] or [planner]");
                        continue;
                    }
                    const auto equals = line.find('=');
                    if (equals == std::string::npos)
                        throw InputError(at(number), "", "'key = value', got '" + line + "'");
                    Entry entry{section, lower(trim(line.substr(0, equals))), trim(line.substr(equals + 1)),
                                number};
                    if (entry.key.empty())
                        throw InputError(at(number), "", "a key before '='");
                    if (section.empty())
                        throw InputError(at(number), entry.key,
                                         "the key inside a section ([problem], [benchmark] or [planner])");
                    result.push_back(std::move(entry));
                }
                return result;
            }

            double positive(const Entry &entry, bool allowZero = false) const
            {
                char *stop = nullptr;
                errno = 0;
                const double value = std::strtod(entry.value.c_str(), &stop);
                const bool parsed = !entry.value.empty() && stop == entry.value.c_str() + entry.value.size() &&
                                    errno != ERANGE && std::isfinite(value);
                if (!parsed || value < 0.0 || (!allowZero && value == 0.0))
                    fail(entry, std::string("a finite number ") + (allowZero ? ">= 0" : "> 0") + ", got '" +
                                    entry.value + "'");
                return value;
            }

            unsigned count(const Entry &entry, unsigned minimum) const
            {
                const bool digits = !entry.value.empty() &&
                                    std::all_of(entry.value.begin(), entry.value.end(),
                                                [](unsigned char c) { return std::isdigit(c); });
                errno = 0;
                const unsigned long value = digits ? std::strtoul(entry.value.c_str(), nullptr, 10) : 0;
                if (!digits || errno == ERANGE || value < minimum || value > 100'000'000ul)
                    fail(entry, "a whole number >= " + std::to_string(minimum) + ", got '" + entry.value + "'");
                return static_cast<unsigned>(value);
            }

            bool boolean(const Entry &entry) const
            {
                const std::string value = lower(entry.value);
                if (value == "1" || value == "true" || value == "yes" || value == "on")
                    return true;
                if (value == "0" || value == "false" || value == "no" || value == "off")
                    return false;
                fail(entry, "true or false (1/0, yes/no, on/off), got '" + entry.value + "'");
            }

            // Paths in the file are relative to the file, so that a config can be run from anywhere.
            std::string path(const Entry &entry) const
            {
                if (entry.value.empty())
                    fail(entry, "a file path (relative to the config file)");
                fs::path file(entry.value);
                if (file.is_relative())
                    file = fs::absolute(fs::path(path_)).parent_path() / file;
                file = file.lexically_normal();
                // The error-code overload: the throwing one aborts the tool on a name too long for the system.
                boost::system::error_code error;
                const fs::file_status status = fs::status(file, error);
                if (fs::is_regular_file(status))
                    return file.string();
                std::string problem = "does not exist";
                if (fs::is_directory(status))
                    problem = "is a directory";
                else if (error && error != boost::system::errc::no_such_file_or_directory)
                    problem = "cannot be read (" + error.message() + ")";
                fail(entry, "an existing file; '" + file.string() + "' " + problem);
            }

        private:
            std::string path_;
        };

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
        // An ifstream opens a directory without complaint and reads nothing: a wrong path would look like an
        // empty config.
        boost::system::error_code error;
        if (fs::is_directory(path, error))
            throw InputError(path, "", "a readable benchmark config file (this is a directory)");
        std::ifstream in(path);
        if (!in)
            throw InputError(path, "", "a readable benchmark config file");
        std::stringstream text;
        text << in.rdbuf();
        return parseBenchmarkConfig(text.str(), path);
    }

    BenchmarkConfig parseBenchmarkConfig(const std::string &text, const std::string &path)
    {
        if (isOmplAppConfig(text))
            return fromOmplApp(text, path);
        const Reader reader(path);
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
                    config.robot = reader.path(entry);
                else if (entry.key == "srdf")
                    config.srdf = entry.value.empty() ? "" : reader.path(entry);
                else if (entry.key == "scene")
                    config.scene = reader.path(entry);
                else if (entry.key == "request")
                    config.request = reader.path(entry);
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
                        known += (known.empty() ? "" : ", ") + lower(name);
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
