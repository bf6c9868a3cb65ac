// Reliability beyond bad input: the same input gives the same answer run after run through the tool; two planners
// solving at once in one process do not disturb each other; the time limit and the state budget stop a search
// cleanly; an interrupted benchmark keeps every finished run in its log and its database.

#include <signal.h>

#include <chrono>
#include <limits>
#include <cstdio>
#include <fstream>
#include <future>
#include <regex>
#include <string>
#include <thread>
#include <vector>

#include <boost/filesystem.hpp>
#include <gtest/gtest.h>
#include <ompl/base/PlannerTerminationCondition.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/util/Console.h>

#include "burstar/planners/bur_arastar.h"
#include "burstar/planners/lattice_arastar.h"
#include "burstar/problem/planning_problem.h"
#include "cli_runner.h"
#include "config_problems.h"

namespace fs = boost::filesystem;
namespace ob = ompl::base;
namespace og = ompl::geometric;
using namespace burstar_test;

namespace
{

    std::vector<std::string> planArguments(int dof, int scene)
    {
        return {"plan",      "--robot",   planarRobotFile(dof),
                "--scene",   planarScenarioFile(dof, "scene", scene),
                "--request", planarScenarioFile(dof, "request", scene)};
    }

    class ScratchDirectory
    {
    public:
        ScratchDirectory()
        {
            char pattern[] = "/tmp/burstar_reliability_XXXXXX";
            if (::mkdtemp(pattern))
                path_ = pattern;
        }
        ~ScratchDirectory()
        {
            if (!path_.empty() && !::testing::Test::HasFailure())
                fs::remove_all(path_);
            else if (!path_.empty())
                std::cerr << "test files kept in " << path_ << "\n";
        }
        const std::string &path() const { return path_; }

    private:
        std::string path_;
    };

    /// The JSON of `burstar plan` without its one measured time.
    std::string withoutTimes(const std::string &json)
    {
        return std::regex_replace(json, std::regex("\"(first_solution|guide|search_solution)_time\": [^,\\n]*"),
                                  "\"$1_time\": T");
    }

    /// What a planner's solve gives that must not depend on anything but its input.
    struct Outcome
    {
        ob::PlannerStatus::StatusType status{ob::PlannerStatus::UNKNOWN};
        std::vector<std::vector<double>> path;
        std::uint64_t expansions{0};
        std::uint64_t firstSolutionExpansions{0};
        double epsilon{0.0};
        double cost{0.0};

        bool operator==(const Outcome &other) const
        {
            return status == other.status && path == other.path && expansions == other.expansions &&
                   firstSolutionExpansions == other.firstSolutionExpansions && epsilon == other.epsilon &&
                   cost == other.cost;
        }
    };

    /// Loads the scenario afresh and solves it with BurARAstar, to epsilon 1 or (repair time 0) to the first
    /// solution, well within the time limit, so that the clock cannot cut the search short at a different place
    /// each time.
    Outcome solveScenario(int dof, int scene, double primitiveDegrees, double repairTime)
    {
        burstar::PlanningProblem problem = loadPlanar(dof, scene);
        auto planner = std::make_shared<burstar::BurARAstar>(problem.setup->getSpaceInformation());
        planner->setEpsilon(10.0);
        planner->setPrimitiveLength(primitiveDegrees * M_PI / 180.0);
        planner->setRepairTime(repairTime);
        // The joint-distance heuristic, for searches long enough (a good part of a second) to overlap.
        planner->setHeuristic("joint");
        problem.setup->setPlanner(planner);
        problem.setup->setup();
        Outcome outcome;
        outcome.status = problem.setup->solve(ob::timedPlannerTerminationCondition(120.0));
        outcome.expansions = planner->expansions();
        outcome.firstSolutionExpansions = planner->firstSolutionExpansions();
        outcome.epsilon = planner->currentEpsilon();
        outcome.cost = planner->bestCost();
        if (problem.setup->haveExactSolutionPath())
            for (const ob::State *state : problem.setup->getSolutionPath().getStates())
                outcome.path.push_back(problem.checker->jointMap().toVector(state));
        return outcome;
    }

