#include "burstar/search/joint_lattice_graph.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <cstdlib>
#include <limits>
#include <stdexcept>
#include <typeinfo>

#include <boost/math/constants/constants.hpp>
#include <ompl/base/spaces/RealVectorStateSpace.h>

namespace ob = ompl::base;

namespace burstar
{
    namespace
    {
        constexpr double kPi = boost::math::constants::pi<double>();
        constexpr double kDegree = kPi / 180.0;

        enum : std::uint8_t
        {
            kUntried = 0,
            kConnected = 1,
            kBlocked = 2
        };

        // A pending edge's token: its kind in the low two bits, then what it takes to check it. A primitive keeps
        // its joint (8 bits), its steps + 2048 (12 bits) and whether a certified prefix of its start state's is
        // kept for it (1 bit); a goal connection its target's index.
        enum : EdgeToken
        {
            kPrimitiveEdge = 1,
            kGoalEdge = 2,
            kRejoinEdge = 3
        };
        constexpr EdgeToken kKindMask = 3;
        constexpr std::uint32_t kMaxTokenJoint = 255;
        constexpr std::int32_t kMaxTokenSteps = 2047;
        constexpr EdgeToken kPrefixedToken = EdgeToken(1) << 22;
        constexpr std::size_t kMaxTokenTarget = (std::size_t(1) << 30) - 1;
    }  // namespace

    JointLatticeGraph::JointLatticeGraph(ob::SpaceInformationPtr si, const JointVectorMap &map,
                                         SuccessorGenerator &generator)
      : si_(std::move(si)), map_(map), generator_(generator), from_(si_->allocState()), to_(si_->allocState())
    {
        // In a plain RealVectorStateSpace the state is the joint vector: edges copy values instead of mapping.
        if (typeid(*si_->getStateSpace()) == typeid(ob::RealVectorStateSpace))
        {
            fromValues_ = from_->as<ob::RealVectorStateSpace::StateType>()->values;
            toValues_ = to_->as<ob::RealVectorStateSpace::StateType>()->values;
        }
    }

    JointLatticeGraph::~JointLatticeGraph()
    {
        si_->freeState(from_);
        si_->freeState(to_);
    }

    void JointLatticeGraph::reset(const double *start, const std::vector<std::vector<double>> &goals,
                                  const Options &options, std::function<bool(const double *)> inGoalRegion)
    {
        options_ = options;
        inGoalRegion_ = std::move(inGoalRegion);
        JointLattice::Joints joints{map_.lower(), map_.upper(), {}, {}};
        for (std::size_t j = 0; j < map_.size(); ++j)
            joints.wraps.push_back(map_.wraps(j) ? 1 : 0);
        weight_.assign(map_.size(), 1.0);
        double extent = 0.0;
        for (std::size_t j = 0; j < map_.size(); ++j)
            if (map_.isTranslation(j))
                extent = std::max(extent, map_.upper()[j] - map_.lower()[j]);
        if (extent > 0.0)
        {
            const double step =
                options.translationResolution > 0.0 ? options.translationResolution : 0.02 * extent;
            if (!std::isfinite(step))
                throw std::invalid_argument("translation resolution must be finite (bounded positions)");
            joints.scale.assign(map_.size(), 1.0);
            for (std::size_t j = 0; j < map_.size(); ++j)
                if (map_.isTranslation(j))
                {
                    joints.scale[j] = step / options.resolution;
                    weight_[j] = options.resolution / step;
                }
        }
        lattice_.reset(joints, start, options.resolution, options.lattice, kDegree);

        targets_.clear();
        targetValues_.clear();
        for (const auto &goal : goals)
        {
            targets_.push_back(lattice_.addOffGrid(goal.data()));
            targetValues_.insert(targetValues_.end(), goal.begin(), goal.end());
        }
        const bool needTerminal = targets_.size() != 1 || inGoalRegion_;
        terminal_ = needTerminal ? lattice_.addOffGrid(goals.empty() ? start : goals.front().data()) : kNoState;
        goal_ = needTerminal ? terminal_ : targets_.front();
        connection_.clear();
        firstGuide_ = kNoState;
        guideCount_ = 0;
        primitiveKnown_.clear();
        prefixEnd_.assign(map_.size(), 0.0);
        insertedValues_.assign(map_.size(), 0.0);
        expandedValues_.assign(map_.size(), 0.0);
        edgeFromValues_.assign(map_.size(), 0.0);
        edgeToValues_.assign(map_.size(), 0.0);
        prefixBlock_.clear();
        prefixes_.clear();
        rejoinKnown_.clear();
        edgeChecks_ = 0;

        // The authors' lattice: span / round(span / 1 deg) per joint, from the lower limit.
        degreeSpacing_.resize(map_.size());
        for (std::size_t j = 0; j < map_.size(); ++j)
        {
            const double span = map_.upper()[j] - map_.lower()[j];
            degreeSpacing_[j] = span / std::max(1.0, std::round(span / kDegree));
        }
    }

