#pragma once

#include <atomic>
#include <chrono>
#include <functional>
#include <limits>
#include <memory>
#include <string>
#include <vector>

#include <ompl/base/Planner.h>
#include <ompl/geometric/PathGeometric.h>

#include "burstar/problem/joint_vector.h"
#include "burstar/robot/robot_model.h"
#include "burstar/search/arastar.h"
#include "burstar/search/experience.h"
#include "burstar/search/guide_tree.h"
#include "burstar/search/joint_lattice_graph.h"

namespace burstar
{
    /// What BurARAstar and LatticeARAstar share: ARA* over a joint-space lattice with a goal connection at
    /// every expansion, its parameters, progress properties and OMPL plumbing. Subclasses decide only how
    /// successors are made (makeSuccessorGenerator).
    ///
    /// Parameters (declareParam): epsilon, delta_epsilon, primitive_length [rad], planning_time and
    /// repair_time [s, measured from the start of solve; repair_time 0 stops at the first solution; both
    /// unbounded by default], goal_connection, goal_samples (targets drawn from a sampleable goal region),
    /// max_states (a memory budget), lazy_edges (check an edge when the search reaches a state through it, not
    /// when it is made; off with lattice = first_state), preset ("default", "paper" or "authors"), and the pieces
    /// of the emulation of the authors' implementation, each switchable on its own: costs, ties, incons,
    /// goal_connection_first, lattice, limits, clearance_model, edge_check, base_radius, voxel_size,
    /// voxel_max_distance, workspace.
    ///
    /// The anytime contract, as OMPL's RRTstar and BITstar keep it: every solve() that returns EXACT_SOLUTION
    /// leaves the best path found in the problem definition (published again when the caller cleared the
    /// solutions), marked optimized when the objective's cost threshold is met (opt->isSatisfied). A solve()
    /// without clear() goes on with the same search and never publishes a worse path; it returns as soon as the
    /// threshold is met, and otherwise repairs until epsilon reaches its final value or the termination condition
    /// holds. A start or goal changed on the problem definition starts a new search and takes the previous
    /// query's paths out of it. clearQuery() is clear(): the lattice and the search are anchored at the start and
    /// made for the goal, so nothing carries over.
    class ARAStarPlanner : public ompl::base::Planner
    {
    public:
        ~ARAStarPlanner() override;

        void setup() override;
        void clear() override;
        using ompl::base::Planner::solve;
        ompl::base::PlannerStatus solve(const ompl::base::PlannerTerminationCondition &ptc) override;
        void getPlannerData(ompl::base::PlannerData &data) const override;

