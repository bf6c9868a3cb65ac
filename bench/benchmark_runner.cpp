#include "benchmark_runner.h"

#include <fcntl.h>
#include <sys/file.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <iomanip>
#include <limits>
#include <map>
#include <set>
#include <sstream>
#include <stdexcept>

#include <boost/filesystem.hpp>
#include <ompl/base/objectives/PathLengthOptimizationObjective.h>
#include <ompl/config.h>
#include <ompl/tools/benchmark/Benchmark.h>
#include <ompl/tools/benchmark/MachineSpecs.h>
#include <ompl/util/Exception.h>
#include <ompl/util/RandomNumbers.h>

#include "burstar/error.h"
#include "burstar/planner_registry.h"
#include "burstar/planners/arastar_planner.h"

namespace fs = boost::filesystem;
namespace ob = ompl::base;
namespace ot = ompl::tools;

namespace burstar::bench
{
    namespace
    {
        constexpr double kDegree = 3.14159265358979323846 / 180.0;

        std::string omplVersion()
        {
            return std::to_string(OMPL_MAJOR_VERSION) + "." + std::to_string(OMPL_MINOR_VERSION) + "." +
                   std::to_string(OMPL_PATCH_VERSION);
        }

        std::string formatNumber(double value)
        {
            std::ostringstream out;
            out << std::setprecision(10) << std::round(value * 1e6) / 1e6;
            return out.str();
        }

        std::string at(const std::string &file, int line)
        {
            return file + ":" + std::to_string(line);
        }

        std::string joined(const std::vector<std::string> &names)
        {
            std::string all;
            for (const std::string &name : names)
                all += (all.empty() ? "" : ", ") + name;
            return all;
        }

        // The experiment data of the log is Benchmark's protected member: this subclass is the log that the
        // single-run benchmarks are merged into, written with OMPL's own saveResultsToStream.
        class ExperimentLog : public ot::Benchmark
        {
        public:
            ExperimentLog(ompl::geometric::SimpleSetup &setup, const std::string &name) : Benchmark(setup, name)
            {
            }

            CompleteExperiment &data()
            {
                return exp_;
            }
        };

        std::string mendedVersion(std::string text)
        {
            const std::string prefix = "OMPL version";
            const auto end = text.find('\n');
            const std::string first = text.substr(0, end);
            if (first.compare(0, prefix.size(), prefix) != 0)
                return text;
            const std::string rest = first.substr(prefix.size());
            if (rest.find_first_not_of(" \t\r") != std::string::npos)
                return text;
            return prefix + " " + omplVersion() + (end == std::string::npos ? "" : text.substr(end));
        }

        void writeFileAtomically(const std::string &path, const std::string &text)
        {
            const std::string temporary = path + ".tmp";
            {
                std::ofstream out(temporary, std::ios::binary | std::ios::trunc);
                out << text;
                out.flush();
                if (!out)
                    throw std::runtime_error("cannot write " + temporary);
            }
            // A reader or a killed run never sees half a log.
            if (std::rename(temporary.c_str(), path.c_str()) != 0)
                throw std::runtime_error("cannot rename " + temporary + " to " + path + ": " + std::strerror(errno));
        }

        void writeLog(const ExperimentLog &log, const std::string &path)
        {
            std::ostringstream text;
            if (!log.saveResultsToStream(text))
                return;  // no finished run yet: nothing to keep
            writeFileAtomically(path, mendedVersion(text.str()));
        }

        std::string clock(double seconds)
        {
            if (!std::isfinite(seconds) || seconds < 0.0)
                return "?";
            const long total = std::lround(seconds);
            char buffer[32];
            std::snprintf(buffer, sizeof buffer, "%ld:%02ld:%02ld", total / 3600, (total / 60) % 60, total % 60);
            return buffer;
        }

        using SteadyClock = std::chrono::steady_clock;

        double since(SteadyClock::time_point start)
        {
            return std::chrono::duration<double>(SteadyClock::now() - start).count();
        }

        // Status lines on the terminal: the experiment, the run, elapsed and estimated time left. The estimate
        // is the mean wall time per run so far times the runs left: planners take turns, so the mix of fast
        // and slow planners in the mean is the mix still to come.
        class Progress
        {
        public:
            Progress(std::ostream *out, bool terminal, std::size_t totalRuns)
              : out_(out), terminal_(terminal), totalRuns_(totalRuns), start_(SteadyClock::now())
            {
            }

