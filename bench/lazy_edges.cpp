// Eager against lazy edge checks (docs/results.md, "Lazy edges"): BurARAstar and LatticeARAstar on the paper's six
// scenarios and the MotionBenchMaker problems the repository holds, each stopping at its first solution, once with
// lazy_edges = 0 and once with 1, interleaved. Prints one tab-separated line per run: the counts are
// machine-independent (expansions, graph edge checks, state checks, distance queries, pending edges checked), the
// times are CPU seconds of the planning thread (noisy on a shared machine).
//
// Usage: burstar_lazy_edges [--set key=value ...] [--only NAME] [--lazy 0|1] [--repeat N] [--time S] [--expansions N]
//                           [--planner BurARAstar|LatticeARAstar] [--heuristic joint|experience]
//                           [--degrees D] [--paper] [--mbm]
//   --paper / --mbm choose the problem sets (both by default); --only keeps problems whose name contains NAME;
//   --lazy runs one mode only (for callgrind: valgrind --tool=callgrind build/bench/burstar_lazy_edges --only ...);
//   --expansions stops each run after that many (the expansions column then counts them, solved or not).
#include <time.h>

#include <cstring>
#include <iostream>
#include <map>
#include <memory>
#include <string>
#include <vector>

#include <ompl/base/PlannerTerminationCondition.h>
#include <ompl/util/Console.h>

#include "burstar/planners/bur_arastar.h"
#include "burstar/planners/lattice_arastar.h"
#include "burstar/problem/planning_problem.h"

namespace ob = ompl::base;

namespace
{
    const std::string kConfigs = std::string(BURSTAR_SOURCE_DIR) + "/configs/";

    double threadSeconds()
    {
        timespec now{};
        clock_gettime(CLOCK_THREAD_CPUTIME_ID, &now);
        return double(now.tv_sec) + 1e-9 * double(now.tv_nsec);
    }

    struct Problem
    {
        std::string name;
        std::string robot, srdf, scene, request;
        bool panda{false};
    };

    std::vector<Problem> paperProblems()
    {
        std::vector<Problem> problems;
        const char *levels[] = {"EASY", "MEDIUM", "HARD"};
        for (const int dof : {2, 7})
            for (int scene = 1; scene <= 3; ++scene)
            {
                const std::string arm = "planar_" + std::to_string(dof) + "dof";
                const std::string dir = kConfigs + "scenarios/" + arm + "/";
                problems.push_back({std::to_string(dof) + "DoF_" + levels[scene - 1],
                                    kConfigs + "robots/" + arm + "/" + arm + ".urdf", "",
                                    dir + "scene000" + std::to_string(scene) + ".yaml",
                                    dir + "request000" + std::to_string(scene) + ".yaml", false});
            }
        return problems;
    }

    std::vector<Problem> mbmProblems()
    {
        std::vector<Problem> problems;
        for (const char *scene : {"bookshelf_small_panda", "bookshelf_tall_panda", "bookshelf_thin_panda", "box_panda",
                                  "cage_panda", "table_pick_panda", "table_under_pick_panda"})
            for (const char *number : {"0001", "0002", "0003"})
            {
                const std::string dir = kConfigs + "scenarios/mbm_panda/" + scene + "/";
                problems.push_back({std::string(scene) + "_" + number, kConfigs + "robots/panda/panda_spherized.urdf",
                                    kConfigs + "robots/panda/panda.srdf", dir + "scene" + number + ".yaml",
                                    dir + "request" + number + ".yaml", true});
            }
        return problems;
    }

    struct Settings
    {
        std::string planner{"BurARAstar"};
        std::string heuristic{"experience"};
        double degrees{0.0};  ///< 0: the planner's default (8 deg) on the Panda, 10 deg on the planar arms
        double timeLimit{60.0};
        int repeat{1};
        int lazy{-1};  ///< -1: both, interleaved
        std::uint64_t expansions{0};  ///< > 0: stop after this many expansions (for instruction counts per expansion)
        std::map<std::string, std::string> extra;
    };

