// burstar bench end to end through the command-line tool: a tiny 2-DoF benchmark of the three planners gives
// an ompl_benchmark_statistics database with the expected experiments, runs and progress; shards merge; bad
// configs are refused with a message naming the offending key.

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include <sys/wait.h>

#include <boost/filesystem.hpp>
#include <gtest/gtest.h>

#include "temporary_directory.h"

namespace fs = boost::filesystem;

namespace
{
    std::string quoted(const std::string &text)
    {
        std::string result = "'";
        for (const char c : text)
            result += c == '\'' ? std::string("'\\''") : std::string(1, c);
        return result + "'";
    }

    std::string readFile(const fs::path &path)
    {
        std::ifstream in(path.string());
        std::stringstream text;
        text << in.rdbuf();
        return text.str();
    }

    struct Result
    {
        int exitCode;
        std::string output;  ///< stdout and stderr
    };

    class BenchCliTest : public burstar_test::TemporaryDirectoryTest
    {
    protected:
        fs::path writeConfig(const std::string &name, const std::string &text) const
        {
            const fs::path path = dir_ / name;
            std::ofstream(path.string()) << text;
            return path;
        }

        Result cli(const std::string &arguments) const
        {
            const fs::path output = dir_ / "cli_output.txt";
            const std::string command =
                quoted(BURSTAR_CLI) + " " + arguments + " > " + quoted(output.string()) + " 2>&1";
            const int status = std::system(command.c_str());
            return {WIFEXITED(status) ? WEXITSTATUS(status) : -1, readFile(output)};
        }

        // One query through the sqlite3 command-line shell; rows are lines, columns separated by '|'.
        static std::vector<std::string> query(const fs::path &database, const std::string &sql)
        {
            const std::string command = "sqlite3 -batch -noheader " + quoted(database.string()) + " " + quoted(sql);
            std::vector<std::string> rows;
            FILE *pipe = ::popen(command.c_str(), "r");
            if (!pipe)
                return rows;
            char buffer[4096];
            std::string text;
            while (std::fgets(buffer, sizeof buffer, pipe))
                text += buffer;
            ::pclose(pipe);
            std::istringstream lines(text);
            std::string line;
            while (std::getline(lines, line))
                rows.push_back(line);
            return rows;
        }

        static std::set<std::string> columnsOf(const fs::path &database, const std::string &table)
        {
            std::set<std::string> names;
            for (const std::string &row : query(database, "SELECT name FROM pragma_table_info('" + table + "')"))
                names.insert(row);
            return names;
        }

        static std::string problemSection()
        {
            const std::string configs = std::string(BURSTAR_SOURCE_DIR) + "/configs/";
            return "[problem]\n"
                   "name = 2DoF_EASY\n"
                   "robot = " + configs + "robots/planar_2dof/planar_2dof.urdf\n"
                   "scene = " + configs + "scenarios/planar_2dof/scene0001.yaml\n"
                   "request = " + configs + "scenarios/planar_2dof/request0001.yaml\n";
        }

        // The paper's 2-DoF settings with short deadlines; 4 deg keeps the ARA* runs long enough (a few ms)
        // for progress samples every millisecond.
        static std::string tinyBenchmark(unsigned runs)
        {
            std::string text = problemSection() +
                               "[benchmark]\n"
                               "time_limit = 2\n"
                               "run_count = " + std::to_string(runs) + "\n"
                               "update_interval = 0.001\n"
                               "[planner]\n";
            for (const std::string planner : {"burarastar", "latticearastar"})
                text += planner + " =\n" + planner + ".epsilon = 10\n" + planner + ".delta_epsilon = 1\n" +
                        planner + ".planning_time = 1\n" + planner + ".repair_time = 1\n" + planner +
                        ".primitive_length = 0.06981317007977318  # 4 deg\n";
            return text + "burarastar.d_crit = 0.03\nrrtconnect =\n";
        }

    };

