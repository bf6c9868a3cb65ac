#pragma once

#include <cstdint>
#include <functional>
#include <limits>
#include <memory>
#include <random>
#include <vector>

#include <ompl/base/SpaceInformation.h>

#include "burstar/collision/clearance_provider.h"
#include "burstar/problem/joint_vector.h"

namespace burstar
{
    class SpineCertificate;

    /// The planner of the guide path: RRT-Connect's two trees (Kuffner and LaValle), grown with burs where the
    /// space information's validity checker is a ClearanceProvider that gives its JointCoupling (Lacevic's
    /// RBT-Connect). A node as far from the world as burs pay (Options::criticalDistance, queryCost) grows a
    /// whole bur from one distance query: spines towards the random sample and towards random states around it,
    /// each as long as the query certifies (SpineCertificate), so no spine is edge-checked. The other tree
    /// connects by spines towards the new node, one distance query each. Nodes nearer the world, and every node
    /// without a provider, grow by RRT-Connect's steps, checked by the motion validator; with a provider, lazily:
    /// taken on their coarse states, and checked (certified by spines from both ends as far as they reach, from
    /// any clearance, the rest by the motion validator) only if still on the path after its shortcuts, which are
    /// taken and checked the same way. Nearest neighbours come from OMPL's GNAT. Every edge of the returned path
    /// is thus certified or checked.
    ///
    /// Deterministic for a given seed: every random draw comes from one generator in a fixed order, and the
    /// nearest-neighbour answers are exact.
    class GuideTree
    {
    public:
        struct Options
        {
            /// d_crit [m]: nodes nearer the world grow by checked steps. Burs grow only where they pay, too: from a
            /// clearance of at least queryCost * lazySpacing * (one motion-validator step) * (the robot's reach, its
            /// largest joint radius at the start), where a bur's spines (about clearance / reach rad) advance
            /// farther per query than lazy steps do for what the query costs.
            double criticalDistance{0.03};
            /// What one distance query costs in state checks. burstar's checker: 1.7 on the 2-DoF arm (callgrind
            /// instructions), 3.1 on the 7-DoF arm and 4.7 on the Panda (micro-benchmarks Clearance and
            /// StateCheck); the low end taken (docs/results.md, "Where burs pay").
            double queryCost{2.0};
            /// Spines per bur: the one towards the sample and one towards a random state. More explore more per
            /// distance query but grow the trees that every nearest-neighbour query searches; 2 measured fastest
            /// on the paper's scenarios and on MotionBenchMaker's (docs/results.md, "Spines per bur").
            unsigned int spines{2};
            double spineReach{3.141592653589793};  ///< a spine's target lies at most this far (rad)
            /// Extensions in one connect attempt where burs are grown (RRT-Connect's checked connect has no limit).
            unsigned int connectSteps{50};
            std::size_t maxIterations{200000};
            unsigned int shortcutAttempts{100};
            /// After the shortcuts, each corner of the path replaced by the chord between points halfway (else a
            /// quarter of the way) along its two edges, where that chord is free.
            bool cutCorners{true};
            bool useBurs{true};  ///< false: the checked RRT-Connect tree even where burs could be grown
            /// Certifying a motion by spines from both ends: at most this many further spines (each a distance
            /// query) per end, and none once a spine was shorter than walkMinimum (rad). What the walks leave is
            /// certified from its middles (a query at the middle of a piece longer than 2 walkMinimum, spines both
            /// ways, kept if one reaches walkMinimum), and the rest checked.
            unsigned int walkSpines{4};
            double walkMinimum{0.035};
            /// A shortcut is taken, and a corner cut tried, only if the motion validator's states of its first
            /// probeLevels bisection levels (2^probeLevels - 1 states) are free: a blocked one costs a few state
            /// checks, not the distance queries and checks that make sure of a free one.
            unsigned int probeLevels{3};
            /// Where burs are grown, a checked step is taken on its end state and its bisection states down to
            /// this many motion-validator steps apart, and checked in full only if its path needs it. Sparser
            /// coarse states check less per step but miss more thin obstacles, and each one missed on the trees'
            /// path costs a round of shortcuts; 16, 8, 4 and 2 measured in that order of speed on the paper's
            /// scenarios and the Panda (docs/results.md), 8 taken.
            double lazySpacing{8.0};
        };

