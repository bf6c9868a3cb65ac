// Lazy edges (lazy_edges = 1): ARA* with edges checked when a state is reached through them is still ARA*. On
// random graphs against Dijkstra: every iteration within eps of the optimum of the valid edges, the optimum at
// eps = 1, only valid edges on any path, interrupted or not, and interruptions change nothing. On the planners:
// the same lattice optimum as eager checks at eps = 1 (planar 2-DoF arm, a point among discs, random R^n box
// worlds against an independent Dijkstra), every published path covered edge by edge by a check the planner asked
// for or by a bur, and free when re-checked densely by exact geometry, also when solve() is cut short at every
// few expansions; determinism; the parameter itself.

#include <algorithm>
#include <cmath>
#include <fstream>
#include <functional>
#include <limits>
#include <map>
#include <memory>
#include <queue>
#include <random>
#include <set>
#include <sstream>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <ompl/base/MotionValidator.h>
#include <ompl/base/ProblemDefinition.h>
#include <ompl/base/ScopedState.h>
#include <ompl/base/objectives/PathLengthOptimizationObjective.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/util/Console.h>
#include <ompl/util/Exception.h>

#include "burstar/planners/bur_arastar.h"
#include "burstar/planners/lattice_arastar.h"
#include "burstar/search/arastar.h"
#include "burstar/search/bur_primitives.h"
#include "burstar/search/lattice.h"
#include "config_problems.h"
#include "planar_point_world.h"

namespace ob = ompl::base;
namespace og = ompl::geometric;
using burstar::StateId;

namespace
{
    constexpr double kInf = std::numeric_limits<double>::infinity();

    /// A parameter value that reads back as exactly x (std::to_string keeps six decimals).
    std::string exactly(double x)
    {
        std::ostringstream text;
        text.precision(17);
        text << x;
        return text.str();
    }

    // ---------------------------------------------------------------------------------------------------------
    // The search alone, on random graphs.

    /// A random directed graph; some edges are given checked, the others pending, and some pending ones are
    /// invalid. Parallel edges (same ends, other cost or kind) are common, so tokens must tell them apart.
    class RandomGraph : public burstar::SearchGraph, public burstar::Heuristic
    {
    public:
        enum class Kind
        {
            Checked,
            PendingValid,
            PendingInvalid
        };
        struct Edge
        {
            StateId from, to;
            double cost;
            Kind kind;
        };

        RandomGraph(std::size_t states, unsigned seed, bool lazy, double invalidShare, int maxDegree = 6)
          : lazy_(lazy), out_(states)
        {
            std::mt19937 rng(seed);
            std::uniform_int_distribution<StateId> anyState(0, StateId(states - 1));
            std::uniform_int_distribution<int> degree(2, maxDegree);
            std::uniform_real_distribution<double> cost(0.5, 2.0), unit(0.0, 1.0);
            for (StateId s = 0; s + 1 < states; ++s)
                for (int k = degree(rng); k > 0; --k)
                {
                    StateId to = anyState(rng);
                    if (to == s)
                        continue;
                    const double u = unit(rng);
                    const Kind kind = u < 0.3 ? Kind::Checked : u < 0.3 + 0.7 * invalidShare ? Kind::PendingInvalid
                                                                                             : Kind::PendingValid;
                    // Costs on a grid of 1/8: parallel paths of equal cost are frequent (ties).
                    out_[s].push_back(edges_.size());
                    edges_.push_back({s, to, std::round(8.0 * cost(rng)) / 8.0, kind});
                }
            // A consistent heuristic: the distance to the goal with every edge, the invalid ones too, scaled.
            toGoal_ = distances(goalState(), true, true);
            heuristicScale_ = unit(rng);
        }

        StateId startState() const override { return 0; }
        StateId goalState() const override { return StateId(out_.size() - 1); }
        std::size_t stateCount() const override { return out_.size(); }
        void successors(StateId state, std::vector<burstar::Successor> &out) override
        {
            for (const std::size_t e : out_[state])
            {
                const Edge &edge = edges_[e];
                if (edge.kind == Kind::Checked || (!lazy_ && edge.kind == Kind::PendingValid))
                    out.push_back({edge.to, edge.cost});
                else if (lazy_)
                    out.push_back({edge.to, edge.cost, burstar::EdgeToken(e + 1)});
            }
        }
        bool edgeValid(StateId from, StateId to, burstar::EdgeToken token) override
        {
            const Edge &edge = edges_.at(token - 1);
            EXPECT_EQ(edge.from, from);
            EXPECT_EQ(edge.to, to);
            EXPECT_NE(edge.kind, Kind::Checked);
            ++checks;
            return edge.kind == Kind::PendingValid;
        }
        double costToGo(StateId state) override { return heuristicScale_ * toGoal_[state]; }

        /// Distances from `from` over valid edges (all edges with invalid); backwards gives distances to it.
        std::vector<double> distances(StateId from, bool backwards, bool invalid) const
        {
            std::vector<std::vector<std::size_t>> in(out_.size());
            for (std::size_t e = 0; e < edges_.size(); ++e)
                in[edges_[e].to].push_back(e);
            std::vector<double> d(out_.size(), kInf);
            using Entry = std::pair<double, StateId>;
            std::priority_queue<Entry, std::vector<Entry>, std::greater<>> open;
            d[from] = 0.0;
            open.push({0.0, from});
            while (!open.empty())
            {
                const auto [du, u] = open.top();
                open.pop();
                if (du > d[u])
                    continue;
                for (const std::size_t e : backwards ? in[u] : out_[u])
                {
                    const Edge &edge = edges_[e];
                    if (!invalid && edge.kind == Kind::PendingInvalid)
                        continue;
                    const StateId v = backwards ? edge.from : edge.to;
                    if (du + edge.cost < d[v])
                    {
                        d[v] = du + edge.cost;
                        open.push({d[v], v});
                    }
                }
            }
            return d;
        }
        double optimum() const { return distances(startState(), false, false)[goalState()]; }

