#include "burstar/planners/bur_arastar.h"

#include <cmath>
#include <string>

#include <ompl/util/Exception.h>

#include "burstar/collision/skeleton_radii.h"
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
        declareParam<std::string>("radii", this, &BurARAstar::setRadii, &BurARAstar::getRadii, "axis,authors");
        declareParam<std::string>("spine_limit", this, &BurARAstar::setSpineLimit, &BurARAstar::getSpineLimit,
                                  "joint_limits,pi");
        declareParam<std::string>("spine_floor", this, &BurARAstar::setSpineFloor, &BurARAstar::getSpineFloor,
                                  "strict,authors");
        planner_params::declareTrueFalse(
            *this, "fallback_prefix", [this](bool enabled) { setFallbackPrefix(enabled); },
            [this] { return getFallbackPrefix(); });
        declareParam<std::string>("spine_end", this, &BurARAstar::setSpineEnd, &BurARAstar::getSpineEnd,
                                  "floored,raw");
        declareParam<double>("spine_unit", this, &BurARAstar::setSpineUnit, &BurARAstar::getSpineUnit,
                             "0.:0.01:0.5");
    }

    void BurARAstar::setRadii(const std::string &radii)
    {
        if (radii != "axis" && radii != "authors")
            throw ompl::Exception(getName() + ": radii: expected 'axis' or 'authors', got '" + radii + "'");
        skeletonRadii_ = radii == "authors";
    }

    void BurARAstar::setSpineLimit(const std::string &limit)
    {
        if (limit != "joint_limits" && limit != "pi")
            throw ompl::Exception(getName() + ": spine_limit: expected 'joint_limits' or 'pi', got '" + limit + "'");
        burOptions_.spineLimit =
            limit == "pi" ? BurPrimitives::SpineLimit::Pi : BurPrimitives::SpineLimit::JointLimits;
    }

    std::string BurARAstar::getSpineLimit() const
    {
        return burOptions_.spineLimit == BurPrimitives::SpineLimit::Pi ? "pi" : "joint_limits";
    }

    void BurARAstar::setSpineFloor(const std::string &floor)
    {
        if (floor != "strict" && floor != "authors")
            throw ompl::Exception(getName() + ": spine_floor: expected 'strict' or 'authors', got '" + floor + "'");
        burOptions_.authorsFloor = floor == "authors";
    }

    void BurARAstar::setSpineEnd(const std::string &end)
    {
        if (end != "floored" && end != "raw")
            throw ompl::Exception(getName() + ": spine_end: expected 'floored' or 'raw', got '" + end + "'");
        burOptions_.spineEnd = end == "raw" ? BurPrimitives::SpineEnd::Raw : BurPrimitives::SpineEnd::Floored;
    }

    std::string BurARAstar::getSpineEnd() const
    {
        return burOptions_.spineEnd == BurPrimitives::SpineEnd::Raw ? "raw" : "floored";
    }

    void BurARAstar::setSpineUnit(double radians)
    {
        if (!(radians >= 0.0) || !std::isfinite(radians))
            throw ompl::Exception(getName() + ": spine_unit: expected a finite length >= 0 (radians; 0 = the "
                                              "primitive length)");
        burOptions_.spineUnit = radians;
    }

    void BurARAstar::checkRuleAndLattice() const
    {
        const bool offGrid = burOptions_.spineEnd == BurPrimitives::SpineEnd::Raw ||
                             (burOptions_.spineUnit > 0.0 && burOptions_.spineUnit != getPrimitiveLength());
        if (offGrid && getLattice() != "first_state")
            throw ompl::Exception(getName() + ": spine_end = raw and a spine_unit other than the primitive length "
                                              "make moves off the lattice's grid: they need lattice = first_state");
    }

    void BurARAstar::setup()
    {
        checkRuleAndLattice();
        ARAStarPlanner::setup();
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

    void BurARAstar::applyPreset(const std::string &preset)
    {
        // The authors' one-voxel correction of their distance field, applied to burstar's exact distances too
        // in the paper preset.
        const bool authors = preset == "authors";
        burOptions_.clearanceOffset = preset != "default" ? 0.02 : 0.0;
        burOptions_.spineIterations = 1;
        burOptions_.linkProfile = false;
        burOptions_.intermediateNodes = false;
        burOptions_.layers = 1;
        setGoalConnectionFirst(false);
        skeletonRadii_ = authors;
        burOptions_.spineLimit = authors ? BurPrimitives::SpineLimit::Pi : BurPrimitives::SpineLimit::JointLimits;
        burOptions_.authorsFloor = authors;
        burOptions_.fallbackPrefix = !authors;
        burOptions_.spineEnd = BurPrimitives::SpineEnd::Floored;
        burOptions_.spineUnit = 0.0;
    }

    std::unique_ptr<SuccessorGenerator> BurARAstar::makeSuccessorGenerator()
    {
        checkRuleAndLattice();
        const ompl::base::SpaceInformationPtr &si = searchSpaceInformation();
        const auto *provider = dynamic_cast<const ClearanceProvider *>(si->getStateValidityChecker().get());
        bursActive_ = provider != nullptr;
        burs_ = nullptr;
        radiiProvider_.reset();
        if (!provider)
        {
            if (!warnedNoClearance_)
                OMPL_WARN("%s: the validity checker gives no clearance (it does not implement "
                          "burstar::ClearanceProvider): planning with fixed primitives only, as LatticeARAstar",
                          getName().c_str());
            warnedNoClearance_ = true;
            return std::make_unique<FixedPrimitives>();
        }
        if (skeletonRadii_)
        {
            if (!searchRobot())
                throw ompl::Exception(getName() + ": radii = authors needs burstar's validity checker (its robot)");
            radiiProvider_ = std::make_unique<SkeletonRadiiProvider>(*provider, searchRobot(), si->getStateSpace());
            provider = radiiProvider_.get();
        }
        auto burs = std::make_unique<BurPrimitives>(si, *provider, jointMap(), burOptions_);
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
