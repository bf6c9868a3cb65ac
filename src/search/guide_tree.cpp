#include "burstar/search/guide_tree.h"

#include <cmath>
#include <deque>
#include <limits>
#include <numeric>
#include <unordered_set>

#include <boost/math/constants/constants.hpp>
#include <ompl/datastructures/NearestNeighborsGNATNoThreadSafety.h>

#include "burstar/search/spine_certificate.h"

namespace ob = ompl::base;

namespace burstar
{
    namespace
    {
        constexpr double kPi = boost::math::constants::pi<double>();
        // A distance query that certifies a motion runs to the end while the state is free: the bur clearance
        // bounds where burs are grown, not where spines certify, and a spine from a clearance below it still saves
        // the checks of the states it covers.
        constexpr double kExact = 0.0;
        constexpr std::size_t kNone = std::numeric_limits<std::size_t>::max();
        constexpr std::size_t kQuery = kNone - 1;  ///< the element standing for the query point in the GNAT
    }  // namespace

    // One tree of the bidirectional search: joint vectors in a flat array, parent links, whether the edge to the
    // parent is a certified spine, the distance reports of the nodes queried so far, and a GNAT over node indices.
    // Kept from one solve to the next with its memory: a tree of tens of thousands of reports (a guide that ran
    // its whole time) takes tens of milliseconds to free, which a solve would spend after its time was up.
    struct GuideTree::Tree
    {
        std::size_t dimension;
        std::vector<double> nodes;
        std::vector<std::size_t> parent;
        std::vector<char> certified;
        std::vector<char> lazy;  ///< the edge to the parent was taken on its coarse states, not yet checked
        std::vector<std::size_t> reportOf;
        std::deque<ClearanceReport> reports;  ///< a deque: references stay valid as it grows
        std::size_t reportsUsed{0};           ///< reports beyond this are earlier solves', kept for their memory
        ompl::NearestNeighborsGNATNoThreadSafety<std::size_t> nearest;
        const double *query{nullptr};

        std::size_t size() const { return parent.size(); }
        const double *node(std::size_t i) const { return i == kQuery ? query : &nodes[i * dimension]; }
        void clear()
        {
            nodes.clear();
            parent.clear();
            certified.clear();
            lazy.clear();
            reportOf.clear();
            reportsUsed = 0;
            nearest.clear();
            query = nullptr;
        }
    };

    GuideTree::GuideTree(const ob::SpaceInformationPtr &si, const JointVectorMap &map, std::uint32_t seed,
                         const Options &options)
      : si_(si)
      , map_(map)
      , options_(options)
      , n_(map.size())
      , rng_(seed)
      , a_(si->allocState())
      , b_(si->allocState())
      , sample_(n_)
      , target_(n_)
      , delta_(n_)
      , step_(n_)
      , query_(n_)
      , walkDelta_(n_)
      , walkState_(n_)
      , walkStep_(n_)
      , toMiddle_(n_)
      , toEnd_(n_)
      , probeDelta_(n_)
      , probeState_(n_)
      , fromStart_(new Tree{n_, {}, {}, {}, {}, {}, {}, 0, {}, nullptr})
      , fromGoal_(new Tree{n_, {}, {}, {}, {}, {}, {}, 0, {}, nullptr})
    {
        for (std::size_t j = 0; j < n_; ++j)
            anyWraps_ = anyWraps_ || map_.wraps(j);
        for (Tree *tree : {fromStart_.get(), fromGoal_.get()})
            tree->nearest.setDistanceFunction(
                [this, tree](const std::size_t &p, const std::size_t &q)
                { return distance(tree->node(p), tree->node(q)); });
        reset(seed, options);
    }

    void GuideTree::reset(std::uint32_t seed, const Options &options)
    {
        options_ = options;
        rng_.seed(seed);
        // OMPL's RRTConnect default range: a fifth of the space's largest extent.
        range_ = 0.2 * si_->getMaximumExtent();
        // A spine shorter than one step of the motion validator gains nothing over a checked step.
        minimumStep_ = si_->getStateValidityCheckingResolution() * si_->getMaximumExtent();
        // The checker is looked up anew: a user may have given the space information another one.
        provider_ = dynamic_cast<const ClearanceProvider *>(si_->getStateValidityChecker().get());
        certificate_.reset();
        JointCoupling coupling;
        if (options_.useBurs && provider_ && provider_->jointCoupling(coupling) && coupling.joints == n_)
        {
            certificate_ = std::make_unique<SpineCertificate>(coupling);
            if (!certificate_->usable())
                certificate_.reset();
        }
    }