    void JointLatticeGraph::setGuide(const std::vector<std::vector<double>> &path, double snapRadius)
    {
        snapRadius_ = snapRadius;
        guideCount_ = path.size() > 2 ? path.size() - 2 : 0;
        firstGuide_ = StateId(lattice_.size());
        for (std::size_t i = 1; i + 1 < path.size(); ++i)
            lattice_.addOffGrid(path[i].data());
    }

    void JointLatticeGraph::followGuide(const double *q, StateId state, std::vector<Successor> &out)
    {
        if (guideCount_ == 0 && firstGuide_ == kNoState)
            return;
        const StateId goal = targets_.front();
        if (state == 0)
        {
            const StateId next = guideCount_ ? firstGuide_ : goal;
            out.push_back({next, edgeCost(state, next)});
        }
        else if (isGuide(state))
        {
            const StateId next = state + 1 - firstGuide_ < guideCount_ ? state + 1 : goal;
            out.push_back({next, edgeCost(state, next)});
            return;
        }
        if (!lattice_.onGrid(state) || guideCount_ == 0)
            return;
        // Rejoin the guide at the nearest waypoint within reach, if the motion there is free.
        StateId nearest = kNoState;
        double best = snapRadius_;
        for (std::size_t i = 0; i < guideCount_; ++i)
        {
            const double d = distance(q, lattice_.values(firstGuide_ + StateId(i), edgeToValues_.data()));
            if (d < best)
            {
                best = d;
                nearest = firstGuide_ + StateId(i);
            }
        }
        if (nearest != kNoState && lazy())
            pushLazyRejoin(state, nearest, out);
        else if (nearest != kNoState && motionValid(q, lattice_.values(nearest, edgeToValues_.data())))
            out.push_back({nearest, edgeCost(state, nearest)});
    }

    double JointLatticeGraph::squaredTerm(const double *a, const double *b, std::size_t j) const
    {
        double d = std::abs(a[j] - b[j]);
        if (map_.wraps(j) && d > kPi)
            d = 2.0 * kPi - d;
        d *= weight_[j];
        return d * d;
    }

    double JointLatticeGraph::distance(const double *a, const double *b) const
    {
        double sum = 0.0;
        for (std::size_t j = 0; j < lattice_.dimension(); ++j)
            sum += squaredTerm(a, b, j);
        return std::sqrt(sum);
    }

    double JointLatticeGraph::edgeCost(StateId from, StateId to) const
    {
        if (to == terminal_)
            return 0.0;
        return edgeCost(lattice_.values(from, edgeFromValues_.data()), lattice_.values(to, edgeToValues_.data()));
    }

    double JointLatticeGraph::moveCost(const double *q, StateId from, StateId to, std::size_t joint,
                                       const double *end) const
    {
        // On the anchored grid `to`'s values are where the move ends, bit for bit: reading them there spares a
        // cache miss on a state seen long ago. The authors' lattice keeps a cell's first values instead.
        if (keepsFirstState())
            return edgeCost(from, to);
        if (options_.edgeCost != EdgeCost::Euclidean)
            return edgeCost(q, end);
        // The move changes one joint's value: every other term of distance() is an exact 0, and this is its sum
        // bit for bit.
        assert(std::equal(q, q + joint, end) && std::equal(q + joint + 1, q + lattice_.dimension(), end + joint + 1));
        return std::sqrt(squaredTerm(q, end, joint));
    }

    double JointLatticeGraph::edgeCost(const double *a, const double *b) const
    {
        if (options_.edgeCost == EdgeCost::Euclidean)
            return distance(a, b);
        double cells = 0.0;
        const auto &lower = map_.lower();
        for (std::size_t j = 0; j < lattice_.dimension(); ++j)
            cells += std::abs(std::floor((a[j] - lower[j]) / degreeSpacing_[j] + 0.5) -
                              std::floor((b[j] - lower[j]) / degreeSpacing_[j] + 0.5));
        return 10.0 * cells;
    }

