// burstar bench: head-to-head OMPL benchmark runs from .cfg files, the ompl_benchmark_statistics database and
// the report; burstar report: the database and report again from the logs of an output directory.
#include <unistd.h>

#include <algorithm>
#include <atomic>
#include <cerrno>
#include <csignal>
#include <cstdlib>
#include <cstring>
#include <fstream>
#include <iostream>
#include <map>
#include <set>
#include <string>
#include <vector>

#include <boost/filesystem.hpp>
#include <ompl/base/ProblemDefinition.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>

#include "benchmark_config.h"
#include "benchmark_runner.h"
#include "burstar/error.h"
#include "burstar/planner_registry.h"
#include "burstar/problem/omplapp_problem.h"
#include "commands.h"
#include "options.h"
#include "rigid_body_svg.h"

namespace fs = boost::filesystem;

namespace burstar::cli
{
    namespace
    {
        // Interrupted, but every finished run was saved: the shell's convention for SIGINT.
        constexpr int kExitInterrupted = 130;
        // The logs are written but the database import or the report failed.
        constexpr int kExitToolFailed = 4;

        const char *const kBenchUsage =
            "usage: burstar bench CONFIG.cfg [CONFIG.cfg ...] [--runs N] [--out DIR] [--shard K/N]\n"
            "                     [--no-db] [--no-report] [--seed S] [--dry-run] [--verbose]\n"
            "                     [--package-path DIR[:DIR...]]\n"
            "\n"
            "Runs each config (OMPL.app benchmark .cfg layout; docs/benchmark.md lists the keys) as one\n"
            "experiment; OMPL.app's own problem files (a [problem] world = mesh: configs/omplapp/) are read\n"
            "unchanged, their planners burstar does not have skipped with a message. Each runs\n"
            "with ompl::tools::Benchmark: every planner on the same problem, validity checker and\n"
            "motion resolution, taking turns run by run. Writes DIR/<config>.log (OMPL's log format), adds the\n"
            "logs to DIR/results.db with ompl_benchmark_statistics -a, and writes DIR/report.md and plots.\n"
            "\n"
            "options:\n"
            "  --runs N      runs per planner, overriding every config's run_count\n"
            "  --out DIR     output directory (default bench_results)\n"
            "  --shard K/N   run only the runs K, K+N, K+2N, ... of run_count (K is 0-based, 0 <= K < N);\n"
            "                logs are named <config>.shardKofN.log and merge in one database\n"
            "  --no-db       write the logs only (for shards sharing a directory: then burstar report DIR\n"
            "                --rebuild once all are done)\n"
            "  --no-report   import into the database but skip report.md and the plots\n"
            "  --seed S      OMPL's random seed (S + K for shard K); default: OMPL picks one\n"
            "  --dry-run     load and check every config, print what would run, and stop\n"
            "  --verbose     keep OMPL's informational messages\n"
            "  --package-path DIR[:DIR...]\n"
            "                directories to find the packages of package://NAME/... mesh names in\n"
            "                (repeatable; searched before ROS_PACKAGE_PATH)\n"
            "  --help        this text\n"
            "\n"
            "Progress goes to stderr. SIGINT or SIGTERM stops after the current run and still writes the log,\n"
            "database and report (exit 130); a second one quits at once (logs saved so far are kept).\n"
            "Exit codes: 0 done, 1 bad config, 2 usage, 4 database import or report failed, 130 interrupted.\n";

        const char *const kReportUsage =
            "usage: burstar report DIR [--rebuild]\n"
            "\n"
            "Writes DIR/report.md and DIR/plots/*.png from DIR/results.db (bench/report.py).\n"
            "\n"
            "options:\n"
            "  --rebuild   first build DIR/results.db afresh from every DIR/*.log (e.g. after sharded runs\n"
            "              with --no-db, or to drop runs whose logs were removed)\n"
            "  --help      this text\n";

        std::atomic<int> stopSignal{0};

        extern "C" void onStopSignal(int signal)
        {
            if (stopSignal.exchange(signal) != 0)
            {
                // The second request: leave now, as the user expects from a second Ctrl-C.
                std::signal(signal, SIG_DFL);
                std::raise(signal);
                return;
            }
            const char message[] = "\nburstar bench: stopping after the current run (again to quit now)\n";
            [[maybe_unused]] const ssize_t written = ::write(STDERR_FILENO, message, sizeof message - 1);
        }

