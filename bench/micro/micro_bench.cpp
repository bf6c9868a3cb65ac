// Micro-benchmarks of what one expansion costs, piece by piece: forward kinematics, a state check, the
// whole-robot clearance query and its parts, an edge check, one BurARAstar and one LatticeARAstar expansion,
// on the planar 7-DoF HARD scene and on the Panda in a bookshelf (micro_scenarios.h).
//
// "One expansion" is measured two ways:
//  - *Search: a search from the problem's start with a fixed expansion budget, its time divided by the budget.
//    This is what a search pays per expansion: ARA* bookkeeping, lattice hashing, the clearance query, edge
//    checks (with the graph's edge cache, as in a real search) and the goal connection.
//  - *ExpansionCold: JointLatticeGraph::successors on states a real search expanded, each on a lattice freshly
//    anchored at the state, so that no edge is known yet: an upper bound on one expansion. It includes the
//    lattice reset, which GraphReset measures alone.
//
// BurMoves / BurMovesLayers5: BurPrimitives::moves alone with one layer (the paper's bur) and with generalized burs of
// five layers; HalfSpaces: the separating half-spaces of every (sphere, obstacle) pair that a generalized bur records
// at its root (all tangent, the costliest setting).
//
// UR5_primitives / UR5_meshes / UR5_mesh_scene (micro_meshes.cpp): a UR5-sized arm of boxes and cylinders, the
// same arm as meshes, and the primitive arm among the obstacles as meshes: Clearance and StateCheck on 500 random
// states, what a mesh costs against its primitive twin.
//
// Guide / BurFirstSolution / RRTConnectSolve (micro_first_solution.cpp): BurARAstar's guide path alone, BurARAstar's
// solve() to its first solution and OMPL's RRTConnect's solve(), warm and in one process, on the paper's six scenarios
// and the Panda in a bookshelf: the head-to-head without a fresh process's first-use costs or OMPL's watcher thread.
//
// IdealNarrowphase is the floor a clearance query is compared with: only the FCL distance calls it cannot avoid,
// one per link (the link's nearest shape-obstacle pair, found beforehand), on precomputed poses.
//
// BURSTAR_MICRO_ITERATIONS=N runs every benchmark for exactly N iterations, and each *Search for one search of
// BURSTAR_MICRO_SEARCH_BUDGET (default 5000) expansions, instead of as long as timing needs: instruction counts
// under callgrind (scripts/micro_counts.sh) then do not depend on the machine's speed. BURSTAR_MICRO_LAZY_EDGES=1
// makes the searches check edges lazily, as the planners do by default.
#include <algorithm>
#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <limits>
#include <string>
#include <vector>

#include <benchmark/benchmark.h>
#include <fcl/geometry/shape/box.h>
#include <fcl/geometry/shape/cylinder.h>
#include <fcl/geometry/shape/sphere.h>
#include <fcl/narrowphase/distance.h>
#include <ompl/base/SpaceInformation.h>

#include "burstar/collision/collision_world.h"
#include "burstar/collision/fcl_geometry.h"
#include "burstar/search/arastar.h"
#include "burstar/search/bur_primitives.h"
#include "burstar/search/joint_lattice_graph.h"
#include "burstar/search/lattice.h"
#include "micro_first_solution.h"
#include "micro_meshes.h"
#include "micro_scenarios.h"

namespace ob = ompl::base;

namespace burstar::micro
{
    namespace
    {
        constexpr double kInf = std::numeric_limits<double>::infinity();
        constexpr std::uint64_t kDefaultSearchBudget = 5000;

        // Expansions per *Search: BURSTAR_MICRO_SEARCH_BUDGET, else kDefaultSearchBudget. The first 5000 expansions
        // check more edges than the rest of a search does (fewer are known from neighbours); profiles of the whole
        // search's mix want a larger budget.
        std::uint64_t searchBudget()
        {
            static const std::uint64_t budget = []
            {
                const char *text = std::getenv("BURSTAR_MICRO_SEARCH_BUDGET");
                if (!text || !*text)
                    return kDefaultSearchBudget;
                char *end = nullptr;
                const long long count = std::strtoll(text, &end, 10);
                if (*end != '\0' || count <= 0)
                {
                    std::fprintf(stderr, "burstar_micro: BURSTAR_MICRO_SEARCH_BUDGET: expected a positive integer, "
                                         "got '%s'\n", text);
                    std::exit(2);
                }
                return static_cast<std::uint64_t>(count);
            }();
            return budget;
        }

