#include "svg_plot.h"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <limits>
#include <sstream>

#include <boost/math/constants/constants.hpp>

namespace burstar::cli
{
    namespace
    {
        constexpr double kPi = boost::math::constants::pi<double>();
        constexpr double kInf = std::numeric_limits<double>::infinity();

        // Pixels.
        constexpr double kPanel = 420.0;
        constexpr double kMargin = 50.0;
        constexpr double kGap = 70.0;
        constexpr double kLine = 16.0;

        const char *const kObstacleFill = "#9aa5b1";
        const char *const kObstacleStroke = "#4a5560";
        const char *const kCObstacle = "#f2a7c8";  // the paper's pink C-obstacles
        const char *const kStartColour = "#2e9e4f";
        const char *const kGoalColour = "#d43d3d";
        const char *const kRobotColour = "#3b6fd8";
        const char *const kPathColour = "#e07b00";
        const char *const kFirstExpansions = "#1f3f8f";
        const char *const kLaterExpansions = "#9dbbe8";

        /// What a solid covers seen from above, and its height range.
        struct Footprint
        {
            bool circle{false};
            Eigen::Vector2d centre{Eigen::Vector2d::Zero()};
            double radius{0.0};
            std::vector<Eigen::Vector2d> polygon;  // convex, when not a circle
            double zMin{kInf};
            double zMax{-kInf};

            void bounds(Eigen::Vector2d &low, Eigen::Vector2d &high) const
            {
                if (circle)
                {
                    low = low.cwiseMin(centre - Eigen::Vector2d::Constant(radius));
                    high = high.cwiseMax(centre + Eigen::Vector2d::Constant(radius));
                    return;
                }
                for (const Eigen::Vector2d &p : polygon)
                {
                    low = low.cwiseMin(p);
                    high = high.cwiseMax(p);
                }
            }
        };

        double cross(const Eigen::Vector2d &o, const Eigen::Vector2d &a, const Eigen::Vector2d &b)
        {
            return (a - o).x() * (b - o).y() - (a - o).y() * (b - o).x();
        }

        // Andrew's monotone chain.
        std::vector<Eigen::Vector2d> convexHull(std::vector<Eigen::Vector2d> points)
        {
            std::sort(points.begin(), points.end(), [](const Eigen::Vector2d &a, const Eigen::Vector2d &b) {
                return a.x() < b.x() || (a.x() == b.x() && a.y() < b.y());
            });
            if (points.size() < 3)
                return points;
            std::vector<Eigen::Vector2d> hull(2 * points.size());
            std::size_t k = 0;
            for (const Eigen::Vector2d &p : points)
            {
                while (k >= 2 && cross(hull[k - 2], hull[k - 1], p) <= 0.0)
                    --k;
                hull[k++] = p;
            }
            for (std::size_t i = points.size() - 1, lower = k + 1; i-- > 0;)
            {
                while (k >= lower && cross(hull[k - 2], hull[k - 1], points[i]) <= 0.0)
                    --k;
                hull[k++] = points[i];
            }
            hull.resize(k - 1);
            return hull;
        }

