#include "burstar/robot/mesh.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>
#include <stdexcept>
#include <string>

#include "bounding_sphere.h"
#include "mesh_repair.h"

namespace burstar
{
    namespace
    {
        constexpr std::size_t kLeafTriangles = 4;
        constexpr int kStackDepth = 64;  // the tree splits at medians, so its depth is about log2(triangles / 4)

        /// Ericson's closest point on triangle abc to p (Real-Time Collision Detection, 5.1.5).
        Eigen::Vector3d closestOnTriangle(const Eigen::Vector3d &p, const Eigen::Vector3d &a, const Eigen::Vector3d &b,
                                          const Eigen::Vector3d &c)
        {
            const Eigen::Vector3d ab = b - a, ac = c - a, ap = p - a;
            const double d1 = ab.dot(ap), d2 = ac.dot(ap);
            if (d1 <= 0.0 && d2 <= 0.0)
                return a;
            const Eigen::Vector3d bp = p - b;
            const double d3 = ab.dot(bp), d4 = ac.dot(bp);
            if (d3 >= 0.0 && d4 <= d3)
                return b;
            const double vc = d1 * d4 - d3 * d2;
            if (vc <= 0.0 && d1 >= 0.0 && d3 <= 0.0)
                return a + (d1 / (d1 - d3)) * ab;
            const Eigen::Vector3d cp = p - c;
            const double d5 = ab.dot(cp), d6 = ac.dot(cp);
            if (d6 >= 0.0 && d5 <= d6)
                return c;
            const double vb = d5 * d2 - d1 * d6;
            if (vb <= 0.0 && d2 >= 0.0 && d6 <= 0.0)
                return a + (d2 / (d2 - d6)) * ac;
            const double va = d3 * d6 - d5 * d4;
            if (va <= 0.0 && (d4 - d3) >= 0.0 && (d5 - d6) >= 0.0)
                return b + ((d4 - d3) / ((d4 - d3) + (d5 - d6))) * (c - b);
            const double denominator = 1.0 / (va + vb + vc);
            return a + ab * (vb * denominator) + ac * (vc * denominator);
        }

        double squaredDistanceToBox(const Eigen::Vector3d &p, const Eigen::AlignedBox3d &box)
        {
            return (p - p.cwiseMax(box.min()).cwiseMin(box.max())).squaredNorm();
        }

        /// Slab test: does the ray origin + t * direction, t >= 0, meet the box?
        bool rayMeetsBox(const Eigen::Vector3d &origin, const Eigen::Vector3d &inverse, const Eigen::AlignedBox3d &box)
        {
            double near = 0.0, far = std::numeric_limits<double>::infinity();
            for (int axis = 0; axis < 3; ++axis)
            {
                double t0 = (box.min()[axis] - origin[axis]) * inverse[axis];
                double t1 = (box.max()[axis] - origin[axis]) * inverse[axis];
                if (t0 > t1)
                    std::swap(t0, t1);
                near = std::max(near, t0);
                far = std::min(far, t1);
                if (near > far * (1.0 + 1e-12))
                    return false;
            }
            return true;
        }

        /// The solid angle of triangle abc seen from p, signed by orientation (Van Oosterom and Strackee).
        double solidAngle(const Eigen::Vector3d &p, const Eigen::Vector3d &a, const Eigen::Vector3d &b,
                          const Eigen::Vector3d &c)
        {
            const Eigen::Vector3d x = a - p, y = b - p, z = c - p;
            const double lx = x.norm(), ly = y.norm(), lz = z.norm();
            const double numerator = x.dot(y.cross(z));
            const double denominator = lx * ly * lz + x.dot(y) * lz + y.dot(z) * lx + z.dot(x) * ly;
            return 2.0 * std::atan2(numerator, denominator);
        }
    }  // namespace