        const MicroScenario &scenario(std::size_t index) { return *scenarios()[index]; }

        const ob::SpaceInformationPtr &spaceInformation(const MicroScenario &s)
        {
            return s.problem.setup->getSpaceInformation();
        }

        void setStateCounters(benchmark::State &state, std::size_t states)
        {
            state.SetItemsProcessed(static_cast<std::int64_t>(state.iterations()));
            state.counters["states"] = static_cast<double>(states);
        }

        void forwardKinematics(benchmark::State &state, std::size_t index)
        {
            const MicroScenario &s = scenario(index);
            const RobotModel &robot = *s.problem.robot;
            std::vector<Eigen::Isometry3d> poses(robot.linkCount());
            std::size_t i = 0;
            for (auto _ : state)
            {
                robot.forwardKinematics(s.states[i].data(), poses.data());
                benchmark::DoNotOptimize(poses.data());
                i = (i + 1) % s.states.size();
            }
            setStateCounters(state, s.states.size());
        }

        // ClearanceValidityChecker::isValid through the space information, as motion validators call it.
        void stateCheck(benchmark::State &state, std::size_t index)
        {
            const MicroScenario &s = scenario(index);
            const ob::SpaceInformation &si = *spaceInformation(s);
            std::vector<ob::State *> states;
            for (const auto &q : s.states)
            {
                states.push_back(si.allocState());
                s.problem.checker->jointMap().fromVector(q.data(), states.back());
            }
            std::size_t i = 0, valid = 0;
            for (auto _ : state)
            {
                valid += si.isValid(states[i]);
                i = (i + 1) % states.size();
            }
            state.counters["valid_fraction"] = double(valid) / double(state.iterations());
            setStateCounters(state, s.states.size());
            for (ob::State *ompl : states)
                si.freeState(ompl);
        }

        // The whole-robot clearance query BurPrimitives makes: the full profile, or stopping below d_crit.
        void clearance(benchmark::State &state, std::size_t index, bool atCriticalDistance)
        {
            const MicroScenario &s = scenario(index);
            const ClearanceValidityChecker &checker = *s.problem.checker;
            const double stopBelow = atCriticalDistance ? s.criticalDistance : -kInf;
            ClearanceReport report;
            std::size_t i = 0;
            double sink = 0.0;
            for (auto _ : state)
            {
                checker.computeClearance(s.states[i].data(), report, stopBelow);
                sink += report.clearance;
                i = (i + 1) % s.states.size();
            }
            benchmark::DoNotOptimize(sink);
            setStateCounters(state, s.states.size());
        }

        // Forward kinematics and the robot-world distance: the minimum only, or the per-link profile.
        void worldDistance(benchmark::State &state, std::size_t index, bool profile)
        {
            const MicroScenario &s = scenario(index);
            const CollisionWorld &world = s.problem.checker->world();
            const std::size_t links = s.problem.robot->linkCount();
            std::vector<double> linkDistance(links);
            std::vector<Eigen::Vector3d> onRobot(links), onWorld(links);
            CollisionWorld::DistanceQuery query;
            if (profile)
            {
                query.linkDistance = linkDistance.data();
                query.nearestOnRobot = onRobot.data();
                query.nearestOnWorld = onWorld.data();
            }
            CollisionScratch scratch;
            std::size_t i = 0;
            double sink = 0.0;
            for (auto _ : state)
            {
                world.prepare(s.states[i].data(), scratch);
                sink += world.worldDistance(scratch, query).distance;
                i = (i + 1) % s.states.size();
            }
            benchmark::DoNotOptimize(sink);
            setStateCounters(state, s.states.size());
        }

        // The per-joint and per-link enclosing radii of a prepared configuration, as the clearance query computes
        // them.
        void enclosingRadii(benchmark::State &state, std::size_t index)
        {
            const MicroScenario &s = scenario(index);
            const CollisionWorld &world = s.problem.checker->world();
            const RobotModel &robot = *s.problem.robot;
            std::vector<CollisionScratch> prepared(std::min<std::size_t>(s.states.size(), 256));
            for (std::size_t k = 0; k < prepared.size(); ++k)
                world.prepare(s.states[k].data(), prepared[k]);
            std::vector<double> jointRadii(robot.dof()), linkRadii(robot.dof() * robot.linkCount());
            std::size_t i = 0;
            for (auto _ : state)
            {
                world.enclosingRadii(prepared[i], jointRadii.data(), linkRadii.data());
                benchmark::DoNotOptimize(linkRadii.data());
                i = (i + 1) % prepared.size();
            }
            setStateCounters(state, prepared.size());
        }

