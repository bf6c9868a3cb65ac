#include "micro_scenarios.h"

#include <algorithm>
#include <cmath>

#include <ompl/util/Console.h>

#include "burstar/search/arastar.h"
#include "burstar/search/bur_primitives.h"
#include "burstar/search/joint_lattice_graph.h"

namespace burstar::micro
{
    namespace
    {
        constexpr double kDegree = 3.14159265358979323846 / 180.0;
        // Enough expansions to leave the start's neighbourhood, few enough to record in about a second.
        constexpr std::uint64_t kRecordedExpansions = 20000;
        constexpr std::size_t kKeptStates = 2000;

        std::unique_ptr<MicroScenario> load(const std::string &name, const std::string &urdf, const std::string &srdf,
                                            const std::string &scene, const std::string &request)
        {
            const std::string root = std::string(BURSTAR_SOURCE_DIR) + "/configs/";
            auto scenario = std::make_unique<MicroScenario>();
            scenario->name = name;
            scenario->problem = loadPlanningProblem(root + urdf, srdf.empty() ? "" : root + srdf, root + scene,
                                                    root + request);
            scenario->problem.setup->getSpaceInformation()->setup();
            scenario->primitiveLength = 9.0 * kDegree;

            // A BurARAstar search as the planner runs it (paper settings: epsilon 50, d_crit 0.03 m), through
            // its anytime iterations when the first solution comes early.
            const PlanningProblem &problem = scenario->problem;
            const auto &si = problem.setup->getSpaceInformation();
            const JointVectorMap &map = problem.checker->jointMap();
            BurPrimitives::Options burOptions;
            burOptions.criticalDistance = scenario->criticalDistance;
            BurPrimitives burs(si, *problem.checker, map, burOptions);
            JointLatticeGraph graph(si, map, burs);
            JointDistanceHeuristic heuristic(graph);
            ARAStar search(graph, heuristic);
            JointLatticeGraph::Options graphOptions;
            graphOptions.resolution = scenario->primitiveLength;
            graph.reset(problem.start.data(), {problem.goal}, graphOptions);
            ARAStar::Options searchOptions;
            searchOptions.initialEpsilon = scenario->epsilon;
            search.recordExpansions(true);
            search.reset(searchOptions);
            const auto budgetSpent = [&] { return search.expansions() >= kRecordedExpansions; };
            while (search.search(budgetSpent) == ARAStar::Outcome::Solved && !search.finished())
                search.nextIteration();

            const auto &order = search.expansionOrder();
            const std::size_t stride = std::max<std::size_t>(1, order.size() / kKeptStates);
            for (std::size_t i = 0; i < order.size(); i += stride)
            {
                scenario->states.emplace_back(graph.lattice().dimension());
                graph.lattice().copyValues(order[i], scenario->states.back().data());
            }
            return scenario;
        }
    }  // namespace

    const std::vector<std::unique_ptr<MicroScenario>> &scenarios()
    {
        static const std::vector<std::unique_ptr<MicroScenario>> all = []
        {
            ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
            std::vector<std::unique_ptr<MicroScenario>> loaded;
            loaded.push_back(load("7DoF_HARD", "robots/planar_7dof/planar_7dof.urdf", "",
                                  "scenarios/planar_7dof/scene0003.yaml", "scenarios/planar_7dof/request0003.yaml"));
            loaded.push_back(load("Panda_bookshelf", "robots/panda/panda_spherized.urdf", "robots/panda/panda.srdf",
                                  "scenarios/mbm_panda/bookshelf_small_panda/scene0001.yaml",
                                  "scenarios/mbm_panda/bookshelf_small_panda/request0001.yaml"));
            return loaded;
        }();
        return all;
    }
}  // namespace burstar::micro