        Footprint footprint(const Shape &shape, const Eigen::Isometry3d &pose)
        {
            Footprint f;
            const Eigen::Vector3d centre = pose.translation();
            const Eigen::Vector3d axis = pose.linear().col(2);
            std::vector<Eigen::Vector3d> corners;
            switch (shape.type)
            {
                case ShapeType::Sphere:
                    f.circle = true;
                    f.centre = centre.head<2>();
                    f.radius = shape.size.x();
                    f.zMin = centre.z() - f.radius;
                    f.zMax = centre.z() + f.radius;
                    return f;
                case ShapeType::Cylinder:
                    if (std::abs(axis.z()) > 1.0 - 1e-9)
                    {
                        f.circle = true;
                        f.centre = centre.head<2>();
                        f.radius = shape.size.x();
                        f.zMin = centre.z() - 0.5 * shape.size.y();
                        f.zMax = centre.z() + 0.5 * shape.size.y();
                        return f;
                    }
                    // A tilted cylinder: the hull of its two end circles.
                    for (int end = -1; end <= 1; end += 2)
                        for (int k = 0; k < 48; ++k)
                        {
                            const double angle = 2.0 * kPi * k / 48.0;
                            corners.push_back(pose * Eigen::Vector3d(shape.size.x() * std::cos(angle),
                                                                     shape.size.x() * std::sin(angle),
                                                                     0.5 * end * shape.size.y()));
                        }
                    break;
                case ShapeType::Box:
                    for (int corner = 0; corner < 8; ++corner)
                        corners.push_back(pose * Eigen::Vector3d((corner & 1 ? 0.5 : -0.5) * shape.size.x(),
                                                                 (corner & 2 ? 0.5 : -0.5) * shape.size.y(),
                                                                 (corner & 4 ? 0.5 : -0.5) * shape.size.z()));
                    break;
                case ShapeType::Mesh:
                    // The top view of a mesh as the hull of its vertices: concave outlines are filled in.
                    for (const Eigen::Vector3d &vertex : shape.mesh->vertices())
                        corners.push_back(pose * vertex);
                    break;
            }
            std::vector<Eigen::Vector2d> flat;
            for (const Eigen::Vector3d &c : corners)
            {
                flat.push_back(c.head<2>());
                f.zMin = std::min(f.zMin, c.z());
                f.zMax = std::max(f.zMax, c.z());
            }
            f.polygon = convexHull(flat);
            return f;
        }

        std::vector<Footprint> robotFootprints(const RobotModel &robot, const std::vector<double> &q)
        {
            const std::vector<Eigen::Isometry3d> poses = robot.forwardKinematics(q);
            std::vector<Footprint> parts;
            for (std::size_t k = 0; k < robot.linkCount(); ++k)
                for (const Shape &shape : robot.links()[k].shapes)
                    parts.push_back(footprint(shape, poses[k] * shape.pose));
            return parts;
        }

        // Joint-space interpolation, the shorter way round for wrapping joints, as the planners move.
        std::vector<double> interpolate(const JointVectorMap &map, const std::vector<double> &a,
                                        const std::vector<double> &b, double t)
        {
            std::vector<double> q(a.size());
            for (std::size_t i = 0; i < a.size(); ++i)
            {
                double delta = b[i] - a[i];
                if (map.wraps(i))
                    delta = std::remainder(delta, 2.0 * kPi);
                q[i] = a[i] + t * delta;
                if (map.wraps(i))
                    q[i] = std::remainder(q[i], 2.0 * kPi);
            }
            return q;
        }

        double jointDistance(const JointVectorMap &map, const std::vector<double> &a, const std::vector<double> &b)
        {
            double sum = 0.0;
            for (std::size_t i = 0; i < a.size(); ++i)
            {
                const double delta = map.wraps(i) ? std::remainder(b[i] - a[i], 2.0 * kPi) : b[i] - a[i];
                sum += delta * delta;
            }
            return std::sqrt(sum);
        }

        /// count configurations evenly spaced along the path by joint-space length, both ends included.
        std::vector<std::vector<double>> samplePath(const JointVectorMap &map,
                                                    const std::vector<std::vector<double>> &path, std::size_t count)
        {
            if (path.size() < 2 || count < 2)
                return path;
            std::vector<double> along{0.0};
            for (std::size_t i = 1; i < path.size(); ++i)
                along.push_back(along.back() + jointDistance(map, path[i - 1], path[i]));
            std::vector<std::vector<double>> samples;
            std::size_t segment = 1;
            for (std::size_t k = 0; k < count; ++k)
            {
                const double s = along.back() * double(k) / double(count - 1);
                while (segment + 1 < path.size() && along[segment] < s)
                    ++segment;
                const double length = along[segment] - along[segment - 1];
                const double t = length > 0.0 ? std::clamp((s - along[segment - 1]) / length, 0.0, 1.0) : 1.0;
                samples.push_back(interpolate(map, path[segment - 1], path[segment], t));
            }
            return samples;
        }

