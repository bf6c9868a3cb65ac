#include "mesh_cells.h"

#include <algorithm>
#include <cmath>
#include <unordered_map>
#include <utility>

namespace burstar::detail
{
    namespace
    {
        constexpr int kCoarse = 8;  // fine cubes along a coarse cube's edge

        /// Sutherland-Hodgman: keeps the part of polygon with sign * (p[axis] - bound) <= 0.
        void clip(std::vector<Eigen::Vector3d> &polygon, int axis, double bound, double sign,
                  std::vector<Eigen::Vector3d> &scratch)
        {
            scratch.clear();
            for (std::size_t i = 0; i < polygon.size(); ++i)
            {
                const Eigen::Vector3d &a = polygon[i];
                const Eigen::Vector3d &b = polygon[(i + 1) % polygon.size()];
                const double da = sign * (a[axis] - bound), db = sign * (b[axis] - bound);
                if (da <= 0.0)
                    scratch.push_back(a);
                if ((da < 0.0 && db > 0.0) || (da > 0.0 && db < 0.0))
                {
                    Eigen::Vector3d crossing = a + (da / (da - db)) * (b - a);
                    crossing[axis] = bound;  // exactly on the face, so that both neighbouring cubes share it
                    scratch.push_back(crossing);
                }
            }
            polygon.swap(scratch);
        }
    }  // namespace

