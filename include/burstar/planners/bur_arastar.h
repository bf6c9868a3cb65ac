#pragma once

#include "burstar/planners/arastar_planner.h"
#include "burstar/search/bur_primitives.h"

namespace burstar
{
    /// The paper's planner: ARA* on the lattice whose successors come from burs of free C-space (one clearance
    /// query per expansion), falling back to fixed primitives where the clearance is below d_crit.
    ///
    /// Burs need the validity checker to implement ClearanceProvider (burstar's ClearanceValidityChecker does);
    /// with any other checker the planner uses fixed primitives only, as LatticeARAstar, and says so once.
    ///
    /// Parameters besides ARAStarPlanner's: d_crit [m], spine_iterations (1 = the paper; 0 = the closed-form
    /// limit), link_profile, intermediate_nodes, clearance_offset [m].
    class BurARAstar : public ARAStarPlanner
    {
    public:
        explicit BurARAstar(const ompl::base::SpaceInformationPtr &si);

        void setCriticalDistance(double metres);
        double getCriticalDistance() const { return burOptions_.criticalDistance; }
        void setSpineIterations(int iterations);
        int getSpineIterations() const { return burOptions_.spineIterations; }
        void setLinkProfile(bool enabled) { burOptions_.linkProfile = enabled; }
        bool getLinkProfile() const { return burOptions_.linkProfile; }
        void setIntermediateNodes(bool enabled) { burOptions_.intermediateNodes = enabled; }
        bool getIntermediateNodes() const { return burOptions_.intermediateNodes; }
        void setClearanceOffset(double metres);
        double getClearanceOffset() const { return burOptions_.clearanceOffset; }

        /// False when the validity checker gives no clearance and the planner runs on fixed primitives.
        bool usesBurs() const { return bursActive_; }

    protected:
        std::unique_ptr<SuccessorGenerator> makeSuccessorGenerator() override;
        std::uint64_t generatorDistanceQueries() const override;
        void applyPreset(bool paper) override;

    private:
        BurPrimitives::Options burOptions_;
        const BurPrimitives *burs_{nullptr};
        bool bursActive_{false};
        bool warnedNoClearance_{false};
    };
}  // namespace burstar
