#include "burstar/problem/joint_box_goal.h"

#include <cmath>
#include <limits>

#include <boost/math/constants/constants.hpp>
#include <ompl/base/ScopedState.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/util/Exception.h>

namespace ob = ompl::base;

namespace burstar
{
    namespace
    {
        constexpr double kPi = boost::math::constants::pi<double>();

        double *jointBuffer(std::size_t size)
        {
            static thread_local std::vector<double> buffer;
            if (buffer.size() < size)
                buffer.resize(size);
            return buffer.data();
        }
    }  // namespace

    JointBoxGoal::JointBoxGoal(const ob::SpaceInformationPtr &si, std::vector<double> lower,
                               std::vector<double> upper)
      : ob::GoalSampleableRegion(si), map_(si->getStateSpace()), lower_(std::move(lower)), upper_(std::move(upper))
    {
        if (lower_.size() != map_.size() || upper_.size() != map_.size())
            throw ompl::Exception("JointBoxGoal: the box has " + std::to_string(lower_.size()) + "/" +
                                  std::to_string(upper_.size()) + " values for " + std::to_string(map_.size()) +
                                  " dimensions");
        sampleLower_.resize(map_.size());
        sampleUpper_.resize(map_.size());
        for (std::size_t i = 0; i < map_.size(); ++i)
        {
            if (!(lower_[i] <= upper_[i]))
                throw ompl::Exception("JointBoxGoal: dimension " + std::to_string(i) + " has lower bound " +
                                      std::to_string(lower_[i]) + " above upper bound " + std::to_string(upper_[i]));
            if (map_.wraps(i))
            {
                // fromVector wraps the sample, so the unwrapped interval is the sampling range.
                const bool wholeCircle = upper_[i] - lower_[i] >= 2.0 * kPi;
                sampleLower_[i] = wholeCircle ? -kPi : lower_[i];
                sampleUpper_[i] = wholeCircle ? kPi : upper_[i];
            }
            else
            {
                sampleLower_[i] = std::max(lower_[i], map_.lower()[i]);
                sampleUpper_[i] = std::min(upper_[i], map_.upper()[i]);
                if (sampleLower_[i] > sampleUpper_[i])
                    sampleable_ = false;
            }
        }
    }

    double JointBoxGoal::distance(const double *q) const
    {
        double squared = 0.0;
        for (std::size_t i = 0; i < map_.size(); ++i)
        {
            double value = q[i];
            if (map_.wraps(i))
            {
                if (upper_[i] - lower_[i] >= 2.0 * kPi)
                    continue;
                // The representative of q nearest to the interval's middle is the one nearest to the interval.
                const double middle = 0.5 * (lower_[i] + upper_[i]);
                value = middle + std::remainder(value - middle, 2.0 * kPi);
            }
            const double outside = value < lower_[i] ? lower_[i] - value : value > upper_[i] ? value - upper_[i] : 0.0;
            squared += outside * outside;
        }
        return std::sqrt(squared);
    }

    double JointBoxGoal::distanceGoal(const ob::State *state) const
    {
        double *q = jointBuffer(map_.size());
        map_.toVector(state, q);
        return distance(q);
    }

    bool JointBoxGoal::isSatisfied(const ob::State *state, double *distance) const
    {
        const double d = distanceGoal(state);
        if (distance)
            *distance = d;
        return d <= threshold_;
    }

    void JointBoxGoal::sampleGoal(ob::State *state) const
    {
        double *q = jointBuffer(map_.size());
        {
            std::lock_guard<std::mutex> lock(rngMutex_);
            for (std::size_t i = 0; i < map_.size(); ++i)
                q[i] = rng_.uniformReal(sampleLower_[i], sampleUpper_[i]);
        }
        map_.fromVector(q, state);
    }

    unsigned int JointBoxGoal::maxSampleCount() const
    {
        return sampleable_ ? std::numeric_limits<unsigned int>::max() : 0u;
    }
}  // namespace burstar
