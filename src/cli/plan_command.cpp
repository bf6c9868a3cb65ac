// burstar plan: solve one problem with one planner and print the result as JSON.
#include <cmath>
#include <cstdint>
#include <fstream>
#include <functional>
#include <iostream>
#include <sstream>

#include <ompl/base/PlannerTerminationCondition.h>
#include <ompl/base/ProblemDefinition.h>
#include <ompl/base/goals/GoalState.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/util/Console.h>

#include "burstar/error.h"
#include "burstar/planner_registry.h"
#include "burstar/planners/arastar_planner.h"
#include "burstar/planners/bur_arastar.h"
#include "burstar/problem/omplapp_problem.h"
#include "burstar/problem/planning_problem.h"
#include "commands.h"
#include "endpoint_check.h"
#include "json.h"
#include "options.h"
#include "rigid_body_svg.h"
#include "svg_plot.h"

namespace ob = ompl::base;
namespace og = ompl::geometric;

namespace burstar::cli
{
    namespace
    {
        const char *const kPlanUsage =
            "usage: burstar plan --robot URDF [--srdf SRDF] --scene SCENE.yaml --request REQUEST.yaml\n"
            "                    [--planner NAME] [--set KEY=VALUE ...] [--time SECONDS] [--json FILE]\n"
            "                    [--svg FILE] [--package-path DIR[:DIR...]] [--warmup N]\n"
            "       burstar plan --config PROBLEM.cfg [--planner NAME] [--set KEY=VALUE ...] [--time SECONDS]\n"
            "                    [--json FILE] [--svg FILE] [--warmup N]\n"
            "\n"
            "Solves one planning problem and prints a JSON object:\n"
            "  {\"planner\", \"status\", \"solved\", \"first_solution_time\", \"first_solution_expansions\",\n"
            "   \"final_expansions\", \"final_epsilon\", \"state_checks\", \"distance_queries\",\n"
            "   ARA* planners only: \"guide_time\", \"search_solution_time\", \"search_solution_expansions\",\n"
            "   \"lattice_states\";\n"
            "   BurARAstar only: \"bur_spine_moves\", \"bur_spine_cells\", \"bur_fallback_moves\",\n"
            "   \"bur_layer_evaluations\", \"bur_layered_spines\", \"bur_layer_cells\";\n"
            "   \"path_length\", \"path\": [[q...], ...]}\n"
            "Times are in seconds; counts are null for planners that have none (RRTConnect, ...).\n"
            "Exit status: 0 solved, 1 bad input, 2 wrong usage, 3 no solution found.\n"
            "\n"
            "With --config, the problem is an OMPL.app problem file (a rigid robot mesh in SE(2) or SE(3)\n"
            "among a world mesh, e.g. configs/omplapp/3D/Home.cfg; docs/formats.md), its path states as\n"
            "the space's values: [x, y, theta] or [x, y, z, qx, qy, qz, qw].\n"
            "\n"
            "options:\n"
            "  --config CFG      an OMPL.app problem file, instead of --robot, --scene and --request\n"
            "  --robot URDF      robot description\n"
            "  --srdf SRDF       planning group and disabled self-collision pairs (optional)\n"
            "  --package-path D  directories to find the packages of package://NAME/... mesh names in\n"
            "                    (colon-separated, repeatable; searched before ROS_PACKAGE_PATH)\n"
            "  --scene FILE      MoveIt PlanningScene YAML\n"
            "  --request FILE    MoveIt MotionPlanRequest YAML (start state, joint goal)\n"
            "  --planner NAME    BurARAstar (default), LatticeARAstar, or an OMPL geometric planner by class\n"
            "                    name (RRTConnect, RRTstar, BITstar, LazyPRM, ...)\n"
            "  --set KEY=VALUE   a planner parameter (repeatable), e.g. --set primitive_length=0.14\n"
            "  --time SECONDS    time limit; default: the request's allowed_planning_time, else 10\n"
            "                    (with --config: 10; the file's time_limit is for burstar bench)\n"
            "  --json FILE       also write the JSON object to FILE\n"
            "  --warmup N        solve the problem N times first, untimed and unreported, each from clear()\n"
            "                    (an ARA* planner with seeds other than its own): the timed run then finds\n"
            "                    code and memory warm, as in a long-running application or OMPL's Benchmark\n"
            "  --svg FILE        draw the problem and the solution: a top view of the obstacles and of the\n"
            "                    robot along the path (the x-y projection for robots that are not planar arms);\n"
            "                    for 2 joints also the C-space with its C-obstacles and the states that\n"
            "                    LatticeARAstar and BurARAstar expand (two more runs, same --set and --time)\n"
            "  --help            this text\n";