    void GuideTree::trim(std::size_t reports)
    {
        for (Tree *tree : {fromStart_.get(), fromGoal_.get()})
        {
            tree->clear();
            if (tree->reports.size() > reports)
                tree->reports.resize(reports);
        }
    }

    GuideTree::~GuideTree()
    {
        si_->freeState(a_);
        si_->freeState(b_);
    }

    double GuideTree::distance(const double *p, const double *q) const
    {
        // Every nearest-neighbour query calls this tens of times: without wrapping dimensions the loop is plain
        // (the same sums bit for bit).
        double sum = 0.0;
        if (!anyWraps_)
        {
            for (std::size_t j = 0; j < n_; ++j)
            {
                const double d = p[j] - q[j];
                sum += d * d;
            }
            return std::sqrt(sum);
        }
        for (std::size_t j = 0; j < n_; ++j)
        {
            double d = std::abs(p[j] - q[j]);
            if (map_.wraps(j) && d > kPi)
                d = 2.0 * kPi - d;
            sum += d * d;
        }
        return std::sqrt(sum);
    }

    void GuideTree::difference(const double *from, const double *to, double *out) const
    {
        for (std::size_t j = 0; j < n_; ++j)
        {
            out[j] = to[j] - from[j];
            if (map_.wraps(j))
                out[j] = std::remainder(out[j], 2.0 * kPi);
        }
    }

    void GuideTree::advance(const double *q, const double *delta, double t, double *out) const
    {
        for (std::size_t j = 0; j < n_; ++j)
        {
            out[j] = q[j] + t * delta[j];
            if (map_.wraps(j))
                out[j] = std::remainder(out[j], 2.0 * kPi);
        }
    }

    void GuideTree::sampleState(double *out)
    {
        for (std::size_t j = 0; j < n_; ++j)
            out[j] = std::uniform_real_distribution<double>(map_.lower()[j], map_.upper()[j])(rng_);
    }

    bool GuideTree::stateValid(const double *q)
    {
        map_.fromVector(q, a_);
        return si_->isValid(a_);
    }

    bool GuideTree::motionValid(const double *p, const double *q)
    {
        map_.fromVector(p, a_);
        map_.fromVector(q, b_);
        return si_->checkMotion(a_, b_);
    }