    std::string sqlite(const std::string &database, const std::string &query)
    {
        std::string text;
        const std::string command = "sqlite3 -batch -noheader '" + database + "' '" + query + "'";
        FILE *pipe = ::popen(command.c_str(), "r");
        if (!pipe)
            return text;
        char buffer[256];
        while (std::fgets(buffer, sizeof buffer, pipe))
            text += buffer;
        ::pclose(pipe);
        while (!text.empty() && (text.back() == '\n' || text.back() == '\r'))
            text.pop_back();
        return text;
    }

    /// The "N runs" lines of an OMPL benchmark log: for each planner its runs, then its runs' progress samples.
    std::vector<int> runCountsInLog(const std::string &log)
    {
        std::vector<int> counts;
        std::ifstream in(log);
        std::string line;
        const std::regex runs("^([0-9]+) runs$");
        std::smatch match;
        while (std::getline(in, line))
            if (std::regex_match(line, match, runs))
                counts.push_back(std::stoi(match[1]));
        return counts;
    }
}  // namespace

class Reliability : public ::testing::Test
{
protected:
    void SetUp() override { ompl::msg::setLogLevel(ompl::msg::LOG_ERROR); }
};

TEST_F(Reliability, PlanTwiceGivesTheSameJsonExceptTimes)
{
    // The planners' default settings (the experience heuristic draws its guide path from a seeded generator),
    // run to epsilon 1 well within the time limit.
    struct Case
    {
        std::string planner;
        int dof;
        std::string primitiveLength;
    };
    for (const Case &run : {Case{"BurARAstar", 2, "0.0698"}, Case{"LatticeARAstar", 2, "0.0698"},
                            Case{"BurARAstar", 7, "0.1396"}})
    {
        SCOPED_TRACE(run.planner + " " + std::to_string(run.dof) + " DoF");
        std::vector<std::string> arguments = planArguments(run.dof, run.dof == 2 ? 3 : 1);
        arguments.insert(arguments.end(), {"--planner", run.planner, "--set", "primitive_length=" + run.primitiveLength,
                                           "--time", "60"});
        const CliResult first = runCliIn("", arguments);
        const CliResult second = runCliIn("", arguments);
        ASSERT_EQ(first.exitCode, 0) << first.err;
        ASSERT_EQ(second.exitCode, 0) << second.err;
        EXPECT_NE(first.out.find("\"final_epsilon\": 1"), std::string::npos) << "not run to epsilon 1:\n"
                                                                               << first.out;
        EXPECT_EQ(withoutTimes(first.out), withoutTimes(second.out));
    }
}

TEST_F(Reliability, WarmupRunsLeaveTheTimedRunAsItWouldBeAlone)
{
    // The warm-ups run with other seeds and are forgotten: the timed run's path and counts are those of a plan
    // without them (a leaked seed, counter or solution would change them).
    std::vector<std::string> arguments = planArguments(7, 2);
    arguments.insert(arguments.end(), {"--set", "repair_time=0", "--set", "seed=3", "--time", "60"});
    std::vector<std::string> warm = arguments;
    warm.insert(warm.end(), {"--warmup", "2"});
    const CliResult alone = runCliIn("", arguments);
    const CliResult warmed = runCliIn("", warm);
    ASSERT_EQ(alone.exitCode, 0) << alone.err;
    ASSERT_EQ(warmed.exitCode, 0) << warmed.err;
    EXPECT_EQ(withoutTimes(alone.out), withoutTimes(warmed.out));

    for (const std::string bad : {"-1", "1.5", "many"})
    {
        std::vector<std::string> wrong = arguments;
        wrong.insert(wrong.end(), {"--warmup", bad});
        const CliResult refused = runCliIn("", wrong);
        EXPECT_EQ(refused.exitCode, 1) << bad;
        EXPECT_NE(refused.err.find("--warmup"), std::string::npos) << refused.err;
        EXPECT_TRUE(refused.out.empty()) << refused.out;
    }
}

