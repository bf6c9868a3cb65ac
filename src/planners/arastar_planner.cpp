#include "burstar/planners/arastar_planner.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include <boost/math/constants/constants.hpp>
#include <ompl/base/goals/GoalSampleableRegion.h>
#include <ompl/base/goals/GoalState.h>
#include <ompl/base/objectives/PathLengthOptimizationObjective.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/util/Exception.h>

#include "strict_params.h"

namespace ob = ompl::base;
namespace og = ompl::geometric;

namespace burstar
{
    namespace
    {
        constexpr double kInf = std::numeric_limits<double>::infinity();
        constexpr double kDegree = boost::math::constants::pi<double>() / 180.0;
        // docs/results.md ("Lazy edges") measures both.
        constexpr bool kLazyEdgesByDefault = true;
        // Distance reports of the guide kept through clear() per tree (one to two kilobytes each for a 7-DoF arm).
        constexpr std::size_t kGuideReportsKept = 1024;

        std::string toString(double value)
        {
            if (std::isinf(value))
                return "inf";
            return ompl::toString(value);
        }

        double secondsSince(std::chrono::steady_clock::time_point start)
        {
            return std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
        }
    }  // namespace

    ARAStarPlanner::ARAStarPlanner(const ob::SpaceInformationPtr &si, const std::string &name)
      : ob::Planner(si, name), planningTime_(kInf), repairTime_(kInf), bestCost_(kInf)
    {
        specs_.recognizedGoal = ob::GOAL_SAMPLEABLE_REGION;
        specs_.approximateSolutions = false;
        specs_.optimizingPaths = true;
        specs_.canReportIntermediateSolutions = true;
        specs_.directed = true;

        graphOptions_.resolution = 8.0 * kDegree;
        graphOptions_.lazyEdges = kLazyEdgesByDefault;

        declareParam<std::string>("preset", this, &ARAStarPlanner::setPreset, &ARAStarPlanner::getPreset,
                                  "default,paper,authors");
        declareParam<double>("epsilon", this, &ARAStarPlanner::setEpsilon, &ARAStarPlanner::getEpsilon,
                             "1.:1.:100.");
        declareParam<double>("delta_epsilon", this, &ARAStarPlanner::setDeltaEpsilon,
                             &ARAStarPlanner::getDeltaEpsilon, "0.1:0.1:10.");
        declareParam<double>("primitive_length", this, &ARAStarPlanner::setPrimitiveLength,
                             &ARAStarPlanner::getPrimitiveLength, "0.01:0.01:0.5");
        declareParam<double>("translation_step", this, &ARAStarPlanner::setTranslationStep,
                             &ARAStarPlanner::getTranslationStep, "0.:0.01:100.");
        declareParam<double>("planning_time", this, &ARAStarPlanner::setPlanningTime,
                             &ARAStarPlanner::getPlanningTime, "0.1:0.1:600.");
        declareParam<double>("repair_time", this, &ARAStarPlanner::setRepairTime, &ARAStarPlanner::getRepairTime,
                             "0.:0.1:600.");
        planner_params::declareTrueFalse(
            *this, "goal_connection", [this](bool enabled) { setGoalConnection(enabled); },
            [this] { return getGoalConnection(); });
        planner_params::declareTrueFalse(
            *this, "lazy_edges", [this](bool enabled) { setLazyEdges(enabled); }, [this] { return getLazyEdges(); });
        planner_params::declareWholeNumber<unsigned int>(
            *this, "goal_samples", [this](unsigned int count) { setGoalSamples(count); },
            [this] { return getGoalSamples(); }, 1u, "1:1:100");
        declareParam<std::string>("heuristic", this, &ARAStarPlanner::setHeuristic, &ARAStarPlanner::getHeuristic,
                                  "joint,experience");
        declareParam<double>("experience_weight", this, &ARAStarPlanner::setExperienceWeight,
                             &ARAStarPlanner::getExperienceWeight, "1.:0.5:10.");
        declareParam<double>("guide_time", this, &ARAStarPlanner::setGuideTime, &ARAStarPlanner::getGuideTime,
                             "0.1:0.1:600.");
        planner_params::declareWholeNumber<unsigned int>(
            *this, "guide_spines", [this](unsigned int spines) { setGuideSpines(spines); },
            [this] { return getGuideSpines(); }, 1u, "1:1:64");
        planner_params::declareWholeNumber<unsigned int>(
            *this, "guide_shortcuts", [this](unsigned int attempts) { setGuideShortcuts(attempts); },
            [this] { return getGuideShortcuts(); }, 0u, "0:10:1000");
        planner_params::declareTrueFalse(
            *this, "guide_corners", [this](bool enabled) { setGuideCorners(enabled); },
            [this] { return getGuideCorners(); });
        planner_params::declareTrueFalse(
            *this, "publish_guide", [this](bool enabled) { setPublishGuide(enabled); },
            [this] { return getPublishGuide(); });
        planner_params::declareWholeNumber<unsigned int>(
            *this, "seed", [this](unsigned int seed) { setSeed(seed); }, [this] { return getSeed(); }, 0u);
        planner_params::declareWholeNumber<unsigned long>(
            *this, "max_states", [this](unsigned long count) { setMaxStates(count); },
            [this] { return getMaxStates(); }, 0ul);
        declareEmulationParams();

        addPlannerProgressProperty("best cost REAL", [this] { return toString(bestCost_.load()); });
        addPlannerProgressProperty("epsilon REAL", [this] { return toString(epsilon_.load()); });
        addPlannerProgressProperty("expansions INTEGER", [this] { return std::to_string(expansions_.load()); });
        addPlannerProgressProperty("iterations INTEGER", [this] { return std::to_string(iterations_.load()); });
        addPlannerProgressProperty("distance queries INTEGER",
                                   [this] { return std::to_string(distanceQueries_.load()); });
        addPlannerProgressProperty("collision checks INTEGER",
                                   [this] { return std::to_string(collisionChecks_.load()); });
    }