        constexpr double kDefaultTime = 10.0;

        unsigned int warmupRuns(const Options &options)
        {
            if (!options.has("--warmup"))
                return 0;
            const double runs = parseNumber(options.get("--warmup"), "--warmup", "a number of runs >= 0");
            if (!(runs >= 0.0) || runs > 1000.0 || runs != std::floor(runs))
                throw InputError("command line", "--warmup",
                                 "a whole number of runs from 0 to 1000, got '" + options.get("--warmup") + "'");
            return static_cast<unsigned int>(runs);
        }

        // The --warmup runs: solved and forgotten as OMPL's Benchmark forgets a run (clear(), the problem
        // definition's solutions). An ARA* planner gets seeds its timed run does not use, so that no warm-up
        // replays the timed run's path; its own seed is put back afterwards.
        void warmUp(og::SimpleSetup &setup, ob::Planner &planner, unsigned int runs, double timeLimit)
        {
            std::string seed;
            const bool seeded =
                dynamic_cast<const ARAStarPlanner *>(&planner) && planner.params().getParam("seed", seed);
            for (unsigned int run = 0; run < runs; ++run)
            {
                if (seeded)
                    planner.params().setParam("seed", std::to_string(std::uint32_t(std::stoul(seed) + 1 + run)));
                setup.solve(ob::timedPlannerTerminationCondition(timeLimit));
                setup.clear();
            }
            if (seeded)
                planner.params().setParam("seed", seed);
        }

        void requireKeyValue(const std::string &setting)
        {
            const std::size_t equals = setting.find('=');
            if (equals == std::string::npos || equals == 0)
                throw UsageError("--set expects KEY=VALUE, got '" + setting + "'");
        }