        /// The cost of a path over valid edges (the cheapest valid edge between each pair), +inf if a pair has
        /// none.
        double validCost(const std::vector<StateId> &path) const
        {
            double total = 0.0;
            for (std::size_t i = 0; i + 1 < path.size(); ++i)
            {
                double best = kInf;
                for (const std::size_t e : out_[path[i]])
                    if (edges_[e].to == path[i + 1] && edges_[e].kind != Kind::PendingInvalid)
                        best = std::min(best, edges_[e].cost);
                total += best;
            }
            return total;
        }

        std::uint64_t checks{0};

    private:
        bool lazy_;
        std::vector<std::vector<std::size_t>> out_;
        std::vector<Edge> edges_;
        std::vector<double> toGoal_;
        double heuristicScale_{1.0};
    };

    struct Iteration
    {
        double epsilon, cost;
    };

    struct SearchRun
    {
        std::vector<Iteration> iterations;
        bool exhausted{false};
        std::uint64_t expansions{0}, checks{0};
        std::vector<StateId> path;
    };

    /// ARA* from eps (4 by default) down to 1 in steps of 0.5; stop() may interrupt it at any poll, after which it
    /// goes on. Every path seen (after each iteration and after each interruption) must be one of valid edges.
    SearchRun runAraStar(RandomGraph &graph, burstar::ARAStar::TieBreak ties, const std::function<bool()> &stop,
                         double epsilon = 4.0)
    {
        burstar::ARAStar search(graph, graph);
        burstar::ARAStar::Options options;
        options.initialEpsilon = epsilon;
        options.epsilonStep = 0.5;
        options.tieBreak = ties;
        search.reset(options);
        SearchRun run;
        for (;;)
        {
            const auto outcome = search.search(stop);
            if (search.goalCost() < kInf)
            {
                const auto path = search.path();
                EXPECT_EQ(path.front(), graph.startState());
                EXPECT_EQ(path.back(), graph.goalState());
                EXPECT_LE(graph.validCost(path), search.goalCost() + 1e-9) << "a path through an invalid edge";
            }
            if (outcome == burstar::ARAStar::Outcome::Interrupted)
                continue;
            if (outcome == burstar::ARAStar::Outcome::Exhausted)
            {
                run.exhausted = true;
                break;
            }
            run.iterations.push_back({search.epsilon(), search.goalCost()});
            if (search.finished())
                break;
            search.nextIteration();
        }
        run.expansions = search.expansions();
        run.checks = search.pendingChecks();
        run.path = search.path();
        EXPECT_EQ(run.checks, graph.checks);
        return run;
    }

    // ---------------------------------------------------------------------------------------------------------
    // The planners.

    /// Every motion the planner asks to check, with its answer, passed on to the validator it replaces.
    class RecordingMotionValidator : public ob::MotionValidator
    {
    public:
        RecordingMotionValidator(const ob::SpaceInformationPtr &si, ob::MotionValidatorPtr inner)
          : ob::MotionValidator(si), inner_(std::move(inner)), map_(si->getStateSpace())
        {
        }
        bool checkMotion(const ob::State *s1, const ob::State *s2) const override
        {
            const bool valid = inner_->checkMotion(s1, s2);
            if (valid)
                validMotions.push_back({map_.toVector(s1), map_.toVector(s2)});
            return valid;
        }
        bool checkMotion(const ob::State *s1, const ob::State *s2,
                         std::pair<ob::State *, double> &lastValid) const override
        {
            const bool valid = inner_->checkMotion(s1, s2, lastValid);
            if (valid)
                validMotions.push_back({map_.toVector(s1), map_.toVector(s2)});
            return valid;
        }
        mutable std::vector<std::pair<std::vector<double>, std::vector<double>>> validMotions;

    private:
        ob::MotionValidatorPtr inner_;
        burstar::JointVectorMap map_;
    };

    using Vector = std::vector<double>;

    /// Where p lies on the segment [a, b], as a fraction, or NaN when it is not on it (1e-9 absolute).
    double fractionOn(const Vector &p, const Vector &a, const Vector &b)
    {
        double along = 0.0, length = 0.0;
        for (std::size_t j = 0; j < a.size(); ++j)
        {
            along += (p[j] - a[j]) * (b[j] - a[j]);
            length += (b[j] - a[j]) * (b[j] - a[j]);
        }
        const double t = length > 0.0 ? along / length : 0.0;
        for (std::size_t j = 0; j < a.size(); ++j)
            if (std::abs(a[j] + t * (b[j] - a[j]) - p[j]) > 1e-9)
                return std::nan("");
        return t >= -1e-12 && t <= 1.0 + 1e-12 ? t : std::nan("");
    }

    /// Checks a published path edge by edge: each is inside a motion the validator found valid; or is the rest of
    /// a fallback whose certified prefix at one end the bur there covers; or is a certified bur spine.
    struct CoverageCheck
    {
        const RecordingMotionValidator &recorded;
        std::function<void(const Vector &, std::vector<burstar::Move> &, burstar::JointLattice &)> bur;  ///< or null
        double resolution;

