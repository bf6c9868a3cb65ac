#include "burstar/collision/voxel_distance_field.h"

#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <string>

namespace burstar
{
    namespace
    {
        // SMPL's voxelizer takes the corner directions of a cube as (+-0.5774, +-0.5774, +-0.5774), 1/sqrt(3)
        // rounded; kept, since it decides the cells exactly half a cell from a face.
        constexpr double kCornerDirection = 0.5774;

        // Squared distances along one line of a grid (Felzenszwalb and Huttenlocher's lower envelope of
        // parabolas): out[i] = min_j (in[j] + (i - j)^2), in[j] = +inf where nothing is.
        void distanceTransform1d(const std::vector<double> &in, std::vector<double> &out, std::vector<int> &v,
                                 std::vector<double> &z)
        {
            const int n = int(in.size());
            constexpr double kInf = std::numeric_limits<double>::infinity();
            int k = -1;
            for (int q = 0; q < n; ++q)
            {
                if (in[std::size_t(q)] == kInf)
                    continue;
                double s = -kInf;
                while (k >= 0)
                {
                    const int p = v[std::size_t(k)];
                    s = ((in[std::size_t(q)] + double(q) * q) - (in[std::size_t(p)] + double(p) * p)) /
                        (2.0 * (q - p));
                    if (s > z[std::size_t(k)])
                        break;
                    --k;
                }
                ++k;
                v[std::size_t(k)] = q;
                z[std::size_t(k)] = k == 0 ? -kInf : s;
                z[std::size_t(k) + 1] = kInf;
            }
            if (k < 0)
            {
                std::fill(out.begin(), out.end(), kInf);
                return;
            }
            int j = 0;
            for (int q = 0; q < n; ++q)
            {
                while (z[std::size_t(j) + 1] < double(q))
                    ++j;
                const int p = v[std::size_t(j)];
                out[std::size_t(q)] = double(q - p) * (q - p) + in[std::size_t(p)];
            }
        }
    }  // namespace

    VoxelDistanceField::VoxelDistanceField(const std::vector<Obstacle> &obstacles, const Eigen::Vector3d &minCorner,
                                           const Eigen::Vector3d &maxCorner, const Options &options)
      : origin_(minCorner), resolution_(options.resolution), inverseResolution_(1.0 / options.resolution)
    {
        if (!(options.resolution > 0.0) || !std::isfinite(options.resolution))
            throw std::invalid_argument("VoxelDistanceField: resolution must be positive and finite");
        if (!(options.maxDistance > 0.0) || !std::isfinite(options.maxDistance))
            throw std::invalid_argument("VoxelDistanceField: maxDistance must be positive and finite");
        double cellCount = 1.0;
        for (int axis = 0; axis < 3; ++axis)
        {
            const double size = maxCorner[axis] - minCorner[axis];
            if (!(size > 0.0) || !std::isfinite(size))
                throw std::invalid_argument("VoxelDistanceField: the workspace box must have a positive size");
            cells_[axis] = int(size * inverseResolution_ + 0.5);
            if (cells_[axis] < 1)
                throw std::invalid_argument("VoxelDistanceField: the workspace box is smaller than one cell");
            cellCount *= cells_[axis];
        }
        if (cellCount > 2.0e8)
            throw std::invalid_argument("VoxelDistanceField: " + std::to_string(std::llround(cellCount)) +
                                        " cells are too many (at most 2e8): use coarser cells or a smaller box");
        capCells_ = int(std::ceil(options.maxDistance * inverseResolution_));
        const std::size_t total = std::size_t(cells_[0]) * std::size_t(cells_[1]) * std::size_t(cells_[2]);
        occupied_.assign(total, 0);

        for (const Obstacle &obstacle : obstacles)
        {
            const Shape &shape = obstacle.shape;
            if (shape.type != ShapeType::Box)
            {
                voxelizeSolid(obstacle);
                continue;
            }
            const Eigen::Vector3d half = 0.5 * shape.size;
            std::array<Eigen::Vector3d, 8> corner;
            for (int i = 0; i < 8; ++i)
            {
                const Eigen::Vector3d local((i & 1) ? half.x() : -half.x(), (i & 2) ? half.y() : -half.y(),
                                            (i & 4) ? half.z() : -half.z());
                corner[std::size_t(i)] = shape.pose.linear() * local + shape.pose.translation();
            }
            // Two triangles per face, corners numbered by the bits (x, y, z).
            static constexpr int kFaces[6][4] = {{0, 2, 6, 4}, {1, 5, 7, 3}, {0, 4, 5, 1},
                                                 {2, 3, 7, 6}, {0, 1, 3, 2}, {4, 6, 7, 5}};
            for (const auto &face : kFaces)
            {
                voxelizeTriangle(corner[face[0]], corner[face[1]], corner[face[2]]);
                voxelizeTriangle(corner[face[0]], corner[face[2]], corner[face[3]]);
            }
        }

        root_.resize(std::size_t(capCells_) * std::size_t(capCells_) + 1);
        for (std::size_t d2 = 0; d2 < root_.size(); ++d2)
            root_[d2] = resolution_ * std::sqrt(double(d2));
        computeDistances();
    }