        // Catches SIGINT and SIGTERM (Slurm's scancel and time limit) while it lives.
        class StopSignals
        {
        public:
            StopSignals()
            {
                struct sigaction action = {};
                action.sa_handler = onStopSignal;
                sigemptyset(&action.sa_mask);
                sigaction(SIGINT, &action, &previousInterrupt_);
                sigaction(SIGTERM, &action, &previousTerminate_);
            }
            ~StopSignals()
            {
                sigaction(SIGINT, &previousInterrupt_, nullptr);
                sigaction(SIGTERM, &previousTerminate_, nullptr);
            }

        private:
            struct sigaction previousInterrupt_ = {};
            struct sigaction previousTerminate_ = {};
        };

        unsigned parseCount(const std::string &option, const std::string &text, unsigned minimum)
        {
            char *stop = nullptr;
            errno = 0;
            const unsigned long value = std::strtoul(text.c_str(), &stop, 10);
            if (text.empty() || text[0] == '-' || *stop != '\0' || errno == ERANGE || value < minimum ||
                value > 100'000'000ul)
                throw UsageError(option + ": expected a whole number >= " + std::to_string(minimum) + ", got '" +
                                 text + "'");
            return static_cast<unsigned>(value);
        }

        std::string sourceDir()
        {
            return BURSTAR_SOURCE_DIR;
        }

        std::string python()
        {
            // Debian's matplotlib and numpy belong to the system interpreter, not to whatever python3 is first
            // on PATH (a virtualenv, conda).
            return fs::exists("/usr/bin/python3") ? "/usr/bin/python3" : "python3";
        }

        std::string provenance()
        {
            return std::string("burstar version: ") + BURSTAR_VERSION + "\nburstar commit: " + buildCommit() +
                   "\nburstar source: " + sourceDir();
        }

        // The report script: beside the installed tool (PREFIX/share/burstar), else in the source tree the tool
        // was built from.
        fs::path reportScript()
        {
            boost::system::error_code error;
            const fs::path executable = fs::read_symlink("/proc/self/exe", error);
            if (!error)
            {
                const fs::path installed = executable.parent_path().parent_path() / BURSTAR_INSTALL_DATADIR /
                                           "burstar" / "report.py";
                if (fs::exists(installed, error))
                    return installed;
            }
            return fs::path(sourceDir()) / "bench" / "report.py";
        }

        int writeReport(const std::string &outputDir)
        {
            const std::string script = reportScript().string();
            if (!fs::exists(script))
            {
                std::cerr << "burstar: the report script " << script << " is missing\n";
                return kExitToolFailed;
            }
            // The report's own provenance line: the commit this tool was built from, not the source tree's now.
            ::setenv("BURSTAR_COMMIT", buildCommit(), 1);
            const int status = bench::runProgram({python(), script, outputDir});
            if (status != 0)
            {
                std::cerr << "burstar: " << script << " failed (exit " << status << ")\n";
                return kExitToolFailed;
            }
            return kExitOk;
        }

        // OMPL.app's SE(2) problems get a top view for the report: one more BurARAstar run (its defaults, stopping
        // at the first solution, within the experiment's time limit) on the experiment's own problem, apart from
        // the benchmark's runs, whose paths OMPL's Benchmark does not keep. Drawn as plots/NAME_topview.svg, which
        // report.py shows.
        void drawTopViews(const std::vector<std::unique_ptr<bench::Experiment>> &experiments,
                          const std::string &outputDir)
        {
            for (const auto &experiment : experiments)
            {
                const bench::BenchmarkConfig &config = experiment->config();
                if (!config.omplApp || experiment->rigidProblem().config.spatial)
                    continue;
                const OmplAppProblem &problem = experiment->rigidProblem();
                const ompl::base::SpaceInformationPtr &si = problem.setup->getSpaceInformation();
                // A problem definition of its own: the benchmark's keeps its objective and its last run's paths.
                auto pdef = std::make_shared<ompl::base::ProblemDefinition>(si);
                pdef->addStartState(problem.setup->getProblemDefinition()->getStartState(0));
                pdef->setGoal(problem.setup->getGoal());
                const ompl::base::PlannerPtr planner = allocatePlanner("BurARAstar", si);
                planner->params().setParam("repair_time", "0");
                planner->setProblemDefinition(pdef);
                const ompl::base::PlannerStatus status = planner->solve(config.timeLimit);
                const auto *path = status == ompl::base::PlannerStatus::EXACT_SOLUTION ?
                                       pdef->getSolutionPath()->as<ompl::geometric::PathGeometric>() :
                                       nullptr;
                const std::vector<std::string> header{
                    config.name + ": one BurARAstar run (defaults, repair_time 0) apart from the benchmark's: " +
                        status.asString(),
                    "top view (x right, y up); robot at start (green), goal (red) and along the path"};
                const fs::path file = fs::path(outputDir) / "plots" / (config.name + "_topview.svg");
                boost::system::error_code error;
                fs::create_directories(file.parent_path(), error);
                std::ofstream out(file.string());
                if (!(out << renderRigidBodySvg(problem, path, header)))
                    std::cerr << "burstar bench: could not write " << file.string() << "\n";
            }
        }
    }  // namespace

