#include "burstar/search/experience.h"

#include <cmath>

#include <boost/math/constants/constants.hpp>

namespace ob = ompl::base;

namespace burstar
{
    namespace
    {
        constexpr double kPi = boost::math::constants::pi<double>();
    }  // namespace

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
      : graph_(graph), weight_(weight), dimension_(graph.lattice().dimension()), values_(dimension_)
    {
        const auto &joints = graph.lattice().joints();
        for (const auto &point : path)
            waypoints_.insert(waypoints_.end(), point.begin(), point.end());
        const std::size_t count = path.size();
        remaining_.assign(count, 0.0);
        for (std::size_t i = count; i-- > 1;)
            remaining_[i - 1] =
                remaining_[i] + graph.distance(&waypoints_[(i - 1) * dimension_], &waypoints_[i * dimension_]);
        // From waypoint w_i the guide is the preferred route only while no later waypoint w_k (the goal among
        // them) offers a cheaper estimate: weight * |w_i - w_k| + L_k < L_i would send the search from w_i
        // straight towards w_k, through whatever the guide went round. Checking the goal alone is not enough: a
        // guide that leaves and comes back (out of a cage and in again) passes near its own start, and the search
        // then fills the pocket between the two in the obstacle's shadow, never reaching the guide (seen on a
        // cage_panda goal: 113,570 expansions in 8 s; docs/algorithm.md). So the weight is raised until the guide
        // is preferred over every such cut longer than the waypoints' spacing (nearer pairs are neighbours along
        // the guide, or the last ones that connect to the goal directly).
        const double spacingSquared = spacing * spacing;
        for (std::size_t i = 0; i + 1 < count; ++i)
        {
            const double *from = &waypoints_[i * dimension_];
            for (std::size_t k = i + 1; k < count; ++k)
            {
                const double along = remaining_[i] - remaining_[k];
                // Only a pair nearer than along / (weight / margin) can raise the weight: stop summing beyond it.
                const double reach = kGuideMargin * along / weight_;
                const double reachSquared = reach * reach;
                const double *to = &waypoints_[k * dimension_];
                double squared = 0.0;
                for (std::size_t j = 0; j < dimension_ && squared < reachSquared; ++j)
                {
                    double d = std::abs(from[j] - to[j]);
                    if (joints.wraps[j] && d > kPi)
                        d = 2.0 * kPi - d;
                    squared += d * d;
                }
                if (squared >= reachSquared || squared <= spacingSquared)
                    continue;
                weight_ = std::max(weight_, kGuideMargin * along / std::sqrt(squared));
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
        const double *q = graph_.lattice().values(state, values_.data());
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
