#include "micro_first_solution.h"

#include <chrono>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include <ompl/base/PlannerTerminationCondition.h>
#include <ompl/base/ProblemDefinition.h>
#include <ompl/base/ScopedState.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>
#include <ompl/util/Console.h>

#include "burstar/planners/bur_arastar.h"
#include "burstar/problem/planning_problem.h"
#include "burstar/search/guide_tree.h"

namespace ob = ompl::base;
namespace og = ompl::geometric;

namespace burstar::micro
{
    struct FirstSolutionProblem
    {
        std::string name;
        PlanningProblem problem;
    };

    // Outside the anonymous namespace so that scripts/micro_counts.sh can name it: the problems' loading is
    // dumped apart from the benchmarks.
    const std::vector<std::unique_ptr<FirstSolutionProblem>> &firstSolutionProblems();

    const std::vector<std::unique_ptr<FirstSolutionProblem>> &firstSolutionProblems()
    {
        static const std::vector<std::unique_ptr<FirstSolutionProblem>> all = []
        {
            ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
            const std::string root = std::string(BURSTAR_SOURCE_DIR) + "/configs/";
            std::vector<std::unique_ptr<FirstSolutionProblem>> loaded;
            const char *levels[] = {"EASY", "MEDIUM", "HARD"};
            for (int dof : {2, 7})
                for (int level = 0; level < 3; ++level)
                {
                    const std::string arm = "planar_" + std::to_string(dof) + "dof";
                    const std::string folder = root + "scenarios/" + arm + "/";
                    const std::string number = "000" + std::to_string(level + 1);
                    auto p = std::make_unique<FirstSolutionProblem>();
                    p->name = std::to_string(dof) + "DoF_" + levels[level];
                    p->problem = loadPlanningProblem(root + "robots/" + arm + "/" + arm + ".urdf", "",
                                                     folder + "scene" + number + ".yaml",
                                                     folder + "request" + number + ".yaml");
                    p->problem.setup->getSpaceInformation()->setup();
                    loaded.push_back(std::move(p));
                }
            auto panda = std::make_unique<FirstSolutionProblem>();
            panda->name = "Panda_bookshelf";
            panda->problem = loadPlanningProblem(
                root + "robots/panda/panda_spherized.urdf", root + "robots/panda/panda.srdf",
                root + "scenarios/mbm_panda/bookshelf_small_panda/scene0001.yaml",
                root + "scenarios/mbm_panda/bookshelf_small_panda/request0001.yaml");
            panda->problem.setup->getSpaceInformation()->setup();
            loaded.push_back(std::move(panda));
            return loaded;
        }();
        return all;
    }

    namespace
    {
        // A time limit polled in the planner's own thread: OMPL's solve(seconds) and Benchmark poll from a
        // thread of their own, whose join adds up to a millisecond to every solve.
        ob::PlannerTerminationCondition limit(double seconds)
        {
            const auto end = std::chrono::steady_clock::now() + std::chrono::duration<double>(seconds);
            return ob::PlannerTerminationCondition([end] { return std::chrono::steady_clock::now() > end; });
        }

        void counters(benchmark::State &state, const PlanningProblem &problem, std::size_t checksBefore,
                      std::size_t queriesBefore, std::size_t solved)
        {
            const double n = double(state.iterations());
            state.counters["state_checks"] = double(problem.checker->collisionChecks() - checksBefore) / n;
            state.counters["distance_queries"] = double(problem.checker->distanceQueries() - queriesBefore) / n;
            state.counters["solved"] = double(solved) / n;
        }