        std::string number(double value, int digits = 3)
        {
            std::ostringstream text;
            text << std::setprecision(digits) << value;
            return text.str();
        }

        /// A square panel showing [low, high] of two coordinates.
        struct Frame
        {
            double left, top;  // pixels
            Eigen::Vector2d low, high;

            double x(double u) const { return left + (u - low.x()) / (high.x() - low.x()) * kPanel; }
            double y(double v) const { return top + (high.y() - v) / (high.y() - low.y()) * kPanel; }
            double scale() const { return kPanel / (high.x() - low.x()); }
        };

        class Svg
        {
        public:
            Svg() { out_ << std::fixed << std::setprecision(2); }

            void text(double x, double y, const std::string &content, const std::string &attributes = "")
            {
                out_ << "<text x=\"" << x << "\" y=\"" << y << "\" " << attributes << ">" << escapeXml(content)
                     << "</text>\n";
            }
            void circle(double x, double y, double r, const std::string &attributes)
            {
                out_ << "<circle cx=\"" << x << "\" cy=\"" << y << "\" r=\"" << r << "\" " << attributes << "/>\n";
            }
            void rect(double x, double y, double w, double h, const std::string &attributes)
            {
                out_ << "<rect x=\"" << x << "\" y=\"" << y << "\" width=\"" << w << "\" height=\"" << h << "\" "
                     << attributes << "/>\n";
            }
            void line(double x1, double y1, double x2, double y2, const std::string &attributes)
            {
                out_ << "<line x1=\"" << x1 << "\" y1=\"" << y1 << "\" x2=\"" << x2 << "\" y2=\"" << y2 << "\" "
                     << attributes << "/>\n";
            }
            void polyline(const std::vector<Eigen::Vector2d> &points, const std::string &attributes,
                          bool closed = false)
            {
                out_ << (closed ? "<polygon" : "<polyline") << " points=\"";
                for (const Eigen::Vector2d &p : points)
                    out_ << p.x() << "," << p.y() << " ";
                out_ << "\" " << attributes << "/>\n";
            }
            void raw(const std::string &content) { out_ << content; }

            std::string str() const { return out_.str(); }

        private:
            std::ostringstream out_;
        };

        void drawFootprint(Svg &svg, const Frame &frame, const Footprint &f, const std::string &attributes)
        {
            if (f.circle)
            {
                svg.circle(frame.x(f.centre.x()), frame.y(f.centre.y()), f.radius * frame.scale(), attributes);
                return;
            }
            std::vector<Eigen::Vector2d> pixels;
            for (const Eigen::Vector2d &p : f.polygon)
                pixels.emplace_back(frame.x(p.x()), frame.y(p.y()));
            svg.polyline(pixels, attributes, true);
        }

        void drawPanelBox(Svg &svg, const Frame &frame, const std::string &clipId)
        {
            svg.raw("<clipPath id=\"" + clipId + "\"><rect x=\"" + number(frame.left, 6) + "\" y=\"" +
                    number(frame.top, 6) + "\" width=\"" + number(kPanel, 6) + "\" height=\"" + number(kPanel, 6) +
                    "\"/></clipPath>\n");
            svg.rect(frame.left, frame.top, kPanel, kPanel, "fill=\"white\" stroke=\"#333\" stroke-width=\"1\"");
        }

        // A length of 1, 2 or 5 times a power of ten, about a fifth of the panel.
        double roundLength(double span)
        {
            const double target = span / 5.0;
            const double power = std::pow(10.0, std::floor(std::log10(target)));
            for (const double step : {5.0, 2.0, 1.0})
                if (step * power <= target)
                    return step * power;
            return power;
        }