TEST_F(Reliability, TwoPlannersAtOnceGiveTheirSerialResults)
{
    // Two problems of different robots, each with a planner of its own: once one after the other, then both
    // at once in two threads.
    const double unbounded = std::numeric_limits<double>::infinity();
    // About 120 000 and 45 000 expansions down to epsilon 1, a quarter and two thirds of a second in Release.
    const Outcome serialPlanar2 = solveScenario(2, 3, 0.5, unbounded);
    const Outcome serialPlanar7 = solveScenario(7, 1, 8.0, unbounded);
    ASSERT_EQ(serialPlanar2.status, ob::PlannerStatus::EXACT_SOLUTION);
    ASSERT_EQ(serialPlanar7.status, ob::PlannerStatus::EXACT_SOLUTION);
    ASSERT_EQ(serialPlanar2.epsilon, 1.0);
    ASSERT_EQ(serialPlanar7.epsilon, 1.0);

    for (int round = 0; round < 2; ++round)
    {
        auto planar2 = std::async(std::launch::async, [&] { return solveScenario(2, 3, 0.5, unbounded); });
        auto planar7 = std::async(std::launch::async, [&] { return solveScenario(7, 1, 8.0, unbounded); });
        EXPECT_TRUE(planar2.get() == serialPlanar2) << "round " << round;
        EXPECT_TRUE(planar7.get() == serialPlanar7) << "round " << round;
    }
}

TEST_F(Reliability, TimeLimitStopsTheSearchAtAnyEpsilon)
{
    // Generous bounds only: bench/overshoot.cpp measures the overshoot (docs/results.md).
    for (const double epsilon : {1.0, 10.0, 100.0})
    {
        burstar::PlanningProblem problem = loadPlanar(7, 3);
        auto planner = std::make_shared<burstar::LatticeARAstar>(problem.setup->getSpaceInformation());
        // Steps of 0.2 deg, no straight connection to the goal and no guide path: far from done in 0.3 s.
        planner->setEpsilon(epsilon);
        planner->setPrimitiveLength(0.2 * M_PI / 180.0);
        planner->setGoalConnection(false);
        planner->setHeuristic("joint");
        problem.setup->setPlanner(planner);
        problem.setup->setup();
        const double limit = 0.3;
        const auto started = std::chrono::steady_clock::now();
        const ob::PlannerStatus status = problem.setup->solve(ob::timedPlannerTerminationCondition(limit));
        const double elapsed = std::chrono::duration<double>(std::chrono::steady_clock::now() - started).count();
        EXPECT_EQ(status, ob::PlannerStatus::TIMEOUT) << "epsilon " << epsilon;
        EXPECT_LT(elapsed, limit + 1.0) << "epsilon " << epsilon;
        EXPECT_FALSE(planner->searchExhausted());
    }
}

TEST_F(Reliability, StateBudgetStopsPlanWithAMemoryLimitMessage)
{
    std::vector<std::string> arguments = planArguments(7, 3);
    // Steps of 0.002 rad, no straight connection to the goal and no guide path: far more than 20000 states.
    arguments.insert(arguments.end(), {"--planner", "LatticeARAstar", "--set", "primitive_length=0.002", "--set",
                                       "goal_connection=0", "--set", "heuristic=joint", "--set",
                                       "max_states=20000"});
    const CliResult result = runCliIn("", arguments);
    EXPECT_EQ(result.signal, 0);
    EXPECT_EQ(result.exitCode, 3) << result.err;
    EXPECT_NE(result.err.find("memory limit"), std::string::npos) << result.err;
    EXPECT_NE(result.err.find("max_states = 20000"), std::string::npos) << result.err;
    EXPECT_NE(result.out.find("\"solved\": false"), std::string::npos) << result.out;
    EXPECT_NE(result.out.find("\"path\": []"), std::string::npos) << result.out;
}

