#include "burstar/planners/bur_arastar.h"

#include <cmath>

#include <ompl/util/Exception.h>

namespace burstar
{
    BurARAstar::BurARAstar(const ompl::base::SpaceInformationPtr &si) : ARAStarPlanner(si, "BurARAstar")
    {
        declareParam<double>("d_crit", this, &BurARAstar::setCriticalDistance, &BurARAstar::getCriticalDistance,
                             "0.:0.005:0.2");
        declareParam<int>("spine_iterations", this, &BurARAstar::setSpineIterations,
                          &BurARAstar::getSpineIterations, "0:1:10");
        declareParam<bool>("link_profile", this, &BurARAstar::setLinkProfile, &BurARAstar::getLinkProfile, "0,1");
        declareParam<bool>("intermediate_nodes", this, &BurARAstar::setIntermediateNodes,
                           &BurARAstar::getIntermediateNodes, "0,1");
        declareParam<double>("clearance_offset", this, &BurARAstar::setClearanceOffset,
                             &BurARAstar::getClearanceOffset, "0.:0.005:0.1");
    }

    void BurARAstar::setCriticalDistance(double metres)
    {
        if (!(metres >= 0.0) || !std::isfinite(metres))
            throw ompl::Exception(getName() + ": d_crit: expected a finite distance >= 0 (metres)");
        burOptions_.criticalDistance = metres;
    }

    void BurARAstar::setSpineIterations(int iterations)
    {
        if (iterations < 0)
            throw ompl::Exception(getName() + ": spine_iterations: expected 0 (closed-form limit) or more");
        burOptions_.spineIterations = iterations;
    }

    void BurARAstar::setClearanceOffset(double metres)
    {
        if (!(metres >= 0.0) || !std::isfinite(metres))
            throw ompl::Exception(getName() + ": clearance_offset: expected a finite distance >= 0 (metres)");
        burOptions_.clearanceOffset = metres;
    }

    void BurARAstar::applyPreset(bool paper)
    {
        burOptions_.clearanceOffset = paper ? 0.02 : 0.0;
        burOptions_.spineIterations = 1;
        burOptions_.linkProfile = false;
        burOptions_.intermediateNodes = false;
    }

    std::unique_ptr<SuccessorGenerator> BurARAstar::makeSuccessorGenerator()
    {
        const auto *provider = dynamic_cast<const ClearanceProvider *>(si_->getStateValidityChecker().get());
        bursActive_ = provider != nullptr;
        burs_ = nullptr;
        if (!provider)
        {
            if (!warnedNoClearance_)
                OMPL_WARN("%s: the validity checker gives no clearance (it does not implement "
                          "burstar::ClearanceProvider): planning with fixed primitives only, as LatticeARAstar",
                          getName().c_str());
            warnedNoClearance_ = true;
            return std::make_unique<FixedPrimitives>();
        }
        auto burs = std::make_unique<BurPrimitives>(si_, *provider, jointMap(), burOptions_);
        burs_ = burs.get();
        return burs;
    }

    std::uint64_t BurARAstar::generatorDistanceQueries() const
    {
        return burs_ ? burs_->distanceQueries() : 0;
    }
}  // namespace burstar