    MeshCells::MeshCells(const Mesh &mesh, double fineEdge)
      : fineEdge_(fineEdge), coarseEdge_(kCoarse * fineEdge), origin_(mesh.bounds().min())
    {
        const Eigen::Vector3d sizes = mesh.bounds().sizes();
        for (int axis = 0; axis < 3; ++axis)
        {
            const int fine = std::max(1, static_cast<int>(std::ceil(sizes[axis] / fineEdge - 1e-9)));
            coarseCount_[axis] = (fine + kCoarse - 1) / kCoarse;
        }
        const Eigen::Array3i fineCount = coarseCount_ * kCoarse;
        const auto fineKey = [&](int i, int j, int k)
        { return (static_cast<std::uint64_t>(k) * fineCount.y() + j) * fineCount.x() + i; };
        const auto fineCell = [&](double value, int axis)
        {
            const int index = static_cast<int>(std::floor((value - origin_[axis]) / fineEdge));
            return std::clamp(index, 0, fineCount[axis] - 1);
        };
        const auto corner = [&](int i, int j, int k) -> Eigen::Vector3d
        { return origin_ + fineEdge * Eigen::Vector3d(i, j, k); };

        std::vector<std::pair<std::uint64_t, Eigen::Vector3d>> pieces;
        std::vector<Eigen::Vector3d> polygon, scratch;
        for (const Mesh::Triangle &t : mesh.triangles())
        {
            const auto &vertices = mesh.vertices();
            const Eigen::Vector3d &a = vertices[t[0]], &b = vertices[t[1]], &c = vertices[t[2]];
            const Eigen::Vector3d low = a.cwiseMin(b).cwiseMin(c), high = a.cwiseMax(b).cwiseMax(c);
            for (int k = fineCell(low.z(), 2); k <= fineCell(high.z(), 2); ++k)
                for (int j = fineCell(low.y(), 1); j <= fineCell(high.y(), 1); ++j)
                    for (int i = fineCell(low.x(), 0); i <= fineCell(high.x(), 0); ++i)
                    {
                        polygon = {a, b, c};
                        const Eigen::Vector3d from = corner(i, j, k), to = corner(i + 1, j + 1, k + 1);
                        for (int axis = 0; axis < 3 && !polygon.empty(); ++axis)
                        {
                            clip(polygon, axis, from[axis], -1.0, scratch);
                            if (!polygon.empty())
                                clip(polygon, axis, to[axis], 1.0, scratch);
                        }
                        for (const Eigen::Vector3d &p : polygon)
                            pieces.emplace_back(fineKey(i, j, k), p);
                    }
        }
        std::stable_sort(pieces.begin(), pieces.end(), [](const auto &x, const auto &y) { return x.first < y.first; });

        const std::size_t coarseTotal = static_cast<std::size_t>(coarseCount_.prod());
        std::vector<char> crossed(coarseTotal, 0);
        const auto coarseOf = [&](int i, int j, int k)
        {
            return (static_cast<std::size_t>(k / kCoarse) * coarseCount_.y() + j / kCoarse) * coarseCount_.x() +
                   i / kCoarse;
        };
        for (const auto &piece : pieces)
        {
            const std::uint64_t key = piece.first;
            const int i = static_cast<int>(key % fineCount.x());
            const int j = static_cast<int>((key / fineCount.x()) % fineCount.y());
            const int k = static_cast<int>(key / (static_cast<std::uint64_t>(fineCount.x()) * fineCount.y()));
            crossed[coarseOf(i, j, k)] = 1;
        }

        // Inside tests of fine-grid corners, each done once.
        std::unordered_map<std::uint64_t, bool> cornerInside;
        const auto inside = [&](int i, int j, int k)
        {
            const std::uint64_t key =
                (static_cast<std::uint64_t>(k) * (fineCount.y() + 1) + j) * (fineCount.x() + 1) + i;
            const auto known = cornerInside.find(key);
            if (known != cornerInside.end())
                return known->second;
            const bool result = mesh.contains(corner(i, j, k));
            cornerInside.emplace(key, result);
            return result;
        };

        for (int K = 0; K < coarseCount_.z(); ++K)
            for (int J = 0; J < coarseCount_.y(); ++J)
                for (int I = 0; I < coarseCount_.x(); ++I)
                {
                    const std::size_t coarse =
                        (static_cast<std::size_t>(K) * coarseCount_.y() + J) * coarseCount_.x() + I;
                    bucketFirst_.push_back(size());
                    if (!crossed[coarse])
                    {
                        // The surface misses the whole coarse cube: inside or outside, as its centre is.
                        const Eigen::Vector3d low = corner(kCoarse * I, kCoarse * J, kCoarse * K);
                        if (!mesh.closed() || !mesh.contains(low + Eigen::Vector3d::Constant(0.5 * coarseEdge_)))
                            continue;
                        for (int c = 0; c < 8; ++c)
                            points_.push_back(low + coarseEdge_ * Eigen::Vector3d(c & 1, (c >> 1) & 1, c >> 2));
                        close();
                        continue;
                    }
                    for (int k = kCoarse * K; k < kCoarse * (K + 1); ++k)
                        for (int j = kCoarse * J; j < kCoarse * (J + 1); ++j)
                            for (int i = kCoarse * I; i < kCoarse * (I + 1); ++i)
                            {
                                const std::uint64_t key = fineKey(i, j, k);
                                auto piece = std::lower_bound(pieces.begin(), pieces.end(), key,
                                                              [](const auto &p, std::uint64_t value)
                                                              { return p.first < value; });
                                const bool cut = piece != pieces.end() && piece->first == key;
                                for (; piece != pieces.end() && piece->first == key; ++piece)
                                    points_.push_back(piece->second);
                                if (mesh.closed())
                                {
                                    const bool whole = !cut && mesh.contains(corner(i, j, k) +
                                                                             Eigen::Vector3d::Constant(0.5 * fineEdge));
                                    for (int c = 0; c < 8; ++c)
                                    {
                                        const int ci = i + (c & 1), cj = j + ((c >> 1) & 1), ck = k + (c >> 2);
                                        if (whole || (cut && inside(ci, cj, ck)))
                                            points_.push_back(corner(ci, cj, ck));
                                    }
                                }
                                if (points_.size() > first_.back())
                                    close();
                            }
                }
        bucketFirst_.push_back(size());
    }

