#pragma once

#include <mutex>
#include <vector>

#include <ompl/base/goals/GoalSampleableRegion.h>
#include <ompl/util/RandomNumbers.h>

#include "burstar/problem/joint_vector.h"

namespace burstar
{
    /// A joint-space goal box lower <= q <= upper (per dimension of the state space, see JointVectorMap). For a
    /// wrapping (SO2) dimension the interval is taken modulo 2 pi. The distance to the goal is the Euclidean
    /// norm of the per-dimension distances to the box; samples are uniform in the box intersected with the state
    /// space bounds.
    class JointBoxGoal : public ompl::base::GoalSampleableRegion
    {
    public:
        JointBoxGoal(const ompl::base::SpaceInformationPtr &si, std::vector<double> lower, std::vector<double> upper);

        using ompl::base::GoalSampleableRegion::isSatisfied;
        bool isSatisfied(const ompl::base::State *state, double *distance) const override;
        double distanceGoal(const ompl::base::State *state) const override;
        void sampleGoal(ompl::base::State *state) const override;
        /// Large when the box meets the bounds, 0 when it does not (nothing can be sampled).
        unsigned int maxSampleCount() const override;

        const std::vector<double> &lower() const { return lower_; }
        const std::vector<double> &upper() const { return upper_; }

        /// Distance to the box of a joint vector (size() values).
        double distance(const double *q) const;

    private:
        JointVectorMap map_;
        std::vector<double> lower_;
        std::vector<double> upper_;
        std::vector<double> sampleLower_;  // the box within the bounds; SO2 dimensions unwrapped
        std::vector<double> sampleUpper_;
        bool sampleable_{true};
        mutable std::mutex rngMutex_;  // sampleGoal is const but the RNG is not thread-safe
        mutable ompl::RNG rng_;
    };
}  // namespace burstar