    void runOnce(const Problem &p, const Settings &s, bool lazy, int run)
    {
        burstar::PlanningProblem problem = burstar::loadPlanningProblem(p.robot, p.srdf, p.scene, p.request);
        const auto si = problem.setup->getSpaceInformation();
        std::shared_ptr<burstar::ARAStarPlanner> planner;
        if (s.planner == "LatticeARAstar")
            planner = std::make_shared<burstar::LatticeARAstar>(si);
        else
            planner = std::make_shared<burstar::BurARAstar>(si);
        auto set = [&](const std::string &key, const std::string &value) {
            if (!planner->params().setParam(key, value))
                throw std::runtime_error("cannot set " + key + " = " + value);
        };
        set("heuristic", s.heuristic);
        set("epsilon", p.panda ? "10" : p.name.rfind("2DoF", 0) == 0 ? "10" : "50");
        set("repair_time", "0");
        const double degrees = s.degrees > 0.0 ? s.degrees : p.panda ? 8.0 : 10.0;
        set("primitive_length", ompl::toString(degrees * M_PI / 180.0));
        set("lazy_edges", lazy ? "1" : "0");
        for (const auto &[key, value] : s.extra)
            set(key, value);
        problem.setup->setPlanner(planner);
        problem.setup->setup();
        problem.checker->resetCounters();
        const double started = threadSeconds();
        const auto deadline = ob::timedPlannerTerminationCondition(s.timeLimit);
        const ob::PlannerStatus status = problem.setup->solve(ob::PlannerTerminationCondition([&] {
            return deadline() || (s.expansions > 0 && planner->expansions() >= s.expansions);
        }));
        const double cpu = threadSeconds() - started;
        auto progress = planner->getPlannerProgressProperties();
        const auto *burs = dynamic_cast<const burstar::BurARAstar *>(planner.get());
        const bool solved = status == ob::PlannerStatus::EXACT_SOLUTION;
        std::cout << p.name << '\t' << s.planner << '\t' << s.heuristic << '\t' << degrees << '\t' << (lazy ? 1 : 0)
                  << '\t' << run << '\t' << (solved ? 1 : 0) << '\t'
                  << (solved ? planner->firstSolutionExpansions() : planner->expansions()) << '\t'
                  << progress["collision checks INTEGER"]() << '\t' << problem.checker->collisionChecks() << '\t'
                  << progress["distance queries INTEGER"]() << '\t'
                  << (burs && burs->burPrimitives() ? burs->burPrimitives()->fallbackMoves() : 0) << '\t'
                  << planner->pendingChecks() << '\t' << planner->bestCost() << '\t' << cpu << std::endl;
    }
}  // namespace

int main(int argc, char **argv)
{
    Settings settings;
    std::string only;
    bool paper = false, mbm = false;
    for (int i = 1; i < argc; ++i)
    {
        const std::string arg = argv[i];
        const auto value = [&]() -> std::string {
            if (i + 1 >= argc)
                throw std::runtime_error(arg + " needs a value");
            return argv[++i];
        };
        if (arg == "--set")
        {
            const std::string kv = value();
            const auto eq = kv.find('=');
            if (eq == std::string::npos)
                throw std::runtime_error("--set needs key=value, got " + kv);
            settings.extra[kv.substr(0, eq)] = kv.substr(eq + 1);
        }
        else if (arg == "--only")
            only = value();
        else if (arg == "--lazy")
            settings.lazy = std::stoi(value());
        else if (arg == "--expansions")
            settings.expansions = std::stoull(value());
        else if (arg == "--repeat")
            settings.repeat = std::stoi(value());
        else if (arg == "--time")
            settings.timeLimit = std::stod(value());
        else if (arg == "--planner")
            settings.planner = value();
        else if (arg == "--heuristic")
            settings.heuristic = value();
        else if (arg == "--degrees")
            settings.degrees = std::stod(value());
        else if (arg == "--paper")
            paper = true;
        else if (arg == "--mbm")
            mbm = true;
        else
        {
            std::cerr << "burstar_lazy_edges: unknown argument " << arg << "\n";
            return 2;
        }
    }
    if (!paper && !mbm)
        paper = mbm = true;
    ompl::msg::setLogLevel(ompl::msg::LOG_ERROR);
    std::vector<Problem> problems;
    if (paper)
        problems = paperProblems();
    if (mbm)
        for (const Problem &p : mbmProblems())
            problems.push_back(p);
    std::cout << "problem\tplanner\theuristic\tdegrees\tlazy\trun\tsolved\tfirst_expansions\tedge_checks\tstate_checks"
                 "\tdistance_queries\tfallback_moves\tpending_checks\tcost\tcpu_s\n";
    for (const Problem &p : problems)
    {
        if (!only.empty() && p.name.find(only) == std::string::npos)
            continue;
        for (int run = 0; run < settings.repeat; ++run)
            for (const int lazy : {0, 1})
                if (settings.lazy < 0 || settings.lazy == lazy)
                    runOnce(p, settings, lazy == 1, run);
    }
    return 0;
}