        // The spine or fallback move of the bur at `from` along the single joint in which `to` differs.
        bool burCovers(const Vector &from, const Vector &to, double checkedFrom) const
        {
            if (!bur)
                return false;
            std::size_t moved = 0, joint = 0;
            for (std::size_t j = 0; j < from.size(); ++j)
                if (from[j] != to[j])
                {
                    ++moved;
                    joint = j;
                }
            if (moved != 1)
                return false;
            std::vector<burstar::Move> moves;
            burstar::JointLattice lattice;
            bur(from, moves, lattice);
            const double delta = to[joint] - from[joint];
            for (const burstar::Move &move : moves)
            {
                if (move.joint != joint || (move.steps > 0) != (delta > 0))
                    continue;
                const double length = std::abs(move.steps) * lattice.spacing(joint);
                if (move.certified && std::abs(length - std::abs(delta)) < 1e-9)
                    return true;
                if (!move.certified && move.certifiedPrefix >= checkedFrom * std::abs(delta) - 1e-12)
                    return true;
            }
            return false;
        }

        bool covered(const Vector &a, const Vector &b) const
        {
            for (const auto &[x, y] : recorded.validMotions)
            {
                const double ta = fractionOn(a, x, y), tb = fractionOn(b, x, y);
                if (!std::isnan(ta) && !std::isnan(tb))
                    return true;  // inside a checked motion (the edge itself, or a piece of a guide's)
                // A fallback checked beyond its certified prefix: from a point of the edge to one of its ends.
                for (const bool fromA : {true, false})
                {
                    const Vector &start = fromA ? a : b, &end = fromA ? b : a;
                    const double t = fractionOn(x, start, end);
                    if (y == end && !std::isnan(t) && burCovers(start, end, t))
                        return true;
                }
            }
            return burCovers(a, b, 1.0);
        }
    };

    /// The path's states as joint vectors.
    std::vector<Vector> pathValues(const ob::SpaceInformationPtr &si, const og::PathGeometric &path)
    {
        const burstar::JointVectorMap map(si->getStateSpace());
        std::vector<Vector> values;
        for (std::size_t i = 0; i < path.getStateCount(); ++i)
            values.push_back(map.toVector(path.getState(i)));
        return values;
    }

    /// Every sample at `step` along every edge is valid by `valid`, which must not be the planner's validator.
    void expectDenselyValid(const ob::SpaceInformationPtr &si, const og::PathGeometric &path, double step,
                            const std::function<bool(const ob::State *)> &valid, const std::string &what)
    {
        ob::ScopedState<> s(si);
        for (std::size_t i = 0; i + 1 < path.getStateCount(); ++i)
        {
            const double d = si->distance(path.getState(i), path.getState(i + 1));
            const int samples = 1 + int(d / step);
            for (int k = 0; k <= samples; ++k)
            {
                si->getStateSpace()->interpolate(path.getState(i), path.getState(i + 1), double(k) / samples,
                                                 s.get());
                ASSERT_TRUE(valid(s.get())) << what << ": edge " << i << " collides at sample " << k;
            }
        }
    }

    /// A point in [0, 1]^n among axis-aligned boxes, with the clearance extension (Euclidean distance to the
    /// nearest box; the point moves one unit per unit of any coordinate).
    class BoxWorld : public ob::StateValidityChecker, public burstar::ClearanceProvider
    {
    public:
        struct Box
        {
            Vector lower, upper;
        };

        BoxWorld(const ob::SpaceInformationPtr &si, std::vector<Box> boxes)
          : ob::StateValidityChecker(si), boxes_(std::move(boxes))
        {
        }
        double distance(const double *q) const
        {
            double best = kInf;
            for (const Box &box : boxes_)
            {
                double outside = 0.0, inside = kInf;
                for (std::size_t j = 0; j < box.lower.size(); ++j)
                {
                    const double below = box.lower[j] - q[j], above = q[j] - box.upper[j];
                    const double gap = std::max(below, above);
                    if (gap > 0.0)
                        outside += gap * gap;
                    inside = std::min(inside, -gap);
                }
                best = std::min(best, outside > 0.0 ? std::sqrt(outside) : -inside);
            }
            return best;
        }
        bool isValid(const ob::State *state) const override
        {
            return si_->satisfiesBounds(state) && distance(values(state)) > 0.0;
        }
        bool computeClearance(const ob::State *state, burstar::ClearanceReport &report, double) const override
        {
            report.clearance = distance(values(state));
            report.jointRadii.assign(si_->getStateDimension(), 1.0);
            return report.clearance > 0.0;
        }

    private:
        static const double *values(const ob::State *state)
        {
            return state->as<ob::RealVectorStateSpace::StateType>()->values;
        }
        std::vector<Box> boxes_;
    };

    struct BoxProblem
    {
        ob::SpaceInformationPtr si;
        ob::ProblemDefinitionPtr pdef;
        std::shared_ptr<BoxWorld> world;
        Vector start, goal;
    };