    bool GuideTree::segmentFree(const double *p, const ClearanceReport *fromP, bool walkP, const double *q,
                                const ClearanceReport *fromQ, bool walkQ)
    {
        // Certified from both ends in turn, as far as spines reach: [0, low] from p's side, [high, 1] from q's.
        // Each spine from a front without a report costs a distance query there, worth it only while spines are
        // long; what is left between the fronts is checked by the motion validator.
        difference(p, q, walkDelta_.data());
        const double length =
            std::sqrt(std::inner_product(walkDelta_.begin(), walkDelta_.end(), walkDelta_.begin(), 0.0));
        double low = 0.0, high = 1.0;
        const ClearanceReport *front[2] = {fromP, fromQ};
        bool open[2] = {walkP, walkQ};
        unsigned int spines[2] = {0, 0};
        for (unsigned int k = 0; open[0] || open[1]; ++k)
        {
            const int side = open[k % 2] ? int(k % 2) : 1 - int(k % 2);
            // The spine budget is looked at before a query is paid for.
            if (spines[side] > options_.walkSpines)
            {
                open[side] = false;
                continue;
            }
            if (!front[side])
            {
                advance(p, walkDelta_.data(), side == 0 ? low : high, walkState_.data());
                front[side] = &query(walkState_.data(), walkReport_[side], kExact);
                // The query tells validity too: a blocked end ends the check at once.
                if (!(front[side]->clearance > 0.0))
                    return false;
            }
            if (!certifies(front[side]))
            {
                open[side] = false;
                continue;
            }
            ++spines[side];
            if (front[side]->clearance <= burClearance_)
                ++statistics_.nearSpines;
            const double span = high - low;
            for (std::size_t j = 0; j < n_; ++j)
                walkStep_[j] = (side == 0 ? span : -span) * walkDelta_[j];
            const double t = certificate_->reach(*front[side], walkStep_.data());
            if (t >= 1.0)
            {
                ++statistics_.certifiedMotions;
                return true;
            }
            (side == 0 ? low : high) += (side == 0 ? t : -t) * span;
            front[side] = nullptr;
            if (t * span * length < options_.walkMinimum)
                open[side] = false;
        }
        // What the walks left, [low, high]: a query at its middle certifies as far as its spines reach either
        // way, and the pieces beyond are left in turn, while a piece is long and its spines are. The walks stop
        // where an end is near the world; the middle of a long motion seldom is. No cap on the queries: each one
        // kept certifies at least walkMinimum, more than the states its cost would check.
        pieces_.assign(1, {low, high});
        bool checked = false;
        while (!pieces_.empty())
        {
            const auto [a, b] = pieces_.back();
            pieces_.pop_back();
            if ((b - a) * length >= 2.0 * options_.walkMinimum)
            {
                const double m = 0.5 * (a + b);
                advance(p, walkDelta_.data(), m, walkState_.data());
                const ClearanceReport &middle = query(walkState_.data(), walkReport_[0], kExact);
                if (!(middle.clearance > 0.0))
                    return false;
                if (certifies(&middle))
                {
                    const double half = 0.5 * (b - a);
                    for (std::size_t j = 0; j < n_; ++j)
                        walkStep_[j] = half * walkDelta_[j];
                    const double ahead = std::min(certificate_->reach(middle, walkStep_.data()), 1.0);
                    for (std::size_t j = 0; j < n_; ++j)
                        walkStep_[j] = -walkStep_[j];
                    const double behind = std::min(certificate_->reach(middle, walkStep_.data()), 1.0);
                    if (std::max(ahead, behind) * half * length >= options_.walkMinimum)
                    {
                        ++statistics_.middleSpines;
                        if (middle.clearance <= burClearance_)
                            ++statistics_.nearSpines;
                        if (behind < 1.0)
                            pieces_.push_back({a, m - behind * half});
                        if (ahead < 1.0)
                            pieces_.push_back({m + ahead * half, b});
                        continue;
                    }
                }
            }
            advance(p, walkDelta_.data(), a, walkState_.data());
            advance(p, walkDelta_.data(), b, walkStep_.data());
            if (!motionValid(walkState_.data(), walkStep_.data()))
                return false;
            checked = true;
        }
        if (!checked)
            ++statistics_.certifiedMotions;
        return true;
    }

    bool GuideTree::coarselyFree(const double *p, const double *q, unsigned int levels)
    {
        // The motion validator's first states, in its order: the middle, then the middles of the halves, and so
        // on for this many levels. A blocked motion is almost always found among them, for a few checks, before
        // the checks and distance queries that make sure of a free one are paid for.
        difference(p, q, probeDelta_.data());
        for (unsigned int level = 1; level <= levels; ++level)
        {
            const unsigned int parts = 1u << level;
            for (unsigned int k = 1; k < parts; k += 2)
            {
                advance(p, probeDelta_.data(), double(k) / double(parts), probeState_.data());
                if (!stateValid(probeState_.data()))
                    return false;
            }
        }
        return true;
    }

    const ClearanceReport &GuideTree::query(const double *q, ClearanceReport &out, double stopBelow)
    {
        ++statistics_.distanceQueries;
        // Through the state interface, so that a subclass of the provider is asked as it wants to be.
        map_.fromVector(q, a_);
        out.nearestPoints = false;
        provider_->computeClearance(a_, out, stopBelow);
        return out;
    }

    const ClearanceReport *GuideTree::report(Tree &tree, std::size_t node)
    {
        if (!certificate_)
            return nullptr;
        if (tree.reportOf[node] == kNone)
        {
            if (tree.reportsUsed == tree.reports.size())
                tree.reports.emplace_back();
            tree.reportOf[node] = tree.reportsUsed++;
            // A node this near the world grows by checked steps: the rest of its report would go unused.
            query(tree.node(node), tree.reports[tree.reportOf[node]], burClearance_);
        }
        return &tree.reports[tree.reportOf[node]];
    }

    bool GuideTree::certifies(const ClearanceReport *r)
    {
        return r && !r->stoppedEarly && r->clearance > 0.0;
    }