    ARAStarPlanner::~ARAStarPlanner()
    {
        releaseSearch();
        if (goalScratch_)
            si_->freeState(goalScratch_);
    }

    void ARAStarPlanner::releaseSearch()
    {
        search_.reset();
        heuristic_.reset();
        repairHeuristic_.reset();
        graph_.reset();
        generator_.reset();
    }

    void ARAStarPlanner::setEpsilon(double epsilon)
    {
        if (!(epsilon >= 1.0) || !std::isfinite(epsilon))
            throw ompl::Exception(getName() + ": epsilon: expected a finite number >= 1, got " + toString(epsilon));
        searchOptions_.initialEpsilon = epsilon;
    }

    void ARAStarPlanner::setDeltaEpsilon(double step)
    {
        if (!(step > 0.0) || !std::isfinite(step))
            throw ompl::Exception(getName() + ": delta_epsilon: expected a finite number > 0, got " + toString(step));
        searchOptions_.epsilonStep = step;
    }

    void ARAStarPlanner::setPrimitiveLength(double radians)
    {
        if (!(radians > 0.0) || !std::isfinite(radians))
            throw ompl::Exception(getName() + ": primitive_length: expected a finite length > 0 (radians), got " +
                                  toString(radians));
        graphOptions_.resolution = radians;
    }

    void ARAStarPlanner::setTranslationStep(double length)
    {
        if (!(length >= 0.0) || !std::isfinite(length))
            throw ompl::Exception(getName() + ": translation_step: expected a finite length >= 0 (0: 2% of the "
                                  "largest extent of the position bounds), got " + toString(length));
        graphOptions_.translationResolution = length;
    }

