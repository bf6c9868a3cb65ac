// burstar: the command-line tool. Each subcommand lives in its own file and registers in commands().
#include <cstring>
#include <iostream>

#include "commands.h"

int main(int argc, char **argv)
{
    using namespace burstar::cli;
    // Usage asked for goes to stdout; usage as the answer to a wrong call goes to stderr, keeping stdout for JSON.
    if (argc < 2)
    {
        printUsage(std::cerr);
        return kExitUsage;
    }
    if (!std::strcmp(argv[1], "--help") || !std::strcmp(argv[1], "-h"))
    {
        printUsage(std::cout);
        return kExitOk;
    }
    if (!std::strcmp(argv[1], "--version"))
    {
        printVersion(std::cout);
        return kExitOk;
    }
    for (const Command &command : commands())
        if (command.name == argv[1])
            return runGuarded(command, argc - 1, argv + 1);
    std::cerr << "burstar: unknown command '" << argv[1] << "' (try burstar --help)\n";
    return kExitUsage;
}
