#include "burstar/robot/sphere_cover.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <memory>
#include <queue>
#include <unordered_map>
#include <sstream>
#include <stdexcept>
#include <utility>

#include "bounding_sphere.h"
#include "mesh_cells.h"

namespace burstar
{
    namespace
    {
        constexpr double kInfinity = std::numeric_limits<double>::infinity();
        constexpr int kBisectionSteps = 5;

        /// How deep a point lies inside a closed mesh's solid, negative outside; for an open mesh, which bounds
        /// nothing, minus its distance to the surface. The ball of radius depth(c) about c lies in the solid, so
        /// a ball of radius r about c reaches at most r - depth(c) beyond the mesh.
        double depth(const Mesh &mesh, const Eigen::Vector3d &c)
        {
            const double d = mesh.surfaceDistance(c);
            return mesh.closed() && mesh.contains(c) ? d : -d;
        }

        struct Candidate
        {
            Eigen::Vector3d point;
            double depth;
        };

        struct Chosen
        {
            Candidate centre;
            std::vector<std::size_t> cells;
        };

        /// Greedy set cover: a candidate c covers the cells within depth(c) + epsilon of it; take the candidate
        /// covering the most cells not yet covered until none is left (lazy greedy: a count popped is recounted
        /// and taken only if it is still the largest). A cell no candidate covers gets a sphere of its own. Stops
        /// early, with limit + 1 spheres, once more than limit are needed.
        std::vector<Chosen> greedyCover(const detail::MeshCells &cells, const std::vector<Candidate> &candidates,
                                        double epsilon, std::size_t limit)
        {
            std::vector<char> covered(cells.size(), 0);
            std::vector<std::size_t> uncovered = cells.bucketSizes();  // per bucket
            const auto holds = [&](const Candidate &c, std::size_t cell)
            {
                const double reach = c.depth + epsilon;
                const double toCentroid = (cells.centroid(cell) - c.point).norm();
                if (toCentroid - cells.radius(cell) > reach)
                    return false;
                return toCentroid + cells.radius(cell) <= reach || cells.reach(cell, c.point) <= reach;
            };
            const auto uncoveredWithin = [&](const Candidate &c, std::vector<std::size_t> *take)
            {
                std::size_t count = 0;
                if (c.depth + epsilon <= 0.0)
                    return count;
                cells.near(
                    c.point, c.depth + epsilon,
                    [&](std::size_t cell)
                    {
                        if (!covered[cell] && holds(c, cell))
                        {
                            ++count;
                            if (take)
                                take->push_back(cell);
                        }
                    },
                    &uncovered);
                return count;
            };

            // Lazy greedy from upper bounds: the cells in the buckets near a candidate. A popped candidate is
            // recounted and taken when its count is still at least every other bound.
            std::priority_queue<std::pair<std::size_t, std::size_t>> queue;  // (count bound, candidate)
            for (std::size_t i = 0; i < candidates.size(); ++i)
                if (candidates[i].depth + epsilon > 0.0)
                    if (const std::size_t bound = cells.countNear(candidates[i].point, candidates[i].depth + epsilon,
                                                                  uncovered))
                        queue.emplace(bound, i);
            std::vector<Chosen> chosen;
            std::size_t left = cells.size();
            while (left > 0 && !queue.empty())
            {
                const std::size_t index = queue.top().second;
                queue.pop();
                const std::size_t now = uncoveredWithin(candidates[index], nullptr);
                if (now == 0)
                    continue;
                if (!queue.empty() && queue.top().first > now)
                {
                    queue.emplace(now, index);
                    continue;
                }
                Chosen sphere{candidates[index], {}};
                uncoveredWithin(candidates[index], &sphere.cells);
                for (const std::size_t cell : sphere.cells)
                {
                    covered[cell] = 1;
                    --uncovered[cells.bucket(cell)];
                }
                left -= sphere.cells.size();
                chosen.push_back(std::move(sphere));
                if (chosen.size() > limit)
                    return chosen;
            }
            for (std::size_t cell = 0; cell < cells.size() && chosen.size() <= limit; ++cell)
                if (!covered[cell])
                    chosen.push_back({{cells.centroid(cell), -kInfinity}, {cell}});
            return chosen;
        }