    void ARAStarPlanner::setPlanningTime(double seconds)
    {
        if (!(seconds > 0.0))
            throw ompl::Exception(getName() + ": planning_time: expected seconds > 0 (inf = unbounded), got " +
                                  toString(seconds));
        planningTime_ = seconds;
    }

    void ARAStarPlanner::setRepairTime(double seconds)
    {
        if (!(seconds >= 0.0))
            throw ompl::Exception(getName() + ": repair_time: expected seconds >= 0 (0 = stop at the first "
                                              "solution, inf = unbounded), got " + toString(seconds));
        repairTime_ = seconds;
    }

    void ARAStarPlanner::setGoalSamples(unsigned int count)
    {
        if (count == 0)
            throw ompl::Exception(getName() + ": goal_samples: expected at least 1");
        goalSamples_ = count;
    }

    void ARAStarPlanner::setHeuristic(const std::string &name)
    {
        if (name != "joint" && name != "experience")
            throw ompl::Exception(getName() + ": heuristic: expected 'joint' or 'experience', got '" + name + "'");
        useExperience_ = name == "experience";
    }

    void ARAStarPlanner::setExperienceWeight(double weight)
    {
        if (!(weight >= 1.0) || !std::isfinite(weight))
            throw ompl::Exception(getName() + ": experience_weight: expected a finite number >= 1, got " +
                                  toString(weight));
        experienceWeight_ = weight;
    }

    void ARAStarPlanner::setGuideTime(double seconds)
    {
        if (!(seconds > 0.0))
            throw ompl::Exception(getName() + ": guide_time: expected seconds > 0 (inf: until the solve stops), got " +
                                  toString(seconds));
        guideTimeLimit_ = seconds;
    }

    void ARAStarPlanner::setGuideSpines(unsigned int spines)
    {
        if (spines < 1 || spines > 64)
            throw ompl::Exception(getName() + ": guide_spines: expected a whole number from 1 to 64, got " +
                                  std::to_string(spines));
        guideSpines_ = spines;
    }

    void ARAStarPlanner::setGuideShortcuts(unsigned int attempts)
    {
        if (attempts > 100000)
            throw ompl::Exception(getName() + ": guide_shortcuts: expected a whole number from 0 to 100000, got " +
                                  std::to_string(attempts));
        guideShortcuts_ = attempts;
    }

    void ARAStarPlanner::setPreset(const std::string &preset)
    {
        if (preset != "default" && preset != "paper" && preset != "authors")
            throw ompl::Exception(getName() + ": preset: expected 'default', 'paper' or 'authors', got '" + preset +
                                  "'");
        // paper: the authors' search on burstar's geometry; authors: their collision model and lattice too.
        const bool paper = preset != "default";
        const bool authors = preset == "authors";
        preset_ = preset;
        setCosts(paper ? "authors" : "euclidean");
        setTies(paper ? "smpl" : "smaller_h");
        graphOptions_.lazyEdges = !paper && kLazyEdgesByDefault;
        if (paper)
            useExperience_ = false;
        setIncons(authors ? "smpl" : "once");
        graphOptions_.lattice = authors ? JointLattice::Identity::FirstState : JointLattice::Identity::AnchoredGrid;
        collision_.voxel = authors;
        collision_.waypointEdges = authors;
        collision_.piLimits = authors;
        collision_.baseRadius = 0.0;
        applyPreset(preset);
    }

    void ARAStarPlanner::setup()
    {
        Planner::setup();
        map_ = std::make_unique<JointVectorMap>(si_->getStateSpace());
        forgetSearch();
        ensureSearchSpace();
        if (pdef_)
            takeObjective();
        else
            setup_ = false;
    }

    void ARAStarPlanner::clear()
    {
        Planner::clear();
        forgetSearch();
        // The guide's memory stays for the next solve, up to a few megabytes of it: made anew, a 2-DoF guide's
        // trees and reports cost a tenth of its solve in allocation.
        if (guideTree_)
            guideTree_->trim(kGuideReportsKept);
    }