    BoxProblem makeBoxProblem(std::size_t n, unsigned seed)
    {
        std::mt19937 rng(seed);
        std::uniform_real_distribution<double> unit(0.0, 1.0);
        std::vector<BoxWorld::Box> boxes;
        for (int b = 0; b < 4 + int(n) * 2; ++b)
        {
            BoxWorld::Box box;
            for (std::size_t j = 0; j < n; ++j)
            {
                const double centre = 0.15 + 0.7 * unit(rng), half = 0.05 + 0.12 * unit(rng);
                box.lower.push_back(centre - half);
                box.upper.push_back(centre + half);
            }
            boxes.push_back(box);
        }
        BoxProblem p;
        auto space = std::make_shared<ob::RealVectorStateSpace>(n);
        space->setBounds(0.0, 1.0);
        p.si = std::make_shared<ob::SpaceInformation>(space);
        p.world = std::make_shared<BoxWorld>(p.si, boxes);
        p.si->setStateValidityChecker(p.world);
        p.si->setStateValidityCheckingResolution(0.004);
        p.si->setup();
        // Start and goal near opposite corners, outside every box.
        for (const double corner : {0.04, 0.96})
        {
            Vector q(n);
            do
                for (std::size_t j = 0; j < n; ++j)
                    q[j] = corner + (corner < 0.5 ? 0.1 : -0.1) * unit(rng);
            while (!(p.world->distance(q.data()) > 0.02));
            (corner < 0.5 ? p.start : p.goal) = q;
        }
        p.pdef = std::make_shared<ob::ProblemDefinition>(p.si);
        ob::ScopedState<> s(p.si), g(p.si);
        for (std::size_t j = 0; j < n; ++j)
        {
            s[j] = p.start[j];
            g[j] = p.goal[j];
        }
        p.pdef->setStartAndGoalStates(s, g);
        p.pdef->setOptimizationObjective(std::make_shared<ob::PathLengthOptimizationObjective>(p.si));
        return p;
    }

    /// Dijkstra over the lattice the planners search: cells of spacing delta anchored at the start inside the
    /// bounds, +-1 cell moves and a straight connection from every cell to the goal, each checked by the
    /// validator.
    double latticeOptimum(const BoxProblem &p, double delta)
    {
        const std::size_t n = p.start.size();
        using Cell = std::vector<int>;
        ob::ScopedState<> a(p.si), b(p.si), goal(p.si);
        for (std::size_t j = 0; j < n; ++j)
            goal[j] = p.goal[j];
        auto place = [&](const Cell &c, ob::ScopedState<> &s) {
            for (std::size_t j = 0; j < n; ++j)
                s[j] = p.start[j] + c[j] * delta;
        };
        std::map<Cell, double> dist;
        using Entry = std::pair<double, Cell>;
        std::priority_queue<Entry, std::vector<Entry>, std::greater<>> open;
        dist[Cell(n, 0)] = 0.0;
        open.push({0.0, Cell(n, 0)});
        double best = kInf;
        while (!open.empty())
        {
            const auto [d, c] = open.top();
            open.pop();
            if (d > dist[c] || d >= best)
                continue;
            place(c, a);
            if (p.si->checkMotion(a.get(), goal.get()))
                best = std::min(best, d + p.si->distance(a.get(), goal.get()));
            for (std::size_t j = 0; j < n; ++j)
                for (const int step : {+1, -1})
                {
                    Cell next = c;
                    next[j] += step;
                    place(next, b);
                    if (!p.si->satisfiesBounds(b.get()) || !p.si->checkMotion(a.get(), b.get()))
                        continue;
                    auto it = dist.find(next);
                    if (it == dist.end() || d + delta < it->second)
                    {
                        dist[next] = d + delta;
                        open.push({d + delta, next});
                    }
                }
        }
        return best;
    }

    template <typename Planner>
    std::shared_ptr<Planner> planner(const ob::SpaceInformationPtr &si, const ob::ProblemDefinitionPtr &pdef,
                                     const std::map<std::string, std::string> &params)
    {
        auto p = std::make_shared<Planner>(si);
        for (const auto &[key, value] : params)
            EXPECT_TRUE(p->params().setParam(key, value)) << key << " = " << value;
        p->setProblemDefinition(pdef);
        p->setup();
        return p;
    }

    double pathCost(const ob::ProblemDefinitionPtr &pdef)
    {
        return pdef->getSolutionPath()->as<og::PathGeometric>()->length();
    }
}  // namespace

class LazyEdges : public ::testing::Test
{
protected:
    void SetUp() override { ompl::msg::setLogLevel(ompl::msg::LOG_ERROR); }
};

