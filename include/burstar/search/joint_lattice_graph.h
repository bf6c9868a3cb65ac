#pragma once

#include <cstdint>
#include <functional>
#include <vector>

#include <ompl/base/SpaceInformation.h>

#include "burstar/problem/joint_vector.h"
#include "burstar/search/lattice.h"
#include "burstar/search/search_graph.h"
#include "burstar/search/successor_generator.h"

namespace burstar
{
    /// How edges are priced.
    enum class EdgeCost
    {
        /// Joint-space Euclidean distance in radians (the paper's text); the default.
        Euclidean,
        /// The authors' code: 10 per degree of L1 motion on a 1-degree lattice of the joint range.
        AuthorsL1
    };

    /// The search graph of both ARA* planners: a JointLattice whose moves come from a SuccessorGenerator, edges
    /// checked through the space information's motion validator unless certified, and a goal connection from
    /// every expanded state: a checked straight motion to each goal target.
    ///
    /// Goal states are off-grid states of their own. With one exact goal the goal state is the search's goal;
    /// with several targets, or a goal region whose lattice states count as goals, a terminal state joined to
    /// them by zero-cost edges is.
    class JointLatticeGraph : public SearchGraph
    {
    public:
        struct Options
        {
            double resolution{0.1};  ///< lattice spacing, radians
            /// Lattice spacing of the dimensions that are positions of a rigid body (JointVectorMap::
            /// isTranslation), in the problem's length unit; 0: 2% of the largest extent of their bounds.
            /// Distances (edge costs, the heuristic) count such a step as one `resolution` step.
            double translationResolution{0.0};
            bool goalConnection{true};
            /// The authors' fixed-primitive planner tries the goal connection before the primitives, their bur
            /// planner after them; the order only decides ties.
            bool goalConnectionFirst{false};
            EdgeCost edgeCost{EdgeCost::Euclidean};
            /// AnchoredGrid: burstar's lattice. FirstState: the authors' (JointLattice::Identity::FirstState,
            /// 1-degree key cells); edges are then checked from a state's values to where the move ends, a
            /// move that ends exactly at a goal target reaches it, and a successful goal connection also makes
            /// the goal's key cell, as SMPL does.
            JointLattice::Identity lattice{JointLattice::Identity::AnchoredGrid};
            /// Lazy edges: fallback and fixed primitives, goal connections and guide rejoins not yet known are
            /// given unchecked (Successor::pending) and checked in edgeValid() when the search needs them.
            /// Certified spines need no check either way.
            bool lazyEdges{false};
        };

        JointLatticeGraph(ompl::base::SpaceInformationPtr si, const JointVectorMap &map,
                          SuccessorGenerator &generator);
        ~JointLatticeGraph() override;
        JointLatticeGraph(const JointLatticeGraph &) = delete;
        JointLatticeGraph &operator=(const JointLatticeGraph &) = delete;

        /// Lays a new lattice at start; goals are the goal-connection targets. inGoalRegion, when set, makes
        /// every lattice state it accepts a goal too.
        void reset(const double *start, const std::vector<std::vector<double>> &goals, const Options &options,
                   std::function<bool(const double *)> inGoalRegion = {});

        /// Adds a known collision-free path from the start to the first goal target (an experience, Phillips et
        /// al. 2012): its waypoints become states joined in order, and every grid state within snapRadius of a
        /// waypoint may connect to it by a checked motion, so the search can follow the path, leave it and
        /// rejoin it. path.front() must be the start and path.back() the first goal target.
        void setGuide(const std::vector<std::vector<double>> &path, double snapRadius);

        StateId startState() const override { return 0; }
        StateId goalState() const override { return goal_; }
        std::size_t stateCount() const override { return lattice_.size(); }
        void successors(StateId state, std::vector<Successor> &out) override;
        bool edgeValid(StateId from, StateId to, EdgeToken token) override;
        void prefetch(StateId state) const override;

        const JointLattice &lattice() const { return lattice_; }
        const std::vector<StateId> &goalTargets() const { return targets_; }
        /// The joint values of goalTargets()[t], contiguous for the heuristic's loop.
        const double *targetValues(std::size_t t) const { return targetValues_.data() + t * lattice_.dimension(); }
        bool isTerminal(StateId state) const { return state == terminal_; }

        /// Joint-space Euclidean distance, the shorter way round for wrapping joints, a rigid body's position
        /// counted in units of Options::translationResolution / Options::resolution.
        double distance(const double *a, const double *b) const;
        double edgeCost(StateId from, StateId to) const;

        std::uint64_t edgeChecks() const { return edgeChecks_; }