    double GuideTree::burClearanceFor(const ClearanceReport &r) const
    {
        // A bur's spine from clearance d is about d / reach long. A lazy step advances lazySpacing motion-validator
        // steps per state check it pays, and a distance query costs queryCost state checks: from a clearance below
        // queryCost * lazySpacing * step * reach, a bur buys less progress for its query than lazy steps would.
        double reach = 0.0;
        for (const double radius : r.jointRadii)
            reach = std::max(reach, radius);
        const double even = options_.queryCost * options_.lazySpacing * minimumStep_ * reach;
        return std::max(options_.criticalDistance, std::isfinite(even) ? even : 0.0);
    }

    bool GuideTree::bursAt(const ClearanceReport *r) const
    {
        return certifies(r) && r->clearance > burClearance_;
    }

    std::size_t GuideTree::addNode(Tree &tree, const double *q, std::size_t parent, bool certified, bool lazy)
    {
        tree.nodes.insert(tree.nodes.end(), q, q + n_);
        tree.parent.push_back(parent);
        tree.certified.push_back(certified ? 1 : 0);
        tree.lazy.push_back(lazy ? 1 : 0);
        tree.reportOf.push_back(kNone);
        const std::size_t id = tree.size() - 1;
        tree.nearest.add(id);
        ++statistics_.nodes;
        return id;
    }

    GuideTree::Extend GuideTree::checkedStep(Tree &tree, std::size_t near, const double *target, std::size_t &added)
    {
        const double d = distance(tree.node(near), target);
        const bool reaches = d <= range_;
        if (reaches)
            std::copy(target, target + n_, step_.begin());
        else
        {
            difference(tree.node(near), target, delta_.data());
            advance(tree.node(near), delta_.data(), range_ / d, step_.data());
        }
        ++statistics_.checkedSteps;
        // Where burs are grown, a step is taken lazily: on its end state and its coarse states (bisection levels
        // down to lazySpacing of the motion validator's steps apart), which find almost every blocked step, and
        // checked in full only if it is still on the path when the shortcuts are done: most steps are not on the
        // trees' path, and most of those that are get cut by a shortcut. One found blocked then is cut from its
        // tree, with what grew from it (cutSubtree), and the trees grow on.
        const bool lazy = certificate_ != nullptr;
        if (!lazy)
        {
            if (!motionValid(tree.node(near), step_.data()))
                return Extend::Trapped;
        }
        else
        {
            unsigned int levels = options_.probeLevels;
            while (levels < 30 &&
                   std::ldexp(std::min(d, range_), -int(levels)) > options_.lazySpacing * minimumStep_)
                ++levels;
            if (!stateValid(step_.data()) || !coarselyFree(tree.node(near), step_.data(), levels))
                return Extend::Trapped;
            ++statistics_.lazySteps;
        }
        added = addNode(tree, step_.data(), near, false, lazy);
        return reaches ? Extend::Reached : Extend::Advanced;
    }

    GuideTree::Extend GuideTree::spineStep(Tree &tree, std::size_t node, const ClearanceReport &r,
                                           const double *target, double limit, bool checkedInstead,
                                           std::size_t &added)
    {
        difference(tree.node(node), target, delta_.data());
        const double length = std::sqrt(std::inner_product(delta_.begin(), delta_.end(), delta_.begin(), 0.0));
        const bool whole = length <= limit;
        if (!whole)
            for (double &d : delta_)
                d *= limit / length;
        const double reach = std::min(length, limit);
        const double t = certificate_->reach(r, delta_.data());
        if (t * reach < minimumStep_ && t < 1.0)
            return checkedInstead ? checkedStep(tree, node, target, added) : Extend::Trapped;
        advance(tree.node(node), delta_.data(), std::min(t, 1.0), step_.data());
        added = addNode(tree, step_.data(), node, true);
        ++statistics_.spines;
        statistics_.spineLength += std::min(t, 1.0) * reach;
        return t >= 1.0 && whole ? Extend::Reached : Extend::Advanced;
    }