    void ARAStarPlanner::forgetSearch()
    {
        releaseSearch();
        searchStarted_ = false;
        iterationSolved_ = false;
        bestPath_.reset();
        queryGoal_.reset();
        queryProblem_.reset();
        queryStart_.clear();
        queryGoalState_.clear();
        firstSolutionTime_ = 0.0;
        firstSolutionExpansions_ = 0;
        searchSolutionTime_ = -1.0;
        searchSolutionExpansions_ = 0;
        guide_.clear();
        guideStatistics_ = GuideTree::Statistics();
        exhausted_ = false;
        memoryLimitHit_ = false;
        guideTime_ = 0.0;
        guideWaypoints_ = 0;
        experienceWeightUsed_ = 0.0;
        experienceActive_ = false;
        bestCost_ = kInf;
        epsilon_ = 0.0;
        expansions_ = 0;
        iterations_ = 0;
        distanceQueries_ = 0;
        collisionChecks_ = 0;
        latticeStates_ = 0;
    }

    void ARAStarPlanner::takeObjective()
    {
        // Read at every solve, as the problem definition's objective (or its threshold) may change in between.
        if (pdef_->hasOptimizationObjective())
            opt_ = pdef_->getOptimizationObjective();
        else
        {
            opt_ = std::make_shared<ob::PathLengthOptimizationObjective>(si_);
            pdef_->setOptimizationObjective(opt_);
        }
        if (bestPath_)
            bestCost_.store(bestPath_->cost(opt_).value());
    }

    bool ARAStarPlanner::queryChanged() const
    {
        if (pdef_->getGoal() != queryGoal_)
            return true;
        if (queryGoal_->hasType(ob::GOAL_STATE) &&
            map_->toVector(queryGoal_->as<ob::GoalState>()->getState()) != queryGoalState_)
            return true;
        for (unsigned int i = 0; i < pdef_->getStartStateCount(); ++i)
            if (map_->toVector(pdef_->getStartState(i)) == queryStart_)
                return false;
        return true;
    }

    void ARAStarPlanner::startNewQuery()
    {
        // OMPL's planners pick up added start and goal states through pis_ but keep the ones they already have,
        // so that a start replaced on the same problem definition goes unnoticed without clear() or clearQuery().
        // The lattice is anchored at one start and searched towards one goal: another query is another search.
        OMPL_WARN("%s: the start or goal changed since the last solve() without clear(): starting a new search",
                  getName().c_str());
        if (queryProblem_.lock() == pdef_ && pdef_->getSolutionCount() > 0)
        {
            // What the problem definition holds answers the previous query; left there, getSolutionPath() could
            // return a path from the old start after this call says EXACT_SOLUTION.
            OMPL_WARN("%s: removing the %u solution path(s) of the previous query from the problem definition",
                      getName().c_str(), (unsigned int)pdef_->getSolutionCount());
            pdef_->clearSolutionPaths();
        }
        clear();
    }

