#include "commands.h"

#include <iostream>

#include <ompl/util/Exception.h>

#include "burstar/error.h"

namespace burstar::cli
{
    const std::vector<Command> &commands()
    {
        static const std::vector<Command> all = {
            {"check", "validity, clearance, per-link distances and radii of one state", runCheck},
            {"plan", "solve one problem with one planner, print the result as JSON", runPlan},
            {"bench", "benchmark planners head to head from .cfg files: logs, database, report", runBench},
            {"report", "the report (and with --rebuild the database) of a bench output directory", runReport},
        };
        return all;
    }

    void printUsage(std::ostream &out)
    {
        out << "usage: burstar COMMAND [OPTIONS]\n\ncommands:\n";
        for (const Command &command : commands())
            out << "  " << command.name << std::string(10 - std::min<std::size_t>(9, command.name.size()), ' ')
                << command.summary << "\n";
        out << "\nburstar COMMAND --help describes a command's options; burstar --version prints the version and\n"
               "the commit the tool was built from.\n";
    }

    void printVersion(std::ostream &out)
    {
        out << "burstar " << BURSTAR_VERSION << "\ncommit " << buildCommit() << "\n";
    }

    int runGuarded(const Command &command, int argc, char **argv)
    {
        try
        {
            return command.run(argc, argv);
        }
        catch (const UsageError &e)
        {
            std::cerr << "burstar " << command.name << ": " << e.what() << "\n";
            return kExitUsage;
        }
        catch (const InputError &e)
        {
            std::cerr << "burstar " << command.name << ": " << e.what() << "\n";
            return kExitBadInput;
        }
        catch (const ompl::Exception &e)
        {
            std::cerr << "burstar " << command.name << ": " << e.what() << "\n";
            return kExitBadInput;
        }
    }
}  // namespace burstar::cli
