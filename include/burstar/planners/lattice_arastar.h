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
        /// The authors' fixed-primitive planner tries the goal connection first, and checks its moves against the
        /// URDF's limits (their bur planner against +-pi).
        void applyPreset(const std::string &preset) override;
    };
}  // namespace burstar