TEST_F(Reliability, InterruptedBenchKeepsEveryFinishedRun)
{
    // 200 runs of 0.1 s each (a lattice far too fine to solve the hard 7-DoF scene in time, without the straight
    // goal connection and the guide path); SIGINT once the first runs are done. The runs finished by then must
    // all be in the log and in the database.
    const ScratchDirectory dir;
    ASSERT_FALSE(dir.path().empty());
    const std::string config = dir.path() + "/interrupted.cfg";
    std::ofstream(config) << "[problem]\n"
                          << "robot = " << planarRobotFile(7) << "\n"
                          << "scene = " << planarScenarioFile(7, "scene", 3) << "\n"
                          << "request = " << planarScenarioFile(7, "request", 3) << "\n"
                          << "[benchmark]\ntime_limit = 0.1\nrun_count = 200\nsimplify = false\n"
                          << "[planner]\nlatticearastar =\nlatticearastar.primitive_length = 0.002\n"
                          << "latticearastar.goal_connection = 0\nlatticearastar.heuristic = joint\n";
    const std::string out = dir.path() + "/out";
    CliProcess bench({"bench", config, "--out", out, "--no-report"}, dir.path(), dir.path() + "/bench");
    // The progress line of the first run, then time for a few runs to finish.
    while (bench.errorsSoFar().find("run 1/200") == std::string::npos && bench.secondsSinceStart() < 60.0)
        std::this_thread::sleep_for(std::chrono::milliseconds(20));
    std::this_thread::sleep_for(std::chrono::milliseconds(1500));
    bench.sendSignal(SIGINT);
    const CliResult result = bench.wait(120.0);

    EXPECT_FALSE(result.hung);
    EXPECT_EQ(result.signal, 0);
    EXPECT_EQ(result.exitCode, 130) << result.err;
    EXPECT_NE(result.err.find("interrupted"), std::string::npos) << result.err;
    const std::vector<int> logged = runCountsInLog(out + "/interrupted.log");
    ASSERT_EQ(logged.size(), 2u) << result.err;
    EXPECT_EQ(logged[1], logged[0]) << "progress samples of every run";
    EXPECT_GE(logged[0], 1);
    EXPECT_LT(logged[0], 200);
    EXPECT_EQ(sqlite(out + "/results.db", "SELECT COUNT(*) FROM runs"), std::to_string(logged[0]));
    EXPECT_EQ(sqlite(out + "/results.db", "SELECT runcount FROM experiments"), std::to_string(logged[0]));
}

TEST_F(Reliability, BenchMemoryLimitStopsARun)
{
    // A lattice far too fine to finish (as above); mem_limit 5 MB is spent within a second, long before the
    // 60 s limit.
    const ScratchDirectory dir;
    ASSERT_FALSE(dir.path().empty());
    const std::string config = dir.path() + "/memory.cfg";
    std::ofstream(config) << "[problem]\n"
                          << "robot = " << planarRobotFile(7) << "\n"
                          << "scene = " << planarScenarioFile(7, "scene", 3) << "\n"
                          << "request = " << planarScenarioFile(7, "request", 3) << "\n"
                          << "[benchmark]\ntime_limit = 60\nmem_limit = 5\nrun_count = 1\nsimplify = false\n"
                          << "[planner]\nlatticearastar =\nlatticearastar.primitive_length = 0.002\n"
                          << "latticearastar.goal_connection = 0\nlatticearastar.heuristic = joint\n";
    const std::string out = dir.path() + "/out";
    const CliResult result = runCliIn(dir.path(), {"bench", config, "--out", out, "--no-report"}, 120.0);
    ASSERT_EQ(result.exitCode, 0) << result.err;
    const std::string run = sqlite(out + "/results.db", "SELECT time, solved, memory FROM runs");
    double seconds = 0.0, memory = 0.0;
    int solved = -1;
    ASSERT_EQ(std::sscanf(run.c_str(), "%lf|%d|%lf", &seconds, &solved, &memory), 3) << run;
    EXPECT_EQ(solved, 0);
    EXPECT_LT(seconds, 30.0) << "the memory limit did not stop the run: " << run;
}
