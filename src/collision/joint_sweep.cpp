#include "joint_sweep.h"

#include "burstar/robot/sine_cosine.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <limits>

namespace burstar
{
    namespace
    {
        constexpr double kInfinity = std::numeric_limits<double>::infinity();
        // Certificates stop this far short of touching: far above rounding, far below any clearance that
        // matters.
        constexpr double kSweepSlack = 1e-9;
        constexpr double kTwoPi = 6.283185307179586476925286766559;
    }  // namespace

    JointSweep::JointSweep(const RobotBody &body, const ObstacleSet &obstacles, const WorldPairs &world,
                           const SelfPairs &self, bool fclOnly)
      : body_(body), obstacles_(obstacles), world_(world), self_(self),
        // Sweeps place spheres only; a robot with boxes or cylinders is checked state by state.
        canSweep_(body.robot().dof(), !fclOnly && body.spheresOnly() ? 1 : 0)
    {
        const RobotModel &robot = body.robot();
        const std::size_t dof = robot.dof();
        const auto linkOf = [&](std::size_t e) { return static_cast<std::size_t>(body.link(e).link); };
        unmovedPartners_.resize(body.linkCount() * dof);
        for (std::size_t e = 0; e < body.linkCount(); ++e)
            for (std::size_t joint = 0; joint < dof; ++joint)
            {
                Range &range = unmovedPartners_[e * dof + joint];
                range.begin = static_cast<std::uint32_t>(partnerIndex_.size());
                for (std::uint32_t i = self.partnersBegin(e); i < self.partnersEnd(e); ++i)
                    if (!robot.moves(joint, linkOf(self.partner(i))))
                        partnerIndex_.push_back(i);
                range.end = static_cast<std::uint32_t>(partnerIndex_.size());
            }
        for (std::size_t joint = 0; joint < dof; ++joint)
        {
            unmovedLinkRange_.push_back({static_cast<std::uint32_t>(unmovedLinks_.size()), 0});
            for (std::size_t e = 0; e < body.linkCount(); ++e)
                if (!robot.moves(joint, linkOf(e)))
                    unmovedLinks_.push_back(static_cast<std::uint32_t>(e));
            unmovedLinkRange_.back().end = static_cast<std::uint32_t>(unmovedLinks_.size());
            unmovedPairRange_.push_back({static_cast<std::uint32_t>(unmovedPairs_.size()), 0});
            for (std::size_t p = 0; p < self.size(); ++p)
            {
                const bool movesA = robot.moves(joint, linkOf(static_cast<std::size_t>(self.pair(p).a)));
                const bool movesB = robot.moves(joint, linkOf(static_cast<std::size_t>(self.pair(p).b)));
                if (movesA == movesB)
                    unmovedPairs_.push_back(static_cast<std::uint32_t>(p));
            }
            unmovedPairRange_.back().end = static_cast<std::uint32_t>(unmovedPairs_.size());
        }
    }

    void JointSweep::resize(CollisionScratch &scratch) const
    {
        SweepScratch &sweep = scratch.sweep;
        const std::size_t links = body_.linkCount();
        const std::size_t dof = body_.robot().dof();
        body_.resize(sweep.base);
        if (sweep.baseDistance.size() < links)
        {
            sweep.baseDistance.resize(links);
            sweep.baseDistanceCap.resize(links);
        }
        if (sweep.spheres.size() < body_.sphereCount())
            sweep.spheres.resize(body_.sphereCount());
        if (sweep.clusters.size() < body_.clusterCount())
            sweep.clusters.resize(body_.clusterCount());
        if (sweep.basePairDistance.size() < self_.size())
        {
            sweep.basePairDistance.resize(self_.size());
            sweep.basePairCap.resize(self_.size());
        }
        if (sweep.baseReach.size() < links * dof)
            sweep.baseReach.resize(links * dof);
        if (sweep.baseUnmovedState.size() < dof)
            sweep.baseUnmovedState.resize(dof);
        // Nothing of another world's sweep base can be reused.
        sweep.base.chain.invalidate();
    }