    int runBench(int argc, char **argv)
    {
        std::vector<std::string> configFiles;
        bench::RunnerOptions options;
        bool importDatabase = true;
        bool report = true;
        bool verbose = false;
        bool dryRun = false;
        bool haveSeed = false;
        unsigned long seed = 0;
        std::vector<std::string> packagePaths;
        for (int i = 1; i < argc; ++i)
        {
            const std::string arg = argv[i];
            const auto value = [&]() -> std::string {
                if (i + 1 >= argc)
                    throw UsageError(arg + " needs a value (see burstar bench --help)");
                return argv[++i];
            };
            if (arg == "--help" || arg == "-h")
            {
                std::cout << kBenchUsage;
                return kExitOk;
            }
            else if (arg == "--runs")
                options.runCount = parseCount(arg, value(), 1);
            else if (arg == "--out")
                options.outputDir = value();
            else if (arg == "--shard")
            {
                const std::string text = value();
                const auto slash = text.find('/');
                if (slash == std::string::npos)
                    throw UsageError("--shard: expected K/N (K 0-based, 0 <= K < N), got '" + text + "'");
                options.shardIndex = parseCount(arg, text.substr(0, slash), 0);
                options.shardCount = parseCount(arg, text.substr(slash + 1), 1);
                if (options.shardIndex >= options.shardCount)
                    throw UsageError("--shard: K is 0-based and must be below N, got '" + text + "'");
            }
            else if (arg == "--no-db")
                importDatabase = false;
            else if (arg == "--no-report")
                report = false;
            else if (arg == "--seed")
            {
                seed = parseCount(arg, value(), 1);
                haveSeed = true;
            }
            else if (arg == "--verbose")
                verbose = true;
            else if (arg == "--dry-run")
                dryRun = true;
            else if (arg == "--package-path")
                packagePaths.push_back(value());
            else if (!arg.empty() && arg[0] == '-')
                throw UsageError("unknown option '" + arg + "' (see burstar bench --help)");
            else
                configFiles.push_back(arg);
        }
        if (configFiles.empty())
            throw UsageError("no config file given (see burstar bench --help)");

        // OMPL's RNG takes a seed only before its first generator exists, i.e. before any planner is made.
        if (haveSeed)
            ompl::RNG::setSeed(static_cast<std::uint_fast32_t>(seed + options.shardIndex));
        if (!verbose)
            ompl::msg::setLogLevel(ompl::msg::LOG_WARN);

        // Everything is loaded and checked first: a typo in the last config must not wait for hours of runs.
        std::vector<std::unique_ptr<bench::Experiment>> experiments;
        std::map<std::string, std::string> logOwner;
        for (const std::string &file : configFiles)
        {
            bench::BenchmarkConfig config = bench::loadBenchmarkConfig(file);
            // OMPL.app's files list planners burstar does not have (aps, cforest): said, not fatal, so that
            // they run unchanged.
            for (const std::string &skipped : config.skippedPlanners)
                std::cerr << "burstar bench: " << skipped << "\n";
            for (const std::string &ignored : config.ignoredKeys)
                std::cerr << "burstar bench: " << ignored << "\n";
            auto experiment = std::make_unique<bench::Experiment>(std::move(config), robotLoadOptions(packagePaths));
            const std::string log = bench::logFilePath(experiment->config(), options);
            const auto [owner, fresh] = logOwner.emplace(log, file);
            if (!fresh)
                throw InputError(file, "", "a config file name of its own: " + owner->second +
                                               " writes the same log " + log);
            experiments.push_back(std::move(experiment));
        }

        if (dryRun)
        {
            double longest = 0.0;
            std::size_t runs = 0;
            for (const auto &experiment : experiments)
            {
                const bench::BenchmarkConfig &config = experiment->config();
                const std::size_t count =
                    bench::shardRuns(options.runCount.value_or(config.runCount), options.shardIndex,
                                     options.shardCount).size();
                std::cout << config.file << ": " << config.name << ", " << count << " runs x {";
                for (std::size_t p = 0; p < experiment->planners().size(); ++p)
                    std::cout << (p ? ", " : "") << experiment->planners()[p]->getName();
                std::cout << "}, at most " << config.timeLimit << " s per run -> "
                          << bench::logFilePath(config, options) << "\n";
                runs += count * experiment->planners().size();
                longest += count * experiment->planners().size() * config.timeLimit;
            }
            std::cout << experiments.size() << " experiments, " << runs << " runs, at most " << longest / 3600.0
                      << " hours (every run to its time limit)\n";
            return kExitOk;
        }

        // An output directory that cannot be made is the user's to fix (exit 1), found before the first run.
        boost::system::error_code directoryError;
        fs::create_directories(options.outputDir, directoryError);
        if (directoryError || ::access(options.outputDir.c_str(), W_OK) != 0)
            throw InputError(options.outputDir, "--out",
                             "a directory that can be created and written" +
                                 (directoryError ? " (" + directoryError.message() + ")" : std::string()));

        options.provenance = provenance();
        options.progress = &std::cerr;
        options.progressIsTerminal = ::isatty(STDERR_FILENO) != 0;
        stopSignal = 0;
        options.stopRequested = [] { return stopSignal.load() != 0; };

        bench::RunSummary summary;
        try
        {
            const StopSignals signals;
            summary = bench::runExperiments(experiments, options);
        }
        catch (const std::runtime_error &e)
        {
            // Not the input's fault (a full disk, a broken OMPL run): the logs written so far stay.
            std::cerr << "burstar bench: " << e.what() << "\n";
            return kExitToolFailed;
        }
        std::cerr << "burstar bench: " << summary.runs << " runs in " << summary.seconds << " s"
                  << (summary.interrupted ? " (interrupted)" : "") << "; " << summary.logs.size() << " log"
                  << (summary.logs.size() == 1 ? "" : "s") << " in " << options.outputDir << "\n";

        int status = summary.interrupted ? kExitInterrupted : kExitOk;
        if (!importDatabase)
            return status;
        const std::string database = (fs::path(options.outputDir) / "results.db").string();
        try
        {
            bench::importLogs(database, summary.logs, (fs::path(options.outputDir) / "import.out").string());
        }
        catch (const std::exception &e)
        {
            std::cerr << "burstar bench: " << e.what() << "\n";
            return kExitToolFailed;
        }
        if (!fs::exists(database))
        {
            std::cerr << "burstar bench: no run finished: no database, no report\n";
            return status;
        }
        std::cerr << "burstar bench: database " << database << "\n";
        if (report)
        {
            if (!summary.interrupted)
                drawTopViews(experiments, options.outputDir);
            if (writeReport(options.outputDir) != kExitOk)
                return kExitToolFailed;
            std::cerr << "burstar bench: report " << (fs::path(options.outputDir) / "report.md").string() << "\n";
        }
        return status;
    }

