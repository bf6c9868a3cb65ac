#include "burstar/planners/bur_arastar.h"

#include <cmath>
#include <string>

#include <ompl/util/Exception.h>

#include "strict_params.h"

namespace burstar
{
    BurARAstar::BurARAstar(const ompl::base::SpaceInformationPtr &si) : ARAStarPlanner(si, "BurARAstar")
    {
        declareParam<double>("d_crit", this, &BurARAstar::setCriticalDistance, &BurARAstar::getCriticalDistance,
                             "0.:0.005:0.2");
        planner_params::declareWholeNumber<int>(
            *this, "spine_iterations", [this](int iterations) { setSpineIterations(iterations); },
            [this] { return getSpineIterations(); }, 0, "0:1:10");
        planner_params::declareTrueFalse(
            *this, "link_profile", [this](bool enabled) { setLinkProfile(enabled); },
            [this] { return getLinkProfile(); });
        planner_params::declareTrueFalse(
            *this, "intermediate_nodes", [this](bool enabled) { setIntermediateNodes(enabled); },
            [this] { return getIntermediateNodes(); });
        planner_params::declareWholeNumber<int>(
            *this, "bur_layers", [this](int layers) { setBurLayers(layers); }, [this] { return getBurLayers(); },
            1, "1:1:10");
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

    void BurARAstar::setBurLayers(int layers)
    {
        if (layers < 1 || layers > BurPrimitives::kMaxLayers)
            throw ompl::Exception(getName() + ": bur_layers: expected 1 (the paper's bur) to " +
                                  std::to_string(BurPrimitives::kMaxLayers) + " (layers of a generalized bur), got " +
                                  std::to_string(layers));
        burOptions_.layers = layers;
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
        burOptions_.layers = 1;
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
        if (burOptions_.layers > 1 && !burs->layered() && !warnedNoLayers_)
        {
            OMPL_WARN("%s: bur_layers = %d needs a ClearanceProvider that makes a ClearanceBound (as burstar's "
                      "ClearanceValidityChecker does); with this checker every spine has one layer",
                      getName().c_str(), burOptions_.layers);
            warnedNoLayers_ = true;
        }
        return burs;
    }

    std::uint64_t BurARAstar::generatorDistanceQueries() const
    {
        return burs_ ? burs_->distanceQueries() : 0;
    }
}  // namespace burstar
