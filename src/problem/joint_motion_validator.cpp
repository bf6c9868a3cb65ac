#include "burstar/problem/joint_motion_validator.h"

#include <cstring>
#include <limits>
#include <typeinfo>
#include <vector>

#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/util/Exception.h>

#include "burstar/collision/clearance_checker.h"

namespace ob = ompl::base;

namespace burstar
{
    namespace
    {
        // What a thread reuses from one motion to the next.
        struct MotionScratch
        {
            std::vector<int> order;                  ///< bisection order of the states 1 .. segments - 1
            std::vector<double> fractions;           ///< order[k] / segments, as interpolate() is given it
            int orderSegments{0};                    ///< the segment count order was made for
            std::vector<std::pair<int, int>> queue;  ///< the ranges still to split, first to last
            std::vector<double> values;              ///< the moving joint's value at each state of order
        };

        // Not inlined: inlined, every use of the scratch in its caller computed the thread's storage address
        // again (a call of __tls_get_addr in a shared library), several times per lattice edge.
        __attribute__((noinline)) MotionScratch &motionScratch()
        {
            static thread_local MotionScratch scratch;
            return scratch;
        }

        // DiscreteMotionValidator's order: the middle state, then the middles of the two halves, and so on,
        // breadth first.
        // The fractions are computed once per segment count, with the very division interpolate() would be given,
        // so that the states are bit for bit DiscreteMotionValidator's.
        const std::vector<int> &bisectionOrder(MotionScratch &scratch, int segments)
        {
            if (scratch.orderSegments == segments)
                return scratch.order;
            scratch.order.clear();
            scratch.queue.clear();
            scratch.queue.emplace_back(1, segments - 1);
            for (std::size_t head = 0; head < scratch.queue.size(); ++head)
            {
                const auto [first, last] = scratch.queue[head];
                const int mid = (first + last) / 2;
                scratch.order.push_back(mid);
                if (first < mid)
                    scratch.queue.emplace_back(first, mid - 1);
                if (last > mid)
                    scratch.queue.emplace_back(mid + 1, last);
            }
            scratch.fractions.resize(scratch.order.size());
            for (std::size_t k = 0; k < scratch.order.size(); ++k)
                scratch.fractions[k] = static_cast<double>(scratch.order[k]) / static_cast<double>(segments);
            scratch.orderSegments = segments;
            return scratch.order;
        }

        bool sameValue(double a, double b)
        {
            return std::memcmp(&a, &b, sizeof(double)) == 0;
        }
    }  // namespace

    JointMotionValidator::JointMotionValidator(const ob::SpaceInformationPtr &si) : JointMotionValidator(si.get())
    {
    }

    JointMotionValidator::JointMotionValidator(ob::SpaceInformation *si)
      : ob::MotionValidator(si), space_(si->getStateSpace().get())
    {
        if (!space_)
            throw ompl::Exception("JointMotionValidator: no state space");
        plainRealVector_ = typeid(*space_) == typeid(ob::RealVectorStateSpace);
    }

    ob::State *JointMotionValidator::threadState() const
    {
        // One state per thread, kept for the space it belongs to (held alive, so its address is never reused).
        struct Held
        {
            ob::StateSpacePtr space;
            ob::State *state{nullptr};
            ~Held()
            {
                if (state)
                    space->freeState(state);
            }
        };
        static thread_local Held held;
        if (held.space.get() != space_)
        {
            if (held.state)
                held.space->freeState(held.state);
            held.space = si_->getStateSpace();
            held.state = held.space->allocState();
        }
        return held.state;
    }

    bool JointMotionValidator::checkMotion(const ob::State *s1, const ob::State *s2) const
    {
        // s1 is assumed valid, as OMPL does; s2 is checked first.
        const bool result = plainRealVector_ ? checkAlongJoint(s1, s2) : checkInOrder(s1, s2);
        if (result)
            ++valid_;
        else
            ++invalid_;
        return result;
    }

    const ClearanceValidityChecker *JointMotionValidator::clearanceChecker() const
    {
        // The exact class only: a subclass may check more than the sweeps know of.
        const ob::StateValidityChecker *checker = si_->getStateValidityChecker().get();
        return checker && typeid(*checker) == typeid(ClearanceValidityChecker) ?
                   static_cast<const ClearanceValidityChecker *>(checker) :
                   nullptr;
    }

