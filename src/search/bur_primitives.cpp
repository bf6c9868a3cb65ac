#include "burstar/search/bur_primitives.h"

#include <algorithm>
#include <cmath>

#include <boost/math/constants/constants.hpp>

#include "burstar/collision/clearance_checker.h"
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
      : si_(si)
      , provider_(provider)
      , checker_(dynamic_cast<const ClearanceValidityChecker *>(&provider))
      , map_(map)
      , options_(options)
      , revolute_(map.size(), 0)
      , scratch_(si->allocState())
    {
        // The iterated spine relies on points moving along circles about the joint axis; that is known for
        // burstar's own robot model and for SO2 dimensions, and assumed for nothing else.
        for (std::size_t j = 0; j < map.size(); ++j)
            revolute_[j] = map.wraps(j) ||
                           (checker_ && j < checker_->robot().dof() &&
                            checker_->robot().joints()[j].type != JointType::Prismatic);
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

    double BurPrimitives::spineLength(std::size_t joint) const
    {
        const ClearanceReport &r = report_;
        const bool revolute = revolute_[joint];
        double length;
        const std::size_t links = r.linkCount();
        if (options_.linkProfile && links > 0 && r.linkRadii.size() == links * r.jointRadii.size())
        {
            length = kInf;
            const double *radii = &r.linkRadii[joint * links];
            for (std::size_t k = 0; k < links; ++k)
                if (radii[k] > 0.0)
                    length = std::min(length,
                                      spineAngle(r.linkDistance[k] - options_.clearanceOffset, radii[k], revolute));
        }
        else
            length = spineAngle(r.clearance - options_.clearanceOffset, r.jointRadii[joint], revolute);
        // Self-collision: the links joint j moves turn rigidly about its axis relative to all others, so the
        // same bound holds for the checked pairs that joint j separates.
        if (!r.selfClearance.empty())
            length = std::min(length, spineAngle(r.selfClearance[joint], r.jointRadii[joint], revolute));
        return length;
    }

    void BurPrimitives::moves(const double *q, const JointLattice &lattice, std::vector<Move> &out)
    {
        const std::size_t n = lattice.dimension();
        ++distanceQueries_;
        const double stopBelow = options_.criticalDistance + options_.clearanceOffset;
        if (checker_)
            checker_->computeClearance(q, report_, stopBelow);
        else
        {
            map_.fromVector(q, scratch_);
            provider_.computeClearance(scratch_, report_, stopBelow);
        }

        const bool useBurs = !report_.stoppedEarly && report_.clearance - options_.clearanceOffset >=
                                                          options_.criticalDistance;
        const auto &joints = lattice.joints();
        for (std::uint32_t j = 0; j < n; ++j)
        {
            const double length = useBurs ? spineLength(j) : 0.0;
            const double cell = lattice.spacing(j);
            for (const int sign : {+1, -1})
            {
                // The spine is open at its free end (distance exactly d_c touches), and closed at a joint limit.
                const double room = joints.wraps[j] ? kPi : sign > 0 ? joints.upper[j] - q[j] : q[j] - joints.lower[j];
                const auto byClearance = std::int64_t(std::ceil(std::min(length, 4.0 * kPi) / cell)) - 1;
                const auto byLimit = std::int64_t(std::floor(room / cell + 1e-9));
                const std::int64_t cells = std::min(byClearance, byLimit);
                if (cells < 1)
                {
                    out.push_back({j, sign, false, std::min(length, cell)});
                    ++fallbackMoves_;
                    continue;
                }
                ++spineMoves_;
                if (options_.intermediateNodes)
                    for (std::int64_t k = 1; k < cells; ++k)
                        out.push_back({j, std::int32_t(sign * k), true});
                out.push_back({j, std::int32_t(sign * cells), true});
            }
        }
    }
}  // namespace burstar