    double JointSweep::distance(std::size_t e, const Eigen::Vector3d &bound, const Eigen::Vector3d *clusterCentres,
                                const Eigen::Vector3d *sphereCentres, double cap, bool world,
                                const std::size_t *selfJoint, const CollisionScratch &scratch) const
    {
        const RobotBody &body = body_;
        const ObstacleSet &obstacles = obstacles_;
        const WorldPairs &worldPairs = world_;
        const SelfPairs &selfPairs = self_;
        const RobotBody::GeometricLink &entry = body.link(e);
        double best = cap;
        // As in WorldPairs::linkDistance: squared distances against (best + radius)^2, a square root only on
        // improvement.
        auto visit = [&](const auto &squaredDistance, std::int32_t) BURSTAR_ALWAYS_INLINE -> bool
        {
            const double linkReach = best + entry.boundRadius;
            if (squaredDistance(bound) >= linkReach * linkReach)
                return false;
            for (std::uint32_t c = entry.firstCluster; c < entry.firstCluster + entry.clusterCount; ++c)
            {
                const RobotBody::Cluster &cluster = body.cluster(c);
                if (entry.clusterCount > 1)
                {
                    const double reach = best + cluster.radius;
                    if (squaredDistance(clusterCentres[c]) >= reach * reach)
                        continue;
                }
                for (std::uint32_t i = cluster.firstSphere; i < cluster.firstSphere + cluster.sphereCount; ++i)
                {
                    const double radius = body.sphere(i).radius;
                    const double limit = best + radius;
                    const double squared = squaredDistance(sphereCentres[i]);
                    if (squared < limit * limit)
                    {
                        best = std::max(std::sqrt(squared) - radius, 0.0);
                        if (best <= 0.0)
                            return true;
                    }
                }
            }
            return false;
        };
        // The obstacle the clearance queries found nearest to this link first: the bound it gives prunes most
        // others.
        const auto linkReach = [&] { return best + entry.boundRadius; };
        if (world && obstacles.visitKernelsNear(worldPairs.obstaclesOf(e), scratch.nearestObstacle[e], bound,
                                                linkReach, visit))
            return 0.0;
        if (!selfJoint)
            return best;

        // Partners the joint does not move stand still at the sweep base: obstacles made of spheres.
        const RobotGeometry &base = scratch.sweep.base;
        const Range &partners = unmovedPartners(e, *selfJoint);
        for (std::uint32_t k = partners.begin; k < partners.end && best > 0.0; ++k)
        {
            const std::uint32_t l = selfPairs.partner(partnerIndex_[k]);
            best = selfPairs.sphereDistance(e, bound, clusterCentres, sphereCentres, l, base.boundCentres[l],
                                            base.clusterCentres.data(), base.sphereCentres.data(), best);
        }
        return best;
    }

    double JointSweep::basePairDistance(std::size_t pair, double cap, CollisionScratch &scratch) const
    {
        SweepScratch &sweep = scratch.sweep;
        double &known = sweep.basePairDistance[pair];
        double &knownCap = sweep.basePairCap[pair];
        // As baseDistance: exact below the cap it was computed with, else only known to be at least that.
        if (known < knownCap || known >= cap)
            return known;
        const RobotGeometry &base = sweep.base;
        const auto a = static_cast<std::size_t>(self_.pair(pair).a);
        const auto b = static_cast<std::size_t>(self_.pair(pair).b);
        known = self_.sphereDistance(a, base.boundCentres[a], base.clusterCentres.data(), base.sphereCentres.data(),
                                     b, base.boundCentres[b], base.clusterCentres.data(), base.sphereCentres.data(),
                                     cap);
        knownCap = cap;
        return known;
    }

    double JointSweep::baseDistance(std::size_t e, std::size_t joint, double cap, bool self,
                                    CollisionScratch &scratch) const
    {
        SweepScratch &sweep = scratch.sweep;
        const RobotGeometry &base = sweep.base;
        // A remembered value serves when it is exact (below the cap it was computed with) or already enough.
        double &world = sweep.baseDistance[e];
        double &worldCap = sweep.baseDistanceCap[e];
        if (!(world < worldCap || world >= cap))
        {
            world = distance(e, base.boundCentres[e], base.clusterCentres.data(), base.sphereCentres.data(), cap, true,
                             nullptr, scratch);
            worldCap = cap;
        }
        double result = world;
        if (!self)
            return result;
        // And the self partners the joint does not move: pair by pair, remembered for every joint's edges.
        const Range &partners = unmovedPartners(e, joint);
        for (std::uint32_t k = partners.begin; k < partners.end && result > 0.0; ++k)
            result = std::min(result,
                              basePairDistance(self_.partnerPair(partnerIndex_[k]), std::min(result, cap), scratch));
        return result;
    }