    bool JointLatticeGraph::motionValid(const double *from, const double *to)
    {
        ++edgeChecks_;
        if (fromValues_)
        {
            std::copy(from, from + lattice_.dimension(), fromValues_);
            std::copy(to, to + lattice_.dimension(), toValues_);
        }
        else
        {
            map_.fromVector(from, from_);
            map_.fromVector(to, to_);
        }
        return si_->checkMotion(from_, to_);
    }

    bool JointLatticeGraph::motionValid(StateId from, StateId to)
    {
        return motionValid(lattice_.values(from, edgeFromValues_.data()), lattice_.values(to, edgeToValues_.data()));
    }

    bool JointLatticeGraph::primitiveValid(const double *q, StateId from, StateId to, const Move &move,
                                           const double *end)
    {
        const bool cacheable = (move.steps == 1 || move.steps == -1) && lattice_.dimension() <= 32;
        const unsigned forward = 2 * move.joint + (move.steps > 0 ? 0 : 1);
        if (cacheable)
        {
            // Grown a little ahead, not doubled: clearing the new half of a doubled array of millions of states
            // would stall the search.
            if (primitiveKnown_.size() < lattice_.size())
                primitiveKnown_.resize(lattice_.size() + lattice_.size() / 8 + 1024, 0);
            const std::uint64_t known = primitiveKnown_[from] >> (2 * forward) & 3u;
            if (known)
                return known == 1;
        }

        const double *a = q;
        if (move.certifiedPrefix > 0.0)
        {
            std::copy(a, a + lattice_.dimension(), prefixEnd_.begin());
            prefixEnd_[move.joint] += move.steps > 0 ? move.certifiedPrefix : -move.certifiedPrefix;
            a = prefixEnd_.data();
        }
        const bool valid = motionValid(a, end);

        if (cacheable)
        {
            const std::uint64_t mark = valid ? 1u : 2u;
            primitiveKnown_[from] |= mark << (2 * forward);
            // The way back is the same edge only where states are their cells' values.
            if (!keepsFirstState())
                primitiveKnown_[to] |= mark << (2 * (forward ^ 1u));
        }
        return valid;
    }

    void JointLatticeGraph::connectToGoals(const double *q, StateId state, std::vector<Successor> &out)
    {
        if (!options_.goalConnection)
            return;
        if (lazy())
            return connectToGoalsLazily(q, state, out);
        const std::size_t targets = targets_.size();
        if (connection_.size() < lattice_.size() * targets)
            connection_.resize((lattice_.size() + lattice_.size() / 8 + 1024) * targets, kUntried);
        for (std::size_t t = 0; t < targets; ++t)
        {
            std::uint8_t &known = connection_[std::size_t(state) * targets + t];
            if (known == kUntried)
            {
                known = motionValid(q, targetValues(t)) ? kConnected : kBlocked;
                if (known == kConnected && keepsFirstState())
                {
                    // SMPL makes the key cell of every successor, the goal's too: a later move into that cell
                    // finds the goal's values there.
                    const double *goal = targetValues(t);
                    std::copy(goal, goal + lattice_.dimension(), insertedValues_.begin());
                    lattice_.insertState(insertedValues_.data());
                }
            }
            if (known == kConnected)
                out.push_back({targets_[t], edgeCost(q, targetValues(t))});
        }
    }