    std::size_t VoxelDistanceField::occupiedCount() const
    {
        return std::size_t(std::count(occupied_.begin(), occupied_.end(), std::uint8_t(1)));
    }

    int VoxelDistanceField::voxelIndex(double value, int axis) const
    {
        return int(std::floor((value - origin_[axis]) / resolution_ + 0.5));
    }

    void VoxelDistanceField::voxelizeTriangle(const Eigen::Vector3d &a, const Eigen::Vector3d &b,
                                              const Eigen::Vector3d &c)
    {
        const Eigen::Vector3d normalRaw = (b - a).cross(c - b);
        if (normalRaw.norm() == 0.0)
            return;
        const Eigen::Vector3d n = normalRaw.normalized();
        const double reach = std::sqrt(3.0) * 0.5 * resolution_;  // corner to centre of a cell
        const double reach2 = reach * reach;
        const double slab = reach * kCornerDirection * (std::abs(n.x()) + std::abs(n.y()) + std::abs(n.z()));
        const double planeOffset = -n.dot(a);
        // Inward normals of the three edges, within the triangle's plane.
        const std::array<Eigen::Vector3d, 3> from{a, b, c}, to{b, c, a};
        std::array<Eigen::Vector3d, 3> inward;
        std::array<double, 3> inwardOffset;
        for (int e = 0; e < 3; ++e)
        {
            inward[std::size_t(e)] = n.cross(to[std::size_t(e)] - from[std::size_t(e)]).normalized();
            inwardOffset[std::size_t(e)] = -inward[std::size_t(e)].dot(from[std::size_t(e)]);
        }

        Eigen::Vector3i low, high;
        for (int axis = 0; axis < 3; ++axis)
        {
            const double lo = std::min({a[axis], b[axis], c[axis]});
            const double hi = std::max({a[axis], b[axis], c[axis]});
            low[axis] = std::max(0, voxelIndex(lo, axis));
            high[axis] = std::min(cells_[axis] - 1, voxelIndex(hi, axis));
        }
        for (int z = low.z(); z <= high.z(); ++z)
            for (int y = low.y(); y <= high.y(); ++y)
                for (int x = low.x(); x <= high.x(); ++x)
                {
                    std::uint8_t &cell = occupied_[index(x, y, z)];
                    if (cell)
                        continue;
                    const Eigen::Vector3d p = centre(x, y, z);
                    bool fill = false;
                    for (int e = 0; e < 3 && !fill; ++e)
                    {
                        const Eigen::Vector3d &s = from[std::size_t(e)];
                        const Eigen::Vector3d edge = to[std::size_t(e)] - s;
                        if ((p - s).squaredNorm() <= reach2)
                            fill = true;
                        const double along = (p - s).dot(edge) / edge.squaredNorm();
                        if (along >= 0.0 && along <= 1.0 && (p - (s + along * edge)).squaredNorm() <= reach2)
                            fill = true;
                    }
                    if (!fill)
                    {
                        const double height = n.dot(p) + planeOffset;
                        fill = height >= -slab && height <= slab;
                        for (int e = 0; e < 3 && fill; ++e)
                            fill = inward[std::size_t(e)].dot(p) + inwardOffset[std::size_t(e)] > 0.0;
                    }
                    if (fill)
                        cell = 1;
                }
    }

