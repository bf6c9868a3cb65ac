#include "burstar/planners/lattice_arastar.h"

namespace burstar
{
    LatticeARAstar::LatticeARAstar(const ompl::base::SpaceInformationPtr &si) : ARAStarPlanner(si, "LatticeARAstar")
    {
    }

    void LatticeARAstar::applyPreset(const std::string &preset)
    {
        setGoalConnectionFirst(preset != "default");
        setLimits("bounds");
    }

    std::unique_ptr<SuccessorGenerator> LatticeARAstar::makeSuccessorGenerator()
    {
        return std::make_unique<FixedPrimitives>();
    }
}  // namespace burstar