    bool JointMotionValidator::checkInOrder(const ob::State *s1, const ob::State *s2) const
    {
        // The same end state comes again and again (every expansion's goal connection): burstar's checker
        // remembers the last one it found valid.
        const ClearanceValidityChecker *checker = clearanceChecker();
        if (!(checker ? checker->isValidRemembered(s2) : si_->isValid(s2)))
            return false;
        const int segments = static_cast<int>(space_->validSegmentCount(s1, s2));
        if (segments < 2)
            return true;
        // DiscreteMotionValidator's queue of ranges, split as they come: a blocked motion stops early, so the
        // order is made only as far as it is needed.
        MotionScratch &scratch = motionScratch();
        ob::State *test = threadState();
        std::vector<std::pair<int, int>> &queue = scratch.queue;
        queue.clear();
        queue.emplace_back(1, segments - 1);
        for (std::size_t head = 0; head < queue.size(); ++head)
        {
            const auto [first, last] = queue[head];
            const int mid = (first + last) / 2;
            space_->interpolate(s1, s2, static_cast<double>(mid) / static_cast<double>(segments), test);
            if (!si_->isValid(test))
                return false;
            if (first < mid)
                queue.emplace_back(first, mid - 1);
            if (last > mid)
                queue.emplace_back(mid + 1, last);
        }
        return true;
    }

    bool JointMotionValidator::checkAlongJoint(const ob::State *s1, const ob::State *s2) const
    {
        const double *from = s1->as<ob::RealVectorStateSpace::StateType>()->values;
        const double *to = s2->as<ob::RealVectorStateSpace::StateType>()->values;
        const unsigned int dimension = space_->getDimension();
        unsigned int joint = dimension, moving = 0;
        for (unsigned int i = 0; i < dimension; ++i)
            if (!sameValue(from[i], to[i]))
            {
                joint = i;
                ++moving;
            }
        const ClearanceValidityChecker *checker = clearanceChecker();
        if (moving != 1 || !checker || !checker->canCheckAlongJoint(joint) || !si_->satisfiesBounds(s2))
            return checkInOrder(s1, s2);

        // The states: s2 first, then the bisection order. They differ from s1 in the moving joint only
        // (RealVectorStateSpace::interpolate leaves equal values exactly as they are), and s2 passed the bounds
        // check in every other dimension.
        const int segments = static_cast<int>(space_->validSegmentCount(s1, s2));
        MotionScratch &scratch = motionScratch();
        static const std::vector<int> noStates;
        const std::vector<int> &order = segments >= 2 ? bisectionOrder(scratch, segments) : noStates;
        const double *fractions = scratch.fractions.data();
        const auto &bounds = space_->as<ob::RealVectorStateSpace>()->getBounds();
        const double low = bounds.low[joint], high = bounds.high[joint];
        constexpr double epsilon = std::numeric_limits<double>::epsilon();
        // Plain pointers from here on: the scratch is thread-local, and through it every access to the vector
        // would look the thread's storage up again.
        const std::size_t count = order.size() + 1;
        scratch.values.resize(count);
        double *values = scratch.values.data();
        values[0] = to[joint];
        const double start = from[joint], span = to[joint] - from[joint];
        for (std::size_t k = 1; k < count; ++k)
            values[k] = start + span * fractions[k - 1];
        std::size_t outOfBounds = 1;
        while (outOfBounds < count && !(values[outOfBounds] - epsilon > high || values[outOfBounds] + epsilon < low))
            ++outOfBounds;
        const std::size_t firstInvalid = checker->firstInvalidAlongJoint(from, joint, values, outOfBounds);
        if (firstInvalid < outOfBounds)
            return false;
        if (outOfBounds < count)
        {
            // Let the checker see (and count) the state that leaves the bounds, as it would have.
            ob::State *test = threadState();
            space_->interpolate(s1, s2, static_cast<double>(order[outOfBounds - 1]) / static_cast<double>(segments),
                                test);
            return si_->isValid(test);
        }
        return true;
    }

    bool JointMotionValidator::checkMotion(const ob::State *s1, const ob::State *s2,
                                           std::pair<ob::State *, double> &lastValid) const
    {
        // DiscreteMotionValidator's second form: states in order from s1, the end state last.
        bool result = true;
        const int segments = static_cast<int>(space_->validSegmentCount(s1, s2));
        if (segments > 1)
        {
            ob::State *test = threadState();
            for (int j = 1; j < segments; ++j)
            {
                space_->interpolate(s1, s2, static_cast<double>(j) / static_cast<double>(segments), test);
                if (!si_->isValid(test))
                {
                    lastValid.second = static_cast<double>(j - 1) / static_cast<double>(segments);
                    if (lastValid.first != nullptr)
                        space_->interpolate(s1, s2, lastValid.second, lastValid.first);
                    result = false;
                    break;
                }
            }
        }
        if (result && !si_->isValid(s2))
        {
            lastValid.second = static_cast<double>(segments - 1) / static_cast<double>(segments);
            if (lastValid.first != nullptr)
                space_->interpolate(s1, s2, lastValid.second, lastValid.first);
            result = false;
        }
        if (result)
            ++valid_;
        else
            ++invalid_;
        return result;
    }
}  // namespace burstar