TEST_F(LazyEdges, AraStarIsWithinEpsilonOfTheValidGraphsOptimumInEveryIteration)
{
    // Sparse graphs (two or three edges out of a state) leave few ways round an invalid edge: a search that lost
    // an edge offered to a state whose cheaper pending edge proved invalid would miss the optimum there.
    int solvedGraphs = 0, unsolvable = 0;
    std::uint64_t lazyChecks = 0;
    for (unsigned seed = 1; seed <= 120; ++seed)
        for (const auto ties : {burstar::ARAStar::TieBreak::SmallerHeuristic, burstar::ARAStar::TieBreak::None})
        {
            SCOPED_TRACE("seed " + std::to_string(seed));
            const double invalidShare = seed % 3 == 0 ? 0.6 : 0.25;
            const int maxDegree = seed % 2 ? 3 : 6;
            const double epsilon = seed % 4 < 2 ? 1.0 : 4.0;
            RandomGraph lazy(300, seed, true, invalidShare, maxDegree), eager(300, seed, false, invalidShare, maxDegree);
            const double optimum = lazy.optimum();
            const SearchRun lazyRun = runAraStar(lazy, ties, [] { return false; }, epsilon);
            const SearchRun eagerRun = runAraStar(eager, ties, [] { return false; }, epsilon);
            EXPECT_EQ(eager.checks, 0u);
            if (optimum == kInf)
            {
                EXPECT_TRUE(lazyRun.exhausted);
                EXPECT_TRUE(eagerRun.exhausted);
                ++unsolvable;
                continue;
            }
            ASSERT_FALSE(lazyRun.iterations.empty());
            ++solvedGraphs;
            for (const Iteration &it : lazyRun.iterations)
            {
                EXPECT_LE(it.cost, it.epsilon * optimum + 1e-9) << "eps " << it.epsilon;
                EXPECT_GE(it.cost, optimum - 1e-9);
            }
            EXPECT_DOUBLE_EQ(lazyRun.iterations.back().epsilon, 1.0);
            EXPECT_NEAR(lazyRun.iterations.back().cost, optimum, 1e-9);
            EXPECT_NEAR(eagerRun.iterations.back().cost, optimum, 1e-9);
            for (std::size_t i = 1; i < lazyRun.iterations.size(); ++i)
                EXPECT_LE(lazyRun.iterations[i].cost, lazyRun.iterations[i - 1].cost + 1e-12);
            lazyChecks += lazyRun.checks;
        }
    // The graphs must exercise both outcomes, and lazy edges must have been checked.
    EXPECT_GT(solvedGraphs, 80);
    EXPECT_GT(unsolvable, 0);
    EXPECT_GT(lazyChecks, 1000u);
}

TEST_F(LazyEdges, AraStarInterruptedAtAnyPollGoesOnAsIfNeverInterrupted)
{
    for (unsigned seed = 1; seed <= 30; ++seed)
    {
        SCOPED_TRACE("seed " + std::to_string(seed));
        RandomGraph once(300, seed, true, 0.4), cut(300, seed, true, 0.4);
        const SearchRun whole = runAraStar(once, burstar::ARAStar::TieBreak::SmallerHeuristic, [] { return false; });
        // Interrupted at random polls, at least every 7th; runAraStar checks the path after each interruption.
        std::mt19937 rng(seed);
        int countdown = 0;
        const SearchRun pieces = runAraStar(cut, burstar::ARAStar::TieBreak::SmallerHeuristic, [&] {
            if (countdown-- > 0)
                return false;
            countdown = int(rng() % 7);
            return true;
        });
        EXPECT_EQ(pieces.exhausted, whole.exhausted);
        EXPECT_EQ(pieces.expansions, whole.expansions);
        EXPECT_EQ(pieces.checks, whole.checks);
        EXPECT_EQ(pieces.path, whole.path);
        ASSERT_EQ(pieces.iterations.size(), whole.iterations.size());
        for (std::size_t i = 0; i < whole.iterations.size(); ++i)
            EXPECT_EQ(pieces.iterations[i].cost, whole.iterations[i].cost);
    }
}

TEST_F(LazyEdges, PlanarArmLazyAndEagerReachTheSameLatticeOptimum)
{
    for (int scene = 1; scene <= 3; ++scene)
        for (const int degrees : {6, 10})
            for (const bool burs : {true, false})
            {
                SCOPED_TRACE("2-DoF scene " + std::to_string(scene) + " at " + std::to_string(degrees) + " deg, " +
                             (burs ? "BurARAstar" : "LatticeARAstar"));
                double cost[2];
                std::uint64_t stateChecks[2];
                for (const int lazy : {0, 1})
                {
                    auto problem = burstar_test::loadPlanar(2, scene);
                    const std::map<std::string, std::string> params{
                        {"epsilon", "1"},
                        {"heuristic", "joint"},
                        {"primitive_length", exactly(degrees * M_PI / 180.0)},
                        {"lazy_edges", std::to_string(lazy)}};
                    const auto si = problem.setup->getSpaceInformation();
                    const auto pdef = problem.setup->getProblemDefinition();
                    std::shared_ptr<burstar::ARAStarPlanner> p;
                    if (burs)
                        p = planner<burstar::BurARAstar>(si, pdef, params);
                    else
                        p = planner<burstar::LatticeARAstar>(si, pdef, params);
                    problem.checker->resetCounters();
                    ASSERT_EQ(p->solve(ob::timedPlannerTerminationCondition(60.0)), ob::PlannerStatus::EXACT_SOLUTION);
                    EXPECT_TRUE(p->latticeOptimal());
                    cost[lazy] = p->bestCost();
                    stateChecks[lazy] = problem.checker->collisionChecks();
                    EXPECT_EQ(p->pendingChecks() > 0, lazy == 1);
                }
                EXPECT_NEAR(cost[1], cost[0], 1e-9 * cost[0]);
                // At eps = 1 the states lazy edges reach are nearly all expanded: no saving is asked for, but
                // neither may it check much more.
                EXPECT_LE(stateChecks[1], stateChecks[0] + stateChecks[0] / 4);
            }
}