            void beforeRun(const std::string &experiment, std::size_t experimentIndex, std::size_t experiments,
                           const std::string &planner, std::size_t run, std::size_t runs)
            {
                if (!out_)
                    return;
                const double elapsed = since(start_);
                // A terminal line can be rewritten often; a log file (Slurm, nohup) gets a line now and then.
                const double interval = terminal_ ? 0.2 : 15.0;
                const bool newExperiment = experimentIndex != lastExperiment_;
                if (!newExperiment && elapsed - lastPrint_ < interval)
                    return;
                lastPrint_ = elapsed;
                lastExperiment_ = experimentIndex;
                const double left = done_ ? elapsed / done_ * (totalRuns_ - done_) : NAN;
                std::ostringstream line;
                line << "bench [" << experimentIndex + 1 << "/" << experiments << "] " << experiment << ": run "
                     << run << "/" << runs << " " << planner << "  elapsed " << clock(elapsed) << "  left ~"
                     << clock(left) << "  (" << done_ << "/" << totalRuns_ << " runs)";
                if (terminal_)
                    *out_ << "\r\033[K" << line.str() << std::flush;
                else
                    *out_ << line.str() << std::endl;
            }

            void afterRun()
            {
                ++done_;
            }

            void message(const std::string &text)
            {
                if (!out_)
                    return;
                if (terminal_)
                    *out_ << "\r\033[K";
                *out_ << text << std::endl;
            }

        private:
            std::ostream *out_;
            bool terminal_;
            std::size_t totalRuns_;
            std::size_t done_{0};
            SteadyClock::time_point start_;
            double lastPrint_{-1e9};
            std::size_t lastExperiment_{static_cast<std::size_t>(-1)};
        };
    }  // namespace

