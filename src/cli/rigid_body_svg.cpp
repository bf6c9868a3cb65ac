#include "rigid_body_svg.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include <Eigen/Geometry>
#include <ompl/base/goals/GoalState.h>
#include <ompl/base/spaces/SE2StateSpace.h>
#include <ompl/geometric/PathGeometric.h>

#include "svg_plot.h"

namespace ob = ompl::base;
namespace og = ompl::geometric;

namespace burstar::cli
{
    namespace
    {
        constexpr double kWidth = 900.0;
        constexpr double kMargin = 20.0;
        constexpr double kLine = 16.0;
        constexpr std::size_t kGhosts = 10;
        constexpr std::size_t kPathSamples = 400;
    }  // namespace

    std::string renderRigidBodySvg(const OmplAppProblem &problem, const og::PathGeometric *path,
                                   const std::vector<std::string> &header)
    {
        const auto *space = problem.setup->getStateSpace()->as<ob::SE2StateSpace>();
        const ob::RealVectorBounds &bounds = space->getBounds();
        const double x0 = bounds.low[0], x1 = bounds.high[0], y0 = bounds.low[1], y1 = bounds.high[1];
        const double scale = (kWidth - 2.0 * kMargin) / std::max(x1 - x0, 1e-9);
        const double top = kMargin + kLine * static_cast<double>(header.size() + 1);
        const double height = top + scale * (y1 - y0) + kMargin;
        std::ostringstream svg;
        svg.precision(6);
        // World y grows upwards, the picture's downwards.
        const auto point = [&](const Eigen::Vector3d &p) {
            std::ostringstream text;
            text.precision(7);
            text << kMargin + scale * (p.x() - x0) << "," << top + scale * (y1 - p.y());
            return text.str();
        };
        const auto triangles = [&](const Mesh &mesh, const Eigen::Isometry3d &pose, const char *style) {
            svg << "<g style=\"" << style << "\">\n";
            for (const Mesh::Triangle &t : mesh.triangles())
            {
                const Eigen::Vector3d a = pose * mesh.vertices()[t[0]], b = pose * mesh.vertices()[t[1]],
                                      c = pose * mesh.vertices()[t[2]];
                // Triangles standing on edge in the top view cover nothing.
                const Eigen::Vector3d ab = b - a, ac = c - a;
                if (std::abs(ab.x() * ac.y() - ab.y() * ac.x()) < 1e-12)
                    continue;
                svg << "<polygon points=\"" << point(a) << " " << point(b) << " " << point(c) << "\"/>\n";
            }
            svg << "</g>\n";
        };
        const auto poseOf = [](const ob::State *state) {
            const auto *s = state->as<ob::SE2StateSpace::StateType>();
            Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
            pose.translation() = Eigen::Vector3d(s->getX(), s->getY(), 0.0);
            pose.linear() = Eigen::AngleAxisd(s->getYaw(), Eigen::Vector3d::UnitZ()).toRotationMatrix();
            return pose;
        };

        svg << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << kWidth << "\" height=\"" << height
            << "\" viewBox=\"0 0 " << kWidth << " " << height << "\">\n<rect width=\"100%\" height=\"100%\" "
            << "fill=\"white\"/>\n";
        for (std::size_t i = 0; i < header.size(); ++i)
            svg << "<text x=\"" << kMargin << "\" y=\"" << kMargin + kLine * static_cast<double>(i)
                << "\" font-family=\"sans-serif\" font-size=\"12\">" << escapeXml(header[i]) << "</text>\n";
        svg << "<rect x=\"" << kMargin << "\" y=\"" << top << "\" width=\"" << scale * (x1 - x0) << "\" height=\""
            << scale * (y1 - y0) << "\" fill=\"none\" stroke=\"#888\"/>\n";
        triangles(*problem.world, Eigen::Isometry3d::Identity(), "fill:#555;stroke:none");

        // The path as OMPL interpolates it, and the robot at evenly spaced points of it (start and goal included);
        // without a solution, the robot at start and goal.
        if (!path || path->getStateCount() < 2)
        {
            const ob::ProblemDefinitionPtr &pdef = problem.setup->getProblemDefinition();
            for (const ob::State *state :
                 {pdef->getStartState(0), problem.setup->getGoal()->as<ob::GoalState>()->getState()})
                triangles(*problem.robot, poseOf(state), "fill:#999;fill-opacity:0.8;stroke:none");
            svg << "</svg>\n";
            return svg.str();
        }
        og::PathGeometric dense(*path);
        dense.interpolate(kPathSamples);
        const std::size_t last = dense.getStateCount() - 1;
        for (std::size_t g = 0; g < kGhosts; ++g)
            triangles(*problem.robot, poseOf(dense.getState(g * last / (kGhosts - 1))),
                      g == 0              ? "fill:#2a7;fill-opacity:0.8;stroke:none" :
                      g + 1 == kGhosts ? "fill:#c33;fill-opacity:0.8;stroke:none" :
                                         "fill:#36c;fill-opacity:0.35;stroke:none");
        svg << "<polyline fill=\"none\" stroke=\"#f90\" stroke-width=\"2\" points=\"";
        for (const ob::State *state : dense.getStates())
        {
            const auto *s = state->as<ob::SE2StateSpace::StateType>();
            svg << point(Eigen::Vector3d(s->getX(), s->getY(), 0.0)) << " ";
        }
        svg << "\"/>\n";
        svg << "</svg>\n";
        return svg.str();
    }
}  // namespace burstar::cli