TEST_F(LazyEdges, PointAmongDiscsLazyAndEagerReachTheSameLatticeOptimum)
{
    using burstar_test::Disc;
    const std::vector<Disc> discs = {{0.0, 0.0, 0.35}, {-0.5, 0.45, 0.2}, {0.55, -0.4, 0.25}, {0.1, 0.6, 0.15}};
    for (const bool clearance : {true, false})
        for (const double delta : {0.04, 0.07})
        {
            SCOPED_TRACE(std::string(clearance ? "burs" : "no clearance") + ", spacing " + std::to_string(delta));
            double cost[2];
            for (const int lazy : {0, 1})
            {
                auto si = burstar_test::makePlane();
                if (clearance)
                    si->setStateValidityChecker(std::make_shared<burstar_test::DiscClearanceChecker>(si, discs));
                else
                    si->setStateValidityChecker(std::make_shared<burstar_test::DiscChecker>(si, discs));
                si->setStateValidityCheckingResolution(0.002);
                si->setup();
                auto pdef = std::make_shared<ob::ProblemDefinition>(si);
                ob::ScopedState<> s(si), g(si);
                s[0] = -0.9;
                s[1] = -0.85;
                g[0] = 0.83;
                g[1] = 0.71;
                pdef->setStartAndGoalStates(s, g);
                auto p = planner<burstar::BurARAstar>(si, pdef,
                                                     {{"epsilon", "1"},
                                                      {"heuristic", "joint"},
                                                      {"primitive_length", exactly(delta)},
                                                      {"lazy_edges", std::to_string(lazy)}});
                ASSERT_EQ(p->solve(ob::timedPlannerTerminationCondition(60.0)), ob::PlannerStatus::EXACT_SOLUTION);
                EXPECT_EQ(p->usesBurs(), clearance);
                cost[lazy] = p->bestCost();
            }
            EXPECT_NEAR(cost[1], cost[0], 1e-9 * cost[0]);
        }
}

TEST_F(LazyEdges, RandomBoxWorldsLazyAndEagerReachTheIndependentLatticeOptimum)
{
    int compared = 0;
    for (const std::size_t n : {2u, 3u, 4u})
        for (unsigned seed = 1; seed <= 4; ++seed)
        {
            SCOPED_TRACE("R^" + std::to_string(n) + ", seed " + std::to_string(seed));
            const double delta = n == 4 ? 0.125 : 0.1;
            const BoxProblem reference = makeBoxProblem(n, seed);
            const double optimum = latticeOptimum(reference, delta);
            for (const bool burs : {false, true})
            {
                double cost[2];
                for (const int lazy : {0, 1})
                {
                    const BoxProblem p = makeBoxProblem(n, seed);
                    const std::map<std::string, std::string> params{{"epsilon", "1"},
                                                                    {"heuristic", "joint"},
                                                                    {"primitive_length", exactly(delta)},
                                                                    {"lazy_edges", std::to_string(lazy)}};
                    std::shared_ptr<burstar::ARAStarPlanner> planned;
                    if (burs)
                        planned = planner<burstar::BurARAstar>(p.si, p.pdef, params);
                    else
                        planned = planner<burstar::LatticeARAstar>(p.si, p.pdef, params);
                    const auto status = planned->solve(ob::timedPlannerTerminationCondition(60.0));
                    if (optimum == kInf && !burs)
                    {
                        EXPECT_EQ(status, ob::PlannerStatus::TIMEOUT);
                        EXPECT_TRUE(planned->searchExhausted());
                        cost[lazy] = kInf;
                        continue;
                    }
                    if (status != ob::PlannerStatus::EXACT_SOLUTION)
                    {
                        EXPECT_TRUE(burs && optimum == kInf) << "no path found";
                        cost[lazy] = kInf;
                        continue;
                    }
                    EXPECT_TRUE(planned->latticeOptimal());
                    cost[lazy] = pathCost(p.pdef);
                }
                if (cost[0] < kInf || cost[1] < kInf)
                    EXPECT_NEAR(cost[1], cost[0], 1e-9 * cost[0]);
                if (!burs && optimum < kInf)
                {
                    // Path length of the fixed-primitive lattice: Dijkstra's sums the same edges.
                    EXPECT_NEAR(cost[0], optimum, 1e-9 * optimum);
                    ++compared;
                }
            }
        }
    EXPECT_GE(compared, 8) << "too few of the random worlds have a path: the comparison proves little";
}

