// How far past their time limit the planners return (docs/results.md, "Time-limit overshoot"), and how long
// the work between two termination polls can take:
//   1. ARA*'s re-keying of OPEN between iterations (nextIteration), with 10^5 .. 4*10^6 states in OPEN, on a
//      synthetic graph that fills OPEN in one expansion;
//   2. BurARAstar and LatticeARAstar on the paper's hard scenes and a MotionBenchMaker Panda scene, at
//      epsilon 1 .. 100, stopped by a termination condition polled at every expansion, by OMPL's threaded one
//      (solve(T) for T >= 1 s, checked every 0.1 s, as Benchmark does) and by the planners' own planning_time;
//   3. one 20 s run, in which the lattice's arrays and hash table grow several times.
// Prints markdown tables. Usage: burstar_overshoot [--quick]
#include <time.h>

#include <algorithm>
#include <chrono>
#include <cstring>
#include <iomanip>
#include <iostream>
#include <memory>
#include <sstream>
#include <string>
#include <vector>

#include <ompl/base/PlannerData.h>
#include <ompl/base/PlannerTerminationCondition.h>
#include <ompl/util/Console.h>

#include "burstar/planners/bur_arastar.h"
#include "burstar/planners/lattice_arastar.h"
#include "burstar/problem/planning_problem.h"
#include "burstar/search/arastar.h"

namespace ob = ompl::base;

namespace
{
    using Clock = std::chrono::steady_clock;

    double secondsSince(Clock::time_point start)
    {
        return std::chrono::duration<double>(Clock::now() - start).count();
    }

    /// CPU time of the calling thread: a stretch of it is the planner's own work, without the time other
    /// processes had the core (the machine is shared).
    double threadSeconds()
    {
        timespec now{};
        clock_gettime(CLOCK_THREAD_CPUTIME_ID, &now);
        return double(now.tv_sec) + 1e-9 * double(now.tv_nsec);
    }

    // Start 0 fans out to states 2 .. n+1 (cost 1 each), each of which reaches the goal 1 at a cost a little
    // above 1: the first expansion fills OPEN with n states, the second finds the goal, and the iteration ends
    // with all of them still in OPEN.
    class FanGraph : public burstar::SearchGraph, public burstar::Heuristic
    {
    public:
        explicit FanGraph(std::size_t fan) : fan_(fan) {}
        burstar::StateId startState() const override { return 0; }
        burstar::StateId goalState() const override { return 1; }
        std::size_t stateCount() const override { return fan_ + 2; }
        void successors(burstar::StateId state, std::vector<burstar::Successor> &out) override
        {
            if (state == 0)
                for (std::size_t i = 0; i < fan_; ++i)
                    out.push_back({static_cast<burstar::StateId>(i + 2), 1.0});
            else if (state != 1)
                out.push_back({1, 1.0 + 1e-9 * static_cast<double>(state)});
        }
        double costToGo(burstar::StateId state) override
        {
            return state == 1 ? 0.0 : state == 0 ? 2.0 : 1.0 + 1e-9 * static_cast<double>(state % 1000);
        }

    private:
        std::size_t fan_;
    };

    // The re-key runs inside the search() after nextIteration(); the stop function it polls records the longest
    // stretch of work between two polls.
    void rekeyTable(const std::vector<std::size_t> &sizes)
    {
        std::cout << "| states in OPEN | re-key, total [ms] | longest stretch between two polls [ms] |\n"
                     "|---:|---:|---:|\n";
        for (const std::size_t size : sizes)
        {
            FanGraph graph(size);
            burstar::ARAStar search(graph, graph);
            burstar::ARAStar::Options options;
            options.initialEpsilon = 10.0;
            search.reset(options);
            const auto outcome = search.search([] { return false; });
            if (outcome != burstar::ARAStar::Outcome::Solved)
            {
                std::cerr << "overshoot: the fan graph did not solve\n";
                continue;
            }
            const auto started = Clock::now();
            auto lastPoll = started;
            double longest = 0.0;
            search.nextIteration();
            search.search([&] {
                longest = std::max(longest, secondsSince(lastPoll));
                lastPoll = Clock::now();
                return false;
            });
            longest = std::max(longest, secondsSince(lastPoll));
            std::cout << "| " << size << " | " << std::fixed << std::setprecision(1) << 1000.0 * secondsSince(started)
                      << " | " << std::setprecision(2) << 1000.0 * longest << " |" << std::defaultfloat << "\n";
        }
        std::cout << "\n";
    }

