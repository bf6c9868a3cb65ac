#include "burstar/search/bur_primitives.h"

#include <algorithm>
#include <cmath>

#include <boost/math/constants/constants.hpp>

#include "burstar/search/lattice.h"

namespace ob = ompl::base;

namespace burstar
{
    namespace
    {
        constexpr double kPi = boost::math::constants::pi<double>();
        constexpr double kInf = std::numeric_limits<double>::infinity();
    }  // namespace

    BurPrimitives::BurPrimitives(const ob::SpaceInformationPtr &si, const ClearanceProvider &provider,
                                 const JointVectorMap &map, const Options &options)
      : si_(si), provider_(provider), map_(map), options_(options), revolute_(map.size(), 0),
        scratch_(si->allocState())
    {
        // The iterated spine relies on points moving along circles about the joint axis; that is known for SO2
        // dimensions and for those the provider says are revolute, and assumed for nothing else.
        for (std::size_t j = 0; j < map.size(); ++j)
            revolute_[j] = map.wraps(j) || provider.isRevolute(j);
        if (options_.layers > 1)
            bound_ = provider.makeClearanceBound();
        if (bound_)
            layerEnd_.resize(map.size());
    }

    BurPrimitives::~BurPrimitives()
    {
        si_->freeState(scratch_);
    }

    double BurPrimitives::spineAngle(double clearance, double radius, bool revolute) const
    {
        if (clearance <= 0.0)
            return 0.0;
        if (radius <= 0.0)
            return kInf;
        const double first = clearance / radius;
        if (!revolute || options_.spineIterations == 1)
            return first;
        // A point at distance r <= radius from the axis, turned by t, has moved by the chord 2 r sin(t/2): each
        // iteration spends the clearance the chord has not yet used. The limit solves 2 R sin(t/2) = d.
        if (options_.spineIterations <= 0)
            return clearance >= 2.0 * radius ? kInf : 2.0 * std::asin(clearance / (2.0 * radius));
        double angle = 0.0;
        for (int k = 0; k < options_.spineIterations; ++k)
        {
            const double used = 2.0 * radius * std::sin(std::min(angle, kPi) / 2.0);
            const double step = (clearance - used) / radius;
            if (step <= 0.0)
                break;
            angle += step;
            if (angle >= kPi && clearance >= 2.0 * radius)
                return kInf;
        }
        return angle;
    }

    double BurPrimitives::worldSpine(std::size_t joint, double clearance, const double *linkDistance) const
    {
        const ClearanceReport &r = report_;
        const bool revolute = revolute_[joint];
        const std::size_t links = r.linkCount();
        if (options_.linkProfile && linkDistance && links > 0 && r.linkRadii.size() == links * r.jointRadii.size())
        {
            double length = kInf;
            const double *radii = &r.linkRadii[joint * links];
            for (std::size_t k = 0; k < links; ++k)
                if (radii[k] > 0.0)
                    length =
                        std::min(length, spineAngle(linkDistance[k] - options_.clearanceOffset, radii[k], revolute));
            return length;
        }
        return spineAngle(clearance - options_.clearanceOffset, r.jointRadii[joint], revolute);
    }

    double BurPrimitives::selfSpine(std::size_t joint) const
    {
        // Self-collision: the links joint j moves turn rigidly about its axis relative to all others, so the
        // same bound holds for the checked pairs that joint j separates.
        const ClearanceReport &r = report_;
        if (r.selfClearance.empty())
            return kInf;
        return spineAngle(r.selfClearance[joint], r.jointRadii[joint], revolute_[joint]);
    }

    double BurPrimitives::spineLength(std::size_t joint) const
    {
        const ClearanceReport &r = report_;
        return std::min(worldSpine(joint, r.clearance, r.linkDistance.data()), selfSpine(joint));
    }

    double BurPrimitives::layeredSpine(const double *q, std::size_t joint, int sign, double limit)
    {
        // Layer 1 is the root's spine. Each further layer starts where the last ended, at q1, and spends the
        // provider's lower bound d(q1) <= the true clearance there: the segment [q, q1) is free by the layer
        // before, q1 and [q1, q2) by the bound, and so on. The root's radii stay valid enclosing radii, since a
        // motion of joint j alone keeps every point's distance to j's axis.
        const ClearanceReport &r = report_;
        double t = worldSpine(joint, r.clearance, r.linkDistance.data());
        const double stopBelow = options_.criticalDistance + options_.clearanceOffset;
        double *linkBound = layerLinkBound_.empty() ? nullptr : layerLinkBound_.data();
        for (int layer = 1; layer < options_.layers && t < limit; ++layer)
        {
            layerEnd_[joint] = q[joint] + sign * t;
            const double bound = bound_->bound(layerEnd_.data(), linkBound);
            ++layerEvaluations_;
            if (!(bound >= stopBelow))
                break;
            const double step = worldSpine(joint, bound, linkBound);
            if (!(step > 0.0))
                break;
            t += step;
        }
        layerEnd_[joint] = q[joint];
        return t;
    }