        // One-cell single-joint moves out of the recorded states, as the fixed primitives make them, through the
        // space information's motion validator.
        void edgeCheck(benchmark::State &state, std::size_t index)
        {
            const MicroScenario &s = scenario(index);
            const auto &si = spaceInformation(s);
            const JointVectorMap &map = s.problem.checker->jointMap();
            std::vector<std::pair<ob::State *, ob::State *>> edges;
            for (std::size_t k = 0; k < s.states.size(); ++k)
            {
                std::vector<double> to = s.states[k];
                const std::size_t joint = k % to.size();
                const double step = (k / to.size()) % 2 == 0 ? s.primitiveLength : -s.primitiveLength;
                to[joint] += step;
                if (to[joint] < map.lower()[joint] || to[joint] > map.upper()[joint])
                    to[joint] -= 2.0 * step;
                ob::State *a = si->allocState();
                ob::State *b = si->allocState();
                map.fromVector(s.states[k].data(), a);
                map.fromVector(to.data(), b);
                edges.emplace_back(a, b);
            }
            const std::size_t checksBefore = s.problem.checker->collisionChecks();
            std::size_t i = 0, valid = 0;
            for (auto _ : state)
            {
                valid += si->checkMotion(edges[i].first, edges[i].second);
                i = (i + 1) % edges.size();
            }
            const double checks = double(s.problem.checker->collisionChecks() - checksBefore);
            state.counters["state_checks_per_edge"] = checks / double(state.iterations());
            state.counters["valid_fraction"] = double(valid) / double(state.iterations());
            setStateCounters(state, edges.size());
            for (auto &edge : edges)
            {
                si->freeState(edge.first);
                si->freeState(edge.second);
            }
        }

        std::unique_ptr<SuccessorGenerator> makeGenerator(const MicroScenario &s, bool burs)
        {
            if (!burs)
                return std::make_unique<FixedPrimitives>();
            BurPrimitives::Options options;
            options.criticalDistance = s.criticalDistance;
            return std::make_unique<BurPrimitives>(spaceInformation(s), *s.problem.checker,
                                                   s.problem.checker->jointMap(), options);
        }

        JointLatticeGraph::Options graphOptions(const MicroScenario &s)
        {
            JointLatticeGraph::Options options;
            options.resolution = s.primitiveLength;
            // BURSTAR_MICRO_LAZY_EDGES=1: edges checked when the search pops them, as the planners' default does
            // (the paper preset checks them eagerly, as here by default).
            const char *lazy = std::getenv("BURSTAR_MICRO_LAZY_EDGES");
            options.lazyEdges = lazy && std::string(lazy) == "1";
            return options;
        }

        // BurPrimitives::moves alone on a freshly anchored lattice: the clearance query and the spines, with one
        // layer (the paper's bur) or with generalized burs of `layers` layers (half-spaces and their bounds).
        void burMoves(benchmark::State &state, std::size_t index, int layers)
        {
            const MicroScenario &s = scenario(index);
            BurPrimitives::Options options;
            options.criticalDistance = s.criticalDistance;
            options.layers = layers;
            BurPrimitives burs(spaceInformation(s), *s.problem.checker, s.problem.checker->jointMap(), options);
            const JointVectorMap &map = s.problem.checker->jointMap();
            JointLattice lattice;
            JointLattice::Joints joints{map.lower(), map.upper(), std::vector<char>(map.size(), 0), {}};
            std::vector<Move> moves;
            std::size_t i = 0;
            for (auto _ : state)
            {
                lattice.reset(joints, s.states[i].data(), s.primitiveLength);
                moves.clear();
                burs.moves(s.states[i].data(), lattice, moves);
                benchmark::DoNotOptimize(moves.data());
                i = (i + 1) % s.states.size();
            }
            const double n = double(state.iterations());
            state.counters["spine_cells"] = double(burs.spineCells()) / n;
            state.counters["layer_evaluations"] = double(burs.layerEvaluations()) / n;
            setStateCounters(state, s.states.size());
        }