        // The guide path alone, as BurARAstar grows it (its seed the iteration number).
        void guide(benchmark::State &state, std::size_t index)
        {
            const PlanningProblem &p = firstSolutionProblems()[index]->problem;
            const auto &si = p.setup->getSpaceInformation();
            const std::size_t checks = p.checker->collisionChecks(), queries = p.checker->distanceQueries();
            std::uint32_t seed = 1;
            std::size_t solved = 0;
            double nodes = 0, burs = 0, spines = 0, spineLength = 0, checkedSteps = 0, iterations = 0;
            double stepsUndone = 0, shortcutsUndone = 0;
            for (auto _ : state)
            {
                const ob::PlannerTerminationCondition stop = limit(5.0);
                GuideTree tree(si, p.checker->jointMap(), seed++, GuideTree::Options());
                solved += !tree.solve(p.start, p.goal, [&] { return stop(); }).empty();
                const GuideTree::Statistics &s = tree.statistics();
                nodes += s.nodes;
                burs += s.burCount;
                spines += s.spines;
                spineLength += s.spineLength;
                checkedSteps += s.checkedSteps;
                stepsUndone += s.stepsUndone;
                shortcutsUndone += s.shortcutsUndone;
                iterations += s.iterations;
            }
            counters(state, p, checks, queries, solved);
            const double n = double(state.iterations());
            state.counters["nodes"] = nodes / n;
            state.counters["burs"] = burs / n;
            state.counters["spines"] = spines / n;
            state.counters["spine_length"] = spines > 0 ? spineLength / spines : 0.0;
            state.counters["checked_steps"] = checkedSteps / n;
            state.counters["steps_undone"] = stepsUndone / n;
            state.counters["shortcuts_undone"] = shortcutsUndone / n;
            state.counters["guide_iterations"] = iterations / n;
        }

        // The planner's solve() from clear() to its first solution: BurARAstar with its defaults, or RRTConnect.
        void firstSolution(benchmark::State &state, std::size_t index, bool bur)
        {
            const PlanningProblem &p = firstSolutionProblems()[index]->problem;
            const auto &si = p.setup->getSpaceInformation();
            auto pdef = std::make_shared<ob::ProblemDefinition>(si);
            ob::ScopedState<> start(si), goal(si);
            p.checker->jointMap().fromVector(p.start.data(), start.get());
            p.checker->jointMap().fromVector(p.goal.data(), goal.get());
            pdef->setStartAndGoalStates(start, goal);
            ob::PlannerPtr planner;
            if (bur)
            {
                planner = std::make_shared<BurARAstar>(si);
                planner->params().setParam("repair_time", "0");
            }
            else
                planner = std::make_shared<og::RRTConnect>(si);
            planner->setProblemDefinition(pdef);
            planner->setup();
            const std::size_t checks = p.checker->collisionChecks(), queries = p.checker->distanceQueries();
            std::uint32_t seed = 1;
            std::size_t solved = 0;
            for (auto _ : state)
            {
                state.PauseTiming();
                planner->clear();
                pdef->clearSolutionPaths();
                if (bur)
                    planner->params().setParam("seed", std::to_string(seed++));
                state.ResumeTiming();
                solved += planner->solve(limit(5.0)) == ob::PlannerStatus::EXACT_SOLUTION;
            }
            counters(state, p, checks, queries, solved);
        }
    }  // namespace

    void registerFirstSolutionBenchmarks(benchmark::IterationCount iterations)
    {
        // A whole solve is a thousand expansions' worth: a fixed count under callgrind stays at 20 solves.
        if (iterations > 20)
            iterations = 20;
        for (std::size_t index = 0; index < firstSolutionProblems().size(); ++index)
        {
            const std::string prefix = firstSolutionProblems()[index]->name + "/";
            for (auto *b : {benchmark::RegisterBenchmark((prefix + "Guide").c_str(), guide, index),
                            benchmark::RegisterBenchmark((prefix + "BurFirstSolution").c_str(), firstSolution, index,
                                                         true),
                            benchmark::RegisterBenchmark((prefix + "RRTConnectSolve").c_str(), firstSolution, index,
                                                         false)})
            {
                b->Unit(benchmark::kMillisecond);
                if (iterations > 0)
                    b->Iterations(iterations);
            }
        }
    }
}  // namespace burstar::micro