    GuideTree::Extend GuideTree::grow(Tree &tree, const double *target, std::size_t &added)
    {
        tree.query = target;
        const std::size_t near = tree.nearest.nearest(kQuery);
        const ClearanceReport *r = report(tree, near);
        if (!bursAt(r))
            return checkedStep(tree, near, target, added);

        // A bur: the first spine aims at the sample (the Voronoi bias of RRT's extension), the others at random
        // states; every target is brought within spineReach. One distance query certifies them all.
        ++statistics_.burCount;
        Extend result = spineStep(tree, near, *r, target, options_.spineReach, true, added);
        for (unsigned int s = 1; s < options_.spines; ++s)
        {
            sampleState(target_.data());
            std::size_t node = 0;
            if (spineStep(tree, near, *r, target_.data(), options_.spineReach, false, node) != Extend::Trapped &&
                result == Extend::Trapped)
            {
                added = node;
                result = Extend::Advanced;
            }
        }
        return result;
    }

    GuideTree::Extend GuideTree::connect(Tree &tree, const double *target, std::size_t &reached,
                                         const std::function<bool()> &stop)
    {
        std::copy(target, target + n_, query_.begin());
        if (!certificate_)
        {
            // RRT-Connect's connect: extend from the nearest node until the target is reached or the tree stuck.
            Extend result;
            do
            {
                tree.query = query_.data();
                const std::size_t near = tree.nearest.nearest(kQuery);
                result = checkedStep(tree, near, query_.data(), reached);
            } while (result == Extend::Advanced && !stop());
            return result;
        }

        tree.query = query_.data();
        std::size_t node = tree.nearest.nearest(kQuery);
        for (unsigned int steps = 0; steps < options_.connectSteps && !stop(); ++steps)
        {
            const ClearanceReport *r = report(tree, node);
            const Extend result =
                bursAt(r) ? spineStep(tree, node, *r, query_.data(), std::numeric_limits<double>::infinity(), true,
                                      reached)
                          : checkedStep(tree, node, query_.data(), reached);
            if (result != Extend::Advanced)
                return result;
            node = reached;
        }
        return Extend::Advanced;
    }

    std::vector<std::vector<double>> GuideTree::join(const Tree &fromStart, std::size_t a, const Tree &fromGoal,
                                                     std::size_t b)
    {
        // Node a of the start tree and node b of the goal tree are the same state.
        std::vector<std::vector<double>> path;
        certifiedEdges_.clear();
        pathReports_.clear();
        lazyEdges_.clear();
        const auto reportOf = [](const Tree &tree, std::size_t node) -> const ClearanceReport *
        { return tree.reportOf[node] == kNone ? nullptr : &tree.reports[tree.reportOf[node]]; };
        for (std::size_t i = a; i != kNone; i = fromStart.parent[i])
        {
            path.emplace_back(fromStart.node(i), fromStart.node(i) + n_);
            pathReports_.push_back(reportOf(fromStart, i));
            if (fromStart.parent[i] != kNone)
            {
                certifiedEdges_.push_back(fromStart.certified[i]);
                lazyEdges_.push_back(fromStart.lazy[i] ? LazyEdge{true, i} : LazyEdge{});
            }
        }
        std::reverse(path.begin(), path.end());
        std::reverse(pathReports_.begin(), pathReports_.end());
        std::reverse(certifiedEdges_.begin(), certifiedEdges_.end());
        std::reverse(lazyEdges_.begin(), lazyEdges_.end());
        for (std::size_t i = b; fromGoal.parent[i] != kNone; i = fromGoal.parent[i])
        {
            const std::size_t next = fromGoal.parent[i];
            path.emplace_back(fromGoal.node(next), fromGoal.node(next) + n_);
            pathReports_.push_back(reportOf(fromGoal, next));
            certifiedEdges_.push_back(fromGoal.certified[i]);
            lazyEdges_.push_back(fromGoal.lazy[i] ? LazyEdge{false, i} : LazyEdge{});
        }
        return path;
    }