        void drawWorkspace(Svg &svg, const PlanPicture &picture, double left, double top, bool planar)
        {
            const PlanningProblem &problem = *picture.problem;
            const RobotModel &robot = *problem.robot;
            const JointVectorMap &map = problem.checker->jointMap();

            std::vector<std::vector<double>> poses =
                picture.path.empty() ? std::vector<std::vector<double>>{problem.start, problem.goal}
                                     : samplePath(map, picture.path, std::max<std::size_t>(2, picture.ghostPoses));
            std::vector<std::vector<Footprint>> robotAt;
            Eigen::Vector2d robotLow = Eigen::Vector2d::Constant(kInf), robotHigh = -robotLow;
            double robotZMin = kInf, robotZMax = -kInf;
            for (const std::vector<double> &q : poses)
            {
                robotAt.push_back(robotFootprints(robot, q));
                for (const Footprint &f : robotAt.back())
                {
                    f.bounds(robotLow, robotHigh);
                    robotZMin = std::min(robotZMin, f.zMin);
                    robotZMax = std::max(robotZMax, f.zMax);
                }
            }
            std::vector<Footprint> obstacles;
            Eigen::Vector2d low = robotLow, high = robotHigh;
            for (const Obstacle &obstacle : problem.scene.obstacles)
            {
                obstacles.push_back(footprint(obstacle.shape, obstacle.shape.pose));
                obstacles.back().bounds(low, high);
            }
            if (!(robotHigh.x() >= robotLow.x()))
            {
                robotLow = Eigen::Vector2d::Constant(-1.0);
                robotHigh = Eigen::Vector2d::Constant(1.0);
            }
            // A floor or a wall far larger than the robot would shrink it to a dot: show at most the robot's own
            // extent again on each side.
            const Eigen::Vector2d robotSize = (robotHigh - robotLow).cwiseMax(0.2);
            low = low.cwiseMax(robotLow - robotSize);
            high = high.cwiseMin(robotHigh + robotSize);
            const double side = 1.08 * (high - low).maxCoeff();
            const Eigen::Vector2d middle = 0.5 * (low + high);
            const Frame frame{left, top, middle - Eigen::Vector2d::Constant(0.5 * side),
                              middle + Eigen::Vector2d::Constant(0.5 * side)};

            svg.text(left, top - 10, planar ? "top view (x-y plane)" : "x-y projection of the 3-D geometry",
                     "font-weight=\"bold\"");
            drawPanelBox(svg, frame, "workspace");
            svg.raw("<g clip-path=\"url(#workspace)\">\n");
            for (const Footprint &f : obstacles)
            {
                // Out of the robot's height range: drawn, but it can never be touched.
                const bool apart = f.zMax < robotZMin || f.zMin > robotZMax;
                drawFootprint(svg, frame, f,
                              std::string("fill=\"") + kObstacleFill + "\" fill-opacity=\"" +
                                  (apart ? "0.25" : "0.9") + "\" stroke=\"" + kObstacleStroke +
                                  "\" stroke-width=\"1\"" + (apart ? " stroke-dasharray=\"4 3\"" : ""));
            }
            for (std::size_t i = 0; i < robotAt.size(); ++i)
            {
                const bool first = i == 0, last = i + 1 == robotAt.size();
                const double fade = robotAt.size() > 2 ? 0.05 + 0.2 * double(i) / double(robotAt.size() - 1) : 0.3;
                const std::string colour = first ? kStartColour : last ? kGoalColour : kRobotColour;
                const std::string attributes =
                    "fill=\"" + colour + "\" fill-opacity=\"" + number(first || last ? 0.3 : fade) +
                    "\" stroke=\"" + colour + "\" stroke-opacity=\"" + number(first || last ? 0.9 : fade + 0.3) +
                    "\" stroke-width=\"0.8\"";
                for (const Footprint &f : robotAt[i])
                    drawFootprint(svg, frame, f, attributes);
            }
            // The tip's trace: the robot geometry farthest from the base at the start, followed densely.
            if (picture.path.size() >= 2 && !robotAt.front().empty())
            {
                std::size_t tip = 0;
                for (std::size_t s = 1; s < robotAt.front().size(); ++s)
                    if (robotAt.front()[s].centre.norm() + robotAt.front()[s].radius >
                        robotAt.front()[tip].centre.norm() + robotAt.front()[tip].radius)
                        tip = s;
                std::vector<Eigen::Vector2d> trace;
                for (const std::vector<double> &q : samplePath(map, picture.path, 200))
                {
                    const std::vector<Footprint> footprints = robotFootprints(robot, q);
                    const Footprint &f = footprints[tip];
                    Eigen::Vector2d c = f.centre;
                    if (!f.circle && !f.polygon.empty())
                    {
                        c.setZero();
                        for (const Eigen::Vector2d &p : f.polygon)
                            c += p;
                        c /= double(f.polygon.size());
                    }
                    trace.emplace_back(frame.x(c.x()), frame.y(c.y()));
                }
                svg.polyline(trace, std::string("fill=\"none\" stroke=\"") + kPathColour +
                                        "\" stroke-width=\"1.6\"");
            }
            // The world origin (the robot's root frame).
            svg.line(frame.x(0) - 5, frame.y(0), frame.x(0) + 5, frame.y(0), "stroke=\"black\"");
            svg.line(frame.x(0), frame.y(0) - 5, frame.x(0), frame.y(0) + 5, "stroke=\"black\"");
            svg.raw("</g>\n");

            const double bar = roundLength(side);
            const double barLeft = left + 10, barY = top + kPanel - 12;
            svg.line(barLeft, barY, barLeft + bar * frame.scale(), barY, "stroke=\"black\" stroke-width=\"2\"");
            svg.text(barLeft, barY - 5, number(bar) + " m", "font-size=\"11\"");

            double y = top + kPanel + 18;
            svg.text(left, y, "green: start pose, red: goal pose, blue: poses along the path (later = darker);",
                     "font-size=\"11\"");
            svg.text(left, y += 14, "orange: trace of the outermost collision shape; grey: obstacles (dashed:",
                     "font-size=\"11\"");
            svg.text(left, y += 14, "outside the robot's height range, cannot be touched).", "font-size=\"11\"");
        }