    Mesh::Mesh(std::vector<Eigen::Vector3d> vertices, std::vector<Triangle> triangles)
    {
        for (std::size_t i = 0; i < vertices.size(); ++i)
            if (!vertices[i].allFinite())
                throw std::invalid_argument("burstar::Mesh: vertex " + std::to_string(i) + " is not finite");
        for (std::size_t t = 0; t < triangles.size(); ++t)
            for (const std::uint32_t index : triangles[t])
                if (index >= vertices.size())
                    throw std::invalid_argument("burstar::Mesh: triangle " + std::to_string(t) + " names vertex " +
                                                std::to_string(index) + " of " + std::to_string(vertices.size()));

        // Merge equal coordinates (-0 equals +0 here), then keep the vertices that triangles with area can use.
        std::vector<std::uint32_t> byPosition(vertices.size());
        std::iota(byPosition.begin(), byPosition.end(), 0u);
        const auto lexicographic = [&vertices](std::uint32_t i, std::uint32_t j)
        {
            const Eigen::Vector3d &a = vertices[i], &b = vertices[j];
            return a.x() != b.x() ? a.x() < b.x() : a.y() != b.y() ? a.y() < b.y() : a.z() < b.z();
        };
        std::sort(byPosition.begin(), byPosition.end(), lexicographic);
        std::vector<std::uint32_t> merged(vertices.size());
        for (std::size_t i = 0, first = 0; i < byPosition.size(); ++i)
        {
            if (i > 0 && vertices[byPosition[i]] != vertices[byPosition[first]])
                first = i;
            merged[byPosition[i]] = byPosition[first];
        }
        constexpr std::uint32_t kUnused = std::numeric_limits<std::uint32_t>::max();
        std::vector<std::uint32_t> renumbered(vertices.size(), kUnused);
        for (Triangle triangle : triangles)
        {
            for (std::uint32_t &index : triangle)
                index = merged[index];
            if (triangle[0] == triangle[1] || triangle[1] == triangle[2] || triangle[0] == triangle[2])
                continue;
            for (std::uint32_t &index : triangle)
            {
                if (renumbered[index] == kUnused)
                {
                    renumbered[index] = static_cast<std::uint32_t>(vertices_.size());
                    vertices_.push_back(vertices[index]);
                }
                index = renumbered[index];
            }
            triangles_.push_back(triangle);
        }
        if (triangles_.empty())
            throw std::invalid_argument("burstar::Mesh: no triangle with three distinct vertices");

        detail::removeDuplicateTriangles(triangles_);
        detail::orientConsistently(vertices_, triangles_);

        // Closed: each directed edge occurs once and its reverse occurs once.
        std::vector<std::uint64_t> edges;
        edges.reserve(3 * triangles_.size());
        for (const Triangle &triangle : triangles_)
            for (int e = 0; e < 3; ++e)
                edges.push_back(std::uint64_t(triangle[e]) << 32 | triangle[(e + 1) % 3]);
        std::sort(edges.begin(), edges.end());
        closed_ = std::adjacent_find(edges.begin(), edges.end()) == edges.end();
        for (std::size_t e = 0; e < edges.size() && closed_; ++e)
        {
            const std::uint64_t reverse = (edges[e] << 32) | (edges[e] >> 32);
            closed_ = std::binary_search(edges.begin(), edges.end(), reverse);
        }

        // Connected parts: union-find over the triangles' vertices.
        std::vector<std::uint32_t> root(vertices_.size());
        std::iota(root.begin(), root.end(), 0u);
        const auto find = [&root](std::uint32_t v)
        {
            while (root[v] != v)
                v = root[v] = root[root[v]];
            return v;
        };
        for (const Triangle &triangle : triangles_)
            for (int e = 1; e < 3; ++e)
                root[find(triangle[e])] = find(triangle[0]);
        for (std::uint32_t v = 0; v < vertices_.size(); ++v)
            if (find(v) == v)
                partVertices_.push_back(v);

        bounds_.setEmpty();
        for (const Eigen::Vector3d &vertex : vertices_)
        {
            bounds_.extend(vertex);
            originRadius_ = std::max(originRadius_, vertex.norm());
        }
        boundingSphere_ = detail::smallestEnclosingBall(vertices_);

        std::vector<Eigen::Vector3d> centroids(triangles_.size());
        for (std::size_t t = 0; t < triangles_.size(); ++t)
        {
            const Triangle &triangle = triangles_[t];
            centroids[t] = (vertices_[triangle[0]] + vertices_[triangle[1]] + vertices_[triangle[2]]) / 3.0;
        }
        order_.resize(triangles_.size());
        std::iota(order_.begin(), order_.end(), 0u);
        nodes_.reserve(2 * triangles_.size() / kLeafTriangles + 1);
        buildTree(0, static_cast<std::uint32_t>(order_.size()), centroids);
    }