    std::vector<std::vector<double>> GuideTree::solve(const std::vector<double> &start,
                                                      const std::vector<double> &goal,
                                                      const std::function<bool()> &stop)
    {
        statistics_ = Statistics();
        statistics_.burs = certificate_ != nullptr;
        rawPath_.clear();
        certifiedEdges_.clear();
        Tree *fromStart = fromStart_.get(), *fromGoal = fromGoal_.get();
        fromStart->clear();
        fromGoal->clear();
        addNode(*fromStart, start.data(), kNone, false);
        addNode(*fromGoal, goal.data(), kNone, false);
        if (certificate_)
        {
            // The start's whole report (it is the start tree's first) gives the robot's reach.
            burClearance_ = -std::numeric_limits<double>::infinity();
            const ClearanceReport &root = *report(*fromStart, 0);
            burClearance_ = burClearanceFor(root);
            statistics_.burClearance = burClearance_;
        }

        std::vector<std::vector<double>> path;
        if (certificate_)
        {
            // The goal is the goal tree's first new node: the start tree connects to it by spines.
            std::size_t reached = 0;
            if (connect(*fromStart, goal.data(), reached, stop) == Extend::Reached)
                path = join(*fromStart, reached, *fromGoal, 0);
        }
        else if (motionValid(start.data(), goal.data()))
        {
            path = {start, goal};
            certifiedEdges_ = {0};
            lazyEdges_.assign(1, LazyEdge{});
            pathReports_.assign(2, nullptr);
        }

        Tree *grown = fromStart, *other = fromGoal;
        std::size_t iteration = 0;
        for (;;)
        {
            for (; path.empty() && iteration < options_.maxIterations && !stop(); ++iteration)
            {
                ++statistics_.iterations;
                sampleState(sample_.data());
                std::size_t added = 0;
                if (grow(*grown, sample_.data(), added) != Extend::Trapped)
                {
                    const std::vector<double> reachedState(grown->node(added), grown->node(added) + n_);
                    std::size_t joined = 0;
                    if (connect(*other, reachedState.data(), joined, stop) == Extend::Reached)
                        path = grown == fromStart ? join(*fromStart, added, *fromGoal, joined)
                                                  : join(*fromStart, joined, *fromGoal, added);
                }
                std::swap(grown, other);
            }
            rawPath_ = path;
            if (path.empty())
                break;
            const std::size_t blockedEdge = shortcut(path, stop);
            if (blockedEdge == kNone)
                break;
            // A lazily taken step of the trees' path is blocked: it goes, with everything grown from it, and the
            // trees grow on.
            ++statistics_.stepsUndone;
            const LazyEdge &edge = lazyEdges_[blockedEdge];
            cutSubtree(edge.inStartTree ? *fromStart : *fromGoal, edge.child);
            path.clear();
        }
        return path;
    }

    bool GuideTree::between(const double *a, const double *b, const double *c)
    {
        // b lies on the segment a -> c, as the motion validator interpolates it, to within kStraight: robot
        // points then move by at most the robot's reach times that, far below the certificates' slack (1e-9).
        constexpr double kStraight = 1e-12;
        difference(a, b, toMiddle_.data());
        difference(a, c, toEnd_.data());
        const double along = std::inner_product(toMiddle_.begin(), toMiddle_.end(), toEnd_.begin(), 0.0);
        const double squared = std::inner_product(toEnd_.begin(), toEnd_.end(), toEnd_.begin(), 0.0);
        if (!(along > 0.0 && along < squared))
            return false;
        const double s = along / squared;
        double off = 0.0;
        for (std::size_t j = 0; j < n_; ++j)
            off = std::max(off, std::abs(toMiddle_[j] - s * toEnd_[j]));
        return off <= kStraight;
    }

    std::vector<std::size_t> GuideTree::straightRuns(const std::vector<std::vector<double>> &path)
    {
        // Edge k (waypoint k -> k + 1) continues the run of edge k - 1 when both are spines and the run's first
        // waypoint, waypoint k and waypoint k + 1 lie on one line.
        const std::size_t edges = path.empty() ? 0 : path.size() - 1;
        std::vector<std::size_t> run(edges);
        std::iota(run.begin(), run.end(), std::size_t(0));
        if (certifiedEdges_.size() != edges)
            return run;
        std::size_t first = 0;  // the first waypoint of edge k - 1's run
        for (std::size_t k = 1; k < edges; ++k)
        {
            if (certifiedEdges_[k] && certifiedEdges_[k - 1] &&
                between(path[first].data(), path[k].data(), path[k + 1].data()))
                run[k] = run[k - 1];
            else
                first = k;
        }
        return run;
    }

    void GuideTree::cutSubtree(Tree &tree, std::size_t root)
    {
        // A node comes after its parent: one pass in order finds every descendant.
        std::vector<char> cut(tree.size(), 0);
        cut[root] = 1;
        for (std::size_t i = root; i < tree.size(); ++i)
        {
            if (i != root && (tree.parent[i] == kNone || !cut[tree.parent[i]]))
                continue;
            cut[i] = 1;
            tree.nearest.remove(i);
        }
    }