    int runReport(int argc, char **argv)
    {
        std::string outputDir;
        bool rebuild = false;
        for (int i = 1; i < argc; ++i)
        {
            const std::string arg = argv[i];
            if (arg == "--help" || arg == "-h")
            {
                std::cout << kReportUsage;
                return kExitOk;
            }
            else if (arg == "--rebuild")
                rebuild = true;
            else if (!arg.empty() && arg[0] == '-')
                throw UsageError("unknown option '" + arg + "' (see burstar report --help)");
            else if (outputDir.empty())
                outputDir = arg;
            else
                throw UsageError("one directory only (see burstar report --help)");
        }
        if (outputDir.empty())
            throw UsageError("no directory given (see burstar report --help)");
        if (!fs::is_directory(outputDir))
            throw InputError(outputDir, "", "a directory written by burstar bench");

        const fs::path database = fs::path(outputDir) / "results.db";
        if (rebuild)
        {
            std::vector<std::string> logs;
            for (const auto &entry : fs::directory_iterator(outputDir))
                if (entry.path().extension() == ".log")
                    logs.push_back(entry.path().string());
            std::sort(logs.begin(), logs.end());
            if (logs.empty())
                throw InputError(outputDir, "", "benchmark logs (*.log) to rebuild the database from");
            // Built beside the old database and moved over it, so that a failed import loses nothing.
            const std::string fresh = database.string() + ".new";
            fs::remove(fresh);
            try
            {
                bench::importLogs(fresh, logs, (fs::path(outputDir) / "import.out").string());
            }
            catch (const std::exception &e)
            {
                std::cerr << "burstar report: " << e.what() << "\n";
                return kExitToolFailed;
            }
            fs::rename(fresh, database);
            fs::remove(fresh + ".lock");
            std::cerr << "burstar report: " << database.string() << " rebuilt from " << logs.size() << " logs\n";
        }
        if (!fs::exists(database))
            throw InputError(database.string(), "", "a database (run burstar bench, or burstar report DIR --rebuild)");
        const int status = writeReport(outputDir);
        if (status == kExitOk)
            std::cerr << "burstar report: " << (fs::path(outputDir) / "report.md").string() << "\n";
        return status;
    }
}  // namespace burstar::cli
