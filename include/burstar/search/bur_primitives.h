#pragma once

#include <cstdint>
#include <limits>
#include <memory>
#include <vector>

#include <ompl/base/SpaceInformation.h>

#include "burstar/collision/clearance_provider.h"
#include "burstar/problem/joint_vector.h"
#include "burstar/search/successor_generator.h"

namespace burstar
{
    /// Moves from burs of free C-space (Lacevic et al.): one clearance query per state gives d_c and the
    /// enclosing radii R_j; the single-joint spine along joint j is certified collision-free for any motion
    /// shorter than d_c / R_j. Each spine is cut to the joint limits and floored to whole cells; where the
    /// clearance is below d_crit, or a spine is shorter than one cell, the fixed primitive is used instead.
    class BurPrimitives : public SuccessorGenerator
    {
    public:
        /// How far a spine may reach: to the joint limits, or to +-pi as in the authors' code (states beyond the
        /// joint limits are still not made: the lattice rejects them).
        enum class SpineLimit
        {
            JointLimits,
            Pi
        };
        /// Where a spine's successor lies: at its end cut to whole moves (the paper; the authors' final code),
        /// or at its raw end (an older version of the authors' code: off the lattice's grid).
        enum class SpineEnd
        {
            Floored,
            Raw
        };

        struct Options
        {
            double criticalDistance{0.03};  ///< d_crit, metres
            /// Subtracted from every reported distance before spines are computed. The paper preset uses
            /// 0.02 m, the one-voxel correction of the authors' distance field.
            double clearanceOffset{0.0};
            /// 1: the paper's spine d_c / R. k > 1: Lacevic's iterated spine (each step spends the clearance
            /// not yet used up by the chord travelled so far). 0: the limit of that iteration, in closed form.
            int spineIterations{1};
            /// Bound each joint's spine by every link it moves, min_k d_k / R_jk, instead of d_c / R_j: a
            /// distal link near an obstacle then no longer limits the proximal joints so much. Needs a
            /// provider that reports the per-link profile; otherwise d_c / R_j is used.
            bool linkProfile{false};
            /// Also emit every intermediate cell along a spine, not only its floored end.
            bool intermediateNodes{false};
            /// 1: one spine per joint and direction, the paper's bur. k > 1: a generalized bur (RGBT-Connect):
            /// each spine goes on for up to k layers; at the end of a layer the clearance is replaced by a lower
            /// bound from the separating half-spaces recorded at the root (no new distance query), and the
            /// next layer's spine uses that bound with the root's radii. Needs a provider that makes a
            /// ClearanceBound (burstar's checker does); with any other only the first layer is used. The whole
            /// layered spine stays within the root's self-collision bound.
            int layers{1};
            SpineLimit spineLimit{SpineLimit::JointLimits};
            /// false: a spine of length L gives ceil(L / u) - 1 whole moves of length u (a spine that ends
            /// exactly at d_c / R touches an obstacle). true, the authors' rule: a spine shorter than u falls
            /// back, a longer one gives floor((L + 1e-7) / u) moves.
            bool authorsFloor{false};
            /// Check a fallback primitive only beyond the part the bur still certifies (burstar), or whole (the
            /// authors).
            bool fallbackPrefix{true};
            SpineEnd spineEnd{SpineEnd::Floored};
            /// The length spines and fallbacks move in, radians; 0: the lattice spacing. An older version of the
            /// authors' code hard-coded 8 degrees whatever the primitive length.
            double spineUnit{0.0};
        };

        /// The largest layer count accepted (BurARAstar rejects more).
        static constexpr int kMaxLayers = 100;

        /// The provider is queried on states of si's space, in the dimensions order of map.
        BurPrimitives(const ompl::base::SpaceInformationPtr &si, const ClearanceProvider &provider,
                      const JointVectorMap &map, const Options &options);
        ~BurPrimitives() override;

        void moves(const double *q, const JointLattice &lattice, std::vector<Move> &out) override;

        std::uint64_t distanceQueries() const { return distanceQueries_; }
        /// Certified spine moves (longer than one cell, not edge-checked) and fallback moves emitted.
        std::uint64_t spineMoves() const { return spineMoves_; }
        std::uint64_t fallbackMoves() const { return fallbackMoves_; }
        /// Cells of all certified spine moves emitted (their floored ends), for the mean spine length.
        std::uint64_t spineCells() const { return spineCells_; }
        /// Generalized burs: half-space lower bounds evaluated (one per layer beyond the first), spines that
        /// layers made longer than their first layer, and the cells they added.
        std::uint64_t layerEvaluations() const { return layerEvaluations_; }
        std::uint64_t layeredSpines() const { return layeredSpines_; }
        std::uint64_t layerCells() const { return layerCells_; }
        /// Whether layers beyond the first are in use (layers > 1 and a provider that makes a ClearanceBound).
        bool layered() const { return bound_ != nullptr; }
        /// The last query's report, for tests and pictures.
        const ClearanceReport &lastReport() const { return report_; }

    private:
        double spineAngle(double clearance, double radius, bool revolute) const;
        double spineLength(std::size_t joint) const;
        // The spine bound by the world alone: d / R_j, or with the link profile (when linkDistance is not null)
        // min_k d_k / R_jk.
        double worldSpine(std::size_t joint, double clearance, const double *linkDistance) const;
        double selfSpine(std::size_t joint) const;
        // The layered spine of joint j in direction sign from q, within limit (radians).
        double layeredSpine(const double *q, std::size_t joint, int sign, double limit);
        // The authors' rules (authorsFloor, spineEnd, spineUnit): the moves of joint j in direction sign for a
        // spine of length spine within room; unit is the move length, onGrid whether it is the lattice spacing.
        void authorsMoves(std::uint32_t joint, int sign, double spine, double room, double unit, bool onGrid,
                          bool useBurs, std::vector<Move> &out);

        ompl::base::SpaceInformationPtr si_;
        const ClearanceProvider &provider_;
        const JointVectorMap &map_;
        Options options_;
        std::vector<char> revolute_;
        ompl::base::State *scratch_;
        ClearanceReport report_;
        std::uint64_t distanceQueries_{0};
        std::uint64_t spineMoves_{0};
        std::uint64_t fallbackMoves_{0};
        std::uint64_t spineCells_{0};
        std::uint64_t layerEvaluations_{0};
        std::uint64_t layeredSpines_{0};
        std::uint64_t layerCells_{0};
        // Generalized burs: the provider's bound, recorded at the root of the current expansion; the end of the
        // current layer; the per-link bounds there.
        std::unique_ptr<ClearanceBound> bound_;
        std::vector<double> layerEnd_;
        std::vector<double> layerLinkBound_;
    };
}  // namespace burstar