    void JointSweep::takeBase(const double *from, std::size_t joint, CollisionScratch &scratch) const
    {
        // The samples are offsets of the moving joint from the base, so any base that differs from `from` in
        // that joint alone serves: the edges out of one lattice state share one base, certified prefix or not.
        const KinematicChain &chain = body_.robot().kinematics();
        SweepScratch &sweep = scratch.sweep;
        if (chain.differsAtMostIn(sweep.base.chain, from, joint))
            return;
        RobotGeometry &base = sweep.base;
        RobotGeometry &current = scratch.geometry;
        std::size_t changed = 0;
        const bool currentPlaced =
            std::all_of(current.centresReady.begin(), current.centresReady.begin() + long(body_.linkCount()),
                        [](char ready) { return ready != 0; });
        if (currentPlaced && chain.differsAtMostIn(current.chain, from, joint))
            std::swap(current, base);  // the clearance query of the state being expanded placed everything
        else
        {
            changed = body_.updatePoses(from, base);
            for (std::size_t e = changed; e < body_.linkCount(); ++e)
            {
                body_.placeBound(base, e);
                body_.placeCentres(base, e);
            }
        }
        std::fill(sweep.baseDistance.begin() + long(changed), sweep.baseDistance.end(), -kInfinity);
        std::fill(sweep.baseDistanceCap.begin() + long(changed), sweep.baseDistanceCap.end(), -kInfinity);
        std::fill(sweep.baseReach.begin(), sweep.baseReach.end(), -1.0);
        std::fill(sweep.baseUnmovedState.begin(), sweep.baseUnmovedState.end(), 0);
        std::fill(sweep.basePairDistance.begin(), sweep.basePairDistance.end(), -kInfinity);
        std::fill(sweep.basePairCap.begin(), sweep.basePairCap.end(), -kInfinity);
    }

    bool JointSweep::unmovedTouches(std::size_t joint, bool self, CollisionScratch &scratch) const
    {
        // What the joint does not move is where it is at the base, at every sample: links against the world,
        // and the self pairs whose relative pose the joint does not change. Touching there, every sample does.
        char &unmoved = scratch.sweep.baseUnmovedState[joint];
        if (unmoved == 0)
        {
            unmoved = 1;
            const Range &links = unmovedLinkRange_[joint];
            for (std::uint32_t k = links.begin; k < links.end && unmoved == 1; ++k)
                if (baseDistance(unmovedLinks_[k], joint, 2.0 * kSweepSlack, false, scratch) <= 0.0)
                    unmoved = 2;
            const Range &pairs = unmovedPairRange_[joint];
            for (std::uint32_t k = pairs.begin; k < pairs.end && self && unmoved == 1; ++k)
                if (basePairDistance(unmovedPairs_[k], 2.0 * kSweepSlack, scratch) <= 0.0)
                    unmoved = 2;
        }
        return unmoved == 2;
    }

