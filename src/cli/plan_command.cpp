// burstar plan: solve one problem with one planner and print the result as JSON.
#include <fstream>
#include <iostream>
#include <sstream>

#include <ompl/geometric/PathGeometric.h>
#include <ompl/util/Console.h>

#include "burstar/error.h"
#include "burstar/planner_registry.h"
#include "burstar/planners/arastar_planner.h"
#include "burstar/problem/planning_problem.h"
#include "commands.h"
#include "json.h"
#include "options.h"

namespace ob = ompl::base;
namespace og = ompl::geometric;

namespace burstar::cli
{
    namespace
    {
        const char *const kPlanUsage =
            "usage: burstar plan --robot URDF [--srdf SRDF] --scene SCENE.yaml --request REQUEST.yaml\n"
            "                    [--planner NAME] [--set KEY=VALUE ...] [--time SECONDS] [--json FILE]\n"
            "\n"
            "Solves one planning problem and prints a JSON object:\n"
            "  {\"planner\", \"status\", \"solved\", \"first_solution_time\", \"first_solution_expansions\",\n"
            "   \"final_expansions\", \"final_epsilon\", \"state_checks\", \"distance_queries\", \"path_length\",\n"
            "   \"path\": [[q...], ...]}\n"
            "Times are in seconds; counts are null for planners that have none (RRTConnect, ...).\n"
            "Exit status: 0 solved, 1 bad input, 2 wrong usage, 3 no solution found.\n"
            "\n"
            "options:\n"
            "  --robot URDF      robot description\n"
            "  --srdf SRDF       planning group and disabled self-collision pairs (optional)\n"
            "  --scene FILE      MoveIt PlanningScene YAML\n"
            "  --request FILE    MoveIt MotionPlanRequest YAML (start state, joint goal)\n"
            "  --planner NAME    BurARAstar (default), LatticeARAstar, or an OMPL geometric planner by class\n"
            "                    name (RRTConnect, RRTstar, BITstar, LazyPRM, ...)\n"
            "  --set KEY=VALUE   a planner parameter (repeatable), e.g. --set primitive_length=0.14\n"
            "  --time SECONDS    time limit; default: the request's allowed_planning_time, else 10\n"
            "  --json FILE       also write the JSON object to FILE\n"
            "  --help            this text\n";

        constexpr double kDefaultTime = 10.0;

        void applySetting(ob::Planner &planner, const std::string &setting)
        {
            const std::size_t equals = setting.find('=');
            if (equals == std::string::npos || equals == 0)
                throw UsageError("--set expects KEY=VALUE, got '" + setting + "'");
            const std::string key = setting.substr(0, equals);
            const std::string value = setting.substr(equals + 1);
            if (!planner.params().hasParam(key))
            {
                std::vector<std::string> names;
                planner.params().getParamNames(names);
                std::string known;
                for (const std::string &name : names)
                    known += (known.empty() ? "" : ", ") + name;
                throw InputError("command line", "--set " + key,
                                 "a parameter of " + planner.getName() + " (one of: " + known + ")");
            }
            bool accepted = false;
            std::string why;
            try
            {
                accepted = planner.params().setParam(key, value);
            }
            catch (const std::exception &e)
            {
                why = std::string(": ") + e.what();
            }
            if (!accepted)
                throw InputError("command line", "--set " + key, "a valid value, got '" + value + "'" + why);
        }
    }  // namespace

    int runPlan(int argc, char **argv)
    {
        Options options;
        if (!options.parse(argc, argv,
                           {{"--robot"}, {"--srdf"}, {"--scene"}, {"--request"}, {"--planner"},
                            {"--set", true}, {"--time"}, {"--json"}},
                           "plan"))
        {
            std::cout << kPlanUsage;
            return kExitOk;
        }
        if (!options.positional().empty())
            throw UsageError("unexpected argument '" + options.positional().front() + "'");
        options.require({"--robot", "--scene", "--request"}, "plan");
        ompl::msg::setLogLevel(ompl::msg::LOG_WARN);

        PlanningProblem problem = loadPlanningProblem(options.get("--robot"), options.get("--srdf"),
                                                      options.get("--scene"), options.get("--request"));
        const double requestTime = problem.request.allowedPlanningTime;
        double timeLimit = requestTime > 0.0 ? requestTime : kDefaultTime;
        if (options.has("--time"))
        {
            timeLimit = parseNumber(options.get("--time"), "--time", "a time limit in seconds > 0");
            if (!(timeLimit > 0.0) || !std::isfinite(timeLimit))
                throw InputError("command line", "--time", "a time limit in seconds > 0, got '" +
                                                               options.get("--time") + "'");
        }

        auto &setup = *problem.setup;
        const std::string plannerName = options.get("--planner", "BurARAstar");
        const ob::PlannerPtr planner = allocatePlanner(plannerName, setup.getSpaceInformation());
        for (const std::string &setting : options.all("--set"))
            applySetting(*planner, setting);
        setup.setPlanner(planner);
        setup.setup();

        const ob::PlannerStatus status = setup.solve(timeLimit);
        const bool solved = status == ob::PlannerStatus::EXACT_SOLUTION;
        const auto *arastar = dynamic_cast<const ARAStarPlanner *>(planner.get());

        std::ostringstream text;
        JsonWriter json(text, 2);
        json.beginObject();
        json.member("planner", planner->getName());
        json.member("status", status.asString());
        json.member("solved", solved);
        json.key("first_solution_time");
        if (!solved)
            json.null();
        else if (arastar)
            json.value(arastar->firstSolutionTime());
        else
            json.value(setup.getLastPlanComputationTime());
        json.key("first_solution_expansions");
        if (arastar && solved)
            json.value(static_cast<unsigned long long>(arastar->firstSolutionExpansions()));
        else
            json.null();
        json.key("final_expansions");
        if (arastar)
            json.value(static_cast<unsigned long long>(arastar->expansions()));
        else
            json.null();
        json.key("final_epsilon");
        if (arastar && solved)
            json.value(arastar->currentEpsilon());
        else
            json.null();
        json.member("state_checks", static_cast<unsigned long long>(problem.checker->collisionChecks()));
        json.member("distance_queries", static_cast<unsigned long long>(problem.checker->distanceQueries()));
        json.key("path_length");
        if (solved)
            json.value(setup.getSolutionPath().length());
        else
            json.null();
        json.key("path").beginArray();
        if (solved)
            for (const ob::State *state : setup.getSolutionPath().getStates())
                json.numbers(problem.checker->jointMap().toVector(state));
        json.endArray();
        json.endObject();

        std::cout << text.str() << "\n";
        if (options.has("--json"))
        {
            std::ofstream file(options.get("--json"));
            if (!(file << text.str() << "\n"))
                throw InputError(options.get("--json"), "", "a writable file for --json");
        }
        return solved ? kExitOk : kExitNoSolution;
    }
}  // namespace burstar::cli