        void drawCSpace(Svg &svg, const PlanPicture &picture, const SearchPicture &search, double left, double top,
                        const std::vector<std::pair<std::size_t, std::size_t>> &blocked)
        {
            const PlanningProblem &problem = *picture.problem;
            const JointVectorMap &map = problem.checker->jointMap();
            const Frame frame{left, top, Eigen::Vector2d(map.lower()[0], map.lower()[1]),
                              Eigen::Vector2d(map.upper()[0], map.upper()[1])};
            const std::size_t cells = picture.cspaceCells;
            const double cell = kPanel / double(cells);

            svg.text(left, top - 10, search.title, "font-weight=\"bold\"");
            drawPanelBox(svg, frame, "cspace" + std::to_string(long(left)));
            svg.raw("<g clip-path=\"url(#cspace" + std::to_string(long(left)) + ")\">\n");
            // Runs of blocked cells in a row are one rectangle: 200 x 200 separate cells would make a slow file.
            for (std::size_t i = 0; i < blocked.size();)
            {
                std::size_t j = i;
                while (j + 1 < blocked.size() && blocked[j + 1].first == blocked[i].first &&
                       blocked[j + 1].second == blocked[j].second + 1)
                    ++j;
                const double x = left + blocked[i].second * cell;
                const double y = top + kPanel - (blocked[i].first + 1) * cell;
                svg.rect(x, y, (j - i + 1) * cell, cell,
                         std::string("fill=\"") + kCObstacle + "\" shape-rendering=\"crispEdges\"");
                i = j + 1;
            }
            // Later expansions first, so that those before the first solution stay visible on top. Dots shrink
            // when there are many, so that neighbours stay apart.
            const double dot = search.expanded.size() > 5000 ? 0.8 : 1.4;
            for (int pass = 1; pass >= 0; --pass)
                for (std::size_t k = 0; k < search.expanded.size(); ++k)
                {
                    const bool beforeFirst = k < search.firstSolutionExpansions;
                    if (beforeFirst != (pass == 0))
                        continue;
                    const std::vector<double> &q = search.expanded[k];
                    svg.circle(frame.x(q[0]), frame.y(q[1]), dot,
                               std::string("fill=\"") + (beforeFirst ? kFirstExpansions : kLaterExpansions) + "\"");
                }
            if (search.path.size() >= 2)
            {
                // Split where a wrapping joint crosses its seam, so that no line runs across the picture.
                std::vector<Eigen::Vector2d> piece;
                const auto flush = [&] {
                    if (piece.size() >= 2)
                        svg.polyline(piece, std::string("fill=\"none\" stroke=\"") + kPathColour +
                                                "\" stroke-width=\"2\"");
                    piece.clear();
                };
                for (std::size_t k = 0; k + 1 < search.path.size(); ++k)
                {
                    const std::vector<double> &a = search.path[k], &b = search.path[k + 1];
                    const int steps = 1 + int(jointDistance(map, a, b) / 0.01);
                    for (int s = 0; s <= steps; ++s)
                    {
                        const std::vector<double> q = interpolate(map, a, b, double(s) / steps);
                        if (!piece.empty())
                        {
                            const Eigen::Vector2d previous(piece.back());
                            const Eigen::Vector2d next(frame.x(q[0]), frame.y(q[1]));
                            if ((next - previous).norm() > 0.5 * kPanel)
                                flush();
                        }
                        piece.emplace_back(frame.x(q[0]), frame.y(q[1]));
                    }
                }
                flush();
            }
            svg.circle(frame.x(problem.start[0]), frame.y(problem.start[1]), 5,
                       std::string("fill=\"") + kStartColour + "\" stroke=\"white\"");
            svg.circle(frame.x(problem.goal[0]), frame.y(problem.goal[1]), 5,
                       std::string("fill=\"") + kGoalColour + "\" stroke=\"white\"");
            svg.raw("</g>\n");

            // Axes: the joint ranges, in radians.
            const RobotModel &robot = *problem.robot;
            const char *const small = "font-size=\"11\"";
            svg.text(left, top + kPanel + 14, number(frame.low.x()), small);
            svg.text(left + kPanel - 30, top + kPanel + 14, number(frame.high.x()), small);
            svg.text(left + kPanel / 2 - 40, top + kPanel + 14, robot.joints()[0].name + " [rad]", small);
            svg.text(left - 36, top + kPanel, number(frame.low.y()), small);
            svg.text(left - 36, top + 10, number(frame.high.y()), small);
            svg.text(left - 12, top + kPanel / 2 + 40, robot.joints()[1].name + " [rad]",
                     std::string(small) + " transform=\"rotate(-90 " + number(left - 12, 6) + " " +
                         number(top + kPanel / 2 + 40, 6) + ")\"");

            double y = top + kPanel + 32;
            svg.text(left, y,
                     search.status + ": " + std::to_string(search.firstSolutionExpansions) +
                         " expansions to the first solution, " + std::to_string(search.totalExpansions) +
                         " in all, final epsilon " + number(search.finalEpsilon),
                     small);
            svg.text(left, y += 14,
                     "dark: states expanded before the first solution, light: later; orange: final path", small);
        }
    }  // namespace