    std::size_t GuideTree::shortcut(std::vector<std::vector<double>> &path, const std::function<bool()> &stop)
    {
        // The waypoints' reports: the trees' where they queried the node, else queried on first use.
        pathReports_.resize(path.size(), nullptr);
        const bool shorten = options_.shortcutAttempts > 0 && path.size() > 2;
        std::deque<ClearanceReport> queried;
        const auto reportAt = [&](std::size_t i) -> const ClearanceReport &
        {
            if (!pathReports_[i])
            {
                queried.emplace_back();
                pathReports_[i] = &query(path[i].data(), queried.back(), kExact);
            }
            return *pathReports_[i];
        };
        // A shortcut between the same two waypoints is the same motion: once blocked, it stays blocked. The
        // waypoints keep the numbers they had in the unshortened path.
        std::vector<std::size_t> number(path.size());
        std::iota(number.begin(), number.end(), std::size_t(0));
        std::unordered_set<std::uint64_t> blocked;
        const auto pairOf = [&](std::size_t i, std::size_t j)
        { return std::uint64_t(number[i]) << 32 | std::uint64_t(number[j]); };
        // A shortcut inside a straight run of spines is those spines: free without a check. A shortcut that is
        // not becomes an edge of a run of its own.
        std::vector<std::size_t> run = straightRuns(path);
        std::size_t nextRun = run.size();
        // A shortcut that passes its coarse states is taken at once and checked in full only if it is still on
        // the path when the attempts are over: most are cut again by later shortcuts, and their checks would be
        // lost. Each taken shortcut keeps what it replaced, which is put back if it turns out blocked.
        struct Replaced
        {
            std::vector<std::vector<double>> waypoints;
            std::vector<std::size_t> number;
            std::vector<const ClearanceReport *> reports;
            std::vector<std::size_t> run, unchecked;  ///< per replaced edge
        };
        // Per edge: kChecked, kLazyStep (a step of the trees taken on its coarse states) or its Replaced.
        constexpr std::size_t kChecked = kNone, kLazyStep = kNone - 1;
        std::vector<Replaced> replaced;
        std::vector<std::size_t> unchecked(path.size() - 1, kChecked);
        for (std::size_t e = 0; e < unchecked.size() && e < lazyEdges_.size(); ++e)
            if (lazyEdges_[e].lazy())
                unchecked[e] = kLazyStep;
        const auto take = [&](std::size_t i, std::size_t j, std::size_t edgeRun, std::size_t edgeUnchecked)
        {
            const auto first = std::ptrdiff_t(i) + 1, last = std::ptrdiff_t(j);
            if (edgeUnchecked != kChecked)
            {
                Replaced &r = replaced[edgeUnchecked];
                r.waypoints.assign(std::make_move_iterator(path.begin() + first),
                                   std::make_move_iterator(path.begin() + last));
                r.number.assign(number.begin() + first, number.begin() + last);
                r.reports.assign(pathReports_.begin() + first, pathReports_.begin() + last);
                r.run.assign(run.begin() + first - 1, run.begin() + last);
                r.unchecked.assign(unchecked.begin() + first - 1, unchecked.begin() + last);
            }
            path.erase(path.begin() + first, path.begin() + last);
            number.erase(number.begin() + first, number.begin() + last);
            pathReports_.erase(pathReports_.begin() + first, pathReports_.begin() + last);
            run.erase(run.begin() + first, run.begin() + last);
            unchecked.erase(unchecked.begin() + first, unchecked.begin() + last);
            run[i] = edgeRun;
            unchecked[i] = edgeUnchecked;
        };
        // stop is polled between attempts: the motion checks of long segments add up to tens of milliseconds,
        // and a stop request must not wait for them.
        for (unsigned int k = 0; shorten && k < options_.shortcutAttempts && path.size() > 2 && !stop(); ++k)
        {
            std::uniform_int_distribution<std::size_t> pick(0, path.size() - 1);
            std::size_t i = pick(rng_), j = pick(rng_);
            if (i > j)
                std::swap(i, j);
            if (j < i + 2 || blocked.count(pairOf(i, j)))
                continue;
            if (run[i] == run[j - 1])
            {
                ++statistics_.straightShortcuts;
                take(i, j, run[i], kChecked);
            }
            else if (coarselyFree(path[i].data(), path[j].data(), options_.probeLevels))
            {
                replaced.emplace_back();
                take(i, j, nextRun++, replaced.size() - 1);
            }
            else
                blocked.insert(pairOf(i, j));
        }
        // The taken shortcuts and steps still on the path, checked in full; a blocked shortcut gives back what it
        // replaced, whose own unchecked edges come next. After a stop request no shortcut is checked: each gives
        // back its edges, down to the trees' path, whose steps are checked all the same (a path found is not
        // thrown away for a few motion checks).
        for (std::size_t e = 0; e + 1 < path.size();)
        {
            if (unchecked[e] == kChecked)
            {
                ++e;
                continue;
            }
            const bool step = unchecked[e] == kLazyStep;
            const bool free = (step || !stop()) &&
                              (certificate_ ? segmentFree(path[e].data(), &reportAt(e), true, path[e + 1].data(),
                                                          &reportAt(e + 1), true)
                                            : motionValid(path[e].data(), path[e + 1].data()));
            if (free)
            {
                if (step)
                {
                    // Checked now: a later path through this node need not check it again.
                    const LazyEdge &edge = lazyEdges_[number[e]];
                    (edge.inStartTree ? *fromStart_ : *fromGoal_).lazy[edge.child] = 0;
                }
                unchecked[e] = kChecked;
                ++e;
                continue;
            }
            if (step)
                return number[e];
            ++statistics_.shortcutsUndone;
            blocked.insert(pairOf(e, e + 1));
            Replaced &r = replaced[unchecked[e]];
            const auto at = std::ptrdiff_t(e) + 1;
            path.insert(path.begin() + at, std::make_move_iterator(r.waypoints.begin()),
                        std::make_move_iterator(r.waypoints.end()));
            number.insert(number.begin() + at, r.number.begin(), r.number.end());
            pathReports_.insert(pathReports_.begin() + at, r.reports.begin(), r.reports.end());
            run[e] = r.run.front();
            run.insert(run.begin() + at, r.run.begin() + 1, r.run.end());
            unchecked[e] = r.unchecked.front();
            unchecked.insert(unchecked.begin() + at, r.unchecked.begin() + 1, r.unchecked.end());
        }
        if (shorten && options_.cutCorners)
            cutCornersOf(path, stop);
        return kNone;
    }