        void setEpsilon(double epsilon);
        double getEpsilon() const { return searchOptions_.initialEpsilon; }
        void setDeltaEpsilon(double step);
        double getDeltaEpsilon() const { return searchOptions_.epsilonStep; }
        void setPrimitiveLength(double radians);
        double getPrimitiveLength() const { return graphOptions_.resolution; }
        /// The lattice step of a rigid body's position (SE2, SE3), in the problem's length unit; 0 (the
        /// default): 2% of the largest extent of the position bounds. primitive_length is the rotation step.
        void setTranslationStep(double length);
        double getTranslationStep() const { return graphOptions_.translationResolution; }
        void setPlanningTime(double seconds);
        double getPlanningTime() const { return planningTime_; }
        void setRepairTime(double seconds);
        double getRepairTime() const { return repairTime_; }
        void setGoalConnection(bool enabled) { graphOptions_.goalConnection = enabled; }
        bool getGoalConnection() const { return graphOptions_.goalConnection; }
        /// Lazy edges (Lazy Weighted A*): primitive edges, goal connections and guide rejoins are checked when the
        /// search is about to reach a state through them, not when they are made. false: every edge is checked as
        /// it is made (the paper's search, and its expansion counts).
        void setLazyEdges(bool enabled) { graphOptions_.lazyEdges = enabled; }
        bool getLazyEdges() const { return graphOptions_.lazyEdges; }
        void setGoalSamples(unsigned int count);
        unsigned int getGoalSamples() const { return goalSamples_; }
        void setMaxStates(unsigned long count) { maxStates_ = count; }
        unsigned long getMaxStates() const { return maxStates_; }
        /// "joint": Euclidean joint distance to the goal (the paper's). "experience": first find a guide path
        /// with a quick bidirectional tree, then use it as an experience graph (ExperienceHeuristic).
        void setHeuristic(const std::string &name);
        std::string getHeuristic() const { return useExperience_ ? "experience" : "joint"; }
        void setExperienceWeight(double weight);
        double getExperienceWeight() const { return experienceWeight_; }
        /// Seconds the guide path may take before the search goes on with the joint-distance heuristic.
        void setGuideTime(double seconds);
        double getGuideTime() const { return guideTimeLimit_; }
        /// Spines per bur of the guide tree (GuideTree::Options::spines), 1 to 64: more explore more per distance
        /// query and grow larger trees.
        void setGuideSpines(unsigned int spines);
        unsigned int getGuideSpines() const { return guideSpines_; }
        /// Random shortcut attempts on the guide path (GuideTree::Options::shortcutAttempts), 0 to 100,000; 0: none.
        void setGuideShortcuts(unsigned int attempts);
        unsigned int getGuideShortcuts() const { return guideShortcuts_; }
        /// Whether the guide path's corners are cut after its shortcuts (GuideTree::Options::cutCorners; true by
        /// default): shorter guides for a few more checks.
        void setGuideCorners(bool enabled) { guideCorners_ = enabled; }
        bool getGuideCorners() const { return guideCorners_; }
        /// true (the default): the guide path is the first solution, published as soon as it is found.
        /// false: the first solution is the search's own; the guide is published only when a run would
        /// otherwise end without a solution (time up, memory limit, lattice exhausted).
        void setPublishGuide(bool publish) { publishGuide_ = publish; }
        bool getPublishGuide() const { return publishGuide_; }
        void setSeed(unsigned int seed) { seed_ = seed; }
        unsigned int getSeed() const { return seed_; }
        /// "paper" follows the authors' search (integer costs, their heuristic, SMPL's ties) on burstar's exact
        /// geometry; "authors" emulates their whole implementation (also their voxel distance field, waypoint
        /// edge checks, radii, lattice and spine rules); "default" is burstar's own behaviour. docs/algorithm.md
        /// lists every difference. Setting a preset resets the parameters it covers, so set it first.
        void setPreset(const std::string &preset);
        std::string getPreset() const { return preset_; }