    TEST_F(BenchCliTest, TinyBenchmarkFillsTheDatabase)
    {
        const fs::path config = writeConfig("easy.cfg", tinyBenchmark(2));
        const fs::path out = dir_ / "out";
        const Result result = cli("bench " + quoted(config.string()) + " --out " + quoted(out.string()));
        ASSERT_EQ(result.exitCode, 0) << result.output;

        const fs::path log = out / "easy.log";
        ASSERT_TRUE(fs::exists(log)) << result.output;
        // Debian's OMPL leaves the version out; the log must carry it for Planner Arena.
        EXPECT_EQ(readFile(log).substr(0, readFile(log).find('\n')), "OMPL version 1.5.2");

        const fs::path database = out / "results.db";
        ASSERT_TRUE(fs::exists(database));
        EXPECT_EQ(query(database, "SELECT name, version, runcount, dof, primitive_length_deg, edge_resolution_deg "
                                  "FROM experiments"),
                  std::vector<std::string>{"2DoF_EASY|OMPL 1.5.2|2|2|4.0|0.5"});
        EXPECT_EQ(query(database, "SELECT name FROM plannerConfigs ORDER BY name"),
                  (std::vector<std::string>{"geometric_BurARAstar", "geometric_LatticeARAstar",
                                            "geometric_RRTConnect"}));

        const std::set<std::string> runColumns = columnsOf(database, "runs");
        for (const char *column : {"time", "solved", "status", "correct_solution", "correct_solution_strict",
                                   "solution_length", "first_solution_time", "first_solution_expansions",
                                   "final_expansions", "final_epsilon", "run_index"})
            EXPECT_TRUE(runColumns.count(column)) << "runs has no column " << column;
        // Two runs per planner, all solved, and every path passes the re-check at the benchmark's resolution
        // and the 4x finer one: the planners share one checker and one motion resolution.
        EXPECT_EQ(query(database, "SELECT p.name, COUNT(*), SUM(r.solved), SUM(r.correct_solution), "
                                  "SUM(r.correct_solution_strict), GROUP_CONCAT(r.run_index) FROM runs r JOIN "
                                  "plannerConfigs p ON p.id = r.plannerid GROUP BY p.name ORDER BY p.name"),
                  (std::vector<std::string>{"geometric_BurARAstar|2|2|2|2|0,1",
                                            "geometric_LatticeARAstar|2|2|2|2|0,1",
                                            "geometric_RRTConnect|2|2|2|2|0,1"}));
        // The ARA* planners report their first solution (the guide path, published before any expansion) and
        // the search's own; the sampling baseline has no such column value.
        EXPECT_EQ(query(database, "SELECT COUNT(*) FROM runs r JOIN plannerConfigs p ON p.id = r.plannerid "
                                  "WHERE p.name LIKE '%ARAstar' AND r.first_solution_expansions = 0 AND "
                                  "r.search_first_solution_expansions > 0 AND r.final_epsilon = 1"),
                  std::vector<std::string>{"4"});

        const std::set<std::string> progressColumns = columnsOf(database, "progress");
        for (const char *column : {"runid", "time", "best_cost", "epsilon", "expansions", "iterations"})
            EXPECT_TRUE(progressColumns.count(column)) << "progress has no column " << column;
        const std::vector<std::string> sampled =
            query(database, "SELECT DISTINCT p.name FROM progress g JOIN runs r ON r.id = g.runid JOIN "
                            "plannerConfigs p ON p.id = r.plannerid ORDER BY p.name");
        EXPECT_FALSE(sampled.empty()) << "no progress samples";
        for (const std::string &name : sampled)
            EXPECT_NE(name.find("ARAstar"), std::string::npos) << name;

        const std::string report = readFile(out / "report.md");
        EXPECT_NE(report.find("## 2DoF_EASY"), std::string::npos) << report;
        EXPECT_NE(report.find("RRTConnect"), std::string::npos);
        EXPECT_TRUE(fs::exists(out / "plots" / "2DoF_EASY_fig3.png"));

        // A second benchmark adds to the database instead of replacing it.
        const Result again = cli("bench " + quoted(config.string()) + " --runs 1 --no-report --out " +
                                 quoted(out.string()));
        ASSERT_EQ(again.exitCode, 0) << again.output;
        EXPECT_EQ(query(database, "SELECT COUNT(*) FROM experiments"), std::vector<std::string>{"2"});
        EXPECT_EQ(query(database, "SELECT COUNT(*) FROM runs"), std::vector<std::string>{"9"});
    }