        // The half-spaces of every (sphere, obstacle) pair at a state: what a generalized bur adds at its root.
        void halfSpaces(benchmark::State &state, std::size_t index)
        {
            const MicroScenario &s = scenario(index);
            const CollisionWorld &world = s.problem.checker->world();
            std::vector<Eigen::Vector4d> planes(world.halfSpaceCount());
            std::vector<double> linkBound(world.robot().linkCount());
            RobotGeometry geometry;
            std::size_t i = 0;
            for (auto _ : state)
            {
                world.separatingHalfSpaces(s.states[i].data(), geometry, planes.data(), linkBound.data());
                benchmark::DoNotOptimize(planes.data());
                i = (i + 1) % s.states.size();
            }
            state.counters["pairs"] = double(world.halfSpaceCount());
            setStateCounters(state, s.states.size());
        }

        void graphReset(benchmark::State &state, std::size_t index)
        {
            const MicroScenario &s = scenario(index);
            FixedPrimitives primitives;
            JointLatticeGraph graph(spaceInformation(s), s.problem.checker->jointMap(), primitives);
            const std::vector<std::vector<double>> goals{s.problem.goal};
            const auto options = graphOptions(s);
            std::size_t i = 0;
            for (auto _ : state)
            {
                graph.reset(s.states[i].data(), goals, options);
                i = (i + 1) % s.states.size();
            }
            setStateCounters(state, s.states.size());
        }

        void expansionCold(benchmark::State &state, std::size_t index, bool burs)
        {
            const MicroScenario &s = scenario(index);
            const auto generator = makeGenerator(s, burs);
            JointLatticeGraph graph(spaceInformation(s), s.problem.checker->jointMap(), *generator);
            const std::vector<std::vector<double>> goals{s.problem.goal};
            const auto options = graphOptions(s);
            std::vector<Successor> out;
            const std::size_t checksBefore = s.problem.checker->collisionChecks();
            std::size_t i = 0, successors = 0;
            for (auto _ : state)
            {
                graph.reset(s.states[i].data(), goals, options);
                out.clear();
                graph.successors(graph.startState(), out);
                successors += out.size();
                i = (i + 1) % s.states.size();
            }
            const double n = double(state.iterations());
            state.counters["state_checks"] = double(s.problem.checker->collisionChecks() - checksBefore) / n;
            state.counters["successors"] = double(successors) / n;
            setStateCounters(state, s.states.size());
        }