    ob::PlannerStatus ARAStarPlanner::startSearch(const ob::PlannerTerminationCondition &ptc)
    {
        const ob::State *start = pis_.nextStart();
        if (!start)
        {
            OMPL_ERROR("%s: the start state is invalid or out of bounds", getName().c_str());
            return ob::PlannerStatus::INVALID_START;
        }
        if (pis_.nextStart())
            OMPL_WARN("%s: several start states given; planning from the first", getName().c_str());

        const ob::GoalPtr &goal = pdef_->getGoal();
        if (!goal || !goal->hasType(ob::GOAL_SAMPLEABLE_REGION))
        {
            OMPL_ERROR("%s: unrecognized goal type: a GoalState or a GoalSampleableRegion is needed",
                       getName().c_str());
            return ob::PlannerStatus::UNRECOGNIZED_GOAL_TYPE;
        }
        std::vector<std::vector<double>> targets;
        const unsigned int wanted = goal->hasType(ob::GOAL_STATE) ? 1u : goalSamples_;
        // Only the first target of a region is worth waiting for. Once a region has run out of samples (GoalStates
        // with fewer valid states than goal_samples), waiting for more would hold the search until ptc; further
        // targets are therefore taken without waiting, a bounded number of tries, each of which may hit an
        // invalid sample. An exact goal state is either valid or not: it is never waited for.
        const unsigned int tries = 4 * wanted;
        for (unsigned int attempt = 0; targets.size() < wanted && attempt < tries; ++attempt)
        {
            const bool wait = targets.empty() && !goal->hasType(ob::GOAL_STATE);
            const ob::State *g = wait ? pis_.nextGoal(ptc) : pis_.nextGoal();
            if (g)
                targets.push_back(map_->toVector(g));
            else if (targets.empty())
                break;
        }
        if (targets.empty())
        {
            OMPL_ERROR("%s: no valid goal state", getName().c_str());
            return ob::PlannerStatus::INVALID_GOAL;
        }
        if (ptc())
        {
            // Nothing is built (a guide path cut short now would weaken the whole search); the next solve() reads
            // the start and goal again.
            pis_.restart();
            OMPL_INFORM("%s: the termination condition is already true: no search started", getName().c_str());
            return ob::PlannerStatus::TIMEOUT;
        }

        std::function<bool(const double *)> inRegion;
        if (!goal->hasType(ob::GOAL_STATE))
        {
            // Lattice states inside a goal region are goals themselves.
            if (!goalScratch_)
                goalScratch_ = si_->allocState();
            inRegion = [this, region = goal.get()](const double *q) {
                map_->fromVector(q, goalScratch_);
                return region->isSatisfied(goalScratch_);
            };
        }

        startValues_ = map_->toVector(start);
        targets_ = std::move(targets);
        inRegion_ = std::move(inRegion);
        // Made here rather than in setup() so that parameters changed between solves take effect.
        ensureSearchSpace();
        generator_ = makeSuccessorGenerator();
        guideTime_ = 0.0;
        guideWaypoints_ = 0;
        experienceWeightUsed_ = 0.0;
        experienceActive_ = false;
        guide_.clear();
        guideStatistics_ = GuideTree::Statistics();
        if (useExperience_)
        {
            const auto started = std::chrono::steady_clock::now();
            const double limit = std::min(planningTime_, guideTimeLimit_);
            const auto stop = [&] { return ptc() || secondsSince(started) >= limit; };
            GuideTree::Options options;
            options.spines = guideSpines_;
            options.cutCorners = guideCorners_;
            options.shortcutAttempts = guideShortcuts_;
            if (guideTree_ && guideTree_->serves(searchSi_, *searchMap_))
                guideTree_->reset(seed_, options);
            else
                guideTree_ = std::make_unique<GuideTree>(searchSi_, *searchMap_, seed_, options);
            guide_ = guideTree_->solve(startValues_, targets_.front(), stop);
            guideStatistics_ = guideTree_->statistics();
            guideTime_ = secondsSince(started);
            if (guide_.empty())
                OMPL_WARN("%s: no guide path found in %.3f s: using the joint-distance heuristic",
                          getName().c_str(), guideTime_);
        }
        searchStarted_ = true;
        queryProblem_ = pdef_;
        queryGoal_ = goal;
        queryStart_ = startValues_;
        if (goal->hasType(ob::GOAL_STATE))
            queryGoalState_ = map_->toVector(goal->as<ob::GoalState>()->getState());
        return ob::PlannerStatus::UNKNOWN;
    }