    TEST_F(BenchCliTest, ShardsMergeIntoOneDatabase)
    {
        const fs::path config = writeConfig("easy.cfg", problemSection() +
                                                            "[benchmark]\ntime_limit = 1\nrun_count = 3\n"
                                                            "[planner]\nrrtconnect =\nlatticearastar =\n"
                                                            "latticearastar.repair_time = 0\n");
        const fs::path out = dir_ / "out";
        for (const char *shard : {"0/2", "1/2"})
        {
            const Result result = cli("bench " + quoted(config.string()) + " --no-db --shard " + shard +
                                      " --out " + quoted(out.string()));
            ASSERT_EQ(result.exitCode, 0) << result.output;
        }
        EXPECT_TRUE(fs::exists(out / "easy.shard0of2.log"));
        EXPECT_TRUE(fs::exists(out / "easy.shard1of2.log"));
        EXPECT_FALSE(fs::exists(out / "results.db"));

        const Result report = cli("report " + quoted(out.string()) + " --rebuild");
        ASSERT_EQ(report.exitCode, 0) << report.output;
        const fs::path database = out / "results.db";
        EXPECT_EQ(query(database, "SELECT runcount FROM experiments ORDER BY runcount"),
                  (std::vector<std::string>{"1", "2"}));
        EXPECT_EQ(query(database, "SELECT p.name, GROUP_CONCAT(r.run_index) FROM (SELECT * FROM runs ORDER BY "
                                  "run_index) r JOIN plannerConfigs p ON p.id = r.plannerid GROUP BY p.name "
                                  "ORDER BY p.name"),
                  (std::vector<std::string>{"geometric_LatticeARAstar|0,1,2", "geometric_RRTConnect|0,1,2"}));
    }

    TEST_F(BenchCliTest, StopAtFirstSolutionEndsTheOptimizingPlanners)
    {
        // Without the key RRTstar, BITstar and PRMstar refine their paths until the time limit; with it the
        // objective is met by any solution and they stop at their first, with a smaller graph than after the
        // whole time limit (same seed: the same samples up to the first solution). Not LazyPRM here: OMPL 1.5.2's
        // LazyPRM leaks states (LeakSanitizer finds them in the sanitizer build), which is OMPL's, not ours.
        const std::string planners = "[planner]\nrrtstar =\nbitstar =\nprmstar =\n";
        const std::string limits = "[benchmark]\ntime_limit = 0.5\nrun_count = 1\nsimplify = false\n";
        const auto named = [](const std::string &name) {
            std::string text = problemSection();
            const std::string from = "name = 2DoF_EASY";
            return text.replace(text.find(from), from.size(), "name = " + name);
        };
        const fs::path refine = writeConfig("refine.cfg", named("refine") + limits + planners);
        const fs::path first =
            writeConfig("first.cfg", named("first") + limits + "stop_at_first_solution = true\n" + planners);
        const fs::path out = dir_ / "out";
        const Result result = cli("bench " + quoted(refine.string()) + " " + quoted(first.string()) +
                                  " --seed 1 --no-report --out " + quoted(out.string()));
        ASSERT_EQ(result.exitCode, 0) << result.output;
        const std::vector<std::string> rows = query(
            out / "results.db",
            "SELECT p.name, e.name, r.solved, r.graph_states FROM runs r JOIN plannerConfigs p ON p.id = "
            "r.plannerid JOIN experiments e ON e.id = r.experimentid ORDER BY p.name, e.name");
        ASSERT_EQ(rows.size(), 6u) << result.output;
        for (std::size_t i = 0; i < rows.size(); i += 2)
        {
            // Rows come in pairs per planner: the experiment "first" before "refine".
            std::vector<std::string> firstRun, refineRun;
            for (auto [row, fields] : {std::pair{rows[i], &firstRun}, std::pair{rows[i + 1], &refineRun}})
            {
                std::istringstream cells(row);
                for (std::string cell; std::getline(cells, cell, '|');)
                    fields->push_back(cell);
                ASSERT_EQ(fields->size(), 4u) << row;
            }
            EXPECT_EQ(firstRun[1], "first") << rows[i];
            EXPECT_EQ(refineRun[1], "refine") << rows[i + 1];
            EXPECT_EQ(firstRun[2], "1") << rows[i];
            EXPECT_EQ(refineRun[2], "1") << rows[i + 1];
            EXPECT_LT(std::stol(firstRun[3]), std::stol(refineRun[3])) << rows[i] << " against " << rows[i + 1];
        }
    }