TEST_F(LazyEdges, PublishedPathsAreCheckedEdgeByEdgeAndFreeEvenWhenSolveIsCutShort)
{
    // Each solve() may poll its termination condition only a few times, so that the search is interrupted in
    // every phase: between a pending edge's check and the expansion, in the middle of iterations, while OPEN is
    // re-keyed. Every path ever published (the intermediate-solution callback sees each) is re-checked.
    struct Case
    {
        std::string name;
        int dof, scene, degrees;
        bool burs;
        std::string heuristic;
        double epsilon;
    };
    for (const Case &c : {Case{"2-DoF HARD, BurARAstar", 2, 3, 8, true, "joint", 10.0},
                          Case{"2-DoF MEDIUM, LatticeARAstar", 2, 2, 8, false, "joint", 10.0},
                          Case{"2-DoF EASY, BurARAstar, experience", 2, 1, 6, true, "experience", 10.0},
                          Case{"7-DoF EASY, BurARAstar", 7, 1, 12, true, "joint", 50.0}})
        for (const int polls : {1, 3, 17})
        {
            SCOPED_TRACE(c.name + ", " + std::to_string(polls) + " polls per solve");
            auto problem = burstar_test::loadPlanar(c.dof, c.scene);
            const auto si = problem.setup->getSpaceInformation();
            auto recorder = std::make_shared<RecordingMotionValidator>(si, si->getMotionValidator());
            si->setMotionValidator(recorder);
            const auto pdef = problem.setup->getProblemDefinition();
            pdef->setOptimizationObjective(std::make_shared<ob::PathLengthOptimizationObjective>(si));
            std::vector<og::PathGeometric> published;
            pdef->setIntermediateSolutionCallback(
                [&](const ob::Planner *, const std::vector<const ob::State *> &states, const ob::Cost &) {
                    og::PathGeometric path(si);
                    for (const ob::State *s : states)
                        path.append(s);
                    published.push_back(path);
                });
            const std::map<std::string, std::string> params{{"epsilon", std::to_string(c.epsilon)},
                                                            {"heuristic", c.heuristic},
                                                            {"primitive_length",
                                                             exactly(c.degrees * M_PI / 180.0)},
                                                            {"lazy_edges", "1"}};
            std::shared_ptr<burstar::ARAStarPlanner> p;
            if (c.burs)
                p = planner<burstar::BurARAstar>(si, pdef, params);
            else
                p = planner<burstar::LatticeARAstar>(si, pdef, params);
            for (int call = 0; call < 4000 && !p->latticeOptimal(); ++call)
            {
                auto count = std::make_shared<int>(0);
                const auto status = p->solve(ob::PlannerTerminationCondition([count, polls] {
                    return ++*count > polls;
                }));
                EXPECT_EQ(status == ob::PlannerStatus::EXACT_SOLUTION, pdef->hasSolution());
                if (c.dof == 7 && p->expansions() > 3000)
                    break;  // 7-DoF repair runs long; the first iterations are what is cut here
            }
            ASSERT_TRUE(pdef->hasSolution());
            ASSERT_FALSE(published.empty());
            EXPECT_GT(p->pendingChecks(), 0u);

            burstar::BurPrimitives::Options burOptions;
            burstar::BurPrimitives burs(si, *problem.checker, problem.checker->jointMap(), burOptions);
            const burstar::JointVectorMap &map = problem.checker->jointMap();
            burstar::JointLattice::Joints joints{map.lower(), map.upper(), std::vector<char>(map.size(), 0), {}};
            const double delta = c.degrees * M_PI / 180.0;
            CoverageCheck coverage{*recorder, nullptr, delta};
            if (c.burs)
                coverage.bur = [&](const Vector &q, std::vector<burstar::Move> &moves, burstar::JointLattice &lattice) {
                    lattice.reset(joints, q.data(), delta);
                    burs.moves(q.data(), lattice, moves);
                };
            std::size_t edges = 0;
            for (const og::PathGeometric &path : published)
            {
                const auto values = pathValues(si, path);
                for (std::size_t i = 0; i + 1 < values.size(); ++i, ++edges)
                    ASSERT_TRUE(coverage.covered(values[i], values[i + 1]))
                        << "edge " << i << " of a published path was neither checked nor certified: "
                        << ::testing::PrintToString(values[i]) << " to " << ::testing::PrintToString(values[i + 1])
                        << [&] {
                               std::string m;
                               for (const auto &[x, y] : recorder->validMotions)
                                   if (x == values[i] || y == values[i] || x == values[i + 1] || y == values[i + 1])
                                       m += ::testing::PrintToString(x) + "->" + ::testing::PrintToString(y) + "; ";
                               return m;
                           }();
                // Exact geometry at a tenth of the planners' edge resolution.
                expectDenselyValid(si, path, 0.05 * M_PI / 180.0,
                                   [&](const ob::State *s) { return problem.checker->isValid(s); }, c.name);
            }
            EXPECT_GT(edges, 0u);
        }
}

TEST_F(LazyEdges, PointAmongDiscsPathsAreFreeByExactGeometryWhenCutShort)
{
    // The segment-disc distance, exactly: independent of every sampled check.
    using burstar_test::Disc;
    const std::vector<Disc> discs = {{0.0, 0.0, 0.35}, {-0.5, 0.45, 0.2}, {0.55, -0.4, 0.25}};
    auto segmentFree = [&](const double *a, const double *b) {
        for (const Disc &d : discs)
        {
            const double ux = b[0] - a[0], uy = b[1] - a[1];
            const double length2 = ux * ux + uy * uy;
            const double t =
                length2 > 0.0 ? std::clamp(((d.x - a[0]) * ux + (d.y - a[1]) * uy) / length2, 0.0, 1.0) : 0.0;
            if (std::hypot(a[0] + t * ux - d.x, a[1] + t * uy - d.y) <= d.r)
                return false;
        }
        return true;
    };
    for (const bool clearance : {true, false})
        for (const int polls : {1, 2, 5, 11})
        {
            auto si = burstar_test::makePlane();
            if (clearance)
                si->setStateValidityChecker(std::make_shared<burstar_test::DiscClearanceChecker>(si, discs));
            else
                si->setStateValidityChecker(std::make_shared<burstar_test::DiscChecker>(si, discs));
            si->setStateValidityCheckingResolution(0.002);
            si->setup();
            auto pdef = std::make_shared<ob::ProblemDefinition>(si);
            ob::ScopedState<> s(si), g(si);
            s[0] = -0.8;
            s[1] = -0.8;
            g[0] = 0.83;
            g[1] = 0.71;
            pdef->setStartAndGoalStates(s, g);
            std::size_t checked = 0;
            pdef->setIntermediateSolutionCallback(
                [&](const ob::Planner *, const std::vector<const ob::State *> &states, const ob::Cost &) {
                    for (std::size_t i = 0; i + 1 < states.size(); ++i, ++checked)
                        EXPECT_TRUE(segmentFree(states[i]->as<ob::RealVectorStateSpace::StateType>()->values,
                                                states[i + 1]->as<ob::RealVectorStateSpace::StateType>()->values))
                            << "edge " << i << ", " << polls << " polls per solve";
                });
            auto p = planner<burstar::LatticeARAstar>(si, pdef,
                                                     {{"epsilon", "10"},
                                                      {"heuristic", "joint"},
                                                      {"primitive_length", "0.05"},
                                                      {"lazy_edges", "1"}});
            for (int call = 0; call < 20000 && !p->latticeOptimal(); ++call)
            {
                auto count = std::make_shared<int>(0);
                p->solve(ob::PlannerTerminationCondition([count, polls] { return ++*count > polls; }));
            }
            EXPECT_TRUE(p->latticeOptimal());
            EXPECT_GT(checked, 10u);
        }
}