    Experiment::Experiment(BenchmarkConfig config, const RobotLoadOptions &robotLoading)
      : config_(std::move(config))
    {
        if (config_.omplApp)
            rigid_ = loadOmplAppProblem(config_.file);
        else
        {
            ProblemOptions problemOptions;
            problemOptions.edgeResolution = config_.edgeResolution;
            problemOptions.robot = robotLoading;
            problem_ =
                loadPlanningProblem(config_.robot, config_.srdf, config_.scene, config_.request, problemOptions);
            if (config_.dof && *config_.dof != problem_.robot->dof())
                throw InputError(config_.file, "problem.dof",
                                 std::to_string(*config_.dof) + " joints, but the robot has " +
                                     std::to_string(problem_.robot->dof()));
        }
        ompl::geometric::SimpleSetup &problemSetup = setup();
        const ob::SpaceInformationPtr &si = problemSetup.getSpaceInformation();
        if (config_.stopAtFirstSolution)
        {
            // Path length, as every planner assumes without an objective; a threshold of infinity makes any
            // solution good enough, and the optimizing planners end their solve() on it.
            auto objective = std::make_shared<ob::PathLengthOptimizationObjective>(si);
            objective->setCostThreshold(ob::Cost(std::numeric_limits<double>::infinity()));
            problemSetup.setOptimizationObjective(objective);
        }
        std::map<std::string, int> lineOfName;
        for (const PlannerInstance &instance : config_.planners)
        {
            ob::PlannerPtr planner = allocatePlanner(instance.type, si);
            if (!instance.name.empty())
                planner->setName(instance.name);
            // The request's workspace box for the ARA* planners' voxel field; the config may replace it.
            if (auto *arastar = dynamic_cast<ARAStarPlanner *>(planner.get());
                arastar && !config_.omplApp && !problem_.request.workspace.empty())
                arastar->setWorkspace(problem_.request.workspace);
            bool setOthers = false;
            for (const PlannerParameter &parameter : instance.parameters)
            {
                const std::string where = at(config_.file, parameter.line);
                if (!planner->params().hasParam(parameter.name))
                {
                    std::vector<std::string> known;
                    for (const auto &entry : planner->params().getParams())
                        known.push_back(entry.first);
                    throw InputError(where, parameter.key,
                                     "a parameter of " + instance.type + " (" + joined(known) + "), not '" +
                                         parameter.name + "'");
                }
                // A preset resets the parameters it covers: set after them, it would undo them silently.
                if (parameter.name == "preset" && setOthers)
                    throw InputError(where, parameter.key, "the preset before the other parameters of the "
                                                           "instance (it resets the ones it covers)");
                setOthers = true;
                bool accepted = false;
                try
                {
                    accepted = planner->params().setParam(parameter.name, parameter.value);
                }
                catch (const std::exception &e)
                {
                    throw InputError(where, parameter.key, "a value " + instance.type + " accepts: " + e.what());
                }
                if (!accepted)
                    throw InputError(where, parameter.key,
                                     "a value " + instance.type + " accepts, not '" + parameter.value + "'");
            }
            const auto [previous, fresh] = lineOfName.emplace(planner->getName(), instance.line);
            if (!fresh)
                throw InputError(at(config_.file, instance.line), instance.key,
                                 "a distinct planner name: '" + planner->getName() + "' is also the instance of line " +
                                     std::to_string(previous->second) + " (rename one with " +
                                     instance.key.substr(std::string("planner.").size()) + ".name = ...)");
            planners_.push_back(std::move(planner));
        }

        // Set up now, so that a planner that cannot work on this problem fails before hours of other runs.
        problemSetup.setPlanner(planners_.front());
        for (std::size_t i = 0; i < planners_.size(); ++i)
        {
            try
            {
                if (i == 0)
                    problemSetup.setup();
                planners_[i]->setProblemDefinition(problemSetup.getProblemDefinition());
                if (!planners_[i]->isSetup())
                    planners_[i]->setup();
            }
            catch (const ompl::Exception &e)
            {
                throw InputError(at(config_.file, config_.planners[i].line), config_.planners[i].key,
                                 std::string("a planner that can be set up on this problem: ") + e.what());
            }
        }

        if (config_.omplApp)
        {
            // The space's dimensions (SE2: 3, SE3: 6) and OMPL's validity-checking resolution, a fraction of the
            // space's extent (OMPL.app's problems have no joint-space edge resolution).
            parameters_.emplace_back("dof", "INTEGER", std::to_string(rigid_.checker->dimensions()));
            parameters_.emplace_back("validity_resolution", "REAL",
                                     formatNumber(si->getStateValidityCheckingResolution()));
        }
        else
        {
            parameters_.emplace_back("dof", "INTEGER", std::to_string(problem_.robot->dof()));
            parameters_.emplace_back("edge_resolution_deg", "REAL", formatNumber(config_.edgeResolution / kDegree));
        }
        std::set<double> lengths;
        for (const ob::PlannerPtr &planner : planners_)
            if (const auto *arastar = dynamic_cast<const ARAStarPlanner *>(planner.get()))
                lengths.insert(std::round(arastar->getPrimitiveLength() / kDegree * 1e6) / 1e6);
        // One value describes the experiment only when the ARA* instances agree; otherwise each planner's
        // settings in plannerConfigs hold its own.
        if (lengths.size() == 1)
            parameters_.emplace_back("primitive_length_deg", "REAL", formatNumber(*lengths.begin()));
    }

    std::vector<unsigned> shardRuns(unsigned runCount, unsigned shardIndex, unsigned shardCount)
    {
        std::vector<unsigned> runs;
        for (unsigned run = shardIndex; run < runCount; run += shardCount)
            runs.push_back(run);
        return runs;
    }

    std::string logFilePath(const BenchmarkConfig &config, const RunnerOptions &options)
    {
        std::string name = fs::path(config.file).stem().string();
        if (options.shardCount > 1)
            name += ".shard" + std::to_string(options.shardIndex) + "of" + std::to_string(options.shardCount);
        return (fs::path(options.outputDir) / (name + ".log")).string();
    }

