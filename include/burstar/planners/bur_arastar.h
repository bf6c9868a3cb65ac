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
    /// limit), link_profile, intermediate_nodes, bur_layers (1 = the paper; k > 1 = generalized burs),
    /// clearance_offset [m].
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
        /// 1: the paper's single-layer spines; k > 1: generalized burs of up to k layers (k <= 100).
        void setBurLayers(int layers);
        int getBurLayers() const { return burOptions_.layers; }
        void setClearanceOffset(double metres);
        double getClearanceOffset() const { return burOptions_.clearanceOffset; }

        /// False when the validity checker gives no clearance and the planner runs on fixed primitives.
        bool usesBurs() const { return bursActive_; }
        /// The successor generator of the last solve (null before one, or without burs): its counters.
        const BurPrimitives *burPrimitives() const { return burs_; }

    protected:
        std::unique_ptr<SuccessorGenerator> makeSuccessorGenerator() override;
        std::uint64_t generatorDistanceQueries() const override;
        void applyPreset(bool paper) override;

    private:
        BurPrimitives::Options burOptions_;
        const BurPrimitives *burs_{nullptr};
        bool bursActive_{false};
        bool warnedNoClearance_{false};
        bool warnedNoLayers_{false};
    };
}  // namespace burstar