    std::string milliseconds(double seconds)
    {
        std::ostringstream text;
        text << std::fixed << std::setprecision(1) << 1000.0 * seconds;
        return text.str();
    }

    struct Scenario
    {
        std::string name;
        std::string robot, srdf, scene, request;
        double primitiveLength;  ///< fine enough that no run ends before its limit
    };

    std::vector<Scenario> scenarios()
    {
        const std::string configs = std::string(BURSTAR_SOURCE_DIR) + "/configs/";
        const auto planar = [&](int dof, const std::string &name, double degrees) {
            const std::string arm = "planar_" + std::to_string(dof) + "dof";
            return Scenario{name, configs + "robots/" + arm + "/" + arm + ".urdf", "",
                            configs + "scenarios/" + arm + "/scene0003.yaml",
                            configs + "scenarios/" + arm + "/request0003.yaml", degrees * M_PI / 180.0};
        };
        const std::string mbm = configs + "scenarios/mbm_panda/bookshelf_thin_panda/";
        return {planar(2, "2DoF_HARD", 0.05), planar(7, "7DoF_HARD", 1.0),
                {"panda bookshelf_thin 1", configs + "robots/panda/panda_spherized.urdf",
                 configs + "robots/panda/panda.srdf", mbm + "scene0001.yaml", mbm + "request0001.yaml",
                 1.0 * M_PI / 180.0}};
    }

    enum class Stop
    {
        PolledPtc,     ///< timedPlannerTerminationCondition(T): evaluated at every poll
        ThreadedPtc,   ///< timedPlannerTerminationCondition(T, 0.1): a thread evaluates it every 0.1 s
        PlanningTime,  ///< the planner's planning_time parameter, infinite ptc
    };

    const char *stopName(Stop stop)
    {
        switch (stop)
        {
            case Stop::PolledPtc:
                return "ptc polled";
            case Stop::ThreadedPtc:
                return "ptc, thread 0.1 s";
            case Stop::PlanningTime:
                return "planning_time";
        }
        return "";
    }

    struct Measured
    {
        double longestBetweenPolls{0.0};  ///< the longest stretch of wall time without a look at the ptc
        double longestCpuBetweenPolls{0.0};  ///< the same in the planner thread's CPU time
        double worstOvershoot{-1.0};
        double meanOvershoot{0.0};
        double worstPlannerData{0.0};
        int solvedRuns{0};
        std::uint64_t expansions{0};
    };

    Measured measure(const Scenario &scenario, const std::string &plannerName, double epsilon, Stop stop,
                     double limit, int repeats)
    {
        Measured result;
        for (int run = 0; run < repeats; ++run)
        {
            burstar::PlanningProblem problem =
                burstar::loadPlanningProblem(scenario.robot, scenario.srdf, scenario.scene, scenario.request);
            std::shared_ptr<burstar::ARAStarPlanner> planner;
            if (plannerName == "BurARAstar")
                planner = std::make_shared<burstar::BurARAstar>(problem.setup->getSpaceInformation());
            else
                planner = std::make_shared<burstar::LatticeARAstar>(problem.setup->getSpaceInformation());
            planner->setEpsilon(epsilon);
            planner->setPrimitiveLength(scenario.primitiveLength);
            if (stop == Stop::PlanningTime)
            {
                planner->setPlanningTime(limit);
                planner->setRepairTime(limit);
            }
            problem.setup->setPlanner(planner);
            problem.setup->setup();

            const auto started = Clock::now();
            auto lastPoll = started;
            double longest = 0.0;
            double lastCpu = threadSeconds();
            double longestCpu = 0.0;
            const ob::PlannerTerminationCondition polled([&] {
                const auto now = Clock::now();
                longest = std::max(longest, std::chrono::duration<double>(now - lastPoll).count());
                lastPoll = now;
                const double cpu = threadSeconds();
                longestCpu = std::max(longestCpu, cpu - lastCpu);
                lastCpu = cpu;
                return std::chrono::duration<double>(now - started).count() >= limit;
            });
            ob::PlannerStatus status;
            if (stop == Stop::PolledPtc)
                status = planner->solve(polled);
            else if (stop == Stop::ThreadedPtc)
                status = planner->solve(ob::timedPlannerTerminationCondition(limit, 0.1));
            else
                status = planner->solve(ob::plannerNonTerminatingCondition());
            const auto solveEnded = Clock::now();
            const double overshoot = std::chrono::duration<double>(solveEnded - started).count() - limit;
            // The last stretch, from the last poll to the return, counts too.
            longest = std::max(longest, std::chrono::duration<double>(solveEnded - lastPoll).count());

            const auto dataStarted = Clock::now();
            ob::PlannerData data(problem.setup->getSpaceInformation());
            planner->getPlannerData(data);
            result.worstPlannerData = std::max(result.worstPlannerData, secondsSince(dataStarted));

            if (stop == Stop::PolledPtc)
            {
                result.longestBetweenPolls = std::max(result.longestBetweenPolls, longest);
                result.longestCpuBetweenPolls = std::max(result.longestCpuBetweenPolls, longestCpu);
            }
            result.worstOvershoot = std::max(result.worstOvershoot, overshoot);
            result.meanOvershoot += overshoot / repeats;
            result.solvedRuns += status == ob::PlannerStatus::EXACT_SOLUTION;
            result.expansions = std::max<std::uint64_t>(result.expansions, planner->expansions());
        }
        return result;
    }
}  // namespace