        void applySetting(ob::Planner &planner, const std::string &setting)
        {
            requireKeyValue(setting);
            const std::size_t equals = setting.find('=');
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

        // The request's workspace box for the ARA* planners' voxel field (clearance_model = voxel), before the
        // --set options, which may replace it.
        void giveWorkspace(ob::Planner &planner, const PlanningProblem &problem)
        {
            if (auto *arastar = dynamic_cast<ARAStarPlanner *>(&planner); arastar && !problem.request.workspace.empty())
                arastar->setWorkspace(problem.request.workspace);
        }

        // One run of an ARA* planner for a C-space panel of the --svg picture: a problem definition of its own on
        // the plan's space information, the settings that planner has, the expansions recorded.
        SearchPicture searchForPicture(const PlanningProblem &problem, const std::string &plannerName,
                                       const std::string &title, const std::vector<std::string> &settings,
                                       double timeLimit)
        {
            const ob::SpaceInformationPtr &si = problem.setup->getSpaceInformation();
            const ob::PlannerPtr planner = allocatePlanner(plannerName, si);
            giveWorkspace(*planner, problem);
            for (const std::string &setting : settings)
                if (planner->params().hasParam(setting.substr(0, setting.find('='))))
                    applySetting(*planner, setting);
            auto &arastar = dynamic_cast<ARAStarPlanner &>(*planner);
            arastar.recordExpansions(true);
            auto pdef = std::make_shared<ob::ProblemDefinition>(si);
            pdef->addStartState(problem.setup->getProblemDefinition()->getStartState(0));
            pdef->setGoal(problem.setup->getGoal());
            planner->setProblemDefinition(pdef);
            planner->setup();

            SearchPicture search;
            search.title = title;
            search.status = planner->solve(timeLimit).asString();
            search.expanded = arastar.expandedStates();
            search.totalExpansions = arastar.expansions();
            search.finalEpsilon = arastar.currentEpsilon();
            if (pdef->hasExactSolution())
            {
                search.firstSolutionExpansions = arastar.firstSolutionExpansions();
                for (const ob::State *state : pdef->getSolutionPath()->as<og::PathGeometric>()->getStates())
                    search.path.push_back(problem.checker->jointMap().toVector(state));
            }
            else
                search.firstSolutionExpansions = search.expanded.size();
            return search;
        }

        void writePicture(const std::string &file, const PlanningProblem &problem, const Options &options,
                          const ob::Planner &planner, const std::string &status, double timeLimit)
        {
            PlanPicture picture;
            picture.problem = &problem;
            std::string settings;
            for (const std::string &setting : options.all("--set"))
                settings += " --set " + setting;
            picture.header.push_back("burstar " BURSTAR_VERSION " plan --svg: robot " + problem.robot->name() + " (" +
                                     std::to_string(problem.robot->dof()) + " joints), scene " +
                                     options.get("--scene") + ", request " + options.get("--request"));
            if (problem.setup->haveExactSolutionPath())
            {
                for (const ob::State *state : problem.setup->getSolutionPath().getStates())
                    picture.path.push_back(problem.checker->jointMap().toVector(state));
                picture.header.push_back(planner.getName() + ": " + status + ", path of " +
                                         std::to_string(picture.path.size()) + " states, length " +
                                         std::to_string(problem.setup->getSolutionPath().length()) + " rad" +
                                         (settings.empty() ? "" : ";" + settings));
            }
            else
                picture.header.push_back(planner.getName() + ": " + status + ", no path" +
                                         (settings.empty() ? "" : ";" + settings));
            if (problem.robot->dof() == 2)
            {
                picture.searches.push_back(searchForPicture(problem, "LatticeARAstar",
                                                            "fixed primitives (LatticeARAstar)",
                                                            options.all("--set"), timeLimit));
                picture.searches.push_back(searchForPicture(problem, "BurARAstar", "burs (BurARAstar)",
                                                            options.all("--set"), timeLimit));
            }
            std::ofstream out(file);
            if (!(out << renderPlanSvg(picture)))
                throw InputError(file, "", "a writable file for --svg");
        }
        // The JSON object of one run (see the usage text); values gives a path state's numbers.
        std::string planJson(const ob::Planner &planner, og::SimpleSetup &setup, const ob::PlannerStatus &status,
                             std::size_t collisionChecks, std::size_t distanceQueries,
                             const std::function<std::vector<double>(const ob::State *)> &values)
        {
            const bool solved = status == ob::PlannerStatus::EXACT_SOLUTION;
            const auto *arastar = dynamic_cast<const ARAStarPlanner *>(&planner);
            std::ostringstream text;
            JsonWriter json(text, 2);
            json.beginObject();
            json.member("planner", planner.getName());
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
            // With the experience heuristic the first solution is the guide path; the search's own comes after it.
            if (arastar)
            {
                json.member("guide_time", arastar->guidePathTime());
                json.key("search_solution_time");
                if (arastar->searchSolutionTime() >= 0.0)
                    json.value(arastar->searchSolutionTime());
                else
                    json.null();
                json.key("search_solution_expansions");
                if (arastar->searchSolutionTime() >= 0.0)
                    json.value(static_cast<unsigned long long>(arastar->searchSolutionExpansions()));
                else
                    json.null();
                json.member("lattice_states", static_cast<unsigned long long>(arastar->latticeStates()));
            }
            json.member("state_checks", static_cast<unsigned long long>(collisionChecks));
            json.member("distance_queries", static_cast<unsigned long long>(distanceQueries));
            // BurARAstar's successor counts: spine moves, their cells, the generalized layers.
            if (const auto *bur = dynamic_cast<const BurARAstar *>(&planner); bur && bur->burPrimitives())
            {
                const BurPrimitives &burs = *bur->burPrimitives();
                json.member("bur_spine_moves", static_cast<unsigned long long>(burs.spineMoves()));
                json.member("bur_spine_cells", static_cast<unsigned long long>(burs.spineCells()));
                json.member("bur_fallback_moves", static_cast<unsigned long long>(burs.fallbackMoves()));
                json.member("bur_layer_evaluations", static_cast<unsigned long long>(burs.layerEvaluations()));
                json.member("bur_layered_spines", static_cast<unsigned long long>(burs.layeredSpines()));
                json.member("bur_layer_cells", static_cast<unsigned long long>(burs.layerCells()));
            }
            json.key("path_length");
            if (solved)
                json.value(setup.getSolutionPath().length());
            else
                json.null();
            json.key("path").beginArray();
            if (solved)
                for (const ob::State *state : setup.getSolutionPath().getStates())
                    json.numbers(values(state));
            json.endArray();
            json.endObject();

            return text.str();
        }

        double timeLimitOf(const Options &options, double fallback)
        {
            if (!options.has("--time"))
                return fallback;
            const double timeLimit = parseNumber(options.get("--time"), "--time", "a time limit in seconds > 0");
            if (!(timeLimit > 0.0) || !std::isfinite(timeLimit))
                throw InputError("command line", "--time",
                                 "a time limit in seconds > 0, got '" + options.get("--time") + "'");
            return timeLimit;
        }

        void writeJson(const Options &options, const std::string &text)
        {
            std::cout << text << "\n";
            if (options.has("--json"))
            {
                std::ofstream file(options.get("--json"));
                if (!(file << text << "\n"))
                    throw InputError(options.get("--json"), "", "a writable file for --json");
            }
        }

        // plan --config: an OMPL.app problem file, a rigid body in SE(2) or SE(3).
        int runPlanConfig(const Options &options)
        {
            for (const char *other : {"--robot", "--srdf", "--scene", "--request", "--package-path"})
                if (options.has(other))
                    throw UsageError(std::string("--config names the whole problem: no ") + other + " with it");
            for (const std::string &setting : options.all("--set"))
                requireKeyValue(setting);
            const unsigned int warmups = warmupRuns(options);
            ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
            const double timeLimit = timeLimitOf(options, kDefaultTime);

            OmplAppProblem problem = loadOmplAppProblem(options.get("--config"));
            if (options.has("--svg") && problem.config.spatial)
                throw InputError(problem.config.file, "--svg",
                                 "an SE(2) problem: the top view is drawn for 2D problems only");
            og::SimpleSetup &setup = *problem.setup;
            const ob::PlannerPtr planner = allocatePlanner(options.get("--planner", "BurARAstar"),
                                                           setup.getSpaceInformation());
            for (const std::string &setting : options.all("--set"))
                applySetting(*planner, setting);
            setup.setPlanner(planner);
            setup.setup();
            const ob::ProblemDefinitionPtr &pdef = setup.getProblemDefinition();
            using Named = std::pair<const char *, const ob::State *>;
            for (const auto &[which, state] : {Named{"start", pdef->getStartState(0)},
                                               Named{"goal", setup.getGoal()->as<ob::GoalState>()->getState()}})
                if (!problem.checker->isValid(state))
                    std::cerr << "burstar plan: the " << which << " state of " << problem.config.file
                              << " is in collision or out of the volume\n";
            warmUp(setup, *planner, warmups, timeLimit);
            problem.checker->resetCounters();

            const ob::PlannerStatus status = setup.solve(ob::timedPlannerTerminationCondition(timeLimit));
            const ob::StateSpacePtr &space = setup.getStateSpace();
            const std::string text = planJson(*planner, setup, status, problem.checker->collisionChecks(),
                                              problem.checker->distanceQueries(), [&](const ob::State *state) {
                                                  std::vector<double> values;
                                                  space->copyToReals(values, state);
                                                  return values;
                                              });
            writeJson(options, text);
            if (options.has("--svg"))
            {
                const og::PathGeometric *path =
                    status == ob::PlannerStatus::EXACT_SOLUTION ? &setup.getSolutionPath() : nullptr;
                const std::vector<std::string> header{
                    "burstar " BURSTAR_VERSION " plan --config " + problem.config.file + " --planner " +
                        planner->getName(),
                    problem.config.name + ": " + status.asString() + ", top view (x right, y up); robot at start "
                                                                     "(green), goal (red) and along the path"};
                std::ofstream file(options.get("--svg"));
                if (!(file << renderRigidBodySvg(problem, path, header)))
                    throw InputError(options.get("--svg"), "", "a writable file for --svg");
            }
            return status == ob::PlannerStatus::EXACT_SOLUTION ? kExitOk : kExitNoSolution;
        }
    }  // namespace

