#include "mesh_repair.h"

#include <algorithm>
#include <cstdint>
#include <deque>
#include <tuple>

namespace burstar::detail
{
    void removeDuplicateTriangles(std::vector<Mesh::Triangle> &triangles)
    {
        std::vector<std::pair<Mesh::Triangle, std::size_t>> keyed;
        keyed.reserve(triangles.size());
        for (std::size_t t = 0; t < triangles.size(); ++t)
        {
            Mesh::Triangle key = triangles[t];
            std::sort(key.begin(), key.end());
            keyed.emplace_back(key, t);
        }
        std::sort(keyed.begin(), keyed.end());
        std::vector<char> keep(triangles.size(), 0);
        for (std::size_t i = 0; i < keyed.size(); ++i)
            if (i == 0 || keyed[i].first != keyed[i - 1].first)
                keep[keyed[i].second] = 1;  // the first in file order of each set
        std::size_t out = 0;
        for (std::size_t t = 0; t < triangles.size(); ++t)
            if (keep[t])
                triangles[out++] = triangles[t];
        triangles.resize(out);
    }

    void orientConsistently(const std::vector<Eigen::Vector3d> &vertices, std::vector<Mesh::Triangle> &triangles)
    {
        // Undirected edges with their triangles; an edge of exactly two triangles links them.
        std::vector<std::tuple<std::uint32_t, std::uint32_t, std::uint32_t>> edges;  // (low, high, triangle)
        edges.reserve(3 * triangles.size());
        for (std::size_t t = 0; t < triangles.size(); ++t)
            for (int e = 0; e < 3; ++e)
            {
                const std::uint32_t a = triangles[t][e], b = triangles[t][(e + 1) % 3];
                edges.emplace_back(std::min(a, b), std::max(a, b), static_cast<std::uint32_t>(t));
            }
        std::sort(edges.begin(), edges.end());
        std::vector<std::vector<std::uint32_t>> neighbours(triangles.size());
        for (std::size_t i = 0; i < edges.size();)
        {
            std::size_t j = i;
            while (j < edges.size() && std::get<0>(edges[j]) == std::get<0>(edges[i]) &&
                   std::get<1>(edges[j]) == std::get<1>(edges[i]))
                ++j;
            if (j - i == 2)
            {
                neighbours[std::get<2>(edges[i])].push_back(std::get<2>(edges[i + 1]));
                neighbours[std::get<2>(edges[i + 1])].push_back(std::get<2>(edges[i]));
            }
            i = j;
        }
        // Whether triangle t runs from a to b along one of its edges.
        const auto runs = [&](std::size_t t, std::uint32_t a, std::uint32_t b)
        {
            const Mesh::Triangle &v = triangles[t];
            return (v[0] == a && v[1] == b) || (v[1] == a && v[2] == b) || (v[2] == a && v[0] == b);
        };
        const auto flip = [&](std::size_t t) { std::swap(triangles[t][1], triangles[t][2]); };

        std::vector<char> visited(triangles.size(), 0);
        for (std::size_t seed = 0; seed < triangles.size(); ++seed)
        {
            if (visited[seed])
                continue;
            std::vector<std::size_t> part{seed};
            std::deque<std::size_t> queue{seed};
            visited[seed] = 1;
            bool orientable = true;
            while (!queue.empty())
            {
                const std::size_t t = queue.front();
                queue.pop_front();
                for (const std::uint32_t n : neighbours[t])
                {
                    // The shared edge, as t runs along it.
                    std::uint32_t a = 0, b = 0;
                    for (int e = 0; e < 3; ++e)
                        if (runs(n, triangles[t][e], triangles[t][(e + 1) % 3]) ||
                            runs(n, triangles[t][(e + 1) % 3], triangles[t][e]))
                        {
                            a = triangles[t][e];
                            b = triangles[t][(e + 1) % 3];
                        }
                    const bool agrees = runs(n, b, a);
                    if (!visited[n])
                    {
                        if (!agrees)
                            flip(n);
                        visited[n] = 1;
                        part.push_back(n);
                        queue.push_back(n);
                    }
                    else if (!agrees)
                        orientable = false;
                }
            }
            if (!orientable)
                continue;  // no consistent orientation exists; what was given stays as it came (minus the flips)
            double volume = 0.0;
            for (const std::size_t t : part)
                volume += vertices[triangles[t][0]].dot(vertices[triangles[t][1]].cross(vertices[triangles[t][2]]));
            if (volume < 0.0)
                for (const std::size_t t : part)
                    flip(t);
        }
    }
}  // namespace burstar::detail