        struct Statistics
        {
            bool burs{false};  ///< whether burs were grown (a provider with a usable coupling)
            std::size_t iterations{0};
            std::size_t nodes{0};
            std::size_t distanceQueries{0};
            std::size_t burCount{0};
            std::size_t spines{0};  ///< certified spines added as edges
            double spineLength{0.0};  ///< their total length (rad)
            std::size_t checkedSteps{0};
            std::size_t lazySteps{0};    ///< steps taken on their end and coarse states, checked later if needed
            std::size_t stepsUndone{0};  ///< lazily taken steps of the trees' path found blocked (and cut)
            std::size_t certifiedMotions{0};  ///< motions found free by spines alone, without a motion check
            std::size_t middleSpines{0};      ///< spines from the middle of what the walks left of a motion
            std::size_t nearSpines{0};  ///< spines certifying a motion from a clearance where no bur grows
            double burClearance{0.0};   ///< the clearance above which burs grew [m]
            std::size_t cornersCut{0};
            std::size_t straightShortcuts{0};  ///< shortcuts along spines in one straight line, taken unchecked
            std::size_t shortcutsUndone{0};    ///< shortcuts taken on their coarse states and found blocked
        };

        GuideTree(const ompl::base::SpaceInformationPtr &si, const JointVectorMap &map, std::uint32_t seed,
                  const Options &options);
        ~GuideTree();
        GuideTree(const GuideTree &) = delete;
        GuideTree &operator=(const GuideTree &) = delete;

        /// As if made anew with this seed and these options for the same space information and map (whose
        /// validity checker is looked up again), but keeping the memory of the trees grown so far.
        void reset(std::uint32_t seed, const Options &options);
        /// Forgets the trees grown so far and keeps the memory of at most `reports` distance reports per tree
        /// (one to two kilobytes each for a 7-DoF arm) for the next solve.
        void trim(std::size_t reports);
        /// Whether it was made for this space information and map (reset() serves them, else make a new one).
        bool serves(const ompl::base::SpaceInformationPtr &si, const JointVectorMap &map) const
        {
            return si_ == si && &map_ == &map;
        }

        /// A collision-free path from start to goal, or empty when none was found before stop() said stop or
        /// maxIterations ran out. Shortcut (and its corners cut, with cutCorners) unless shortcutAttempts is 0.
        std::vector<std::vector<double>> solve(const std::vector<double> &start, const std::vector<double> &goal,
                                               const std::function<bool()> &stop);

        const Statistics &statistics() const { return statistics_; }
        /// The last path's edges before shortcuts: for each edge i -> i+1, whether a spine certified it (else it
        /// is a step: checked by the motion validator, or taken lazily and never checked if shortcuts cut it).
        /// For tests.
        const std::vector<char> &certifiedEdges() const { return certifiedEdges_; }
        /// The path before shortcuts. For tests.
        const std::vector<std::vector<double>> &unshortenedPath() const { return rawPath_; }

    private:
        struct Tree;
        enum class Extend
        {
            Trapped,
            Advanced,
            Reached
        };

        double distance(const double *p, const double *q) const;
        void difference(const double *from, const double *to, double *out) const;
        void advance(const double *q, const double *delta, double t, double *out) const;
        void sampleState(double *out);
        bool stateValid(const double *q);
        bool motionValid(const double *p, const double *q);
        // The motion p -> q certified by spines from both ends (reports given or null: that end is not walked
        // from), then from the middles of what is left, the rest checked.
        bool segmentFree(const double *p, const ClearanceReport *fromP, bool walkP, const double *q,
                         const ClearanceReport *fromQ, bool walkQ);
        // Whether the motion validator's states of the first `levels` bisection levels of p -> q are valid.
        bool coarselyFree(const double *p, const double *q, unsigned int levels);
        // The report of tree node i, queried on first use; null when burs are off.
        const ClearanceReport *report(Tree &tree, std::size_t node);
        // Stops at a value below stopBelow (the report then certifies nothing).
        const ClearanceReport &query(const double *q, ClearanceReport &out, double stopBelow);
        // Whether spines from r certify motions: a free state's full report, whatever its clearance.
        static bool certifies(const ClearanceReport *r);
        // Whether burs are grown at r: a full report, farther from the world than burClearance_.
        bool bursAt(const ClearanceReport *r) const;
        // The clearance from which burs pay, for the robot's reach in the report of the start.
        double burClearanceFor(const ClearanceReport &root) const;
        std::size_t addNode(Tree &tree, const double *q, std::size_t parent, bool certified, bool lazy = false);
        // Takes node root and every node grown from it out of the tree's nearest-neighbour structure.
        void cutSubtree(Tree &tree, std::size_t root);

