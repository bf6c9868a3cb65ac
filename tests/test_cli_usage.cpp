// The tool's usage, from the outside: a wrong call of any command (and of burstar alone) exits 2 with nothing on
// stdout, which stays clean for JSON, and says why on stderr; --help and -h of every command print the usage on
// stdout and exit 0; burstar --version prints the version and the commit the tool was built from.

#include <cstdlib>
#include <regex>
#include <string>
#include <vector>

#include <gtest/gtest.h>

#include "cli_runner.h"
#include "temporary_directory.h"

using namespace burstar_test;

namespace
{
    const std::vector<std::string> kCommands = {"check", "plan", "bench", "report"};

    struct WrongCall
    {
        std::vector<std::string> arguments;
        std::string named;  ///< stderr must say this
    };

    std::vector<WrongCall> wrongCalls()
    {
        return {
            {{"solve"}, "unknown command 'solve'"},
            {{"--verbose"}, "unknown command '--verbose'"},
            {{"check"}, "missing option --robot"},
            {{"check", "--robot", "a.urdf", "--scene", "s.yaml"}, "missing option --state"},
            {{"check", "--robot"}, "--robot needs a value"},
            {{"check", "--fast"}, "unknown option '--fast'"},
            {{"check", "extra"}, "unexpected argument 'extra'"},
            {{"plan"}, "missing option --robot"},
            {{"plan", "--robot", "a.urdf", "--scene", "s.yaml"}, "missing option --request"},
            {{"plan", "--time"}, "--time needs a value"},
            {{"plan", "--fast"}, "unknown option '--fast'"},
            {{"plan", "extra"}, "unexpected argument 'extra'"},
            {{"plan", "--json=a", "--json=b"}, "--json given twice"},
            {{"plan", "--robot", "a", "--scene", "s", "--request", "r", "--set", "epsilon"}, "KEY=VALUE"},
            {{"bench"}, "no config file given"},
            {{"bench", "a.cfg", "--runs"}, "--runs needs a value"},
            {{"bench", "a.cfg", "--runs", "many"}, "--runs"},
            {{"bench", "a.cfg", "--shard", "3/2"}, "--shard"},
            {{"bench", "a.cfg", "--fast"}, "unknown option '--fast'"},
            {{"report"}, "no directory given"},
            {{"report", "a", "b"}, "one directory only"},
            {{"report", "--fast"}, "unknown option '--fast'"},
        };
    }

    std::string shown(const std::vector<std::string> &arguments)
    {
        std::string command = "burstar";
        for (const std::string &argument : arguments)
            command += " " + argument;
        return command;
    }
}  // namespace

class CliUsage : public TemporaryDirectoryTest
{
protected:
    CliResult run(const std::vector<std::string> &arguments) { return runCliIn(dir_.string(), arguments, 60.0); }
};

TEST_F(CliUsage, BurstarAlonePrintsTheUsageOnStderrAndExitsTwo)
{
    const CliResult result = run({});
    EXPECT_EQ(result.exitCode, 2);
    EXPECT_EQ(result.out, "");
    EXPECT_EQ(result.err.rfind("usage: burstar COMMAND", 0), 0u) << result.err;
    for (const std::string &command : kCommands)
        EXPECT_NE(result.err.find("  " + command + " "), std::string::npos) << command;
}

TEST_F(CliUsage, WrongCallsOfEveryCommandSayWhyOnStderrOnlyAndExitTwo)
{
    for (const WrongCall &call : wrongCalls())
    {
        SCOPED_TRACE(shown(call.arguments));
        const CliResult result = run(call.arguments);
        EXPECT_FALSE(result.hung);
        EXPECT_EQ(result.exitCode, 2) << result.err;
        EXPECT_EQ(result.out, "");
        const std::vector<std::string> lines = linesOf(result.err);
        ASSERT_EQ(lines.size(), 1u) << result.err;
        const std::string command = call.arguments.front();
        const bool known = command == "check" || command == "plan" || command == "bench" || command == "report";
        EXPECT_EQ(lines.front().rfind(known ? "burstar " + command + ": " : "burstar: ", 0), 0u) << lines.front();
        EXPECT_NE(lines.front().find(call.named), std::string::npos) << lines.front();
    }
}

TEST_F(CliUsage, HelpOfEveryCommandGoesToStdoutWithExitZero)
{
    for (const std::string &help : {"--help", "-h"})
    {
        SCOPED_TRACE(help);
        const CliResult top = run({help});
        EXPECT_EQ(top.exitCode, 0);
        EXPECT_EQ(top.err, "");
        EXPECT_EQ(top.out.rfind("usage: burstar COMMAND", 0), 0u) << top.out;
        EXPECT_NE(top.out.find("--version"), std::string::npos);
        for (const std::string &command : kCommands)
        {
            SCOPED_TRACE(command);
            const CliResult result = run({command, help});
            EXPECT_EQ(result.exitCode, 0) << result.err;
            EXPECT_EQ(result.err, "");
            EXPECT_EQ(result.out.rfind("usage: burstar " + command, 0), 0u) << result.out;
            EXPECT_NE(top.out.find("  " + command + " "), std::string::npos);
        }
    }
}

TEST_F(CliUsage, VersionNamesTheVersionAndTheCommitBuiltFrom)
{
    const CliResult result = run({"--version"});
    EXPECT_EQ(result.exitCode, 0);
    EXPECT_EQ(result.err, "");
    std::smatch match;
    const std::regex format("burstar ([0-9]+\\.[0-9]+\\.[0-9]+)\ncommit (([0-9a-f]{40})( \\(with uncommitted "
                            "changes\\))?|none \\(not built from a git checkout\\))\n");
    ASSERT_TRUE(std::regex_match(result.out, match, format)) << result.out;
    EXPECT_EQ(match[1].str(), BURSTAR_VERSION);

    // Built from a checkout: the commit is one of its own.
    const std::string source = BURSTAR_SOURCE_DIR;
    if (std::system(("git -C '" + source + "' rev-parse --git-dir >/dev/null 2>&1").c_str()) != 0)
        GTEST_SKIP() << source << " is not a git checkout (or git is missing): the commit cannot be looked up";
    ASSERT_TRUE(match[3].matched) << "built from the checkout " << source << ", yet: " << result.out;
    EXPECT_EQ(std::system(("git -C '" + source + "' cat-file -e " + match[3].str() + "^{commit}").c_str()), 0)
        << match[3].str() << " is not a commit of " << source;
}