    std::string escapeXml(const std::string &text)
    {
        std::string out;
        for (const char c : text)
        {
            switch (c)
            {
                case '&':
                    out += "&amp;";
                    break;
                case '<':
                    out += "&lt;";
                    break;
                case '>':
                    out += "&gt;";
                    break;
                case '"':
                    out += "&quot;";
                    break;
                default:
                    out += c;
            }
        }
        return out;
    }

    bool isPlanarArm(const RobotModel &robot, const std::vector<double> &q)
    {
        const std::vector<Eigen::Isometry3d> poses = robot.forwardKinematics(q);
        for (const Joint &joint : robot.joints())
        {
            const double z = std::abs((poses[joint.link].linear() * joint.axis).normalized().z());
            const bool inPlane = joint.type == JointType::Prismatic ? z < 1e-9 : z > 1.0 - 1e-9;
            if (!inPlane)
                return false;
        }
        return true;
    }

    std::string renderPlanSvg(const PlanPicture &picture)
    {
        const PlanningProblem &problem = *picture.problem;
        const bool planar = isPlanarArm(*problem.robot, problem.start);
        const bool cspace = problem.robot->dof() == 2 && !picture.searches.empty();

        std::vector<std::string> header = picture.header;
        if (!planar)
            header.push_back("Not a planar arm (some joint axis is not parallel to z): the left panel is the x-y "
                             "projection of the 3-D geometry, seen from above.");
        if (cspace)
            header.push_back("C-space panels: pink = C-obstacles (" + std::to_string(picture.cspaceCells) + " x " +
                             std::to_string(picture.cspaceCells) + " joint values checked with the validity "
                             "checker); dots = states each planner expanded on this problem.");

        const std::size_t panels = 1 + (cspace ? picture.searches.size() : 0);
        // Wide enough for the header too: about 7.6 px per character at 13 px DejaVu Sans.
        std::size_t longest = 0;
        for (const std::string &line : header)
            longest = std::max(longest, line.size());
        const double width = std::max(2 * kMargin + panels * kPanel + (panels - 1) * kGap, 2 * kMargin + 7.6 * longest);
        const double panelTop = kMargin + header.size() * kLine + 30;
        const double height = panelTop + kPanel + 80;

        Svg svg;
        svg.raw("<?xml version=\"1.0\" encoding=\"UTF-8\"?>\n");
        svg.raw("<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" + number(width, 6) + "\" height=\"" +
                number(height, 6) + "\" viewBox=\"0 0 " + number(width, 6) + " " + number(height, 6) +
                "\" font-family=\"DejaVu Sans, Helvetica, Arial, sans-serif\" font-size=\"13\">\n");
        svg.rect(0, 0, width, height, "fill=\"white\"");
        double y = kMargin;
        for (const std::string &line : header)
        {
            svg.text(kMargin, y, line);
            y += kLine;
        }

        drawWorkspace(svg, picture, kMargin, panelTop, planar);
        if (cspace)
        {
            // One grid of C-obstacles, shared by the panels: the checker is the same for both planners.
            const JointVectorMap &map = problem.checker->jointMap();
            const std::size_t cells = picture.cspaceCells;
            std::vector<std::pair<std::size_t, std::size_t>> blocked;
            std::vector<double> q(2);
            for (std::size_t row = 0; row < cells; ++row)
                for (std::size_t column = 0; column < cells; ++column)
                {
                    q[0] = map.lower()[0] + (column + 0.5) / cells * (map.upper()[0] - map.lower()[0]);
                    q[1] = map.lower()[1] + (row + 0.5) / cells * (map.upper()[1] - map.lower()[1]);
                    if (!problem.checker->isCollisionFree(q.data()))
                        blocked.emplace_back(row, column);
                }
            for (std::size_t p = 0; p < picture.searches.size(); ++p)
                drawCSpace(svg, picture, picture.searches[p], kMargin + (p + 1) * (kPanel + kGap), panelTop,
                           blocked);
        }
        svg.raw("</svg>\n");
        return svg.str();
    }
}  // namespace burstar::cli
