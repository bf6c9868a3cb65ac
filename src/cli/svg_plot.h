#pragma once

// The picture `burstar plan --svg FILE` draws: a top view of the scene and of the robot along its path and, for
// robots with two joints, the C-space with its C-obstacles and the states that fixed primitives and burs
// expanded, side by side as in the paper's Fig. 1.

#include <string>
#include <vector>

#include "burstar/problem/planning_problem.h"

namespace burstar::cli
{
    /// One planner's search, for a C-space panel.
    struct SearchPicture
    {
        std::string title;  ///< e.g. "fixed primitives (LatticeARAstar)"
        std::string status;
        /// Joint values of the expanded states in order of first expansion (ARAStarPlanner::expandedStates);
        /// the first firstSolutionExpansions of them were expanded before the first solution.
        std::vector<std::vector<double>> expanded;
        std::size_t firstSolutionExpansions{0};
        std::size_t totalExpansions{0};
        double finalEpsilon{0.0};  ///< the epsilon the search reached (1: the lattice optimum)
        std::vector<std::vector<double>> path;  ///< chain order, start to goal; empty without a solution
    };

    struct PlanPicture
    {
        const PlanningProblem *problem{nullptr};
        std::vector<std::string> header;        ///< text lines on top: what made the picture, and from what
        std::vector<std::vector<double>> path;  ///< the plan's solution, chain order; empty without one
        std::vector<SearchPicture> searches;    ///< C-space panels; drawn only for robots with two joints
        std::size_t cspaceCells{200};           ///< C-obstacle grid cells per joint
        std::size_t ghostPoses{8};              ///< robot poses drawn along the path, start and goal included
    };

    /// True when the robot moves in a plane: at q every revolute joint's axis is parallel to the world z axis
    /// and every prismatic joint's axis is perpendicular to it.
    bool isPlanarArm(const RobotModel &robot, const std::vector<double> &q);

    /// text with the characters XML gives a meaning (& < > ") written as entities, for an SVG's text and attributes.
    std::string escapeXml(const std::string &text);

    /// The picture as an SVG document. The top view is exact for planar arms; for any other robot it is the
    /// x-y projection of its 3-D geometry, and the picture says so.
    std::string renderPlanSvg(const PlanPicture &picture);
}  // namespace burstar::cli