        void search(benchmark::State &state, std::size_t index, bool burs)
        {
            const MicroScenario &s = scenario(index);
            const auto generator = makeGenerator(s, burs);
            JointLatticeGraph graph(spaceInformation(s), s.problem.checker->jointMap(), *generator);
            JointDistanceHeuristic heuristic(graph);
            ARAStar search(graph, heuristic);
            ARAStar::Options searchOptions;
            searchOptions.initialEpsilon = s.epsilon;
            const std::vector<std::vector<double>> goals{s.problem.goal};
            const auto options = graphOptions(s);
            const std::size_t checksBefore = s.problem.checker->collisionChecks();
            std::uint64_t expansions = 0, edgeChecks = 0;
            for (auto _ : state)
            {
                graph.reset(s.problem.start.data(), goals, options);
                search.reset(searchOptions);
                search.search([&] { return search.expansions() >= searchBudget(); });
                expansions += search.expansions();
                edgeChecks += graph.edgeChecks();
            }
            const double n = double(expansions);
            state.SetItemsProcessed(static_cast<std::int64_t>(expansions));
            // Seconds per expansion, shown in microseconds.
            state.counters["us_per_expansion"] =
                benchmark::Counter(n * 1e-6, benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
            state.counters["state_checks_per_expansion"] =
                double(s.problem.checker->collisionChecks() - checksBefore) / n;
            state.counters["edge_checks_per_expansion"] = double(edgeChecks) / n;
            state.counters["bytes_per_state"] = graph.lattice().bytesPerState() + double(ARAStar::bytesPerState());
        }

        // The nearest shape-obstacle pair of every link with geometry, at every recorded state.
        struct NarrowphasePair
        {
            std::shared_ptr<fcl::CollisionGeometryd> robotShape, obstacle;
            Eigen::Isometry3d robotPose, obstaclePose;
        };

        std::vector<std::vector<NarrowphasePair>> nearestPairs(const MicroScenario &s)
        {
            const RobotModel &robot = *s.problem.robot;
            const Scene &scene = s.problem.scene;
            std::vector<std::vector<NarrowphasePair>> all;
            for (const auto &q : s.states)
            {
                const auto poses = robot.forwardKinematics(q);
                std::vector<NarrowphasePair> pairs;
                for (std::size_t k = 0; k < robot.linkCount(); ++k)
                {
                    const Link &link = robot.links()[k];
                    double best = kInf;
                    NarrowphasePair nearest;
                    for (const Shape &shape : link.shapes)
                        for (const auto &obstacle : scene.obstacles)
                        {
                            if (scene.acm.allowed(link.name, obstacle.id))
                                continue;
                            NarrowphasePair pair{fclGeometry(shape), fclGeometry(obstacle.shape), poses[k] * shape.pose,
                                                 obstacle.shape.pose};
                            fcl::DistanceRequestd request;
                            fcl::DistanceResultd result;
                            fcl::distance(pair.robotShape.get(), pair.robotPose, pair.obstacle.get(),
                                          pair.obstaclePose, request, result);
                            if (result.min_distance < best)
                            {
                                best = result.min_distance;
                                nearest = pair;
                            }
                        }
                    if (best < kInf)
                        pairs.push_back(nearest);
                }
                all.push_back(std::move(pairs));
            }
            return all;
        }

        void idealNarrowphase(benchmark::State &state, std::size_t index)
        {
            const MicroScenario &s = scenario(index);
            const auto pairs = nearestPairs(s);
            const fcl::DistanceRequestd request(true, false, 0.0, 0.0, 1e-8, fcl::GST_LIBCCD);
            std::size_t i = 0, calls = 0;
            double sink = 0.0;
            for (auto _ : state)
            {
                for (const NarrowphasePair &pair : pairs[i])
                {
                    fcl::DistanceResultd result;
                    fcl::distance(pair.robotShape.get(), pair.robotPose, pair.obstacle.get(), pair.obstaclePose,
                                  request, result);
                    sink += result.min_distance;
                }
                calls += pairs[i].size();
                i = (i + 1) % pairs.size();
            }
            benchmark::DoNotOptimize(sink);
            state.counters["fcl_calls"] = double(calls) / double(state.iterations());
            setStateCounters(state, s.states.size());
        }

        // The iteration count BURSTAR_MICRO_ITERATIONS fixes, or 0 to let timing decide.
        benchmark::IterationCount fixedIterations()
        {
            const char *text = std::getenv("BURSTAR_MICRO_ITERATIONS");
            if (!text || !*text)
                return 0;
            char *end = nullptr;
            const long long count = std::strtoll(text, &end, 10);
            if (*end != '\0' || count <= 0)
            {
                std::fprintf(stderr, "burstar_micro: BURSTAR_MICRO_ITERATIONS: expected a positive integer, "
                                     "got '%s'\n", text);
                std::exit(2);
            }
            return static_cast<benchmark::IterationCount>(count);
        }

        void registerAll()
        {
            const benchmark::IterationCount iterations = fixedIterations();
            for (std::size_t index = 0; index < scenarios().size(); ++index)
            {
                const std::string prefix = scenarios()[index]->name + "/";
                const auto add = [&](const std::string &name, auto function, auto... arguments)
                {
                    benchmark::internal::Benchmark *b =
                        benchmark::RegisterBenchmark((prefix + name).c_str(), function, index, arguments...);
                    const bool search = name.find("Search") != std::string::npos;
                    if (iterations > 0)
                        b->Iterations(search ? 1 : iterations);
                    return b;
                };
                add("FK", forwardKinematics);
                add("StateCheck", stateCheck);
                add("Clearance", clearance, false);
                add("ClearanceBelowDcrit", clearance, true);
                add("MinDistance", worldDistance, false);
                add("LinkProfile", worldDistance, true);
                add("EnclosingRadii", enclosingRadii);
                add("IdealNarrowphase", idealNarrowphase);
                add("EdgeCheck", edgeCheck);
                add("GraphReset", graphReset);
                add("BurMoves", burMoves, 1);
                add("BurMovesLayers5", burMoves, 5);
                add("HalfSpaces", halfSpaces);
                add("BurExpansionCold", expansionCold, true);
                add("LatticeExpansionCold", expansionCold, false);
                add("BurSearch", search, true)->Unit(benchmark::kMillisecond);
                add("LatticeSearch", search, false)->Unit(benchmark::kMillisecond);
            }
            registerMeshBenchmarks(iterations);
            registerFirstSolutionBenchmarks(iterations);
        }
    }  // namespace
}  // namespace burstar::micro

int main(int argc, char **argv)
{
    benchmark::Initialize(&argc, argv);
    if (benchmark::ReportUnrecognizedArguments(argc, argv))
        return 1;
    burstar::micro::registerAll();
    benchmark::RunSpecifiedBenchmarks();
    benchmark::Shutdown();
    return 0;
}
