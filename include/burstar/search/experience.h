#pragma once

#include <cstdint>
#include <functional>
#include <vector>

#include <ompl/base/SpaceInformation.h>

#include "burstar/problem/joint_vector.h"
#include "burstar/search/guide_tree.h"
#include "burstar/search/joint_lattice_graph.h"

namespace burstar
{
    /// The path with waypoints added so that consecutive ones are at most spacing apart (the shorter way round
    /// on wrapping joints).
    std::vector<std::vector<double>> densifyPath(const JointLatticeGraph &graph,
                                                 const std::vector<std::vector<double>> &path, double spacing);

    /// The experience-graph heuristic of Phillips et al. (RSS 2012) with one prior path as the experience:
    /// h(q) = min over path waypoints w_i of (weight * |q - w_i| + length of the path from w_i to the goal).
    /// It pulls the search along a corridor known to be free, and may leave it where the lattice finds a
    /// shorter way. Not admissible: ARA*'s suboptimality bound then holds relative to this heuristic only.
    class ExperienceHeuristic : public Heuristic
    {
    public:
        /// path runs from start to goal with waypoints about spacing apart (see densifyPath). weight is the
        /// least ε_E: it is raised where the guide would otherwise not be the preferred route (weight()).
        ExperienceHeuristic(const JointLatticeGraph &graph, const std::vector<std::vector<double>> &path,
                            double weight, double spacing);
        double costToGo(StateId state) override;

        std::size_t waypoints() const { return remaining_.size(); }
        /// The ε_E in use.
        double weight() const { return weight_; }

        /// How far above the least weight that prefers the guide from every waypoint the weight is raised.
        static constexpr double kGuideMargin = 1.25;

    private:
        const JointLatticeGraph &graph_;
        double weight_;
        std::size_t dimension_;
        std::vector<double> waypoints_;  ///< flat, dimension_ per waypoint
        std::vector<double> remaining_;  ///< path length from each waypoint to the goal
        std::vector<double> values_;     ///< the state's, where the lattice computes them
    };
}  // namespace burstar
