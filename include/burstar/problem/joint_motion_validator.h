#pragma once

#include <utility>

#include <ompl/base/MotionValidator.h>
#include <ompl/base/SpaceInformation.h>

namespace burstar
{
    class ClearanceValidityChecker;

    /// OMPL's DiscreteMotionValidator (1.5.2) step for step: the same validSegmentCount states, checked in the
    /// same order (the end state first, then bisection), the same answers and the same valid/invalid motion
    /// counts. Unlike it, it allocates nothing per motion (each thread keeps one state and its work arrays).
    ///
    /// A motion of a single joint in a RealVectorStateSpace, checked by burstar's ClearanceValidityChecker,
    /// goes to ClearanceValidityChecker::firstInvalidAlongJoint: the same answer and the same number of
    /// counted state checks, but most states are decided by distance bounds rather than placed one by one.
    /// Lattice edges are such motions.
    class JointMotionValidator : public ompl::base::MotionValidator
    {
    public:
        explicit JointMotionValidator(const ompl::base::SpaceInformationPtr &si);
        explicit JointMotionValidator(ompl::base::SpaceInformation *si);

        bool checkMotion(const ompl::base::State *s1, const ompl::base::State *s2) const override;
        bool checkMotion(const ompl::base::State *s1, const ompl::base::State *s2,
                         std::pair<ompl::base::State *, double> &lastValid) const override;

    private:
        bool checkInOrder(const ompl::base::State *s1, const ompl::base::State *s2) const;
        bool checkAlongJoint(const ompl::base::State *s1, const ompl::base::State *s2) const;
        ompl::base::State *threadState() const;
        const ClearanceValidityChecker *clearanceChecker() const;

        const ompl::base::StateSpace *space_;
        bool plainRealVector_;  ///< exactly a RealVectorStateSpace, whose interpolation is known
    };
}  // namespace burstar
