#pragma once

// SE(2) and SE(3) spaces whose positions are bounded to [-half, half] on every axis, for the rigid-body tests.

#include <memory>
#include <type_traits>

#include <ompl/base/spaces/SE2StateSpace.h>
#include <ompl/base/spaces/SE3StateSpace.h>

namespace burstar_test
{
    template <class Space>
    ompl::base::StateSpacePtr cubeBoundedSpace(double half)
    {
        auto space = std::make_shared<Space>();
        ompl::base::RealVectorBounds bounds(std::is_same<Space, ompl::base::SE2StateSpace>::value ? 2 : 3);
        bounds.setLow(-half);
        bounds.setHigh(half);
        space->setBounds(bounds);
        return space;
    }
}  // namespace burstar_test
