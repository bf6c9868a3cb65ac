// Scenes of many objects (docs/results.md, "Scenes of many objects (issue 15, item 5)"): MotionBenchMaker box_panda
// 0001 with N extra boxes of 5 cm placed 1.6-3 m from the base, where the arm never reaches, so that every one of
// them is an obstacle the checker must rule out and none changes the answer. BurARAstar (defaults) and RRTConnect
// through burstar's checker, each stopping at its first solution, the two interleaved. Prints one tab-separated
// line per run: wall seconds of solve() and of building the problem (the checker's CollisionWorld, its
// broadphase), the distance queries and state checks (machine-independent), the path length.
//
// Usage: burstar_far_boxes [--counts 0,100,1000,5000] [--repeat N] [--seed S] [--planner-seed S] [--time S]
//                          [--planner NAME] [--no-broadphase]
//   --seed places the boxes; --planner-seed seeds OMPL's sampling (once per process: the runs of one process
//   differ, the same seed in another process repeats them) and BurARAstar's `seed`; --planner runs BurARAstar or
//   RRTConnect only; --no-broadphase checks every obstacle (the reference). bench/far_boxes.sh runs one process
//   per run, so that every count sees the same samples, and prints medians.
#include <chrono>
#include <cmath>
#include <iostream>
#include <random>
#include <sstream>
#include <string>
#include <vector>

#include <ompl/base/PlannerTerminationCondition.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>

#include "burstar/planners/bur_arastar.h"
#include "burstar/problem/planning_problem.h"

namespace ob = ompl::base;

namespace
{
    const std::string kConfigs = std::string(BURSTAR_SOURCE_DIR) + "/configs/";

    double since(std::chrono::steady_clock::time_point start)
    {
        return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    }

    /// count boxes of 5 cm, their centres uniform in direction and 1.6-3 m from the robot's base (the origin),
    /// turned at random; the same boxes for the same seed.
    void addFarBoxes(burstar::Scene &scene, int count, std::uint64_t seed)
    {
        std::mt19937_64 random(seed);
        std::uniform_real_distribution<double> unit(0.0, 1.0);
        std::normal_distribution<double> normal(0.0, 1.0);
        for (int i = 0; i < count; ++i)
        {
            Eigen::Vector3d direction(normal(random), normal(random), normal(random));
            direction.normalize();
            const double distance = 1.6 + 1.4 * unit(random);
            Eigen::Quaterniond turn(normal(random), normal(random), normal(random), normal(random));
            turn.normalize();
            Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
            pose.linear() = turn.toRotationMatrix();
            pose.translation() = distance * direction;
            scene.obstacles.push_back({"far_box_" + std::to_string(i), burstar::Shape::box({0.05, 0.05, 0.05}, pose)});
        }
    }

    // Out of line and named, for callgrind: --toggle-collect='*solveToFirstSolution*' counts the planning alone.
    __attribute__((noinline)) ob::PlannerStatus solveToFirstSolution(ompl::geometric::SimpleSetup &setup,
                                                                     double timeLimit)
    {
        return setup.solve(ob::plannerOrTerminationCondition(
            ob::timedPlannerTerminationCondition(timeLimit),
            ob::exactSolnPlannerTerminationCondition(setup.getProblemDefinition())));
    }

    struct Settings
    {
        std::vector<int> counts{0, 100, 1000, 5000};
        int repeat{3};
        std::uint64_t seed{1};         ///< of the boxes
        std::uint64_t plannerSeed{1};  ///< OMPL's and BurARAstar's
        double timeLimit{10.0};
        std::string planner;  // empty: both
        bool broadphase{true};
    };

    void runOnce(const std::string &plannerName, int count, int run, const Settings &s)
    {
        const std::string dir = kConfigs + "scenarios/mbm_panda/box_panda/";
        auto robot = burstar::loadRobot(kConfigs + "robots/panda/panda_spherized.urdf",
                                        kConfigs + "robots/panda/panda.srdf");
        burstar::Scene scene = burstar::loadScene(dir + "scene0001.yaml");
        addFarBoxes(scene, count, s.seed);
        burstar::PlanRequest request = burstar::loadRequest(dir + "request0001.yaml");
        burstar::ProblemOptions options;
        options.checker.broadphase = s.broadphase;
        const auto built = std::chrono::steady_clock::now();
        burstar::PlanningProblem problem =
            burstar::makePlanningProblem(robot, std::move(scene), std::move(request), options);
        const double buildSeconds = since(built);
        const auto si = problem.setup->getSpaceInformation();
        ob::PlannerPtr planner;
        if (plannerName == "RRTConnect")
            planner = std::make_shared<ompl::geometric::RRTConnect>(si);
        else
            planner = std::make_shared<burstar::BurARAstar>(si);
        if (planner->params().hasParam("seed"))
            planner->params().setParam("seed", std::to_string(s.plannerSeed));
        problem.setup->setPlanner(planner);
        problem.setup->setup();
        problem.checker->resetCounters();
        const auto started = std::chrono::steady_clock::now();
        const ob::PlannerStatus status = solveToFirstSolution(*problem.setup, s.timeLimit);
        const double seconds = since(started);
        const bool solved = status == ob::PlannerStatus::EXACT_SOLUTION;
        std::cout << count << '\t' << plannerName << '\t' << run << '\t' << (s.broadphase ? 1 : 0) << '\t'
                  << (solved ? 1 : 0) << '\t' << seconds << '\t' << buildSeconds << '\t'
                  << problem.checker->distanceQueries() << '\t' << problem.checker->collisionChecks() << '\t'
                  << (solved ? problem.setup->getSolutionPath().length() : 0.0) << std::endl;
    }
}  // namespace

int main(int argc, char **argv)
{
    Settings settings;
    for (int i = 1; i < argc; ++i)
    {
        const std::string arg = argv[i];
        const auto value = [&]() -> std::string
        {
            if (i + 1 >= argc)
                throw std::runtime_error(arg + " needs a value");
            return argv[++i];
        };
        if (arg == "--counts")
        {
            settings.counts.clear();
            std::istringstream list(value());
            for (std::string item; std::getline(list, item, ',');)
                settings.counts.push_back(std::stoi(item));
        }
        else if (arg == "--repeat")
            settings.repeat = std::stoi(value());
        else if (arg == "--seed")
            settings.seed = std::stoull(value());
        else if (arg == "--planner-seed")
            settings.plannerSeed = std::stoull(value());
        else if (arg == "--time")
            settings.timeLimit = std::stod(value());
        else if (arg == "--planner")
            settings.planner = value();
        else if (arg == "--no-broadphase")
            settings.broadphase = false;
        else
        {
            std::cerr << "burstar_far_boxes: unknown argument " << arg << "\n";
            return 2;
        }
    }
    ompl::msg::setLogLevel(ompl::msg::LOG_ERROR);
    // Before any planner exists: RRTConnect's samples then repeat from one invocation to the next.
    ompl::RNG::setSeed(static_cast<std::uint_fast32_t>(settings.plannerSeed));
    std::cout << "far_boxes\tplanner\trun\tbroadphase\tsolved\tsolve_s\tbuild_s\tdistance_queries\tstate_checks"
                 "\tpath_length\n";
    for (const int count : settings.counts)
        for (int run = 0; run < settings.repeat; ++run)
            for (const char *name : {"BurARAstar", "RRTConnect"})
                if (settings.planner.empty() || settings.planner == name)
                    runOnce(name, count, run, settings);
    return 0;
}