    void BurPrimitives::authorsMoves(std::uint32_t j, int sign, double spine, double room, double unit,
                                     bool onGrid, bool useBurs, std::vector<Move> &out)
    {
        // The authors' rule: L = min(d_c / R_j, distance to the limit); shorter than one move: the fixed
        // primitive, checked; else one successor at floor((L + 1e-7) / u) moves, or at L itself.
        constexpr double kFloorSlack = 1e-7;
        const double length = std::min(spine, room);
        const auto move = [&](std::int64_t count, bool certified, double prefix) {
            if (onGrid)
                return Move{j, std::int32_t(sign * count), certified, prefix};
            const double displacement = double(count) * unit;
            return Move{j, 0, certified, prefix, sign > 0 ? displacement : -displacement};
        };
        if (!useBurs || !(length >= unit))
        {
            out.push_back(move(1, false, options_.fallbackPrefix ? std::min(std::max(length, 0.0), unit) : 0.0));
            ++fallbackMoves_;
            return;
        }
        const auto count = std::int64_t(std::floor((std::min(length, 4.0 * kPi) + kFloorSlack) / unit));
        ++spineMoves_;
        spineCells_ += std::uint64_t(count);
        if (options_.spineEnd == SpineEnd::Raw)
        {
            out.push_back(Move{j, 0, true, 0.0, sign > 0 ? length : -length});
            return;
        }
        if (options_.intermediateNodes)
            for (std::int64_t k = 1; k < count; ++k)
                out.push_back(move(k, true, 0.0));
        out.push_back(move(count, true, 0.0));
    }

    void BurPrimitives::moves(const double *q, const JointLattice &lattice, std::vector<Move> &out)
    {
        const std::size_t n = lattice.dimension();
        ++distanceQueries_;
        const double stopBelow = options_.criticalDistance + options_.clearanceOffset;
        map_.fromVector(q, scratch_);
        report_.nearestPoints = false;
        provider_.computeClearance(scratch_, report_, stopBelow);

        const bool useBurs = !report_.stoppedEarly && report_.clearance - options_.clearanceOffset >=
                                                          options_.criticalDistance;
        // Generalized burs: what the provider's bound needs at the root, for the layers of every spine.
        const bool layered = useBurs && bound_;
        if (layered)
        {
            bound_->record(q, report_);
            std::copy(q, q + n, layerEnd_.begin());
            // The per-link bounds only where the spines use them.
            const bool linkBounds = options_.linkProfile && bound_->linkProfile() && report_.linkCount() > 0;
            layerLinkBound_.resize(linkBounds ? report_.linkCount() : 0);
        }
        const auto &joints = lattice.joints();
        for (std::uint32_t j = 0; j < n; ++j)
        {
            const double firstLayer = useBurs ? spineLength(j) : 0.0;
            const double cell = lattice.spacing(j);
            const double unit = options_.spineUnit > 0.0 ? options_.spineUnit : cell;
            const bool onGrid = unit == cell;
            for (const int sign : {+1, -1})
            {
                // The spine is open at its free end (distance exactly d_c touches), and closed at a joint limit.
                const bool toPi = options_.spineLimit == SpineLimit::Pi && !joints.wraps[j];
                const double upper = toPi ? kPi : joints.upper[j], lower = toPi ? -kPi : joints.lower[j];
                const double room = joints.wraps[j] ? kPi : sign > 0 ? upper - q[j] : q[j] - lower;
                if (options_.authorsFloor || options_.spineEnd == SpineEnd::Raw || !onGrid)
                {
                    authorsMoves(j, sign, firstLayer, room, unit, onGrid, useBurs, out);
                    continue;
                }
                // A wrapping joint's spine stays short of half a turn: OMPL interpolates the shorter way round,
                // and at exactly pi either way may be taken.
                const auto byLimit = joints.wraps[j] ? std::int64_t(std::ceil(kPi / cell - 1e-9)) - 1
                                                     : std::int64_t(std::floor(room / cell + 1e-9));
                // Only an infinite spine (radius 0) is cut: no joint can use more than its room.
                const double longest = std::max(4.0 * kPi, room + cell);
                const auto cellsOf = [&](double spine)
                { return std::min(std::int64_t(std::ceil(std::min(spine, longest) / cell)) - 1, byLimit); };
                double length = firstLayer;
                std::int64_t cells = cellsOf(length);
                // Beyond the self-collision bound nothing is certified, so layers stop there too.
                const double self = layered ? selfSpine(j) : kInf;
                if (layered && cells < byLimit && firstLayer < self)
                {
                    length = std::min(layeredSpine(q, j, sign, std::min({self, room + cell, longest})), self);
                    const std::int64_t layeredCells = cellsOf(length);
                    if (layeredCells > std::max<std::int64_t>(cells, 0))
                    {
                        ++layeredSpines_;
                        layerCells_ += std::uint64_t(layeredCells - std::max<std::int64_t>(cells, 0));
                    }
                    cells = layeredCells;
                }
                if (cells < 1)
                {
                    out.push_back({j, sign, false, std::min(length, cell)});
                    ++fallbackMoves_;
                    continue;
                }
                ++spineMoves_;
                spineCells_ += std::uint64_t(cells);
                if (options_.intermediateNodes)
                    for (std::int64_t k = 1; k < cells; ++k)
                        out.push_back({j, std::int32_t(sign * k), true});
                out.push_back({j, std::int32_t(sign * cells), true});
            }
        }
    }
}  // namespace burstar