    void GuideTree::cutCornersOf(std::vector<std::vector<double>> &path, const std::function<bool()> &stop)
    {
        std::vector<double> p(n_), q(n_), back(n_), ahead(n_);
        for (std::size_t k = 1; k + 1 < path.size() && !stop(); ++k)
        {
            const std::vector<double> &corner = path[k];
            difference(corner.data(), path[k - 1].data(), back.data());
            difference(corner.data(), path[k + 1].data(), ahead.data());
            bool cut = false;
            for (double t = 0.5; t > 0.1 && !cut; t *= 0.5)
            {
                advance(corner.data(), back.data(), t, p.data());
                advance(corner.data(), ahead.data(), t, q.data());
                // p becomes a waypoint: the motion validator assumes its first state valid, so p is checked.
                cut = certificate_ ? coarselyFree(p.data(), q.data(), options_.probeLevels) &&
                                         segmentFree(p.data(), nullptr, true, q.data(), nullptr, true)
                                   : stateValid(p.data()) && motionValid(p.data(), q.data());
            }
            if (!cut)
                continue;
            ++statistics_.cornersCut;
            path[k] = p;
            path.insert(path.begin() + std::ptrdiff_t(k) + 1, q);
            pathReports_[k] = nullptr;
            pathReports_.insert(pathReports_.begin() + std::ptrdiff_t(k) + 1, nullptr);
            ++k;
        }
    }

    std::vector<std::vector<double>> findGuidePath(const ob::SpaceInformationPtr &si, const JointVectorMap &map,
                                                   const std::vector<double> &start, const std::vector<double> &goal,
                                                   std::uint32_t seed, const std::function<bool()> &stop,
                                                   std::size_t maxExtensions)
    {
        GuideTree::Options options;
        options.maxIterations = maxExtensions;
        GuideTree tree(si, map, seed, options);
        return tree.solve(start, goal, stop);
    }
}  // namespace burstar