        Extend checkedStep(Tree &tree, std::size_t near, const double *target, std::size_t &added);
        // Grows the tree towards target; added is the node the other tree should connect to.
        Extend grow(Tree &tree, const double *target, std::size_t &added);
        // The spine from node towards target (brought within limit), as far as r certifies it. A spine shorter
        // than one step of the motion validator is not taken: with checkedInstead the checked step towards target
        // is taken in its place (where the clearance is above d_crit but too small for spines to gain anything,
        // as in a narrow passage), else the spine is Trapped.
        Extend spineStep(Tree &tree, std::size_t node, const ClearanceReport &r, const double *target, double limit,
                         bool checkedInstead, std::size_t &added);
        Extend connect(Tree &tree, const double *target, std::size_t &reached, const std::function<bool()> &stop);
        std::vector<std::vector<double>> join(const Tree &fromStart, std::size_t a, const Tree &fromGoal,
                                              std::size_t b);
        // Shortens the trees' path and checks what is left unchecked of it; returns kNone, or the edge of the
        // trees' path (its number there) that is a lazily taken step found blocked, leaving path unusable.
        std::size_t shortcut(std::vector<std::vector<double>> &path, const std::function<bool()> &stop);
        // Each corner between two edges replaced by the chord between their midpoints, where that is free.
        void cutCornersOf(std::vector<std::vector<double>> &path, const std::function<bool()> &stop);
        // Per edge of the path: its straight run, a label shared by consecutive spines that continue one another
        // in one line (a connect's spines towards one target); any other edge has a label of its own.
        std::vector<std::size_t> straightRuns(const std::vector<std::vector<double>> &path);
        // Whether b lies on the segment a -> c (to within far less than the certificates' slack).
        bool between(const double *a, const double *b, const double *c);

        ompl::base::SpaceInformationPtr si_;
        const JointVectorMap &map_;
        Options options_;
        std::size_t n_;
        bool anyWraps_{false};
        std::mt19937 rng_;
        const ClearanceProvider *provider_{nullptr};
        std::unique_ptr<SpineCertificate> certificate_;
        ompl::base::State *a_;
        ompl::base::State *b_;
        double range_;
        double minimumStep_;
        double burClearance_{0.0};  ///< burs grow at nodes farther than this from the world (this solve's)
        std::vector<double> sample_, target_, delta_, step_, query_;
        std::vector<double> walkDelta_, walkState_, walkStep_;
        std::vector<double> toMiddle_, toEnd_;
        std::vector<double> probeDelta_, probeState_;
        std::vector<std::pair<double, double>> pieces_;  ///< segmentFree: what is left of the motion, as fractions
        ClearanceReport walkReport_[2];
        ClearanceReport scratchReport_;
        std::vector<const ClearanceReport *> pathReports_;  ///< per waypoint of the path: its report, if queried
        std::vector<char> certifiedEdges_;
        // Per edge of the trees' path: the tree node whose edge to its parent it is, if that step was taken
        // lazily.
        struct LazyEdge
        {
            bool inStartTree{false};
            std::size_t child{std::numeric_limits<std::size_t>::max()};
            bool lazy() const { return child != std::numeric_limits<std::size_t>::max(); }
        };
        std::vector<LazyEdge> lazyEdges_;
        std::vector<std::vector<double>> rawPath_;
        Statistics statistics_;
        std::unique_ptr<Tree> fromStart_, fromGoal_;
    };

    /// GuideTree::solve with the default options and the given seed, stop and iteration budget.
    std::vector<std::vector<double>> findGuidePath(const ompl::base::SpaceInformationPtr &si,
                                                   const JointVectorMap &map, const std::vector<double> &start,
                                                   const std::vector<double> &goal, std::uint32_t seed,
                                                   const std::function<bool()> &stop,
                                                   std::size_t maxExtensions = 200000);
}  // namespace burstar
