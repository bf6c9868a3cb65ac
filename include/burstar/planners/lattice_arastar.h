#pragma once

#include "burstar/planners/arastar_planner.h"

namespace burstar
{
    /// The fixed-primitive baseline: ARA* on the lattice with +-primitive_length on one joint at a time, every
    /// edge checked through the space information's motion validator.
    class LatticeARAstar : public ARAStarPlanner
    {
    public:
        explicit LatticeARAstar(const ompl::base::SpaceInformationPtr &si);

    protected:
        std::unique_ptr<SuccessorGenerator> makeSuccessorGenerator() override;
        /// The authors' fixed-primitive planner tries the goal connection first.
        void applyPreset(const std::string &preset) override { setGoalConnectionFirst(preset != "default"); }
    };
}  // namespace burstar