    void VoxelDistanceField::voxelizeSolid(const Obstacle &obstacle)
    {
        const Shape &shape = obstacle.shape;
        const double reach = std::sqrt(3.0) * 0.5 * resolution_;
        const double bound = shape.boundingRadius() + reach;
        const Eigen::Vector3d middle = shape.pose.translation();
        Eigen::Vector3i low, high;
        for (int axis = 0; axis < 3; ++axis)
        {
            low[axis] = std::max(0, voxelIndex(middle[axis] - bound, axis));
            high[axis] = std::min(cells_[axis] - 1, voxelIndex(middle[axis] + bound, axis));
        }
        const Eigen::Isometry3d toLocal = shape.pose.inverse();
        for (int z = low.z(); z <= high.z(); ++z)
            for (int y = low.y(); y <= high.y(); ++y)
                for (int x = low.x(); x <= high.x(); ++x)
                {
                    const Eigen::Vector3d p = toLocal * centre(x, y, z);
                    double outside = 0.0;
                    if (shape.type == ShapeType::Sphere)
                        outside = p.norm() - shape.size.x();
                    else
                    {
                        const double radial = std::max(0.0, std::hypot(p.x(), p.y()) - shape.size.x());
                        const double axial = std::max(0.0, std::abs(p.z()) - 0.5 * shape.size.y());
                        outside = std::hypot(radial, axial);
                    }
                    if (outside <= reach)
                        occupied_[index(x, y, z)] = 1;
                }
    }

    void VoxelDistanceField::computeDistances()
    {
        // On the grid with a layer of border cells around it, every border cell occupied.
        constexpr double kInf = std::numeric_limits<double>::infinity();
        const int ex = cells_[0] + 2, ey = cells_[1] + 2, ez = cells_[2] + 2;
        const auto at = [&](int x, int y, int z) { return (std::size_t(z) * ey + y) * ex + x; };
        std::vector<double> grid(std::size_t(ex) * ey * ez, kInf);
        for (int z = 0; z < ez; ++z)
            for (int y = 0; y < ey; ++y)
                for (int x = 0; x < ex; ++x)
                {
                    const bool border = x == 0 || y == 0 || z == 0 || x == ex - 1 || y == ey - 1 || z == ez - 1;
                    if (border || occupied_[index(x - 1, y - 1, z - 1)])
                        grid[at(x, y, z)] = 0.0;
                }
        const auto longest = static_cast<std::size_t>(std::max({ex, ey, ez}));
        std::vector<double> in(longest), out(longest), z(longest + 1);
        std::vector<int> v(longest);
        const auto pass = [&](int length, int countA, int countB, auto position) {
            in.resize(std::size_t(length));
            out.resize(std::size_t(length));
            for (int i = 0; i < countA; ++i)
                for (int j = 0; j < countB; ++j)
                {
                    for (int k = 0; k < length; ++k)
                        in[std::size_t(k)] = grid[position(k, i, j)];
                    distanceTransform1d(in, out, v, z);
                    for (int k = 0; k < length; ++k)
                        grid[position(k, i, j)] = out[std::size_t(k)];
                }
        };
        pass(ex, ey, ez, [&](int k, int i, int j) { return at(k, i, j); });
        pass(ey, ex, ez, [&](int k, int i, int j) { return at(i, k, j); });
        pass(ez, ex, ey, [&](int k, int i, int j) { return at(i, j, k); });

        const double cap = double(capCells_) * capCells_;
        squared_.resize(occupied_.size());
        for (int zc = 0; zc < cells_[2]; ++zc)
            for (int y = 0; y < cells_[1]; ++y)
                for (int x = 0; x < cells_[0]; ++x)
                    squared_[index(x, y, zc)] =
                        std::uint32_t(std::min(cap, grid[at(x + 1, y + 1, zc + 1)]));
    }
}  // namespace burstar