    std::uint32_t Mesh::buildTree(std::uint32_t begin, std::uint32_t end, const std::vector<Eigen::Vector3d> &centroids)
    {
        const auto index = static_cast<std::uint32_t>(nodes_.size());
        nodes_.emplace_back();
        Eigen::AlignedBox3d box, centroidBox;
        box.setEmpty();
        centroidBox.setEmpty();
        for (std::uint32_t i = begin; i < end; ++i)
        {
            for (const std::uint32_t v : triangles_[order_[i]])
                box.extend(vertices_[v]);
            centroidBox.extend(centroids[order_[i]]);
        }
        const Eigen::Vector3d centre = box.center();
        double squared = 0.0;
        for (std::uint32_t i = begin; i < end; ++i)
            for (const std::uint32_t v : triangles_[order_[i]])
                squared = std::max(squared, (vertices_[v] - centre).squaredNorm());
        const double radius = std::sqrt(squared);
        if (end - begin <= kLeafTriangles)
        {
            nodes_[index] = {box, centre, radius, begin, end - begin};
            return index;
        }
        Eigen::Index axis = 0;
        centroidBox.sizes().maxCoeff(&axis);
        const std::uint32_t middle = begin + (end - begin) / 2;
        std::nth_element(order_.begin() + begin, order_.begin() + middle, order_.begin() + end,
                         [&](std::uint32_t a, std::uint32_t b) { return centroids[a][axis] < centroids[b][axis]; });
        buildTree(begin, middle, centroids);
        const std::uint32_t right = buildTree(middle, end, centroids);
        nodes_[index] = {box, centre, radius, right, 0};
        return index;
    }

    double Mesh::farthestFromLine(const Eigen::Isometry3d &pose, const Eigen::Vector3d &a,
                                  const Eigen::Vector3d &u) const
    {
        // In the mesh frame the line is (a', u'); a rigid pose keeps distances.
        const Eigen::Matrix3d toMesh = pose.linear().transpose();
        const Eigen::Vector3d point = toMesh * (a - pose.translation());
        const Eigen::Vector3d direction = toMesh * u;
        const auto squaredDistance = [&](const Eigen::Vector3d &p)
        { return (p - point).cross(direction).squaredNorm(); };

        double best = 0.0;  // squared
        std::uint32_t stack[kStackDepth];
        int top = 0;
        stack[top++] = 0;
        while (top > 0)
        {
            const Node &node = nodes_[stack[--top]];
            const double reach = std::sqrt(squaredDistance(node.centre)) + node.radius;
            if (reach * reach <= best)
                continue;
            if (node.count > 0)
            {
                for (std::uint32_t i = node.first; i < node.first + node.count; ++i)
                    for (const std::uint32_t v : triangles_[order_[i]])
                        best = std::max(best, squaredDistance(vertices_[v]));
                continue;
            }
            const std::uint32_t left = static_cast<std::uint32_t>(&node - nodes_.data()) + 1;
            const std::uint32_t right = node.first;
            // The child that may reach farther goes on top, to raise the bound sooner.
            const bool leftFirst = squaredDistance(nodes_[left].centre) >= squaredDistance(nodes_[right].centre);
            stack[top++] = leftFirst ? right : left;
            stack[top++] = leftFirst ? left : right;
        }
        return std::sqrt(best);
    }

    double Mesh::surfaceDistance(const Eigen::Vector3d &point) const
    {
        return (closestSurfacePoint(point) - point).norm();
    }

    Eigen::Vector3d Mesh::closestSurfacePoint(const Eigen::Vector3d &point) const
    {
        double best = std::numeric_limits<double>::infinity();  // squared
        Eigen::Vector3d closest = point;
        std::uint32_t stack[kStackDepth];
        int top = 0;
        stack[top++] = 0;
        while (top > 0)
        {
            const Node &node = nodes_[stack[--top]];
            if (squaredDistanceToBox(point, node.box) >= best)
                continue;
            if (node.count > 0)
            {
                for (std::uint32_t i = node.first; i < node.first + node.count; ++i)
                {
                    const Triangle &t = triangles_[order_[i]];
                    const Eigen::Vector3d nearest =
                        closestOnTriangle(point, vertices_[t[0]], vertices_[t[1]], vertices_[t[2]]);
                    const double squared = (nearest - point).squaredNorm();
                    if (squared < best)
                    {
                        best = squared;
                        closest = nearest;
                    }
                }
                continue;
            }
            const std::uint32_t left = static_cast<std::uint32_t>(&node - nodes_.data()) + 1;
            const std::uint32_t right = node.first;
            const bool leftFirst = squaredDistanceToBox(point, nodes_[left].box) <=
                                   squaredDistanceToBox(point, nodes_[right].box);
            stack[top++] = leftFirst ? right : left;
            stack[top++] = leftFirst ? left : right;
        }
        return closest;
    }