        // The emulation of the authors' implementation, piece by piece (docs/algorithm.md).
        /// "euclidean": edge costs in radians, h the joint distance. "authors": 10 per degree of L1 joint motion
        /// on a 1-degree grid, h = floor(1000 * joint distance), keys g + floor(eps * h).
        void setCosts(const std::string &costs);
        std::string getCosts() const;
        /// "smaller_h": among equal keys the smaller h first. "smpl": keys alone, SMPL's heap rules.
        void setTies(const std::string &ties);
        std::string getTies() const;
        /// How states improved after their expansion re-enter OPEN: "once" (each once, appended), or "smpl" as
        /// the authors' SMPL code does (ARAStar::Options::smplIncons).
        void setIncons(const std::string &incons);
        std::string getIncons() const { return searchOptions_.smplIncons ? "smpl" : "once"; }
        /// Try the goal connection before the successor moves (the authors' fixed-primitive planner) rather
        /// than after them (their bur planner, burstar's default); the order only decides ties.
        void setGoalConnectionFirst(bool first) { graphOptions_.goalConnectionFirst = first; }
        bool getGoalConnectionFirst() const { return graphOptions_.goalConnectionFirst; }
        /// "anchored": burstar's grid anchored at the start. "first_state": the authors' 1-degree key cells,
        /// each keeping the first continuous state that reached it (JointLattice::Identity::FirstState).
        void setLattice(const std::string &lattice);
        std::string getLattice() const;
        /// "exact": the problem's validity checker. "voxel": the authors' voxel distance field
        /// (VoxelClearanceChecker), for the search's state checks, edge checks and clearance alike.
        void setClearanceModel(const std::string &model);
        std::string getClearanceModel() const { return collision_.voxel ? "voxel" : "exact"; }
        /// "joint": the problem's motion validator (edge_resolution). "waypoint": the authors' checks every
        /// 0.05 m of sphere motion (WaypointMotionValidator).
        void setEdgeCheck(const std::string &check);
        std::string getEdgeCheck() const { return collision_.waypointEdges ? "waypoint" : "joint"; }
        /// "bounds": joints move within the state space's bounds. "pi": a bound within 1e-4 of +-pi is taken as
        /// +-pi itself, as the authors' bur planner does (it checks |q| <= pi where their fixed-primitive planner
        /// checks the URDF's +-3.14159); published paths are clamped to the bounds (by at most 1e-4).
        void setLimits(const std::string &limits);
        std::string getLimits() const { return collision_.piLimits ? "pi" : "bounds"; }
        /// Metres: the radius of the spheres on links no joint moves (the base); 0 keeps the robot's own.
        void setBaseRadius(double metres);
        double getBaseRadius() const { return collision_.baseRadius; }
        /// The voxel field's cell side and distance cap, metres.
        void setVoxelSize(double metres);
        double getVoxelSize() const { return collision_.voxelSize; }
        void setVoxelMaxDistance(double metres);
        double getVoxelMaxDistance() const { return collision_.voxelMaxDistance; }
        /// The box the voxel field covers, "min_x,min_y,min_z,max_x,max_y,max_z" in the robot's root frame
        /// (a MoveIt request's workspace_parameters); "" (the default): the box of everything the robot can
        /// reach, grown by voxel_max_distance, so that the field's border never counts.
        void setWorkspace(const std::string &box);
        /// The same from six numbers (a PlanRequest's workspace), or none.
        void setWorkspace(const std::vector<double> &box);
        std::string getWorkspace() const;

        /// Results of the last solve, also reported as planner-data properties.
        double firstSolutionTime() const { return firstSolutionTime_; }
        std::uint64_t firstSolutionExpansions() const { return firstSolutionExpansions_; }
        /// With the experience heuristic the first solution is the guide path itself, published as soon as it
        /// is found (0 expansions); these tell when the search found its own (searchSolutionTime() < 0: not yet).
        double searchSolutionTime() const { return searchSolutionTime_; }
        std::uint64_t searchSolutionExpansions() const { return searchSolutionExpansions_; }
        /// Seconds the last guide path took (0 without the experience heuristic).
        double guidePathTime() const { return guideTime_; }
        /// The guide's figures: distance queries, spines, nodes (GuideTree::Statistics).
        const GuideTree::Statistics &guideStatistics() const { return guideStatistics_; }
        std::uint64_t expansions() const { return expansions_.load(); }
        /// States of the lattice when the last solve stopped (the planner's memory grows with them).
        std::size_t latticeStates() const { return latticeStates_; }
        /// Lazy edges the search had the graph check (ARAStar::pendingChecks), 0 without lazy edges.
        std::uint64_t pendingChecks() const { return search_ ? search_->pendingChecks() : 0; }
        double currentEpsilon() const { return epsilon_.load(); }
        double bestCost() const { return bestCost_.load(); }
        bool searchExhausted() const { return exhausted_; }
        /// The last iteration ran at the final epsilon (1 by default) on an admissible heuristic: the path is the
        /// cheapest in the lattice. Not OMPL's "optimized", which means the objective's threshold is met.
        bool latticeOptimal() const;
        bool memoryLimitReached() const { return memoryLimitHit_; }

        /// Expanded states in order of first expansion (joint values), recorded when record is set before
        /// solve; for pictures of the search.
        void recordExpansions(bool record) { recordExpansions_ = record; }
        std::vector<std::vector<double>> expandedStates() const;
        /// Every expansion in order, re-expansions of later iterations included (recorded as expandedStates).
        std::vector<std::vector<double>> expansionSequence() const;