    RunSummary runExperiments(const std::vector<std::unique_ptr<Experiment>> &experiments,
                              const RunnerOptions &options)
    {
        RunSummary summary;
        const auto started = SteadyClock::now();
        fs::create_directories(options.outputDir);

        std::vector<std::vector<unsigned>> runsOf;
        std::size_t totalRuns = 0;
        for (const auto &experiment : experiments)
        {
            const unsigned count = options.runCount.value_or(experiment->config().runCount);
            runsOf.push_back(shardRuns(count, options.shardIndex, options.shardCount));
            totalRuns += runsOf.back().size() * experiment->planners().size();
        }
        Progress progress(options.progress, options.progressIsTerminal, totalRuns);
        const auto stopRequested = [&] { return options.stopRequested && options.stopRequested(); };

        for (std::size_t e = 0; e < experiments.size() && !summary.interrupted; ++e)
        {
            const Experiment &experiment = *experiments[e];
            const BenchmarkConfig &config = experiment.config();
            const std::vector<unsigned> &runs = runsOf[e];
            if (runs.empty())
                continue;  // a shard beyond run_count
            ompl::geometric::SimpleSetup &setup = experiment.setup();
            const std::string logPath = logFilePath(config, options);

            ExperimentLog log(setup, config.name);
            for (const auto &[name, type, value] : experiment.parameters())
                log.addExperimentParameter(name, type, value);
            ot::Benchmark::CompleteExperiment &data = log.data();
            data.maxTime = config.timeLimit;
            data.maxMem = config.memoryLimit;
            data.runCount = 0;
            data.host = ompl::machine::getHostname();
            data.cpuInfo = ompl::machine::getCPUInfo();
            data.seed = ompl::RNG::getSeed();
            data.startTime = ompl::time::now();
            data.planners.resize(experiment.planners().size());
            {
                std::ostringstream info;
                setup.print(info);
                info << std::endl << "Properties of benchmarked planners:" << std::endl;
                for (const ob::PlannerPtr &planner : experiment.planners())
                    planner->printProperties(info);
                info << std::endl << options.provenance << std::endl;
                info << "config " << fs::absolute(config.file).lexically_normal().string() << ":" << std::endl;
                std::ifstream cfg(config.file);
                std::string line;
                while (std::getline(cfg, line))
                    if (line.compare(0, 4, "|>>>") != 0)  // the log's end-of-block marker
                        info << line << std::endl;
                if (options.shardCount > 1)
                    info << "shard " << options.shardIndex << " of " << options.shardCount << " (0-based)"
                         << std::endl;
                data.setupInfo = info.str();
            }

            const ot::Benchmark::Request request(config.timeLimit, config.memoryLimit, 1, config.updateInterval,
                                                 false, false, config.simplify);
            const auto experimentStart = SteadyClock::now();
            auto lastWrite = experimentStart;
            std::size_t runsDone = 0;
            for (std::size_t k = 0; k < runs.size() && !summary.interrupted; ++k)
            {
                for (std::size_t p = 0; p < experiment.planners().size(); ++p)
                {
                    if (stopRequested())
                    {
                        summary.interrupted = true;
                        break;
                    }
                    const ob::PlannerPtr &planner = experiment.planners()[p];
                    ot::Benchmark single(setup, config.name);
                    single.addPlanner(planner);
                    single.setPreRunEvent([&](const ob::PlannerPtr &) {
                        progress.beforeRun(config.name + " (" + fs::path(config.file).filename().string() + ")",
                                           e, experiments.size(), planner->getName(), k + 1, runs.size());
                    });
                    // The run's index in the whole study, so that the runs of merged shards stay apart.
                    const unsigned runIndex = runs[k];
                    single.setPostRunEvent([runIndex](const ob::PlannerPtr &, ot::Benchmark::RunProperties &run) {
                        run["run index INTEGER"] = std::to_string(runIndex);
                    });
                    single.benchmark(request);
                    progress.afterRun();

                    const ot::Benchmark::CompleteExperiment &result = single.getRecordedExperimentData();
                    if (result.planners.empty() || result.planners[0].runs.empty())
                        throw std::runtime_error("ompl::tools::Benchmark recorded no run of " + planner->getName() +
                                                 " on " + config.file + " (see the OMPL messages above)");
                    const ot::Benchmark::PlannerExperiment &one = result.planners[0];
                    ot::Benchmark::PlannerExperiment &merged = data.planners[p];
                    if (merged.name.empty())
                    {
                        merged.name = one.name;
                        merged.common = one.common;
                        merged.progressPropertyNames = one.progressPropertyNames;
                    }
                    merged.runs.push_back(one.runs[0]);
                    if (!one.runsProgressData.empty())
                        merged.runsProgressData.push_back(one.runsProgressData[0]);
                    ++summary.runs;
                    ++runsDone;
                }
                data.runCount = 0;
                for (const auto &planner : data.planners)
                    data.runCount = std::max<unsigned>(data.runCount, planner.runs.size());
                data.totalDuration = since(experimentStart);
                if (since(lastWrite) >= options.checkpointSeconds)
                {
                    // Planners without a run yet would leave an unnamed block: keep only those that ran.
                    if (std::all_of(data.planners.begin(), data.planners.end(),
                                    [](const auto &planner) { return !planner.name.empty(); }))
                        writeLog(log, logPath);
                    lastWrite = SteadyClock::now();
                }
            }

            data.totalDuration = since(experimentStart);
            data.planners.erase(std::remove_if(data.planners.begin(), data.planners.end(),
                                               [](const auto &planner) { return planner.runs.empty(); }),
                                data.planners.end());
            if (!data.planners.empty())
            {
                writeLog(log, logPath);
                summary.logs.push_back(logPath);
                progress.message("bench: " + config.name + " (" + config.file + "): " + std::to_string(runsDone) +
                                 " runs in " + clock(data.totalDuration) + " -> " + logPath);
            }
        }
        summary.seconds = since(started);
        return summary;
    }