    std::size_t JointSweep::firstContact(const double *from, std::size_t joint, const double *values,
                                         std::size_t count, bool self, CollisionScratch &scratch) const
    {
        const RobotBody &body = body_;
        assert(canSweep(joint));
        takeBase(from, joint, scratch);
        if (count == 0)
            return 0;

        SweepScratch &sweep = scratch.sweep;
        const RobotGeometry &base = sweep.base;
        const RobotModel &robot = body.robot();
        const Joint &moving = robot.joints()[joint];
        const auto jointLink = static_cast<std::size_t>(moving.link);
        const Eigen::Vector3d point = base.chain.poses[jointLink].translation();
        const Eigen::Vector3d direction = base.chain.poses[jointLink].linear() * moving.axis;
        const bool translate = moving.type == JointType::Prismatic;
        const double baseValue = base.chain.jointValues[joint];
        const bool wraps = moving.wraps();
        auto offsetOf = [baseValue, wraps](double value)
        {
            const double offset = value - baseValue;
            return wraps ? std::remainder(offset, kTwoPi) : offset;
        };
        std::vector<double> &offsets = sweep.offsets;
        offsets.resize(count);
        double maxOffset = 0.0, lowest = kInfinity, highest = -kInfinity;
        for (std::size_t i = 0; i < count; ++i)
        {
            offsets[i] = offsetOf(values[i]);
            maxOffset = std::max(maxOffset, std::abs(offsets[i]));
            lowest = std::min(lowest, offsets[i]);
            highest = std::max(highest, offsets[i]);
        }
        if (unmovedTouches(joint, self, scratch))
            return 0;

        // Link by link: the first sample in the given order at which the link touches something. Samples later
        // than the earliest contact found so far no longer matter.
        const std::size_t *selfJoint = self ? &joint : nullptr;
        sweep.turnReady.assign(count, 0);
        if (sweep.turns.size() < count)
            sweep.turns.resize(count);
        std::size_t first = count;
        for (std::size_t e = body.firstFrom(jointLink); e < body.linkCount() && first > 0; ++e)
        {
            const RobotBody::GeometricLink &entry = body.link(e);
            if (!robot.moves(joint, static_cast<std::size_t>(entry.link)))
                continue;
            // How far any of the link's points travels per unit of joint motion.
            double &reach = sweep.baseReach[e * robot.dof() + joint];
            if (!(reach >= 0.0))
            {
                reach = translate ? 1.0 : 0.0;
                for (std::uint32_t c = entry.firstCluster; c < entry.firstCluster + entry.clusterCount && !translate;
                     ++c)
                    reach = std::max(reach, (base.clusterCentres[c] - point).cross(direction).norm() +
                                                body.cluster(c).radius);
            }
            const double needed = reach * maxOffset + 2.0 * kSweepSlack;
            const double atBase = baseDistance(e, joint, needed, self, scratch);
            if (atBase >= needed)
                continue;  // free all along the motion
            // A certificate: the link is free within halfWidth of the offset it was measured at.
            auto halfWidth = [reach](double distance)
            { return reach > 0.0 ? (distance - kSweepSlack) / reach : (distance > kSweepSlack ? kInfinity : -1.0); };
            const double baseHalfWidth = halfWidth(atBase);
            sweep.certificateAt.clear();
            sweep.certificateRadius.clear();
            for (std::size_t i = 0; i < first; ++i)
            {
                const double offset = offsets[i];
                if (std::abs(offset) < baseHalfWidth)
                    continue;
                bool certified = false;
                for (std::size_t k = 0; k < sweep.certificateAt.size() && !certified; ++k)
                    certified = std::abs(offset - sweep.certificateAt[k]) < sweep.certificateRadius[k];
                if (certified)
                    continue;

                // Place the link at this sample: turned (or shifted) about the joint axis from the base.
                Eigen::Matrix3d &turn = sweep.turns[i];
                if (!translate && !sweep.turnReady[i])
                {
                    // Rodrigues: c I + s [u]x + (1 - c) u u^T.
                    double s = 0.0, c = 1.0;
                    sineCosine(offset, s, c);
                    const double t = 1.0 - c;
                    const double ux = direction.x(), uy = direction.y(), uz = direction.z();
                    turn << c + t * ux * ux, t * ux * uy - s * uz, t * ux * uz + s * uy,
                            t * uy * ux + s * uz, c + t * uy * uy, t * uy * uz - s * ux,
                            t * uz * ux - s * uy, t * uz * uy + s * ux, c + t * uz * uz;
                    sweep.turnReady[i] = 1;
                }
                auto place = [&](const Eigen::Vector3d &p) -> Eigen::Vector3d
                {
                    if (translate)
                        return p + offset * direction;
                    return point + turn * (p - point);
                };
                const Eigen::Vector3d bound = place(base.boundCentres[e]);
                for (std::uint32_t c = entry.firstCluster; c < entry.firstCluster + entry.clusterCount; ++c)
                    sweep.clusters[c] = place(base.clusterCentres[c]);
                for (std::uint32_t k = entry.firstSphere; k < entry.firstSphere + entry.sphereCount; ++k)
                    sweep.spheres[k] = place(base.sphereCentres[k]);

                // Enough to certify the farthest sample from here, no more: a small cap prunes most pairs.
                const double cap = reach * std::max(offset - lowest, highest - offset) + 2.0 * kSweepSlack;
                const double distance = this->distance(e, bound, sweep.clusters.data(), sweep.spheres.data(), cap,
                                                       true, selfJoint, scratch);
                if (distance <= 0.0)
                {
                    first = i;
                    break;
                }
                sweep.certificateAt.push_back(offset);
                sweep.certificateRadius.push_back(halfWidth(distance));
            }
        }
        return first;
    }
}  // namespace burstar