    void ARAStarPlanner::buildSearch()
    {
        graph_ = std::make_unique<JointLatticeGraph>(searchSi_, *searchMap_, *generator_);
        graph_->reset(startValues_.data(), targets_, graphOptions_, inRegion_);
        heuristic_.reset();
        if (!guide_.empty())
        {
            const auto dense = densifyPath(*graph_, guide_, graphOptions_.resolution);
            graph_->setGuide(dense, 2.0 * graphOptions_.resolution);
            auto experience = std::make_unique<ExperienceHeuristic>(*graph_, dense, experienceWeight_,
                                                                    graphOptions_.resolution);
            guideWaypoints_ = experience->waypoints();
            experienceWeightUsed_ = experience->weight();
            experienceActive_ = true;
            heuristic_ = std::move(experience);
        }
        repairHeuristic_ = std::make_unique<JointDistanceHeuristic>(*graph_, heuristicScale_, truncateHeuristic_);
        if (!heuristic_)
            heuristic_ = std::make_unique<JointDistanceHeuristic>(*graph_, heuristicScale_, truncateHeuristic_);
        search_ = std::make_unique<ARAStar>(*graph_, *heuristic_);
        search_->recordExpansions(recordExpansions_);
        search_->reset(searchOptions_);
    }

    void ARAStarPlanner::updateProgress()
    {
        if (!search_)
            return;
        epsilon_.store(search_->epsilon(), std::memory_order_relaxed);
        expansions_.store(search_->expansions(), std::memory_order_relaxed);
        iterations_.store(search_->iterations(), std::memory_order_relaxed);
        distanceQueries_.store(generatorDistanceQueries(), std::memory_order_relaxed);
        collisionChecks_.store(graph_->edgeChecks(), std::memory_order_relaxed);
        latticeStates_ = graph_->stateCount();
    }

    bool ARAStarPlanner::heuristicAdmissible() const
    {
        // The joint distance never exceeds the Euclidean edge cost; the paper's scaled heuristic over-estimates
        // its L1 costs.
        return graphOptions_.edgeCost == EdgeCost::Euclidean && heuristicScale_ <= 1.0;
    }

    bool ARAStarPlanner::latticeOptimal() const
    {
        return bestPath_ && search_ && search_->finished() && !experienceActive_ && heuristicAdmissible() &&
               searchOptions_.finalEpsilon <= 1.0;
    }

    bool ARAStarPlanner::objectiveSatisfied() const
    {
        return bestPath_ && opt_->isSatisfied(bestPath_->cost(opt_));
    }

    std::shared_ptr<og::PathGeometric>
    ARAStarPlanner::pathThrough(const std::vector<std::vector<double>> &waypoints) const
    {
        auto path = std::make_shared<og::PathGeometric>(si_);
        ob::State *state = si_->allocState();
        for (const std::vector<double> &values : waypoints)
        {
            map_->fromVector(values.data(), state);
            if (collision_.piLimits)
                si_->enforceBounds(state);  // a state the authors' +-pi admits, up to 1e-4 beyond the bounds
            path->append(state);
        }
        si_->freeState(state);
        return path;
    }

    std::shared_ptr<og::PathGeometric> ARAStarPlanner::searchPath() const
    {
        std::vector<StateId> ids = search_->path();
        ids.erase(std::remove_if(ids.begin(), ids.end(), [this](StateId id) { return graph_->isTerminal(id); }),
                  ids.end());
        return pathThrough(latticeValues(ids));
    }

    std::vector<std::vector<double>> ARAStarPlanner::latticeValues(const std::vector<StateId> &ids) const
    {
        const JointLattice &lattice = graph_->lattice();
        std::vector<std::vector<double>> values;
        values.reserve(ids.size());
        for (const StateId id : ids)
        {
            values.emplace_back(lattice.dimension());
            lattice.copyValues(id, values.back().data());
        }
        return values;
    }

    std::shared_ptr<og::PathGeometric> ARAStarPlanner::guidePath() const
    {
        return pathThrough(guide_);
    }

    void ARAStarPlanner::offerGuide(std::chrono::steady_clock::time_point started)
    {
        // The guide is a collision-free path to the goal (every edge certified or checked).
        firstSolutionTime_ = secondsSince(started);
        firstSolutionExpansions_ = search_ ? search_->expansions() : 0;
        offerPath(guidePath());
    }