        /// Points on the unit sphere, spread evenly (a Fibonacci spiral).
        const std::vector<Eigen::Vector3d> &unitSpherePoints()
        {
            static const std::vector<Eigen::Vector3d> points = []
            {
                constexpr int count = 128;
                const double golden = M_PI * (3.0 - std::sqrt(5.0));
                std::vector<Eigen::Vector3d> result;
                for (int i = 0; i < count; ++i)
                {
                    const double z = 1.0 - (2.0 * i + 1.0) / count;
                    const double r = std::sqrt(1.0 - z * z);
                    result.emplace_back(r * std::cos(golden * i), r * std::sin(golden * i), z);
                }
                return result;
            }();
            return points;
        }

        /// Each sphere shrunk to the farthest point of its cells; the slack bounded by r - depth per sphere and
        /// reached at sample points of the spheres' surfaces.
        SphereCover assemble(const Mesh &mesh, const detail::MeshCells &cells, std::vector<Chosen> chosen)
        {
            SphereCover cover;
            cover.solid = mesh.closed();
            cover.cellSize = cells.fineEdge();
            for (Chosen &sphere : chosen)
            {
                double radius = 0.0;
                for (const std::size_t cell : sphere.cells)
                    radius = std::max(radius, cells.reach(cell, sphere.centre.point));
                if (sphere.centre.depth == -kInfinity)  // a cell alone: its own smallest ball
                {
                    std::vector<Eigen::Vector3d> points(cells.begin(sphere.cells[0]), cells.end(sphere.cells[0]));
                    const BoundingSphere ball = detail::smallestEnclosingBall(std::move(points));
                    sphere.centre = {ball.centre, depth(mesh, ball.centre)};
                    radius = ball.radius;
                }
                cover.spheres.push_back({sphere.centre.point, radius});
                cover.slackAtMost = std::max(cover.slackAtMost, radius - sphere.centre.depth);
                for (const Eigen::Vector3d &u : unitSpherePoints())
                {
                    const Eigen::Vector3d x = sphere.centre.point + radius * u;
                    const double beyond = mesh.closed() ? mesh.distanceToSolid(x) : mesh.surfaceDistance(x);
                    cover.slackAtLeast = std::max(cover.slackAtLeast, beyond);
                }
            }
            cover.slackAtLeast = std::min(cover.slackAtLeast, cover.slackAtMost);
            return cover;
        }

        /// Covers with slack epsilon on cells a fraction of it (within a range of sizes relative to the mesh),
        /// keeping the cells of each size for the next call.
        class Coverer
        {
        public:
            explicit Coverer(const Mesh &mesh) : mesh_(mesh) {}