    int Mesh::crossings(const Eigen::Vector3d &point, const Eigen::Vector3d &direction) const
    {
        const Eigen::Vector3d inverse = direction.cwiseInverse();
        // Barycentric coordinates this close to an edge, or a plane this close to the ray's line, make the count
        // depend on rounding: the caller then tries another direction.
        constexpr double kEdgeMargin = 1e-9;
        int count = 0;
        std::uint32_t stack[kStackDepth];
        int top = 0;
        stack[top++] = 0;
        while (top > 0)
        {
            const Node &node = nodes_[stack[--top]];
            if (!rayMeetsBox(point, inverse, node.box))
                continue;
            if (node.count == 0)
            {
                stack[top++] = node.first;
                stack[top++] = static_cast<std::uint32_t>(&node - nodes_.data()) + 1;
                continue;
            }
            for (std::uint32_t i = node.first; i < node.first + node.count; ++i)
            {
                const Triangle &t = triangles_[order_[i]];
                const Eigen::Vector3d &a = vertices_[t[0]];
                const Eigen::Vector3d e1 = vertices_[t[1]] - a, e2 = vertices_[t[2]] - a;
                const Eigen::Vector3d p = direction.cross(e2);
                const double det = e1.dot(p);
                const Eigen::Vector3d s = point - a;
                if (std::abs(det) <= 1e-12 * e1.norm() * e2.norm())
                {
                    // Parallel to the plane: no crossing, unless the ray runs in the plane.
                    const Eigen::Vector3d normal = e1.cross(e2);
                    if (std::abs(s.dot(normal)) <= kEdgeMargin * normal.norm() * (s.norm() + e1.norm()))
                        return -1;
                    continue;
                }
                const double inverseDet = 1.0 / det;
                const double beta = s.dot(p) * inverseDet;
                const Eigen::Vector3d q = s.cross(e1);
                const double gamma = direction.dot(q) * inverseDet;
                const double along = e2.dot(q) * inverseDet;
                const double alpha = 1.0 - beta - gamma;
                if (along <= 0.0 || alpha < -kEdgeMargin || beta < -kEdgeMargin || gamma < -kEdgeMargin)
                    continue;
                if (alpha <= kEdgeMargin || beta <= kEdgeMargin || gamma <= kEdgeMargin)
                    return -1;
                ++count;
            }
        }
        return count;
    }

    bool Mesh::contains(const Eigen::Vector3d &point) const
    {
        if (!closed_ || !bounds_.contains(point))
            return false;
        // Directions with no special relation to axis-aligned or symmetric meshes.
        static const Eigen::Vector3d directions[] = {
            Eigen::Vector3d(0.5773, 0.6289, 0.5207).normalized(),
            Eigen::Vector3d(-0.3127, 0.8117, -0.4932).normalized(),
            Eigen::Vector3d(0.7071, -0.2588, -0.6581).normalized(),
            Eigen::Vector3d(-0.6124, -0.5477, 0.5701).normalized(),
            Eigen::Vector3d(0.1411, -0.9037, 0.4042).normalized()};
        for (const Eigen::Vector3d &direction : directions)
        {
            const int count = crossings(point, direction);
            if (count >= 0)
                return count % 2 == 1;
        }
        // Every ray grazed an edge: the winding number decides, at the cost of visiting every triangle.
        double total = 0.0;
        for (const Triangle &t : triangles_)
            total += solidAngle(point, vertices_[t[0]], vertices_[t[1]], vertices_[t[2]]);
        return std::abs(total) > 2.0 * M_PI;
    }

    double Mesh::distanceToSolid(const Eigen::Vector3d &point) const
    {
        return contains(point) ? 0.0 : surfaceDistance(point);
    }
}  // namespace burstar