    void ARAStarPlanner::offerPath(const std::shared_ptr<og::PathGeometric> &path)
    {
        // ARA*'s own cost falls with every iteration; the objective's need not follow it (the paper's L1 edge
        // cost, or an objective other than path length), and a worse path is never published.
        const ob::Cost cost = path->cost(opt_);
        if (bestPath_ && !opt_->isCostBetterThan(cost, bestPath_->cost(opt_)))
            return;
        bestPath_ = path;
        bestCost_.store(cost.value());
        addSolution(cost);
        if (const auto &callback = pdef_->getIntermediateSolutionCallback())
        {
            // Start to goal, both included (OMPL's planners differ here; see docs/api.md).
            std::vector<const ob::State *> view(path->getStates().begin(), path->getStates().end());
            callback(this, view, cost);
        }
    }

    void ARAStarPlanner::addSolution(const ob::Cost &cost)
    {
        ob::PlannerSolution solution(bestPath_);
        solution.setPlannerName(getName());
        solution.setOptimized(opt_, cost, opt_->isSatisfied(cost));
        pdef_->addSolutionPath(solution);
    }

    void ARAStarPlanner::publishBest()
    {
        // The caller may have cleared the solutions, or changed the cost threshold, since the path was added.
        const ob::Cost cost = bestPath_->cost(opt_);
        const bool satisfied = opt_->isSatisfied(cost);
        for (const ob::PlannerSolution &solution : pdef_->getSolutions())
            if (solution.path_ == bestPath_ && solution.optimized_ == satisfied)
                return;
        addSolution(cost);
    }

    ob::PlannerStatus ARAStarPlanner::solve(const ob::PlannerTerminationCondition &ptc)
    {
        checkValidity();
        takeObjective();
        const auto started = std::chrono::steady_clock::now();
        if (searchStarted_ && queryChanged())
            startNewQuery();
        if (!searchStarted_)
        {
            const ob::PlannerStatus status = startSearch(ptc);
            if (status != ob::PlannerStatus::UNKNOWN)
                return status;
        }
        if (publishGuide_ && !guide_.empty() && !bestPath_)
            offerGuide(started);
        // The lattice, its heuristic and ARA* are made only once they are needed: a run that stops at the guide
        // path never pays for them.
        const bool searchWanted = !bestPath_ || (repairTime_ > 0.0 && !objectiveSatisfied());
        if (!search_ && searchWanted)
            buildSearch();
        if (search_ && !exhausted_)
            continueSearch(ptc, started);
        if (!bestPath_ && !guide_.empty())
            // publish_guide = 0 and the search found nothing: a run that found a guide never ends without a path.
            offerGuide(started);

        if (memoryLimitHit_)
            OMPL_WARN("%s: memory limit: stopped at max_states = %lu lattice states", getName().c_str(), maxStates_);
        updateProgress();
        // printf's %g, not toString: the arguments are made even when the log level drops the line, and a string
        // stream's number costs thousands of instructions and cache lines a short solve needs.
        if (search_)
            OMPL_INFORM("%s: %lu expansions, %lu states, epsilon %g, cost %g%s", getName().c_str(),
                        (unsigned long)search_->expansions(), (unsigned long)graph_->stateCount(),
                        search_->epsilon(), bestCost_.load(), latticeOptimal() ? " (optimal in the lattice)" : "");
        else
            OMPL_INFORM("%s: the guide path, cost %g (no search run)", getName().c_str(), bestCost_.load());
        if (!bestPath_)
            return ob::PlannerStatus::TIMEOUT;
        publishBest();
        return ob::PlannerStatus::EXACT_SOLUTION;
    }

