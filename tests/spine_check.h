#pragma once

// The dense re-check of bur spines that several tests share: replay a BurPrimitives generator on given states
// and check every certified spine at 0.002 rad steps with an exact collision check (burstar's checker: world
// and, where it checks it, self-collision; or the test's own).

#include <algorithm>
#include <cmath>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <ompl/base/SpaceInformation.h>

#include "burstar/collision/clearance_checker.h"
#include "burstar/search/bur_primitives.h"
#include "burstar/search/lattice.h"

namespace burstar_test
{
    struct SpineCheck
    {
        std::size_t states{0};       ///< states replayed
        std::size_t certified{0};    ///< certified spine moves re-checked
        std::size_t selfLimited{0};  ///< of them, from states whose self-clearance for the joint was below d_c
        std::size_t cells{0};        ///< their total length in cells
        std::uint64_t layeredSpines{0};  ///< spines that layers beyond the first made longer
        bool passed{true};
    };

    /// Replays a generator on `provider` with `options` on at most `maxStates` of `states` (evenly strided), with
    /// a lattice of spacing `primitiveLength` anchored at each state, and re-checks every certified spine densely
    /// with isFree(joint vector). Records a test failure and stops at the first colliding sample.
    template <class IsFree>
    SpineCheck checkSpinesDensely(const ompl::base::SpaceInformationPtr &si, const burstar::ClearanceProvider &provider,
                                  const burstar::JointVectorMap &map, const IsFree &isFree,
                                  const std::vector<std::vector<double>> &states, double primitiveLength,
                                  const burstar::BurPrimitives::Options &options, std::size_t maxStates,
                                  const std::string &what = "")
    {
        SpineCheck result;
        burstar::BurPrimitives burs(si, provider, map, options);
        burstar::JointLattice lattice;
        burstar::JointLattice::Joints joints{map.lower(), map.upper(), std::vector<char>(map.size(), 0), {}};
        for (std::size_t j = 0; j < map.size(); ++j)
            joints.wraps[j] = map.wraps(j) ? 1 : 0;
        std::vector<burstar::Move> moves;
        const std::size_t stride = std::max<std::size_t>(1, states.size() / std::max<std::size_t>(maxStates, 1));
        for (std::size_t e = 0; e < states.size(); e += stride)
        {
            const std::vector<double> &q = states[e];
            ++result.states;
            lattice.reset(joints, q.data(), primitiveLength);
            moves.clear();
            burs.moves(q.data(), lattice, moves);
            const burstar::ClearanceReport &report = burs.lastReport();
            for (const burstar::Move &move : moves)
            {
                if (!move.certified)
                    continue;
                ++result.certified;
                result.cells += std::size_t(std::abs(move.steps));
                if (!report.selfClearance.empty() && report.selfClearance[move.joint] < report.clearance)
                    ++result.selfLimited;
                const double length = move.steps * lattice.spacing(move.joint);
                const int samples = 1 + int(std::abs(length) / 0.002);
                std::vector<double> s = q;
                for (int k = 1; k <= samples; ++k)
                {
                    s[move.joint] = q[move.joint] + length * k / samples;
                    if (!isFree(s.data()))
                    {
                        ADD_FAILURE() << what << ": spine of joint " << move.joint << " by " << length
                                      << " rad from state " << e << " collides at sample " << k << " of "
                                      << samples << " (layers " << options.layers << ")";
                        result.passed = false;
                        return result;
                    }
                }
            }
        }
        result.layeredSpines = burs.layeredSpines();
        return result;
    }

    /// The same with burstar's checker, which also re-checks.
    inline SpineCheck checkSpinesDensely(const ompl::base::SpaceInformationPtr &si,
                                         const burstar::ClearanceValidityChecker &checker,
                                         const std::vector<std::vector<double>> &states, double primitiveLength,
                                         const burstar::BurPrimitives::Options &options, std::size_t maxStates,
                                         const std::string &what = "")
    {
        return checkSpinesDensely(
            si, checker, checker.jointMap(), [&checker](const double *q) { return checker.isCollisionFree(q); },
            states, primitiveLength, options, maxStates, what);
    }
}  // namespace burstar_test
