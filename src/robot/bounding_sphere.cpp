#include "bounding_sphere.h"

#include <algorithm>
#include <cmath>
#include <random>

#include <Eigen/LU>

namespace burstar::detail
{
    namespace
    {
        struct Ball
        {
            Eigen::Vector3d centre{Eigen::Vector3d::Zero()};
            double squaredRadius{-1.0};  ///< negative: the empty ball

            // Relative slack, so that points on the sphere found (cospherical box corners) do not send the
            // recursion after supports that rounding alone made look necessary.
            bool holds(const Eigen::Vector3d &point) const
            {
                return (point - centre).squaredNorm() <= squaredRadius * (1.0 + 1e-10) + 1e-300;
            }
        };

        Ball ballOfTwo(const Eigen::Vector3d &a, const Eigen::Vector3d &b)
        {
            return {0.5 * (a + b), 0.25 * (a - b).squaredNorm()};
        }

        /// The ball whose boundary circle passes through three points, or the ball of the farthest pair when they
        /// are (nearly) collinear.
        Ball ballOfThree(const Eigen::Vector3d &a, const Eigen::Vector3d &b, const Eigen::Vector3d &c)
        {
            const Eigen::Vector3d u = b - a, v = c - a;
            const Eigen::Vector3d w = u.cross(v);
            const double scale = u.squaredNorm() * v.squaredNorm();
            if (w.squaredNorm() <= 1e-20 * scale)
            {
                Ball best = ballOfTwo(a, b);
                for (const Ball &other : {ballOfTwo(a, c), ballOfTwo(b, c)})
                    if (other.squaredRadius > best.squaredRadius)
                        best = other;
                return best;
            }
            const Eigen::Vector3d offset =
                (u.squaredNorm() * v - v.squaredNorm() * u).cross(w) / (2.0 * w.squaredNorm());
            return {a + offset, offset.squaredNorm()};
        }

        /// The ball whose sphere passes through four points; for (nearly) coplanar points, the smallest ball
        /// through three of them that holds the fourth.
        Ball ballOfFour(const Eigen::Vector3d &a, const Eigen::Vector3d &b, const Eigen::Vector3d &c,
                        const Eigen::Vector3d &d)
        {
            Eigen::Matrix3d rows;
            rows.row(0) = (b - a).transpose();
            rows.row(1) = (c - a).transpose();
            rows.row(2) = (d - a).transpose();
            const double det = rows.determinant();
            const double scale = rows.row(0).norm() * rows.row(1).norm() * rows.row(2).norm();
            if (std::abs(det) > 1e-12 * scale)
            {
                const Eigen::Vector3d rhs(0.5 * rows.row(0).squaredNorm(), 0.5 * rows.row(1).squaredNorm(),
                                          0.5 * rows.row(2).squaredNorm());
                const Eigen::Vector3d offset = rows.partialPivLu().solve(rhs);
                return {a + offset, offset.squaredNorm()};
            }
            const Eigen::Vector3d points[4] = {a, b, c, d};
            Ball best;
            bool found = false;
            for (int skip = 0; skip < 4; ++skip)
            {
                const Eigen::Vector3d *p[3];
                for (int i = 0, n = 0; i < 4; ++i)
                    if (i != skip)
                        p[n++] = &points[i];
                const Ball candidate = ballOfThree(*p[0], *p[1], *p[2]);
                if (candidate.holds(points[skip]) && (!found || candidate.squaredRadius < best.squaredRadius))
                {
                    best = candidate;
                    found = true;
                }
            }
            if (!found)
                best = ballOfThree(a, b, c);
            return best;
        }

        Ball ballOfSupport(const Eigen::Vector3d *support, int size)
        {
            switch (size)
            {
                case 0:
                    return {};
                case 1:
                    return {support[0], 0.0};
                case 2:
                    return ballOfTwo(support[0], support[1]);
                case 3:
                    return ballOfThree(support[0], support[1], support[2]);
                default:
                    return ballOfFour(support[0], support[1], support[2], support[3]);
            }
        }

        /// The smallest ball of points[0, count) with support[0, size) on its boundary; recursion depth <= 4.
        /// Each call spends one unit of budget; at 0 it gives up (rounding can make supports that never hold
        /// the rest, and then the recursion would take the fourth power of the points' number).
        Ball welzl(const std::vector<Eigen::Vector3d> &points, std::size_t count, Eigen::Vector3d *support, int size,
                   std::size_t &budget)
        {
            Ball ball = ballOfSupport(support, size);
            if (size == 4 || budget == 0)
                return ball;
            --budget;
            for (std::size_t i = 0; i < count && budget > 0; ++i)
                if (!ball.holds(points[i]))
                {
                    support[size] = points[i];
                    ball = welzl(points, i, support, size + 1, budget);
                }
            return ball;
        }
    }  // namespace

    double coveringRadius(const Eigen::Vector3d &centre, const std::vector<Eigen::Vector3d> &points)
    {
        double squared = 0.0;
        for (const Eigen::Vector3d &point : points)
            squared = std::max(squared, (point - centre).squaredNorm());
        return std::sqrt(squared);
    }

    BoundingSphere smallestEnclosingBall(std::vector<Eigen::Vector3d> points)
    {
        if (points.empty())
            return {};
        // Expected linear time needs a random order; a fixed seed keeps the result the same on every run.
        std::mt19937 rng(12345);
        std::shuffle(points.begin(), points.end(), rng);
        Eigen::Vector3d support[4];
        // Expected calls are a few per point; a hundred times that means rounding is in the way: then the box's
        // centre, whose ball is at most sqrt(3) times as large.
        std::size_t budget = 100 * points.size() + 1000;
        const Ball ball = welzl(points, points.size(), support, 0, budget);
        BoundingSphere result;
        if (budget > 0 && ball.centre.allFinite())
            result.centre = ball.centre;
        else
        {
            Eigen::AlignedBox3d box;
            box.setEmpty();
            for (const Eigen::Vector3d &point : points)
                box.extend(point);
            result.centre = box.center();
        }
        result.radius = coveringRadius(result.centre, points);
        return result;
    }
}  // namespace burstar::detail