    protected:
        ARAStarPlanner(const ompl::base::SpaceInformationPtr &si, const std::string &name);

        /// Called at the start of every new search, once the space is known to be a joint space.
        virtual std::unique_ptr<SuccessorGenerator> makeSuccessorGenerator() = 0;
        /// Distance queries made by the generator so far (0 for generators that make none).
        virtual std::uint64_t generatorDistanceQueries() const { return 0; }
        /// Applies the preset ("default", "paper" or "authors") to the subclass's own parameters.
        virtual void applyPreset(const std::string &preset) { (void)preset; }

        /// The joint vectors of the search's states (searchSpaceInformation()'s space; the problem's bounds, or
        /// wider with limits = pi).
        const JointVectorMap &jointMap() const { return *searchMap_; }
        /// The space information the search checks states and edges in: the problem's, or one of the planner's
        /// own on the same state space when clearance_model, edge_check or base_radius say so. Valid from the
        /// start of a search.
        const ompl::base::SpaceInformationPtr &searchSpaceInformation() const { return searchSi_; }
        /// The robot of the search's validity checker when it is one of burstar's (null otherwise).
        const std::shared_ptr<const RobotModel> &searchRobot() const { return searchRobot_; }

    private:
        /// How the search checks collisions: the collision parameters, and the space information made for them.
        struct CollisionSettings
        {
            bool voxel{false};
            bool waypointEdges{false};
            bool piLimits{false};
            double baseRadius{0.0};
            double voxelSize{0.02};
            double voxelMaxDistance{1.0};
            std::vector<double> workspace;  ///< min xyz, max xyz; empty: the robot's reach
            bool operator==(const CollisionSettings &o) const
            {
                return voxel == o.voxel && waypointEdges == o.waypointEdges && piLimits == o.piLimits &&
                       baseRadius == o.baseRadius &&
                       voxelSize == o.voxelSize && voxelMaxDistance == o.voxelMaxDistance &&
                       workspace == o.workspace;
            }
        };
        void declareEmulationParams();
        /// Makes searchSi_ (and searchRobot_) for the collision settings, unless made for them already.
        void ensureSearchSpace();

        /// Start and goal targets, the successor generator and the guide path: what every run needs.
        ompl::base::PlannerStatus startSearch(const ompl::base::PlannerTerminationCondition &ptc);
        /// The lattice graph, its heuristics and ARA*: made only for a run that searches.
        void buildSearch();
        void continueSearch(const ompl::base::PlannerTerminationCondition &ptc,
                            std::chrono::steady_clock::time_point started);
        /// An OMPL path through joint vectors of the search's space, each brought within the problem's bounds.
        std::shared_ptr<ompl::geometric::PathGeometric>
        pathThrough(const std::vector<std::vector<double>> &waypoints) const;
        /// The joint values of these lattice states.
        std::vector<std::vector<double>> latticeValues(const std::vector<StateId> &ids) const;
        /// The search's path and the guide's, as OMPL paths.
        std::shared_ptr<ompl::geometric::PathGeometric> searchPath() const;
        std::shared_ptr<ompl::geometric::PathGeometric> guidePath() const;
        /// Kept and published if it is better than the best so far by the objective.
        void offerPath(const std::shared_ptr<ompl::geometric::PathGeometric> &path);
        /// The guide as the first solution, at `started`'s clock.
        void offerGuide(std::chrono::steady_clock::time_point started);
        void addSolution(const ompl::base::Cost &cost);
        /// Adds the best path to the problem definition unless it holds it already, with its current flag.
        void publishBest();
        void takeObjective();
        bool objectiveSatisfied() const;
        bool heuristicAdmissible() const;
        /// Whether the problem definition's start or goal differs from those the search was made for.
        bool queryChanged() const;
        /// A new search for a changed start or goal; the previous query's paths leave the problem definition.
        void startNewQuery();
        void forgetSearch();
        void updateProgress();
        void releaseSearch();

