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
    /// clearance_offset [m], and the pieces of the authors' bur rule (docs/algorithm.md): radii, spine_limit,
    /// spine_floor, fallback_prefix, spine_end, spine_unit [rad].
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

        /// "axis": the checker's enclosing radii (distances to the joint axes). "authors": their planar skeleton
        /// radii (SkeletonRadii).
        void setRadii(const std::string &radii);
        std::string getRadii() const { return skeletonRadii_ ? "authors" : "axis"; }
        /// "joint_limits" or "pi" (the authors'): how far a spine may reach.
        void setSpineLimit(const std::string &limit);
        std::string getSpineLimit() const;
        /// "strict": ceil(L / delta) - 1 whole moves; "authors": floor((L + 1e-7) / delta), L < delta falls back.
        void setSpineFloor(const std::string &floor);
        std::string getSpineFloor() const { return burOptions_.authorsFloor ? "authors" : "strict"; }
        /// Check a fallback primitive only beyond what the bur still certifies (1) or whole (0, the authors').
        void setFallbackPrefix(bool enabled) { burOptions_.fallbackPrefix = enabled; }
        bool getFallbackPrefix() const { return burOptions_.fallbackPrefix; }
        /// "floored": one successor at the spine's end cut to whole moves; "raw": at the spine's end itself (an
        /// older version of the authors' code; needs lattice = first_state).
        void setSpineEnd(const std::string &end);
        std::string getSpineEnd() const;
        /// Radians the spines and fallbacks move in; 0 = the primitive length (an older version of the authors'
        /// code hard-coded 8 degrees; another length needs lattice = first_state).
        void setSpineUnit(double radians);
        double getSpineUnit() const { return burOptions_.spineUnit; }

        void setup() override;

        /// False when the validity checker gives no clearance and the planner runs on fixed primitives.
        bool usesBurs() const { return bursActive_; }
        /// The successor generator of the last solve (null before one, or without burs): its counters.
        const BurPrimitives *burPrimitives() const { return burs_; }

    protected:
        std::unique_ptr<SuccessorGenerator> makeSuccessorGenerator() override;
        std::uint64_t generatorDistanceQueries() const override;
        void applyPreset(const std::string &preset) override;

    private:
        /// Throws when the bur rule needs a lattice that keeps continuous states and the lattice does not.
        void checkRuleAndLattice() const;

        BurPrimitives::Options burOptions_;
        bool skeletonRadii_{false};
        std::unique_ptr<ClearanceProvider> radiiProvider_;  ///< the checker with SkeletonRadii, radii = authors
        const BurPrimitives *burs_{nullptr};
        bool bursActive_{false};
        bool warnedNoClearance_{false};
        bool warnedNoLayers_{false};
    };
}  // namespace burstar
