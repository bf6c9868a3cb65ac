#pragma once

#include <functional>
#include <stdexcept>
#include <ostream>
#include <string>
#include <vector>

namespace burstar::cli
{
    // Exit codes of the tool: 1 bad input, 2 wrong usage, 3 the planner found no solution.
    constexpr int kExitOk = 0;
    constexpr int kExitBadInput = 1;
    constexpr int kExitUsage = 2;
    constexpr int kExitNoSolution = 3;

    /// Thrown by a command for wrong usage (unknown option, missing argument): exit 2.
    struct UsageError : std::runtime_error
    {
        using std::runtime_error::runtime_error;
    };

    struct Command
    {
        std::string name;
        std::string summary;
        std::function<int(int argc, char **argv)> run;  ///< argv[0] is the command name
    };

    const std::vector<Command> &commands();
    void printUsage(std::ostream &out);
    /// "burstar VERSION" and the commit the tool was built from, one per line.
    void printVersion(std::ostream &out);

    /// Runs a command, mapping InputError to exit 1 and UsageError to exit 2 with one line on stderr.
    int runGuarded(const Command &command, int argc, char **argv);

    /// The commit the tool was built from, with " (with uncommitted changes)" when the tree differed from it
    /// (written at build time by cmake/burstar_commit.cmake).
    const char *buildCommit();

    int runCheck(int argc, char **argv);
    int runPlan(int argc, char **argv);
    int runBench(int argc, char **argv);
    int runReport(int argc, char **argv);
}  // namespace burstar::cli