        ARAStar::Options searchOptions_;
        JointLatticeGraph::Options graphOptions_;
        double heuristicScale_{1.0};
        bool truncateHeuristic_{false};
        double planningTime_;
        double repairTime_;
        unsigned int goalSamples_{1};
        unsigned long maxStates_{50'000'000};
        std::string preset_{"default"};
        bool recordExpansions_{false};
        bool useExperience_{true};
        bool publishGuide_{true};
        double experienceWeight_{5.0};
        unsigned int seed_{1};
        double guideTimeLimit_{std::numeric_limits<double>::infinity()};  ///< guide_time; inf: until the solve stops
        unsigned int guideSpines_{GuideTree::Options().spines};  ///< guide_spines
        bool guideCorners_{GuideTree::Options().cutCorners};      ///< guide_corners
        unsigned int guideShortcuts_{GuideTree::Options().shortcutAttempts};  ///< guide_shortcuts
        double guideTime_{0.0};
        std::size_t guideWaypoints_{0};
        double experienceWeightUsed_{0.0};  ///< ε_E of the last guide, raised from experienceWeight_ if needed
        bool experienceActive_{false};  ///< the current iteration runs on the experience heuristic

        CollisionSettings collision_;
        CollisionSettings searchSiSettings_;  ///< what searchSi_ was made for
        ompl::base::SpaceInformationPtr searchSi_;
        std::shared_ptr<const RobotModel> searchRobot_;
        std::unique_ptr<JointVectorMap> searchMap_;  ///< joint vectors of searchSi_'s states

        std::unique_ptr<JointVectorMap> map_;
        std::unique_ptr<SuccessorGenerator> generator_;
        std::unique_ptr<JointLatticeGraph> graph_;
        std::unique_ptr<Heuristic> heuristic_;
        /// With the experience heuristic, the admissible joint-distance heuristic that takes over once the first
        /// solution is found, so that the repair iterations converge to the lattice optimum.
        std::unique_ptr<JointDistanceHeuristic> repairHeuristic_;
        std::unique_ptr<ARAStar> search_;
        ompl::base::OptimizationObjectivePtr opt_;
        bool searchStarted_{false};
        bool iterationSolved_{false};  ///< the current iteration has succeeded: nextIteration() comes next
        // The query the search answers.
        std::weak_ptr<const ompl::base::ProblemDefinition> queryProblem_;
        ompl::base::GoalPtr queryGoal_;
        std::vector<double> queryStart_;
        std::vector<double> queryGoalState_;  ///< a GoalState's state, which can change in place
        std::vector<double> startValues_;
        std::vector<std::vector<double>> targets_;
        std::function<bool(const double *)> inRegion_;
        ompl::base::State *goalScratch_{nullptr};  ///< for goal-region tests of lattice states
        std::size_t latticeStates_{0};

        double firstSolutionTime_{0.0};
        std::uint64_t firstSolutionExpansions_{0};
        double searchSolutionTime_{-1.0};  ///< < 0 until the search itself finds a path
        std::uint64_t searchSolutionExpansions_{0};
        std::vector<std::vector<double>> guide_;  ///< the last guide path (empty: none)
        /// The guide's planner, kept with the trees it grew until clear() (which frees most of their memory and
        /// keeps the rest for the next solve): freeing them is not a solve's work.
        std::unique_ptr<GuideTree> guideTree_;
        GuideTree::Statistics guideStatistics_;
        ompl::base::PathPtr bestPath_;  ///< the best path of this query by the objective, null before one
        bool exhausted_{false};
        bool memoryLimitHit_{false};

        // Read by the benchmark's progress thread while solve runs.
        std::atomic<double> bestCost_;
        std::atomic<double> epsilon_{0.0};
        std::atomic<std::uint64_t> expansions_{0};
        std::atomic<std::uint64_t> iterations_{0};
        std::atomic<std::uint64_t> distanceQueries_{0};
        std::atomic<std::uint64_t> collisionChecks_{0};
    };
}  // namespace burstar