    void MeshCells::close()
    {
        // Neighbouring triangles' pieces share corners: keep each point once.
        const auto from = points_.begin() + static_cast<std::ptrdiff_t>(first_.back());
        std::sort(from, points_.end(), [](const Eigen::Vector3d &a, const Eigen::Vector3d &b)
                  { return std::lexicographical_compare(a.data(), a.data() + 3, b.data(), b.data() + 3); });
        points_.erase(std::unique(from, points_.end()), points_.end());
        Eigen::Vector3d sum = Eigen::Vector3d::Zero();
        for (std::size_t i = first_.back(); i < points_.size(); ++i)
            sum += points_[i];
        const Eigen::Vector3d centroid = sum / static_cast<double>(points_.size() - first_.back());
        double squared = 0.0;
        for (std::size_t i = first_.back(); i < points_.size(); ++i)
            squared = std::max(squared, (points_[i] - centroid).squaredNorm());
        centroids_.push_back(centroid);
        radii_.push_back(std::sqrt(squared));
        bucketOf_.push_back(bucketFirst_.size() - 1);
        first_.push_back(points_.size());
    }

    double MeshCells::reach(std::size_t cell, const Eigen::Vector3d &centre) const
    {
        double squared = 0.0;
        for (const Eigen::Vector3d *p = begin(cell); p != end(cell); ++p)
            squared = std::max(squared, (*p - centre).squaredNorm());
        return std::sqrt(squared);
    }

    bool MeshCells::bucketRange(const Eigen::Vector3d &centre, double distance, Eigen::Array3i &low,
                                Eigen::Array3i &high) const
    {
        for (int axis = 0; axis < 3; ++axis)
        {
            low[axis] = static_cast<int>(std::floor((centre[axis] - distance - origin_[axis]) / coarseEdge_));
            high[axis] = static_cast<int>(std::floor((centre[axis] + distance - origin_[axis]) / coarseEdge_));
            if (high[axis] < 0 || low[axis] >= coarseCount_[axis])
                return false;
            low[axis] = std::max(low[axis], 0);
            high[axis] = std::min(high[axis], coarseCount_[axis] - 1);
        }
        return true;
    }

    void MeshCells::near(const Eigen::Vector3d &centre, double distance,
                         const std::function<void(std::size_t)> &visit, const std::vector<std::size_t> *skipEmpty) const
    {
        Eigen::Array3i low, high;
        if (!bucketRange(centre, distance, low, high))
            return;
        for (int k = low.z(); k <= high.z(); ++k)
            for (int j = low.y(); j <= high.y(); ++j)
                for (int i = low.x(); i <= high.x(); ++i)
                {
                    const std::size_t b = (static_cast<std::size_t>(k) * coarseCount_.y() + j) * coarseCount_.x() + i;
                    if (skipEmpty && (*skipEmpty)[b] == 0)
                        continue;
                    for (std::size_t cell = bucketFirst_[b]; cell < bucketFirst_[b + 1]; ++cell)
                        visit(cell);
                }
    }

    std::size_t MeshCells::countNear(const Eigen::Vector3d &centre, double distance,
                                     const std::vector<std::size_t> &counts) const
    {
        Eigen::Array3i low, high;
        if (!bucketRange(centre, distance, low, high))
            return 0;
        std::size_t total = 0;
        for (int k = low.z(); k <= high.z(); ++k)
            for (int j = low.y(); j <= high.y(); ++j)
                for (int i = low.x(); i <= high.x(); ++i)
                    total += counts[(static_cast<std::size_t>(k) * coarseCount_.y() + j) * coarseCount_.x() + i];
        return total;
    }

    std::vector<std::size_t> MeshCells::bucketSizes() const
    {
        std::vector<std::size_t> sizes(bucketCount());
        for (std::size_t b = 0; b < sizes.size(); ++b)
            sizes[b] = bucketFirst_[b + 1] - bucketFirst_[b];
        return sizes;
    }
}  // namespace burstar::detail
