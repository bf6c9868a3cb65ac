#pragma once

// A small world for planner tests that needs no robot model: a point in the plane among discs, with a checker
// that implements burstar's clearance extension (the point moves one metre per unit of either coordinate).

#include <cmath>
#include <limits>
#include <vector>

#include <ompl/base/SpaceInformation.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>

#include "burstar/collision/clearance_provider.h"

namespace burstar_test
{
    struct Disc
    {
        double x, y, r;
    };

    inline double clearanceOf(const std::vector<Disc> &discs, double x, double y)
    {
        double d = std::numeric_limits<double>::infinity();
        for (const Disc &c : discs)
            d = std::min(d, std::hypot(x - c.x, y - c.y) - c.r);
        return d;
    }

    /// Collision checks only: the planners cannot make burs with it.
    class DiscChecker : public ompl::base::StateValidityChecker
    {
    public:
        DiscChecker(const ompl::base::SpaceInformationPtr &si, std::vector<Disc> discs)
          : ompl::base::StateValidityChecker(si), discs_(std::move(discs))
        {
        }
        bool isValid(const ompl::base::State *state) const override
        {
            const double *v = state->as<ompl::base::RealVectorStateSpace::StateType>()->values;
            return si_->satisfiesBounds(state) && clearanceOf(discs_, v[0], v[1]) > 0.0;
        }

    protected:
        std::vector<Disc> discs_;
    };

    /// The same world with the clearance extension.
    class DiscClearanceChecker : public DiscChecker, public burstar::ClearanceProvider
    {
    public:
        using DiscChecker::DiscChecker;
        bool computeClearance(const ompl::base::State *state, burstar::ClearanceReport &report,
                              double) const override
        {
            const double *v = state->as<ompl::base::RealVectorStateSpace::StateType>()->values;
            report.clearance = clearanceOf(discs_, v[0], v[1]);
            report.jointRadii.assign(2, 1.0);
            ++queries;
            return report.clearance > 0.0;
        }
        mutable std::size_t queries{0};
    };

    inline ompl::base::SpaceInformationPtr makePlane(double low = -1.0, double high = 1.0)
    {
        auto space = std::make_shared<ompl::base::RealVectorStateSpace>(2);
        space->setBounds(low, high);
        auto si = std::make_shared<ompl::base::SpaceInformation>(space);
        return si;
    }
}  // namespace burstar_test