    void ARAStarPlanner::continueSearch(const ob::PlannerTerminationCondition &ptc,
                                        std::chrono::steady_clock::time_point started)
    {
        const auto stop = [&]() {
            updateProgress();
            if (ptc())
                return true;
            if (graph_->stateCount() > maxStates_)
            {
                memoryLimitHit_ = true;
                return true;
            }
            return secondsSince(started) >= (bestPath_ ? repairTime_ : planningTime_);
        };

        // Stops when the objective is satisfied, when the lattice optimum is reached, when repair_time is 0 once a
        // path is known, or at stop(); called again, it goes on where it stopped.
        while (!objectiveSatisfied())
        {
            if (iterationSolved_)
            {
                if ((search_->finished() && !experienceActive_) || repairTime_ == 0.0)
                    return;
                if (experienceActive_)
                {
                    // The experience heuristic found the first path fast but is not admissible: the repair
                    // iterations, down to eps = 1, run on the joint-distance heuristic.
                    experienceActive_ = false;
                    search_->replaceHeuristic(*repairHeuristic_);
                }
                search_->nextIteration();
                iterationSolved_ = false;
                if (stop())
                    return;
            }
            const ARAStar::Outcome outcome = search_->search(stop);
            updateProgress();
            if (outcome == ARAStar::Outcome::Interrupted)
                return;
            if (outcome == ARAStar::Outcome::Exhausted)
            {
                exhausted_ = true;
                if (!bestPath_)
                    OMPL_INFORM("%s: the lattice holds no path to the goal (%lu states); try a shorter "
                                "primitive_length", getName().c_str(), (unsigned long)graph_->stateCount());
                return;
            }
            if (searchSolutionTime_ < 0.0)
            {
                searchSolutionTime_ = secondsSince(started);
                searchSolutionExpansions_ = search_->expansions();
            }
            if (!bestPath_)
            {
                firstSolutionTime_ = secondsSince(started);
                firstSolutionExpansions_ = search_->expansions();
            }
            offerPath(searchPath());
            iterationSolved_ = true;
        }
    }

    void ARAStarPlanner::getPlannerData(ob::PlannerData &data) const
    {
        Planner::getPlannerData(data);
        data.properties["first solution time REAL"] = bestPath_ ? toString(firstSolutionTime_) : "inf";
        data.properties["first solution expansions INTEGER"] =
            bestPath_ ? std::to_string(firstSolutionExpansions_) : "";
        data.properties["final expansions INTEGER"] = std::to_string(expansions_.load());
        data.properties["final epsilon REAL"] = toString(epsilon_.load());
        data.properties["lattice states INTEGER"] = std::to_string(latticeStates_);
        data.properties["guide path time REAL"] = toString(guideTime_);
        data.properties["guide waypoints INTEGER"] = std::to_string(guideWaypoints_);
        data.properties["guide distance queries INTEGER"] = std::to_string(guideStatistics_.distanceQueries);
        data.properties["guide spines INTEGER"] = std::to_string(guideStatistics_.spines);
        data.properties["search first solution time REAL"] =
            searchSolutionTime_ >= 0.0 ? toString(searchSolutionTime_) : "inf";
        data.properties["search first solution expansions INTEGER"] =
            searchSolutionTime_ >= 0.0 ? std::to_string(searchSolutionExpansions_) : "";
        data.properties["experience weight REAL"] = toString(experienceWeightUsed_);
        data.properties["search exhausted BOOLEAN"] = exhausted_ ? "1" : "0";
        data.properties["memory limit reached BOOLEAN"] = memoryLimitHit_ ? "1" : "0";
        data.properties["lattice optimal BOOLEAN"] = latticeOptimal() ? "1" : "0";
    }

    std::vector<std::vector<double>> ARAStarPlanner::expansionSequence() const
    {
        if (!search_ || !graph_)
            return {};
        return latticeValues(search_->expansionSequence());
    }

    std::vector<std::vector<double>> ARAStarPlanner::expandedStates() const
    {
        if (!search_ || !graph_)
            return {};
        return latticeValues(search_->expansionOrder());
    }
}  // namespace burstar
