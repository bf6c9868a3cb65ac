#pragma once

#include <functional>
#include <memory>
#include <optional>
#include <ostream>
#include <string>
#include <tuple>
#include <vector>

#include <ompl/base/Planner.h>

#include "benchmark_config.h"
#include "burstar/problem/omplapp_problem.h"
#include "burstar/problem/planning_problem.h"

namespace burstar::bench
{
    /// A config made ready to run: the problem that every planner shares (one SimpleSetup, one
    /// SpaceInformation, one validity checker, one motion-validation resolution), the planner instances with
    /// their parameters set, and the experiment parameters of the log.
    class Experiment
    {
    public:
        /// Loads the problem (its robot's meshes found with robotLoading) and allocates, configures and sets up
        /// every planner. A bad file, an unknown planner parameter or a value a planner rejects is an InputError
        /// naming the config line and key.
        explicit Experiment(BenchmarkConfig config, const RobotLoadOptions &robotLoading = {});

        const BenchmarkConfig &config() const
        {
            return config_;
        }
        /// The robot-and-scene problem; empty (no setup) for an OMPL.app config, see rigidProblem().
        const PlanningProblem &problem() const
        {
            return problem_;
        }
        /// The OMPL.app problem of an OMPL.app config (BenchmarkConfig::omplApp); empty otherwise.
        const OmplAppProblem &rigidProblem() const
        {
            return rigid_;
        }
        /// The problem every planner runs on, of either kind.
        ompl::geometric::SimpleSetup &setup() const
        {
            return config_.omplApp ? *rigid_.setup : *problem_.setup;
        }
        const std::vector<ompl::base::PlannerPtr> &planners() const
        {
            return planners_;
        }
        /// (name, type, value) triples for Benchmark::addExperimentParameter: dof, edge_resolution_deg and,
        /// when every ARA* instance shares one, primitive_length_deg.
        const std::vector<std::tuple<std::string, std::string, std::string>> &parameters() const
        {
            return parameters_;
        }

    private:
        BenchmarkConfig config_;
        PlanningProblem problem_;
        OmplAppProblem rigid_;
        std::vector<ompl::base::PlannerPtr> planners_;
        std::vector<std::tuple<std::string, std::string, std::string>> parameters_;
    };

    struct RunnerOptions
    {
        std::string outputDir{"bench_results"};
        std::optional<unsigned> runCount;  ///< overrides every config's run_count
        /// This process runs the runs r of run_count with r % shardCount == shardIndex (0-based).
        unsigned shardIndex{0};
        unsigned shardCount{1};
        /// Appended to every log's setup text (burstar version, commit), so that it lands in the database.
        std::string provenance;
        /// Polled between runs; true stops the benchmark after the current run with everything finished kept.
        std::function<bool()> stopRequested;
        std::ostream *progress{nullptr};  ///< where progress lines go (nullptr: quiet)
        bool progressIsTerminal{false};   ///< rewrite one status line instead of printing a line now and then
        double checkpointSeconds{30.0};   ///< rewrite the current log at most this often during an experiment
    };

    struct RunSummary
    {
        std::vector<std::string> logs;  ///< every log written, complete or not
        std::size_t runs{0};
        bool interrupted{false};
        double seconds{0.0};
    };

    /// The run indices of run_count that shard shardIndex of shardCount runs: shardIndex, shardIndex +
    /// shardCount, ...
    std::vector<unsigned> shardRuns(unsigned runCount, unsigned shardIndex, unsigned shardCount);

    /// outputDir/<config file stem>.log, or <stem>.shard<K>of<N>.log when the study is split.
    std::string logFilePath(const BenchmarkConfig &config, const RunnerOptions &options);

    /// Runs the experiments one after the other. Every planner run is an ompl::tools::Benchmark of its own
    /// (one planner, one run) whose result is merged into the experiment's log: the planners take turns (run
    /// i of every planner before run i+1, so drifts of the machine hit all alike), a stop request loses no
    /// finished run, and shards pick their run indices. Logs are rewritten now and then and at the end of
    /// every experiment.
    RunSummary runExperiments(const std::vector<std::unique_ptr<Experiment>> &experiments,
                              const RunnerOptions &options);

    /// Debian's OMPL 1.5.2 writes "OMPL version " with an empty version; the first line becomes
    /// "OMPL version 1.5.2" (from the version macros). Leaves a correct line alone.
    void mendVersionLine(const std::string &logFile);

    /// The ompl_benchmark_statistics executable: $BURSTAR_OMPL_BENCHMARK_STATISTICS, /usr/bin's, or PATH's.
    std::string benchmarkStatisticsTool();

    /// Adds the logs to database (ompl_benchmark_statistics -a: an existing database is kept and extended),
    /// mending each log's version line first. Holds an exclusive lock on database + ".lock" so that
    /// processes sharing an output directory import one at a time. The tool's output goes to transcript.
    /// Throws std::runtime_error if the tool fails.
    void importLogs(const std::string &database, const std::vector<std::string> &logs, const std::string &transcript);

    /// Runs a program (argv[0] looked up on PATH) and waits. Its stdout and stderr go to outputFile (appended)
    /// if not empty, else to ours; with captured, stdout is collected there instead. Returns the exit status,
    /// 127 if it could not be started, 128 + N if killed by signal N.
    int runProgram(const std::vector<std::string> &argv, const std::string &outputFile = "",
                   std::string *captured = nullptr);
}  // namespace burstar::bench