    void mendVersionLine(const std::string &logFile)
    {
        std::ifstream in(logFile, std::ios::binary);
        if (!in)
            throw std::runtime_error("cannot read " + logFile);
        std::stringstream text;
        text << in.rdbuf();
        in.close();
        const std::string original = text.str();
        const std::string mended = mendedVersion(original);
        if (mended != original)
            writeFileAtomically(logFile, mended);
    }

    std::string benchmarkStatisticsTool()
    {
        if (const char *configured = std::getenv("BURSTAR_OMPL_BENCHMARK_STATISTICS"))
            if (*configured)
                return configured;
        // Debian's script runs under /usr/bin/python3 (its shebang) with the system's packages.
        if (fs::exists("/usr/bin/ompl_benchmark_statistics"))
            return "/usr/bin/ompl_benchmark_statistics";
        return "ompl_benchmark_statistics";
    }

    void importLogs(const std::string &database, const std::vector<std::string> &logs, const std::string &transcript)
    {
        if (logs.empty())
            return;
        for (const std::string &log : logs)
            mendVersionLine(log);

        const std::string lockPath = database + ".lock";
        const int lock = ::open(lockPath.c_str(), O_CREAT | O_RDWR | O_CLOEXEC, 0644);
        if (lock < 0)
            throw std::runtime_error("cannot open " + lockPath + ": " + std::strerror(errno));
        // SQLite gives up on a database locked for more than a few seconds; one importer at a time avoids that.
        while (::flock(lock, LOCK_EX) != 0 && errno == EINTR)
        {
        }
        std::vector<std::string> argv = {benchmarkStatisticsTool(), "-a", "-d", database};
        argv.insert(argv.end(), logs.begin(), logs.end());
        const int status = runProgram(argv, transcript);
        ::flock(lock, LOCK_UN);
        ::close(lock);
        if (status != 0)
            throw std::runtime_error(argv[0] + " failed (exit " + std::to_string(status) + ") importing into " +
                                     database + "; its output is in " + transcript);
    }

    int runProgram(const std::vector<std::string> &argv, const std::string &outputFile, std::string *captured)
    {
        if (argv.empty())
            return 127;
        int pipeEnds[2] = {-1, -1};
        if (captured && ::pipe(pipeEnds) != 0)
            return 127;
        std::fflush(nullptr);
        const pid_t child = ::fork();
        if (child < 0)
            return 127;
        if (child == 0)
        {
            if (!outputFile.empty())
            {
                const int fd = ::open(outputFile.c_str(), O_WRONLY | O_CREAT | O_APPEND, 0644);
                if (fd >= 0)
                {
                    ::dup2(fd, STDOUT_FILENO);
                    ::dup2(fd, STDERR_FILENO);
                    ::close(fd);
                }
            }
            if (captured)
            {
                ::dup2(pipeEnds[1], STDOUT_FILENO);
                ::close(pipeEnds[0]);
                ::close(pipeEnds[1]);
            }
            std::vector<char *> args;
            for (const std::string &arg : argv)
                args.push_back(const_cast<char *>(arg.c_str()));
            args.push_back(nullptr);
            ::execvp(args[0], args.data());
            ::_exit(127);
        }
        if (captured)
        {
            ::close(pipeEnds[1]);
            char buffer[4096];
            ssize_t n;
            while ((n = ::read(pipeEnds[0], buffer, sizeof buffer)) > 0 || (n < 0 && errno == EINTR))
                if (n > 0)
                    captured->append(buffer, static_cast<std::size_t>(n));
            ::close(pipeEnds[0]);
        }
        int status = 0;
        while (::waitpid(child, &status, 0) < 0)
            if (errno != EINTR)
                return 127;
        if (WIFEXITED(status))
            return WEXITSTATUS(status);
        if (WIFSIGNALED(status))
            return 128 + WTERMSIG(status);
        return 127;
    }
}  // namespace burstar::bench
