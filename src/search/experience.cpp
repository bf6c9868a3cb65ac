#include "burstar/search/experience.h"

#include <cmath>
#include <random>

#include <boost/math/constants/constants.hpp>

namespace ob = ompl::base;

namespace burstar
{
    namespace
    {
        constexpr double kPi = boost::math::constants::pi<double>();

        // One tree of the bidirectional search: joint vectors in a flat array and parent links.
        struct Tree
        {
            std::size_t dimension;
            std::vector<double> nodes;
            std::vector<std::size_t> parent;

            std::size_t size() const { return parent.size(); }
            const double *node(std::size_t i) const { return &nodes[i * dimension]; }
            std::size_t add(const double *q, std::size_t from)
            {
                nodes.insert(nodes.end(), q, q + dimension);
                parent.push_back(from);
                return parent.size() - 1;
            }
        };

        class GuidePlanner
        {
        public:
            GuidePlanner(const ob::SpaceInformationPtr &si, const JointVectorMap &map, std::uint32_t seed)
              : si_(si), map_(map), n_(map.size()), rng_(seed), a_(si->allocState()), b_(si->allocState())
            {
                // OMPL's RRTConnect default range: a fifth of the space's largest extent.
                range_ = 0.2 * si->getMaximumExtent();
            }
            ~GuidePlanner()
            {
                si_->freeState(a_);
                si_->freeState(b_);
            }

            double distance(const double *p, const double *q) const
            {
                double sum = 0.0;
                for (std::size_t j = 0; j < n_; ++j)
                {
                    double d = std::abs(p[j] - q[j]);
                    if (map_.wraps(j) && d > kPi)
                        d = 2.0 * kPi - d;
                    sum += d * d;
                }
                return std::sqrt(sum);
            }

            // The point t of the way from p to q, the shorter way round on wrapping joints.
            void interpolate(const double *p, const double *q, double t, double *out) const
            {
                for (std::size_t j = 0; j < n_; ++j)
                {
                    double d = q[j] - p[j];
                    if (map_.wraps(j))
                        d = std::remainder(d, 2.0 * kPi);
                    out[j] = p[j] + t * d;
                }
            }

            bool motionValid(const double *p, const double *q)
            {
                map_.fromVector(p, a_);
                map_.fromVector(q, b_);
                return si_->checkMotion(a_, b_);
            }

            std::size_t nearest(const Tree &tree, const double *q) const
            {
                std::size_t best = 0;
                double bestDistance = std::numeric_limits<double>::infinity();
                for (std::size_t i = 0; i < tree.size(); ++i)
                {
                    const double d = distance(tree.node(i), q);
                    if (d < bestDistance)
                    {
                        bestDistance = d;
                        best = i;
                    }
                }
                return best;
            }

            enum class Extend
            {
                Trapped,
                Advanced,
                Reached
            };

            Extend extend(Tree &tree, const double *target, std::size_t &added)
            {
                const std::size_t near = nearest(tree, target);
                const double d = distance(tree.node(near), target);
                std::vector<double> &step = scratch_;
                step.resize(n_);
                const bool reaches = d <= range_;
                if (reaches)
                    std::copy(target, target + n_, step.begin());
                else
                    interpolate(tree.node(near), target, range_ / d, step.data());
                if (!motionValid(tree.node(near), step.data()))
                    return Extend::Trapped;
                added = tree.add(step.data(), near);
                return reaches ? Extend::Reached : Extend::Advanced;
            }

            std::vector<std::vector<double>> solve(const std::vector<double> &start, const std::vector<double> &goal,
                                                   const std::function<bool()> &stop, std::size_t maxExtensions)
            {
                Tree fromStart{n_, {}, {}}, fromGoal{n_, {}, {}};
                fromStart.add(start.data(), SIZE_MAX);
                fromGoal.add(goal.data(), SIZE_MAX);
                if (motionValid(start.data(), goal.data()))
                    return {start, goal};
                std::vector<double> sample(n_);
                Tree *grow = &fromStart, *other = &fromGoal;
                for (std::size_t iteration = 0; iteration < maxExtensions && !stop(); ++iteration)
                {
                    for (std::size_t j = 0; j < n_; ++j)
                        sample[j] = std::uniform_real_distribution<double>(map_.lower()[j], map_.upper()[j])(rng_);
                    std::size_t added = 0;
                    if (extend(*grow, sample.data(), added) != Extend::Trapped)
                    {
                        // Connect: extend the other tree toward the new node until it arrives or is stuck.
                        const std::vector<double> reached(grow->node(added), grow->node(added) + n_);
                        std::size_t joined = 0;
                        Extend result;
                        do
                            result = extend(*other, reached.data(), joined);
                        while (result == Extend::Advanced && !stop());
                        if (result == Extend::Reached)
                            return join(fromStart, fromGoal, grow == &fromStart ? added : joined,
                                        grow == &fromStart ? joined : added);
                    }
                    std::swap(grow, other);
                }
                return {};
            }