    TEST_F(BenchCliTest, BadConfigsNameTheKey)
    {
        struct Case
        {
            std::string text;
            std::string named;
        };
        const std::string planners = "[planner]\nrrtconnect =\n";
        const std::vector<Case> cases = {
            {problemSection() + "[benchmark]\ntime_limt = 1\n" + planners, "benchmark.time_limt"},
            {problemSection() + "colour = red\n" + planners, "problem.colour"},
            {problemSection() + "[planners]\nrrtconnect =\n", "[planners]"},
            {problemSection() + "[planner]\nfancyplanner =\n", "planner.fancyplanner"},
            {problemSection() + "[planner]\nburarastar.primitive_lenght = 0.1\n",
             "planner.burarastar.primitive_lenght"},
            {problemSection() + "[planner]\nburarastar.epsilon = 0.5\n", "planner.burarastar.epsilon"},
            {problemSection() + "[planner]\nrrtconnect.range = fast\n", "planner.rrtconnect.range"},
            {problemSection() + "[benchmark]\nrun_count = -3\n" + planners, "benchmark.run_count"},
            {"[problem]\nrobot = nowhere.urdf\n" + planners, "problem.robot"},
        };
        for (std::size_t i = 0; i < cases.size(); ++i)
        {
            const fs::path config = writeConfig("bad" + std::to_string(i) + ".cfg", cases[i].text);
            const Result result = cli("bench " + quoted(config.string()) + " --out " + quoted((dir_ / "o").string()));
            EXPECT_EQ(result.exitCode, 1) << cases[i].named << ": " << result.output;
            EXPECT_NE(result.output.find(cases[i].named), std::string::npos)
                << "the message does not name " << cases[i].named << ": " << result.output;
            EXPECT_NE(result.output.find(config.string()), std::string::npos)
                << "the message does not name the file: " << result.output;
        }
        EXPECT_FALSE(fs::exists(dir_ / "o" / "results.db"));
    }

    TEST_F(BenchCliTest, CommittedStudiesLoad)
    {
        // Every generated config of the paper's study, of the quick subset, of the beyond-the-paper study, of the
        // study with preset = authors and of the head-to-head
        // loads, and its planners accept their parameters; --dry-run stops before the first run.
        const std::string benchmarks = quoted(std::string(BURSTAR_SOURCE_DIR) + "/configs/benchmarks");
        const Result paper = cli("bench " + benchmarks + "/paper/*.cfg --dry-run");
        ASSERT_EQ(paper.exitCode, 0) << paper.output;
        EXPECT_NE(paper.output.find("51 experiments, 15300 runs"), std::string::npos) << paper.output;
        const Result quick = cli("bench " + benchmarks + "/quick/*.cfg --dry-run");
        ASSERT_EQ(quick.exitCode, 0) << quick.output;
        EXPECT_NE(quick.output.find("14 experiments"), std::string::npos) << quick.output;
        // The beyond-the-paper variants, generalized burs (bur_layers) among them.
        const Result beyond = cli("bench " + benchmarks + "/beyond/*.cfg --dry-run");
        ASSERT_EQ(beyond.exitCode, 0) << beyond.output;
        EXPECT_NE(beyond.output.find("8 experiments, 72 runs"), std::string::npos) << beyond.output;
        EXPECT_NE(beyond.output.find("Bur_joint_layers5"), std::string::npos) << beyond.output;
        // The study with the emulation of the authors' implementation (its ablation's 120 instances are the same
        // parameters in other combinations, each setting up a voxel field: left out here for time).
        const Result authors = cli("bench " + benchmarks + "/paper_authors/*.cfg --dry-run");
        ASSERT_EQ(authors.exitCode, 0) << authors.output;
        EXPECT_NE(authors.output.find("51 experiments, 102 runs"), std::string::npos) << authors.output;
        // The head-to-head of issue 15: 6 paper scenarios and 21 MotionBenchMaker problems, six planners each.
        const Result compare = cli("bench " + benchmarks + "/compare/*.cfg --dry-run");
        ASSERT_EQ(compare.exitCode, 0) << compare.output;
        EXPECT_NE(compare.output.find("27 experiments, 990 runs"), std::string::npos) << compare.output;
    }

    TEST_F(BenchCliTest, UsageErrors)
    {
        EXPECT_EQ(cli("bench").exitCode, 2);
        const fs::path config = writeConfig("easy.cfg", problemSection() + "[planner]\nrrtconnect =\n");
        EXPECT_EQ(cli("bench " + quoted(config.string()) + " --shard 2/2").exitCode, 2);
        EXPECT_EQ(cli("bench " + quoted(config.string()) + " --runs 0").exitCode, 2);
        EXPECT_EQ(cli("bench " + quoted(config.string()) + " --frobnicate").exitCode, 2);
        EXPECT_EQ(cli("report").exitCode, 2);
        EXPECT_EQ(cli("bench --help").exitCode, 0);
    }
}  // namespace