    void JointLatticeGraph::successors(StateId state, std::vector<Successor> &out)
    {
        if (state == terminal_)
            return;
        // A copy: the authors' lattice may move the values it keeps while moves are made.
        const double *q = expandedValues_.data();
        lattice_.copyValues(state, expandedValues_.data());
        const bool isTarget = std::find(targets_.begin(), targets_.end(), state) != targets_.end();
        if (isTarget || (inGoalRegion_ && lattice_.onGrid(state) && inGoalRegion_(q)))
        {
            if (terminal_ != kNoState)
                out.push_back({terminal_, 0.0});
            if (isTarget)
                return;
        }
        followGuide(q, state, out);
        if (!lattice_.onGrid(state))
        {
            if (isGuide(state))
                connectToGoals(q, state, out);
            return;
        }

        if (options_.goalConnectionFirst)
            connectToGoals(q, state, out);
        moves_.clear();
        generator_.moves(q, lattice_, moves_);
        // Every move's hash slot is asked for at once, so that the lookups' cache misses overlap; then every
        // move's state, and the primitive cache's entries of those its checks will mark, before any check.
        for (const Move &move : moves_)
            lattice_.prefetchNeighbour(state, move.joint, move.steps);
        const std::size_t n = lattice_.dimension();
        moveTargets_.resize(moves_.size());
        moveEnds_.resize(moves_.size() * n);
        for (std::size_t k = 0; k < moves_.size(); ++k)
        {
            const Move &move = moves_[k];
            StateId next = kNoState;
            if (move.steps != 0)
                next = lattice_.neighbour(state, move.joint, move.steps);
            else if (keepsFirstState())
                next = lattice_.displaced(state, move.joint, move.displacement);
            moveTargets_[k] = next;
            std::copy(lattice_.target(), lattice_.target() + n, moveEnds_.begin() + std::ptrdiff_t(k * n));
            if (next != kNoState && !move.certified && next < primitiveKnown_.size())
                __builtin_prefetch(&primitiveKnown_[next]);
        }
        for (std::size_t k = 0; k < moves_.size(); ++k)
        {
            const Move &move = moves_[k];
            StateId next = moveTargets_[k];
            if (next == kNoState)
                continue;
            const double *end = moveEnds_.data() + k * n;
            if (!move.certified && lazy())
            {
                pushLazyPrimitive(q, state, next, move, end, out);
                continue;
            }
            if (!move.certified && !primitiveValid(q, state, next, move, end))
                continue;
            if (keepsFirstState())
            {
                const StateId goal = targetAt(end);
                if (goal != kNoState)
                    next = goal;
            }
            out.push_back({next, moveCost(q, state, next, move.joint, end)});
        }
        if (!options_.goalConnectionFirst)
            connectToGoals(q, state, out);
    }

    void JointLatticeGraph::prefetch(StateId state) const
    {
        // What an expansion reads of a state seen long ago: its cell, and its entries of the primitive and goal
        // connection caches.
        lattice_.prefetchState(state);
        if (state < primitiveKnown_.size())
            __builtin_prefetch(&primitiveKnown_[state]);
        if (std::size_t(state) * targets_.size() < connection_.size())
            __builtin_prefetch(&connection_[std::size_t(state) * targets_.size()]);
    }

    StateId JointLatticeGraph::targetAt(const double *values) const
    {
        for (std::size_t t = 0; t < targets_.size(); ++t)
            if (std::equal(values, values + lattice_.dimension(), targetValues(t)))
                return targets_[t];
        return kNoState;
    }

    unsigned JointLatticeGraph::knownPrimitive(StateId from, unsigned forward)
    {
        if (primitiveKnown_.size() < lattice_.size())
            primitiveKnown_.resize(lattice_.size() + lattice_.size() / 8 + 1024, 0);
        return unsigned(primitiveKnown_[from] >> (2 * forward) & 3u);
    }

    bool JointLatticeGraph::keepPrefix(StateId from, const Move &move)
    {
        if (prefixBlock_.size() <= from)
            prefixBlock_.resize(lattice_.size() + lattice_.size() / 8 + 1024, 0);
        const std::size_t moves = 2 * lattice_.dimension();
        if (prefixBlock_[from] == 0)
        {
            if (prefixes_.size() + moves >= std::numeric_limits<std::uint32_t>::max())
                return false;
            prefixBlock_[from] = std::uint32_t(prefixes_.size() + 1);
            prefixes_.resize(prefixes_.size() + moves, std::numeric_limits<double>::quiet_NaN());
        }
        double &kept = prefixes_[prefixBlock_[from] - 1 + 2 * move.joint + (move.steps > 0 ? 0 : 1)];
        if (std::isnan(kept))
            kept = move.certifiedPrefix;
        return kept == move.certifiedPrefix;
    }