            // stop is polled between attempts: the motion checks of long segments add up to tens of
            // milliseconds, and a stop request must not wait for them.
            void shortcut(std::vector<std::vector<double>> &path, std::size_t attempts,
                          const std::function<bool()> &stop)
            {
                for (std::size_t k = 0; k < attempts && path.size() > 2 && !stop(); ++k)
                {
                    std::uniform_int_distribution<std::size_t> pick(0, path.size() - 1);
                    std::size_t i = pick(rng_), j = pick(rng_);
                    if (i > j)
                        std::swap(i, j);
                    if (j < i + 2)
                        continue;
                    if (motionValid(path[i].data(), path[j].data()))
                        path.erase(path.begin() + std::ptrdiff_t(i) + 1, path.begin() + std::ptrdiff_t(j));
                }
            }

        private:
            std::vector<std::vector<double>> join(const Tree &fromStart, const Tree &fromGoal, std::size_t a,
                                                  std::size_t b) const
            {
                std::vector<std::vector<double>> path;
                for (std::size_t i = a; i != SIZE_MAX; i = fromStart.parent[i])
                    path.emplace_back(fromStart.node(i), fromStart.node(i) + n_);
                std::reverse(path.begin(), path.end());
                for (std::size_t i = fromGoal.parent[b]; i != SIZE_MAX; i = fromGoal.parent[i])
                    path.emplace_back(fromGoal.node(i), fromGoal.node(i) + n_);
                return path;
            }

            ob::SpaceInformationPtr si_;
            const JointVectorMap &map_;
            std::size_t n_;
            std::mt19937 rng_;
            ob::State *a_;
            ob::State *b_;
            double range_;
            std::vector<double> scratch_;
        };
    }  // namespace

    std::vector<std::vector<double>> findGuidePath(const ob::SpaceInformationPtr &si, const JointVectorMap &map,
                                                   const std::vector<double> &start, const std::vector<double> &goal,
                                                   std::uint32_t seed, const std::function<bool()> &stop,
                                                   std::size_t maxExtensions)
    {
        GuidePlanner planner(si, map, seed);
        std::vector<std::vector<double>> path = planner.solve(start, goal, stop, maxExtensions);
        planner.shortcut(path, 100, stop);
        return path;
    }

    std::vector<std::vector<double>> densifyPath(const JointLatticeGraph &graph,
                                                 const std::vector<std::vector<double>> &path, double spacing)
    {
        std::vector<std::vector<double>> dense;
        const auto &joints = graph.lattice().joints();
        for (std::size_t i = 0; i + 1 < path.size(); ++i)
        {
            const double length = graph.distance(path[i].data(), path[i + 1].data());
            const auto pieces = std::size_t(std::max(1.0, std::ceil(length / spacing)));
            for (std::size_t k = 0; k < pieces; ++k)
            {
                std::vector<double> point = path[i];
                for (std::size_t j = 0; j < point.size(); ++j)
                {
                    double d = path[i + 1][j] - path[i][j];
                    if (joints.wraps[j])
                        d = std::remainder(d, 2.0 * kPi);
                    point[j] += double(k) / double(pieces) * d;
                    if (joints.wraps[j])
                        point[j] = std::remainder(point[j], 2.0 * kPi);
                }
                dense.push_back(std::move(point));
            }
        }
        if (!path.empty())
            dense.push_back(path.back());
        return dense;
    }

    ExperienceHeuristic::ExperienceHeuristic(const JointLatticeGraph &graph,
                                             const std::vector<std::vector<double>> &path, double weight,
                                             double spacing)
      : graph_(graph), weight_(weight), dimension_(graph.lattice().dimension())
    {
        for (const auto &point : path)
            waypoints_.insert(waypoints_.end(), point.begin(), point.end());
        const std::size_t count = path.size();
        remaining_.assign(count, 0.0);
        for (std::size_t i = count; i-- > 1;)
            remaining_[i - 1] =
                remaining_[i] + graph.distance(&waypoints_[(i - 1) * dimension_], &waypoints_[i * dimension_]);
        // The guide is the preferred route from a waypoint only while weight * (its straight distance to the
        // goal) exceeds its length along the guide; otherwise h there is weight * joint distance, and the search
        // heads straight for the goal into whatever blocks it, as without a guide. So the weight is raised until
        // the guide is preferred from every waypoint farther from the goal than the waypoints' spacing (the last
        // ones connect to the goal directly).
        if (count > 0)
        {
            const double *goal = &waypoints_[(count - 1) * dimension_];
            for (std::size_t i = 0; i + 1 < count; ++i)
            {
                const double straight = graph.distance(&waypoints_[i * dimension_], goal);
                if (straight > spacing)
                    weight_ = std::max(weight_, kGuideMargin * remaining_[i] / straight);
            }
        }
    }

    double ExperienceHeuristic::costToGo(StateId state)
    {
        if (graph_.isTerminal(state))
            return 0.0;
        for (const StateId target : graph_.goalTargets())
            if (target == state)
                return 0.0;
        const double *q = graph_.lattice().values(state);
        double best = std::numeric_limits<double>::infinity();
        for (std::size_t i = 0; i < remaining_.size(); ++i)
        {
            // Cheap lower bound first: the remaining length alone already exceeds the best.
            if (remaining_[i] >= best)
                continue;
            best = std::min(best, weight_ * graph_.distance(q, &waypoints_[i * dimension_]) + remaining_[i]);
        }
        return best;
    }
}  // namespace burstar