            /// The cover for epsilon, or one with limit + 1 spheres (not placed) when it would take more than limit.
            SphereCover cover(double epsilon, std::size_t limit)
            {
                // A crossed cube's cell reaches about 2.2 edges from its centroid: cells of epsilon / 2.5 can
                // each be covered by a sphere about their own centroid.
                // At most about a million fine cubes.
                const double longest = mesh_.bounds().sizes().maxCoeff();
                const Eigen::Vector3d sizes = mesh_.bounds().sizes().cwiseMax(longest / 192.0);
                const double finest = std::max(longest / 192.0, std::cbrt(sizes.prod() / 1e6));
                const double edge = std::clamp(epsilon / 2.5, finest, std::max(finest, longest / 12.0));
                auto &entry = cache_[edge];
                if (!entry.first)
                {
                    entry.first = std::make_unique<detail::MeshCells>(mesh_, edge);
                    // Candidates: per cube of twice the cells' edge, the deepest cell centroid in it.
                    std::unordered_map<std::uint64_t, std::size_t> deepest;
                    const Eigen::Vector3d origin = mesh_.bounds().min();
                    for (std::size_t cell = 0; cell < entry.first->size(); ++cell)
                    {
                        const Eigen::Vector3d &point = entry.first->centroid(cell);
                        const Eigen::Array3i key = ((point - origin).array() / (2.0 * edge)).floor().cast<int>() + 1;
                        const std::uint64_t hash = (std::uint64_t(key.z()) << 42) | (std::uint64_t(key.y()) << 21) |
                                                   std::uint64_t(key.x());
                        const Candidate candidate{point, depth(mesh_, point)};
                        const auto [slot, fresh] = deepest.emplace(hash, entry.second.size());
                        if (fresh)
                            entry.second.push_back(candidate);
                        else if (candidate.depth > entry.second[slot->second].depth)
                            entry.second[slot->second] = candidate;
                    }
                    const Eigen::Vector3d centre = mesh_.boundingSphere().centre;
                    entry.second.push_back({centre, depth(mesh_, centre)});
                }
                std::vector<Chosen> chosen = greedyCover(*entry.first, entry.second, epsilon, limit);
                if (chosen.size() > limit)
                {
                    SphereCover tooMany;
                    tooMany.spheres.resize(chosen.size());
                    tooMany.cellSize = edge;
                    tooMany.slackAtMost = kInfinity;
                    return tooMany;
                }
                return assemble(mesh_, *entry.first, std::move(chosen));
            }

        private:
            const Mesh &mesh_;
            std::map<double, std::pair<std::unique_ptr<detail::MeshCells>, std::vector<Candidate>>> cache_;
        };
    }  // namespace

    SphereCover coverMesh(const Mesh &mesh, const SphereCoverOptions &options)
    {
        if (options.maxSpheres == 0)
            throw std::invalid_argument("burstar::coverMesh: maxSpheres must be at least 1");
        if (!std::isfinite(options.tolerance) || options.tolerance < 0.0)
            throw std::invalid_argument("burstar::coverMesh: the tolerance must be a finite length >= 0");
        Coverer coverer(mesh);
        if (options.tolerance > 0.0)
        {
            SphereCover cover = coverer.cover(options.tolerance, options.maxSpheres);
            if (cover.spheres.size() <= options.maxSpheres && cover.slackAtMost <= options.tolerance)
                return cover;
            std::ostringstream message;
            message << "a slack within " << options.tolerance << " m ";
            if (cover.spheres.size() > options.maxSpheres)
                message << "takes more than " << options.maxSpheres << " spheres";
            else
                message << "needs cells finer than the finest grid (" << cover.cellSize << " m; its certified slack is "
                        << cover.slackAtMost << " m)";
            throw std::runtime_error(message.str());
        }

        // The smallest slack whose greedy cover takes at most maxSpheres spheres: down from the bounding sphere
        // (one sphere, slack radius - depth(centre)) in steps of 0.7 while the count fits, then a bisection
        // between the last two. Large slacks come first because they are cheap (coarse cells).
        const BoundingSphere &ball = mesh.boundingSphere();
        double fits = ball.radius - depth(mesh, ball.centre);
        SphereCover best = coverer.cover(fits, options.maxSpheres);
        double tooSmall = 0.0;
        while (tooSmall == 0.0 && best.spheres.size() <= options.maxSpheres && fits > 1e-9 * ball.radius)
        {
            SphereCover cover = coverer.cover(0.7 * fits, options.maxSpheres);
            if (cover.spheres.size() > options.maxSpheres)
                tooSmall = 0.7 * fits;
            else
            {
                best = std::move(cover);
                fits *= 0.7;
            }
        }
        for (int step = 0; step < kBisectionSteps && tooSmall > 0.0; ++step)
        {
            const double middle = std::sqrt(tooSmall * fits);
            SphereCover cover = coverer.cover(middle, options.maxSpheres);
            if (cover.spheres.size() <= options.maxSpheres)
            {
                best = std::move(cover);
                fits = middle;
            }
            else
                tooSmall = middle;
        }
        if (best.spheres.size() > options.maxSpheres)
            throw std::runtime_error("no cover with at most " + std::to_string(options.maxSpheres) + " spheres found");
        return best;
    }
}  // namespace burstar