    void JointLatticeGraph::pushLazyPrimitive(const double *q, StateId from, StateId to, const Move &move,
                                              const double *end, std::vector<Successor> &out)
    {
        const bool single = move.steps == 1 || move.steps == -1;
        if (single && lattice_.dimension() <= 32)
        {
            const unsigned known = knownPrimitive(from, 2 * move.joint + (move.steps > 0 ? 0 : 1));
            if (known == 1)
                out.push_back({to, moveCost(q, from, to, move.joint, end)});
            if (known)
                return;
        }
        EdgeToken token = kCheckedEdge;
        if (move.joint <= kMaxTokenJoint && std::abs(move.steps) <= kMaxTokenSteps)
            token = kPrimitiveEdge | EdgeToken(move.joint) << 2 | EdgeToken(move.steps + kMaxTokenSteps + 1) << 10;
        if (move.certifiedPrefix > 0.0 && token != kCheckedEdge)
            token = single && keepPrefix(from, move) ? token | kPrefixedToken : kCheckedEdge;
        // A move the token cannot describe is checked now, as without lazy edges.
        if (token == kCheckedEdge)
        {
            if (primitiveValid(q, from, to, move, end))
                out.push_back({to, moveCost(q, from, to, move.joint, end)});
            return;
        }
        out.push_back({to, moveCost(q, from, to, move.joint, end), token});
    }

    void JointLatticeGraph::connectToGoalsLazily(const double *q, StateId state, std::vector<Successor> &out)
    {
        const std::size_t targets = targets_.size();
        if (connection_.size() < lattice_.size() * targets)
            connection_.resize((lattice_.size() + lattice_.size() / 8 + 1024) * targets, kUntried);
        for (std::size_t t = 0; t < targets; ++t)
        {
            const std::uint8_t known = connection_[std::size_t(state) * targets + t];
            if (known == kConnected ||
                (known == kUntried && t > kMaxTokenTarget && motionValid(q, targetValues(t))))
                out.push_back({targets_[t], edgeCost(q, targetValues(t))});
            else if (known == kUntried && t <= kMaxTokenTarget)
                out.push_back({targets_[t], edgeCost(q, targetValues(t)), kGoalEdge | EdgeToken(t) << 2});
        }
    }

    void JointLatticeGraph::pushLazyRejoin(StateId from, StateId waypoint, std::vector<Successor> &out)
    {
        if (rejoinKnown_.size() <= from)
            rejoinKnown_.resize(lattice_.size() + lattice_.size() / 8 + 1024, kUntried);
        const std::uint8_t known = rejoinKnown_[from];
        if (known != kBlocked)
            out.push_back({waypoint, edgeCost(from, waypoint), known == kConnected ? kCheckedEdge : kRejoinEdge});
    }

    bool JointLatticeGraph::edgeValid(StateId from, StateId to, EdgeToken token)
    {
        switch (token & kKindMask)
        {
            case kPrimitiveEdge:
            {
                const auto joint = std::uint32_t(token >> 2 & kMaxTokenJoint);
                const auto steps = std::int32_t(token >> 10 & 0xFFFu) - (kMaxTokenSteps + 1);
                Move move{joint, steps, false};
                if (token & kPrefixedToken)
                    move.certifiedPrefix = prefixes_[prefixBlock_[from] - 1 + 2 * joint + (steps > 0 ? 0 : 1)];
                return primitiveValid(lattice_.values(from, edgeFromValues_.data()), from, to, move,
                                      lattice_.values(to, edgeToValues_.data()));
            }
            case kGoalEdge:
            {
                const std::size_t t = token >> 2;
                std::uint8_t &known = connection_[std::size_t(from) * targets_.size() + t];
                if (known == kUntried)
                    known = motionValid(from, to) ? kConnected : kBlocked;
                return known == kConnected;
            }
            case kRejoinEdge:
            {
                std::uint8_t &known = rejoinKnown_[from];
                if (known == kUntried)
                    known = motionValid(from, to) ? kConnected : kBlocked;
                return known == kConnected;
            }
            default:
                throw std::logic_error("JointLatticeGraph::edgeValid: not a pending edge's token");
        }
    }

    double JointDistanceHeuristic::costToGo(StateId state)
    {
        if (graph_.isTerminal(state))
            return 0.0;
        values_.resize(graph_.lattice().dimension());
        const double *q = graph_.lattice().values(state, values_.data());
        double nearest = std::numeric_limits<double>::infinity();
        for (std::size_t t = 0; t < graph_.goalTargets().size(); ++t)
            nearest = std::min(nearest, graph_.distance(q, graph_.targetValues(t)));
        if (graph_.goalTargets().empty())
            nearest = 0.0;
        const double h = scale_ * nearest;
        return truncate_ ? std::floor(h) : h;
    }
}  // namespace burstar