    private:
        double edgeCost(const double *from, const double *to) const;
        // distance()'s term of joint j.
        double squaredTerm(const double *a, const double *b, std::size_t j) const;
        // edgeCost of a move of `joint` by successors() from the state whose values are q, which ends at `end`
        // (JointLattice::target() when it was made).
        double moveCost(const double *q, StateId from, StateId to, std::size_t joint, const double *end) const;
        bool motionValid(const double *from, const double *to);
        // The same between two states, their values taken into the edge buffers.
        bool motionValid(StateId from, StateId to);
        // end: where the move ends (the target's values on an anchored grid, bit for bit; the authors' lattice
        // checks to there rather than to the values the target keeps).
        // q: from's values.
        bool primitiveValid(const double *q, StateId from, StateId to, const Move &move, const double *end);
        bool keepsFirstState() const { return options_.lattice == JointLattice::Identity::FirstState; }
        // Lazy edges assume states are their cells' values: the authors' lattice checks every edge at once.
        bool lazy() const { return options_.lazyEdges && !keepsFirstState(); }
        // The goal target a move ends exactly at, or kNoState (the authors' goal test on every successor).
        StateId targetAt(const double *values) const;
        // q: the values of the state being expanded.
        void connectToGoals(const double *q, StateId state, std::vector<Successor> &out);
        void followGuide(const double *q, StateId state, std::vector<Successor> &out);
        bool isGuide(StateId state) const { return state >= firstGuide_ && state - firstGuide_ < guideCount_; }
        // Lazy edges: each gives the edge checked when its answer is already known, pending otherwise.
        void pushLazyPrimitive(const double *q, StateId from, StateId to, const Move &move, const double *end,
                               std::vector<Successor> &out);
        void connectToGoalsLazily(const double *q, StateId state, std::vector<Successor> &out);
        void pushLazyRejoin(StateId from, StateId waypoint, std::vector<Successor> &out);
        /// The primitive cache's entry of a single-cell move from a state: 0 unknown, 1 valid, 2 blocked.
        unsigned knownPrimitive(StateId from, unsigned forward);
        /// Keeps a single-cell move's certified prefix for its pending edge; false if another one is kept there.
        bool keepPrefix(StateId from, const Move &move);

        ompl::base::SpaceInformationPtr si_;
        const JointVectorMap &map_;
        SuccessorGenerator &generator_;
        Options options_;
        JointLattice lattice_;
        std::vector<StateId> targets_;
        std::vector<double> targetValues_;  ///< per target, its values (targetValues())
        StateId firstGuide_{kNoState};  ///< guide waypoints are the states firstGuide_ .. firstGuide_ + count - 1
        std::size_t guideCount_{0};
        double snapRadius_{0.0};
        StateId terminal_{kNoState};
        StateId goal_{kNoState};
        std::function<bool(const double *)> inGoalRegion_;
        /// Per state and goal target, 0 = not tried, 1 = valid, 2 = blocked: a state is expanded again in
        /// later ARA* iterations, and its goal connection need not be checked again.
        GrowArray<std::uint8_t> connection_;
        /// Per state, two bits per single-cell move (+j0, -j0, +j1, ...): known valid, known blocked. A move
        /// checked from one end is known at the other end too, and states are expanded again in later
        /// iterations. Only for up to 32 joints.
        GrowArray<std::uint64_t> primitiveKnown_;
        std::vector<double> degreeSpacing_;  ///< EdgeCost::AuthorsL1 cell size per joint
        std::vector<double> weight_;         ///< per joint, what distance() multiplies its difference by
        std::vector<Move> moves_;
        std::vector<StateId> moveTargets_;  ///< per move of moves_: its state, or kNoState
        std::vector<double> moveEnds_;      ///< per move of moves_: where it ends (JointLattice::target())
        ompl::base::State *from_;
        ompl::base::State *to_;
        double *fromValues_{nullptr};  ///< from_'s and to_'s values when the space is a plain RealVectorStateSpace
        double *toValues_{nullptr};
        std::vector<double> prefixEnd_;
        /// Values of states the lattice computes rather than keeps (JointLattice::values): the state being
        /// expanded's, and two for edges between states given by id.
        std::vector<double> expandedValues_;
        mutable std::vector<double> edgeFromValues_, edgeToValues_;
        /// A copy of the values insertState() is given: it may move the lattice's own values while it inserts.
        std::vector<double> insertedValues_;
        /// Lazy edges: per state, 0 or 1 + the offset in prefixes_ of its single-cell moves' certified prefixes
        /// (+j0, -j0, +j1, ...; NaN where none is kept), which pending edges out of it refer to. A kept prefix is
        /// never changed, so a pending edge is checked as the move that made it.
        GrowArray<std::uint32_t> prefixBlock_;
        GrowArray<double> prefixes_;
        /// Lazy edges: per state, whether its guide rejoin is known (the bits of connection_).
        GrowArray<std::uint8_t> rejoinKnown_;
        std::uint64_t edgeChecks_{0};
    };

    /// h = scale * (Euclidean joint distance to the nearest goal target); 0 at the terminal state. scale 1 is
    /// admissible for EdgeCost::Euclidean. The paper preset uses the authors' floor(1000 * distance), which
    /// over-estimates their 573-per-radian costs 1.75 times.
    class JointDistanceHeuristic : public Heuristic
    {
    public:
        JointDistanceHeuristic(const JointLatticeGraph &graph, double scale = 1.0, bool truncate = false)
          : graph_(graph), scale_(scale), truncate_(truncate)
        {
        }
        double costToGo(StateId state) override;

    private:
        const JointLatticeGraph &graph_;
        double scale_;
        bool truncate_;
        std::vector<double> values_;  ///< the state's, where the lattice computes them
    };
}  // namespace burstar