    int runPlan(int argc, char **argv)
    {
        Options options;
        if (!options.parse(argc, argv,
                           {{"--robot"}, {"--srdf"}, {"--scene"}, {"--request"}, {"--planner"},
                            {"--set", true}, {"--time"}, {"--json"}, {"--svg"}, {"--package-path", true},
                            {"--config"}, {"--warmup"}},
                           "plan"))
        {
            std::cout << kPlanUsage;
            return kExitOk;
        }
        if (!options.positional().empty())
            throw UsageError("unexpected argument '" + options.positional().front() + "'");
        if (options.has("--config"))
            return runPlanConfig(options);
        options.require({"--robot", "--scene", "--request"}, "plan");
        // Usage is judged before any file is read.
        for (const std::string &setting : options.all("--set"))
            requireKeyValue(setting);
        const unsigned int warmups = warmupRuns(options);
        ompl::msg::setLogLevel(ompl::msg::LOG_WARN);

        ProblemOptions problemOptions;
        problemOptions.robot = robotLoadOptions(options.all("--package-path"));
        PlanningProblem problem = loadPlanningProblem(options.get("--robot"), options.get("--srdf"),
                                                      options.get("--scene"), options.get("--request"),
                                                      problemOptions);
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
        giveWorkspace(*planner, problem);
        for (const std::string &setting : options.all("--set"))
            applySetting(*planner, setting);
        setup.setPlanner(planner);
        setup.setup();

        // An invalid start or goal is the planner's answer to give (exit 3, "Invalid start" in the JSON), but the
        // reason is ours to say, in one line, instead of the planners' several.
        const std::string invalidEndpoint = explainInvalidEndpoints(problem, options.get("--request"));
        if (!invalidEndpoint.empty())
        {
            std::cerr << "burstar plan: " << invalidEndpoint << "\n";
            ompl::msg::setLogLevel(ompl::msg::LOG_NONE);
        }
        warmUp(setup, *planner, warmups, timeLimit);
        // The counts in the JSON are the timed solve's: not the endpoint checks above, nor the warm-ups'.
        problem.checker->resetCounters();
        // Polled at every check rather than OMPL's solve(seconds), whose watcher thread looks only every 0.1 s:
        // the run ends within milliseconds of the limit (docs/results.md, "Time-limit overshoot").
        const ob::PlannerStatus status = setup.solve(ob::timedPlannerTerminationCondition(timeLimit));
        const bool solved = status == ob::PlannerStatus::EXACT_SOLUTION;

        const std::string text = planJson(*planner, setup, status, problem.checker->collisionChecks(),
                                          problem.checker->distanceQueries(), [&](const ob::State *state) {
                                              return problem.checker->jointMap().toVector(state);
                                          });
        writeJson(options, text);
        if (options.has("--svg"))
            writePicture(options.get("--svg"), problem, options, *planner, status.asString(), timeLimit);
        return solved ? kExitOk : kExitNoSolution;
    }
}  // namespace burstar::cli