TEST_F(LazyEdges, RunsRepeatExactly)
{
    for (const bool burs : {true, false})
    {
        std::vector<std::vector<double>> first;
        std::uint64_t expansions = 0, pending = 0;
        std::size_t stateChecks = 0;
        for (int run = 0; run < 3; ++run)
        {
            auto problem = burstar_test::loadPlanar(7, 1);
            const auto si = problem.setup->getSpaceInformation();
            const std::map<std::string, std::string> params{
                {"epsilon", "50"}, {"heuristic", "joint"}, {"primitive_length", exactly(9 * M_PI / 180.0)},
                {"repair_time", "0"}, {"lazy_edges", "1"}};
            std::shared_ptr<burstar::ARAStarPlanner> p;
            if (burs)
                p = planner<burstar::BurARAstar>(si, problem.setup->getProblemDefinition(), params);
            else
                p = planner<burstar::LatticeARAstar>(si, problem.setup->getProblemDefinition(), params);
            problem.checker->resetCounters();
            ASSERT_EQ(p->solve(ob::timedPlannerTerminationCondition(60.0)), ob::PlannerStatus::EXACT_SOLUTION);
            const auto values =
                pathValues(si, *problem.setup->getProblemDefinition()->getSolutionPath()->as<og::PathGeometric>());
            if (run == 0)
            {
                first = values;
                expansions = p->expansions();
                pending = p->pendingChecks();
                stateChecks = problem.checker->collisionChecks();
                EXPECT_GT(pending, 0u);
            }
            EXPECT_EQ(values, first);
            EXPECT_EQ(p->expansions(), expansions);
            EXPECT_EQ(p->pendingChecks(), pending);
            EXPECT_EQ(problem.checker->collisionChecks(), stateChecks);
        }
    }
}

TEST_F(LazyEdges, TheParameterAndWhereItIsOff)
{
    auto problem = burstar_test::loadPlanar(2, 1);
    const auto si = problem.setup->getSpaceInformation();
    for (const bool burs : {true, false})
    {
        std::shared_ptr<burstar::ARAStarPlanner> p;
        if (burs)
            p = std::make_shared<burstar::BurARAstar>(si);
        else
            p = std::make_shared<burstar::LatticeARAstar>(si);
        const auto &declared = p->params().getParams();
        ASSERT_EQ(declared.count("lazy_edges"), 1u);
        EXPECT_EQ(declared.at("lazy_edges")->getRangeSuggestion(), "0,1");
        EXPECT_EQ(declared.at("lazy_edges")->getValue(), p->getLazyEdges() ? "1" : "0");
        EXPECT_TRUE(p->params().setParam("lazy_edges", "0"));
        EXPECT_FALSE(p->getLazyEdges());
        EXPECT_TRUE(p->params().setParam("lazy_edges", "true"));
        EXPECT_TRUE(p->getLazyEdges());
        EXPECT_THROW(p->params().setParam("lazy_edges", "2"), ompl::Exception);
        EXPECT_TRUE(p->getLazyEdges());
        // The paper preset checks every edge as it is made; default brings back the default.
        EXPECT_TRUE(p->params().setParam("preset", "paper"));
        EXPECT_FALSE(p->getLazyEdges());
        EXPECT_TRUE(p->params().setParam("preset", "default"));
        const bool byDefault = p->getLazyEdges();
        const auto fresh = burs ? std::shared_ptr<burstar::ARAStarPlanner>(std::make_shared<burstar::BurARAstar>(si))
                                : std::make_shared<burstar::LatticeARAstar>(si);
        EXPECT_EQ(fresh->getLazyEdges(), byDefault);
    }
    // The paper-study configs (bench/make_paper_configs.py) set it to 0 for both ARA* planners.
    for (const std::string set : {"paper", "quick"})
        for (const std::string file : {"2DoF_EASY_m08.cfg", "7DoF_HARD_m12.cfg"})
        {
            const std::string path = burstar_test::configsDir() + "benchmarks/" + set + "/" + file;
            std::ifstream in(path);
            if (!in && set == "paper" && file == "7DoF_HARD_m12.cfg")
                ADD_FAILURE() << "missing " << path;
            if (!in)
                continue;
            std::stringstream text;
            text << in.rdbuf();
            EXPECT_NE(text.str().find("burarastar.lazy_edges = 0"), std::string::npos) << path;
            EXPECT_NE(text.str().find("latticearastar.lazy_edges = 0"), std::string::npos) << path;
        }
}