int main(int argc, char **argv)
{
    const bool quick = argc > 1 && !std::strcmp(argv[1], "--quick");
    ompl::msg::setLogLevel(ompl::msg::LOG_ERROR);

    std::cout << "## ARA* re-key of OPEN\n\n";
    rekeyTable(quick ? std::vector<std::size_t>{100000, 1000000}
                     : std::vector<std::size_t>{100000, 1000000, 4000000});

    const int repeats = quick ? 1 : 3;
    const double limit = 1.0;
    std::cout << "## Planners, time limit " << limit << " s, " << repeats << " runs each\n\n"
              << "| scenario | planner | epsilon | stopped by | overshoot mean [ms] | overshoot max [ms] | "
                 "longest between polls [ms] | the same, CPU [ms] | solved runs | expansions (max) | "
                 "getPlannerData max [ms] |\n"
              << "|---|---|---:|---|---:|---:|---:|---:|---:|---:|---:|\n";
    for (const Scenario &scenario : scenarios())
        for (const std::string planner : {"BurARAstar", "LatticeARAstar"})
            for (const double epsilon : {1.0, 2.0, 10.0, 100.0})
                for (const Stop stop : {Stop::PolledPtc, Stop::ThreadedPtc, Stop::PlanningTime})
                {
                    if (quick && stop != Stop::PolledPtc)
                        continue;
                    const Measured m = measure(scenario, planner, epsilon, stop, limit, repeats);
                    std::cout << "| " << scenario.name << " | " << planner << " | " << std::setprecision(6)
                              << epsilon << " | "
                              << stopName(stop) << " | " << std::fixed << std::setprecision(1)
                              << 1000.0 * m.meanOvershoot << " | " << 1000.0 * m.worstOvershoot << " | "
                              << (stop == Stop::PolledPtc ? milliseconds(m.longestBetweenPolls) : "") << " | "
                              << (stop == Stop::PolledPtc ? milliseconds(m.longestCpuBetweenPolls) : "") << " | "
                              << m.solvedRuns << "/" << repeats << " | " << m.expansions << " | "
                              << 1000.0 * m.worstPlannerData << " |" << std::defaultfloat << std::endl;
                }

    if (!quick)
    {
        // Millions of lattice states: the arrays and the hash table grow several times during the run.
        const double longLimit = 20.0;
        std::cout << "\n## One long run: 7DoF_HARD, LatticeARAstar, epsilon 1, " << longLimit << " s\n\n"
                  << "| overshoot [ms] | longest between polls [ms] | the same, CPU [ms] | expansions |\n"
                     "|---:|---:|---:|---:|\n";
        const Measured m = measure(scenarios()[1], "LatticeARAstar", 1.0, Stop::PolledPtc, longLimit, 1);
        std::cout << "| " << milliseconds(m.worstOvershoot) << " | " << milliseconds(m.longestBetweenPolls) << " | "
                  << milliseconds(m.longestCpuBetweenPolls) << " | " << m.expansions << " |" << std::endl;
    }
    return 0;
}
