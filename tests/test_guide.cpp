// The guide path: the certificate of spines that move several joints at once (SpineCertificate) against measured
// displacements and dense re-checks, the bur tree that grows the guide (GuideTree) on the paper's arms, the
// Panda and a generic provider, and the planners' promise that a found guide is a solution.

#include <algorithm>
#include <cmath>
#include <random>

#include <gtest/gtest.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/util/Console.h>

#include "burstar/planners/bur_arastar.h"
#include "burstar/planners/lattice_arastar.h"
#include "burstar/search/arastar.h"
#include "burstar/search/bur_primitives.h"
#include "burstar/search/experience.h"
#include "burstar/search/guide_tree.h"
#include "burstar/search/spine_certificate.h"
#include "config_problems.h"

namespace ob = ompl::base;
namespace og = ompl::geometric;

namespace
{
    constexpr double kDenseStep = 0.002;  // rad of joint-space distance between re-checked states

    class GuideTest : public ::testing::Test
    {
    protected:
        void SetUp() override { ompl::msg::setLogLevel(ompl::msg::LOG_ERROR); }
    };

    std::vector<double> randomState(const burstar::JointVectorMap &map, std::mt19937 &rng)
    {
        std::vector<double> q(map.size());
        for (std::size_t j = 0; j < q.size(); ++j)
            q[j] = std::uniform_real_distribution<double>(map.lower()[j], map.upper()[j])(rng);
        return q;
    }

    // From q to a random state of the joint limits.
    std::vector<double> towardsRandomState(const burstar::JointVectorMap &map, std::mt19937 &rng,
                                           const std::vector<double> &q)
    {
        const std::vector<double> target = randomState(map, rng);
        std::vector<double> delta(q.size());
        for (std::size_t j = 0; j < q.size(); ++j)
            delta[j] = target[j] - q[j];
        return delta;
    }

    double norm(const std::vector<double> &v)
    {
        double s = 0.0;
        for (const double x : v)
            s += x * x;
        return std::sqrt(s);
    }

    // Robot points to measure: every shape's centre and extreme points (sphere poles, box corners, cylinder rims).
    std::vector<Eigen::Vector3d> robotPoints(const burstar::RobotModel &robot, const std::vector<double> &q)
    {
        std::vector<Eigen::Vector3d> points;
        const auto poses = robot.forwardKinematics(q);
        for (std::size_t k = 0; k < robot.linkCount(); ++k)
            for (const burstar::Shape &shape : robot.links()[k].shapes)
            {
                const Eigen::Isometry3d pose = poses[k] * shape.pose;
                points.push_back(pose.translation());
                if (shape.type == burstar::ShapeType::Sphere)
                    for (int axis = 0; axis < 3; ++axis)
                        for (const double sign : {-1.0, 1.0})
                            points.push_back(pose * (sign * shape.size.x() * Eigen::Vector3d::Unit(axis)));
                else if (shape.type == burstar::ShapeType::Box)
                    for (int corner = 0; corner < 8; ++corner)
                        points.push_back(pose * Eigen::Vector3d((corner & 1 ? 0.5 : -0.5) * shape.size.x(),
                                                                (corner & 2 ? 0.5 : -0.5) * shape.size.y(),
                                                                (corner & 4 ? 0.5 : -0.5) * shape.size.z()));
                else
                    for (const double z : {-0.5 * shape.size.y(), 0.5 * shape.size.y()})
                        for (const double x : {-shape.size.x(), shape.size.x()})
                            points.push_back(pose * Eigen::Vector3d(x, 0.0, z));
            }
        return points;
    }

    // The longest way any measured robot point travels along q + s * delta, s <= t (sums of chords, so never more
    // than the true arc length), and the largest distance it gets from where it was.
    struct Travel
    {
        double arc{0.0};
        double displacement{0.0};
    };
    Travel measuredTravel(const burstar::RobotModel &robot, const std::vector<double> &q,
                          const std::vector<double> &delta, double t)
    {
        const auto origin = robotPoints(robot, q);
        auto previous = origin;
        std::vector<double> arcs(origin.size(), 0.0);
        Travel travel;
        std::vector<double> s(q.size());
        const int steps = 200;
        for (int k = 1; k <= steps; ++k)
        {
            for (std::size_t j = 0; j < q.size(); ++j)
                s[j] = q[j] + t * k / steps * delta[j];
            const auto moved = robotPoints(robot, s);
            for (std::size_t i = 0; i < moved.size(); ++i)
            {
                arcs[i] += (moved[i] - previous[i]).norm();
                travel.arc = std::max(travel.arc, arcs[i]);
                travel.displacement = std::max(travel.displacement, (moved[i] - origin[i]).norm());
            }
            previous = moved;
        }
        return travel;
    }

    // Every state of the motion q -> q + t * delta, kDenseStep apart, is free (world and, where checked, self).
    bool denselyFree(const burstar::ClearanceValidityChecker &checker, const std::vector<double> &q,
                     const std::vector<double> &delta, double t)
    {
        const int samples = 1 + int(t * norm(delta) / kDenseStep);
        std::vector<double> s(q.size());
        for (int k = 0; k <= samples; ++k)
        {
            for (std::size_t j = 0; j < q.size(); ++j)
                s[j] = q[j] + t * k / samples * delta[j];
            if (!checker.isCollisionFree(s.data()))
                return false;
        }
        return true;
    }

    burstar::SpineCertificate certificateOf(const burstar::ClearanceProvider &provider)
    {
        burstar::JointCoupling coupling;
        EXPECT_TRUE(provider.jointCoupling(coupling));
        return burstar::SpineCertificate(coupling);
    }

    // The problems the bound is measured on: the paper's two arms and the Panda (self-collision checked).
    std::vector<std::pair<std::string, burstar::PlanningProblem>> boundProblems()
    {
        std::vector<std::pair<std::string, burstar::PlanningProblem>> problems;
        problems.emplace_back("2-DoF HARD", burstar_test::loadPlanar(2, 3));
        problems.emplace_back("7-DoF HARD", burstar_test::loadPlanar(7, 3));
        problems.emplace_back("Panda cage", burstar_test::loadPanda("cage_panda"));
        problems.emplace_back("Panda bookshelf_small", burstar_test::loadPanda("bookshelf_small_panda"));
        return problems;
    }
}  // namespace

TEST_F(GuideTest, TheChainsCouplingIsWhatTheRobotModelSays)
{
    auto panda = burstar_test::loadPanda("box_panda");
    burstar::JointCoupling coupling;
    ASSERT_TRUE(panda.checker->jointCoupling(coupling));
    ASSERT_EQ(coupling.joints, 7u);
    for (std::size_t i = 0; i < 7; ++i)
        for (std::size_t j = 0; j < 7; ++j)
            EXPECT_EQ(coupling.isDistal(i, j), j > i) << i << ", " << j;
    EXPECT_TRUE(burstar::SpineCertificate(coupling).usable());

    // A cycle in the relation would make the series endless: such a coupling certifies nothing.
    coupling.distal[6 * 7 + 0] = 1;
    burstar::SpineCertificate cyclic(coupling);
    EXPECT_FALSE(cyclic.usable());
    burstar::ClearanceReport report;
    const std::vector<double> q = panda.start, delta(7, 0.01);
    panda.checker->computeClearance(q.data(), report);
    EXPECT_EQ(cyclic.reach(report, delta.data()), 0.0);
}

TEST_F(GuideTest, TheTravelBoundIsTheDerivedPolynomial)
{
    // Three joints, a chain: revolute, prismatic, revolute. R = (3, 1, 2), a = |delta| = (1, 2, 0.5). A[i][j] = a_j
    // where j is distal to i; the prismatic joint's row is zero. A R = (a1 R1 + a2 R2, 0, 0) = (3, 0, 0) and
    // A^2 R = 0, so B(t) = t a.R + t^2 / 2 a.(A R) = 6 t + 1.5 t^2.
    burstar::JointCoupling coupling{3, {0, 1, 1, 0, 0, 0, 0, 0, 0}};
    burstar::SpineCertificate certificate(coupling);
    ASSERT_TRUE(certificate.usable());
    burstar::ClearanceReport report;
    report.clearance = 4.0;
    report.jointRadii = {3.0, 1.0, 2.0};
    const std::vector<double> delta{1.0, -2.0, 0.5};
    for (const double t : {0.1, 0.5, 1.0})
        EXPECT_NEAR(certificate.displacementBound(report, delta.data(), t), 6.0 * t + 1.5 * t * t, 1e-12);
    // 6 t + 1.5 t^2 = 4: t = (-6 + sqrt(36 + 24)) / 3.
    const double root = (-6.0 + std::sqrt(60.0)) / 3.0;
    const double t = certificate.reach(report, delta.data(), 0.0);
    EXPECT_LT(t, root);
    EXPECT_NEAR(t, root, 1e-9);

    // A longer chain of revolute joints, every one distal to those before: R = (1, 1, 1, 1), a = 1 each.
    // A^m R counts the paths of m steps up the chain: (A R) = (3, 2, 1, 0), (A^2 R) = (3, 1, 0, 0),
    // (A^3 R) = (1, 0, 0, 0). B(1) = 4 + 6 / 2 + 4 / 6 + 1 / 24.
    burstar::JointCoupling chain{4, {0, 1, 1, 1, 0, 0, 1, 1, 0, 0, 0, 1, 0, 0, 0, 0}};
    burstar::SpineCertificate four(chain);
    report.jointRadii = {1.0, 1.0, 1.0, 1.0};
    const std::vector<double> ones(4, 1.0);
    EXPECT_NEAR(four.displacementBound(report, ones.data(), 1.0), 4.0 + 3.0 + 4.0 / 6.0 + 1.0 / 24.0, 1e-12);

    // Self-collision levels: self clearances (inf, 0.5, 0.2, 0.5). Joint j travels w_j(t) = a_j * integral of D_j:
    // w = (t + 3 t^2/2 + t^3/2 + t^4/24, t + t^2 + t^3/6, t + t^2/2, t). Levels: 0.2: w_2 < 0.2; 0.5: w_1 + w_2 + w_3
    // < 0.5. The world is far (clearance 100).
    report.clearance = 100.0;
    report.selfClearance = {std::numeric_limits<double>::infinity(), 0.5, 0.2, 0.5};
    const auto w1 = [](double x) { return x + x * x + x * x * x / 6.0; };
    const auto w2 = [](double x) { return x + x * x / 2.0; };
    const double level5 = four.reach(report, ones.data(), 0.0);
    EXPECT_LT(w1(level5) + w2(level5) + level5, 0.5);
    EXPECT_GT(w1(level5 * (1 + 1e-6)) + w2(level5 * (1 + 1e-6)) + level5 * (1 + 1e-6), 0.5);
    EXPECT_LT(w2(level5), 0.2);
}

TEST_F(GuideTest, TravelBoundHoldsForEveryRobotPointAndTheFirstOrderSumDoesNot)
{
    // Along q + s * delta no robot point may travel farther than B(t), which bounds the integral of its speed (and
    // so its distance from where it was). The first-order sum sum_j R_j(q) |delta_j| t is no such bound once
    // several joints move: points get farther from an axis than R_j(q) as the joints beyond it move. The test
    // finds motions whose points travel farther than that sum (so a certificate built on it fails here) and none
    // farther than B.
    std::mt19937 rng(5);
    for (auto &[name, problem] : boundProblems())
    {
        SCOPED_TRACE(name);
        const auto &map = problem.checker->jointMap();
        auto certificate = certificateOf(*problem.checker);
        burstar::ClearanceReport report;
        int firstOrderExceeded = 0, motions = 0;
        double tightest = 0.0;
        while (motions < 400)
        {
            const std::vector<double> q = randomState(map, rng);
            if (!problem.checker->computeClearance(q.data(), report))
                continue;
            std::vector<double> delta(q.size());
            for (double &d : delta)
                d = std::uniform_real_distribution<double>(-3.0, 3.0)(rng);
            for (const double t : {0.25, 1.0})
            {
                ++motions;
                const Travel travel = measuredTravel(*problem.robot, q, delta, t);
                const double bound = certificate.displacementBound(report, delta.data(), t);
                ASSERT_LE(travel.arc, bound + 1e-9) << "motion " << motions << ", t " << t;
                ASSERT_LE(travel.displacement, travel.arc + 1e-12);
                tightest = std::max(tightest, travel.arc / bound);
                double firstOrder = 0.0;
                for (std::size_t j = 0; j < q.size(); ++j)
                    firstOrder += report.jointRadii[j] * std::abs(delta[j]) * t;
                firstOrderExceeded += travel.arc > firstOrder ? 1 : 0;
            }
        }
        // On the planar arms a long link folds back over a joint far more readily than on the Panda, whose
        // radii the hand dominates (there about one motion in a thousand of +-3 rad beats the sum).
        if (name.rfind("Panda", 0) != 0)
            EXPECT_GT(firstOrderExceeded, 0) << "no motion beat the first-order sum: the test proves nothing";
        EXPECT_GT(tightest, 0.3) << "the bound is far looser than any measured travel";
    }
}

TEST_F(GuideTest, SingleJointMotionsAreCertifiedAsFarAsTheBursSpine)
{
    // One joint moving: the polynomial is the first-order term, and the reach is d / (R_j |delta_j|) (world) or
    // s_j / (R_j |delta_j|) (self), what BurPrimitives' single-joint spine uses.
    auto panda = burstar_test::loadPanda("cage_panda");
    auto certificate = certificateOf(*panda.checker);
    burstar::ClearanceReport report;
    ASSERT_TRUE(panda.checker->computeClearance(panda.start.data(), report));
    report.linkDistance.clear();  // the whole-robot bound
    report.linkRadii.clear();
    for (std::size_t j = 0; j < 7; ++j)
    {
        std::vector<double> delta(7, 0.0);
        delta[j] = 2.0;
        const double limit = std::min(report.clearance, report.selfClearance[j]);
        const double expected = std::min(1.0, limit / (report.jointRadii[j] * 2.0));
        EXPECT_NEAR(certificate.reach(report, delta.data(), 0.0), expected, 1e-9 * expected) << "joint " << j;
    }
}

TEST_F(GuideTest, EveryCertifiedMotionIsFreeWhenCheckedDensely)
{
    // Random states farther than 3 cm from the world, random targets anywhere in the joint limits: the motion as
    // far as the certificate reaches, re-checked every 0.002 rad (world and self-collision), with the link profile
    // and with the whole-robot bound.
    std::mt19937 rng(9);
    for (auto &[name, problem] : boundProblems())
    {
        SCOPED_TRACE(name);
        const auto &map = problem.checker->jointMap();
        auto certificate = certificateOf(*problem.checker);
        burstar::ClearanceReport report;
        int long_ = 0, selfLimited = 0, linkProfileLonger = 0;
        for (int motion = 0; motion < 300;)
        {
            const std::vector<double> q = randomState(map, rng);
            if (!problem.checker->computeClearance(q.data(), report) || report.clearance < 0.03)
                continue;
            ++motion;
            const std::vector<double> delta = towardsRandomState(map, rng, q);
            const double t = certificate.reach(report, delta.data());
            ASSERT_GT(t, 0.0);
            ASSERT_TRUE(denselyFree(*problem.checker, q, delta, t)) << "motion " << motion << " to t = " << t;
            long_ += t * norm(delta) > 0.05 ? 1 : 0;

            burstar::ClearanceReport whole = report;
            whole.linkDistance.clear();
            whole.linkRadii.clear();
            const double wholeT = certificate.reach(whole, delta.data());
            ASSERT_LE(wholeT, t * (1.0 + 1e-12));
            ASSERT_TRUE(denselyFree(*problem.checker, q, delta, wholeT));
            linkProfileLonger += t > 1.2 * wholeT ? 1 : 0;

            burstar::ClearanceReport worldOnly = whole;
            worldOnly.selfClearance.clear();
            selfLimited += certificate.reach(worldOnly, delta.data()) > wholeT * (1.0 + 1e-9) ? 1 : 0;
        }
        // States nearer the world than d_crit, where the guide certifies motions but grows no burs.
        int near = 0, nearLong = 0;
        for (int attempt = 0; attempt < 200000 && near < 100; ++attempt)
        {
            const std::vector<double> q = randomState(map, rng);
            if (!problem.checker->computeClearance(q.data(), report) || !(report.clearance > 0.0) ||
                report.clearance >= 0.03)
                continue;
            ++near;
            const std::vector<double> delta = towardsRandomState(map, rng, q);
            const double t = certificate.reach(report, delta.data());
            ASSERT_GT(t, 0.0) << "a free state certifies no motion";
            ASSERT_TRUE(denselyFree(*problem.checker, q, delta, t)) << "near the world, t = " << t;
            nearLong += t * norm(delta) > 0.01 ? 1 : 0;
        }
        EXPECT_EQ(near, 100);
        EXPECT_GT(nearLong, 10) << "too few certified motions longer than a step near the world";
        // States near self-contact and far from the world, where the self-collision bound decides.
        int nearSelf = 0;
        for (int attempt = 0; attempt < 200000 && nearSelf < 100 && !report.selfClearance.empty(); ++attempt)
        {
            const std::vector<double> q = randomState(map, rng);
            if (!problem.checker->computeClearance(q.data(), report) || report.selfClearance.empty())
                continue;
            const double self = *std::min_element(report.selfClearance.begin(), report.selfClearance.end());
            if (!(self < 0.02 && report.clearance > 0.1))
                continue;
            ++nearSelf;
            const std::vector<double> delta = towardsRandomState(map, rng, q);
            const double t = certificate.reach(report, delta.data());
            ASSERT_TRUE(denselyFree(*problem.checker, q, delta, t)) << "near self-contact, t = " << t;
        }
        if (name.rfind("Panda", 0) == 0)
            EXPECT_EQ(nearSelf, 100);
        EXPECT_GT(long_, 30) << "too few long certified motions: the test proves little";
        if (name != "2-DoF HARD")  // two links: the profile seldom changes the reach
            EXPECT_GT(linkProfileLonger, 0);
        if (name.rfind("Panda", 0) == 0)
            EXPECT_GT(selfLimited, 0) << "no motion limited by self-collision: that bound went untested";
    }
}

namespace
{
    // Every certified edge of the guide's unshortened path re-checked densely (its other edges are steps, perhaps
    // taken lazily and cut by a shortcut before they were checked); every edge of the returned path passes the
    // motion validator; the path runs from start to goal.
    void expectValidGuide(burstar::GuideTree &tree, const std::vector<std::vector<double>> &path,
                          const burstar::PlanningProblem &problem)
    {
        ASSERT_FALSE(path.empty());
        EXPECT_EQ(path.front(), problem.start);
        EXPECT_EQ(path.back(), problem.goal);
        const auto &raw = tree.unshortenedPath();
        ASSERT_EQ(tree.certifiedEdges().size() + 1, raw.size());
        std::size_t certified = 0;
        const auto si = problem.setup->getSpaceInformation();
        ob::ScopedState<> a(si), b(si);
        for (std::size_t i = 0; i + 1 < raw.size(); ++i)
        {
            if (!tree.certifiedEdges()[i])
                continue;
            ++certified;
            std::vector<double> delta(raw[i].size());
            for (std::size_t j = 0; j < delta.size(); ++j)
                delta[j] = raw[i + 1][j] - raw[i][j];
            ASSERT_TRUE(denselyFree(*problem.checker, raw[i], delta, 1.0)) << "certified edge " << i;
        }
        EXPECT_GT(certified, 0u) << "no certified edge: the guide grew no spine on its path";
        for (std::size_t i = 0; i + 1 < path.size(); ++i)
        {
            problem.checker->jointMap().fromVector(path[i].data(), a.get());
            problem.checker->jointMap().fromVector(path[i + 1].data(), b.get());
            ASSERT_TRUE(si->checkMotion(a.get(), b.get())) << "edge " << i;
        }
    }
}  // namespace

TEST_F(GuideTest, GuidesOnThePapersArmsAreCollisionFreeAndRepeat)
{
    std::size_t lazySteps = 0, middleSpines = 0, nearSpines = 0;
    for (int dof : {2, 7})
        for (int scene = 1; scene <= 3; ++scene)
            for (std::uint32_t seed : {1u, 2u})
            {
                SCOPED_TRACE(std::to_string(dof) + "-DoF scene " + std::to_string(scene) + " seed " +
                             std::to_string(seed));
                auto problem = burstar_test::loadPlanar(dof, scene);
                const auto si = problem.setup->getSpaceInformation();
                si->setup();
                burstar::GuideTree tree(si, problem.checker->jointMap(), seed, {});
                const auto path = tree.solve(problem.start, problem.goal, [] { return false; });
                EXPECT_TRUE(tree.statistics().burs);
                // Burs grow from the clearance where their spines (about clearance / reach) advance more per query
                // than lazy steps per check: queryCost * lazySpacing motion-validator steps times the reach.
                burstar::ClearanceReport startReport;
                ASSERT_TRUE(problem.checker->computeClearance(problem.start.data(), startReport));
                const double reach = *std::max_element(startReport.jointRadii.begin(), startReport.jointRadii.end());
                const burstar::GuideTree::Options defaults;
                const double step = si->getStateValidityCheckingResolution() * si->getMaximumExtent();
                EXPECT_NEAR(tree.statistics().burClearance,
                            std::max(defaults.criticalDistance,
                                     defaults.queryCost * defaults.lazySpacing * step * reach), 1e-12);
                EXPECT_GT(tree.statistics().burClearance, defaults.criticalDistance)
                    << "on these arms the rule lies above d_crit: it went untested";
                expectValidGuide(tree, path, problem);
                lazySteps += tree.statistics().lazySteps;
                middleSpines += tree.statistics().middleSpines;
                nearSpines += tree.statistics().nearSpines;
                burstar::GuideTree again(si, problem.checker->jointMap(), seed, {});
                EXPECT_EQ(again.solve(problem.start, problem.goal, [] { return false; }), path);
                EXPECT_EQ(again.statistics().distanceQueries, tree.statistics().distanceQueries);
                // Reused after growing other trees (their nodes and reports kept for their memory), it solves
                // as a new one does.
                const std::size_t queries = tree.statistics().distanceQueries;
                tree.reset(seed + 10, {});
                tree.solve(problem.goal, problem.start, [] { return false; });
                tree.reset(seed, {});
                EXPECT_EQ(tree.solve(problem.start, problem.goal, [] { return false; }), path);
                EXPECT_EQ(tree.statistics().distanceQueries, queries);
                expectValidGuide(tree, path, problem);
                // Trimmed to a few reports or to none (what a planner's clear() does), likewise.
                for (std::size_t kept : {std::size_t(3), std::size_t(0)})
                {
                    tree.trim(kept);
                    tree.reset(seed, {});
                    EXPECT_EQ(tree.solve(problem.start, problem.goal, [] { return false; }), path) << kept;
                    EXPECT_EQ(tree.statistics().distanceQueries, queries) << kept;
                }
            }
    EXPECT_GT(lazySteps, 0u) << "no step was taken lazily: that went untested";
    EXPECT_GT(middleSpines, 0u) << "no motion was certified from its middle: that went untested";
    EXPECT_GT(nearSpines, 0u) << "no motion was certified from where no bur grows: that went untested";
}

TEST_F(GuideTest, AClearedPlannersGuideIsAFreshPlannersGuide)
{
    // clear() keeps the guide tree's memory for the next solve; what it grows must not depend on that memory.
    auto problem = burstar_test::loadPlanar(7, 3);
    const auto si = problem.setup->getSpaceInformation();
    const auto solveWith = [&](const ob::PlannerPtr &planner, const std::vector<double> &from,
                               const std::vector<double> &to)
    {
        auto pdef = std::make_shared<ob::ProblemDefinition>(si);
        ob::ScopedState<> start(si), goal(si);
        problem.checker->jointMap().fromVector(from.data(), start.get());
        problem.checker->jointMap().fromVector(to.data(), goal.get());
        pdef->setStartAndGoalStates(start, goal);
        planner->setProblemDefinition(pdef);
        planner->setup();
        EXPECT_EQ(planner->solve(30.0), ob::PlannerStatus::EXACT_SOLUTION);
        return pdef->getSolutionPath()->as<og::PathGeometric>()->length();
    };
    auto fresh = std::make_shared<burstar::BurARAstar>(si);
    fresh->setRepairTime(0.0);
    ASSERT_TRUE(fresh->params().setParam("seed", "4"));
    const double length = solveWith(fresh, problem.start, problem.goal);

    auto reused = std::make_shared<burstar::BurARAstar>(si);
    reused->setRepairTime(0.0);
    ASSERT_TRUE(reused->params().setParam("seed", "9"));
    solveWith(reused, problem.goal, problem.start);
    reused->clear();
    ASSERT_TRUE(reused->params().setParam("seed", "4"));
    EXPECT_EQ(solveWith(reused, problem.start, problem.goal), length);
    EXPECT_EQ(reused->guideStatistics().nodes, fresh->guideStatistics().nodes);
    EXPECT_EQ(reused->guideStatistics().distanceQueries, fresh->guideStatistics().distanceQueries);
    EXPECT_EQ(reused->guideStatistics().iterations, fresh->guideStatistics().iterations);
}

TEST_F(GuideTest, GuidesOnThePandaAreFreeOfWorldAndSelfContact)
{
    for (const char *scene : {"box_panda", "bookshelf_small_panda", "table_pick_panda", "cage_panda"})
    {
        SCOPED_TRACE(scene);
        auto problem = burstar_test::loadPanda(scene);
        const auto si = problem.setup->getSpaceInformation();
        si->setup();
        burstar::GuideTree tree(si, problem.checker->jointMap(), 1, {});
        const auto path = tree.solve(problem.start, problem.goal, [] { return false; });
        EXPECT_TRUE(tree.statistics().burs);
        expectValidGuide(tree, path, problem);
    }
}

TEST_F(GuideTest, ShortcutsAlongStraightSpinesAndCutCornersAreFree)
{
    // A connect's spines towards one target continue one another; a shortcut along them is taken unchecked. Cut
    // corners keep parts of the edges they cut. Every edge of the returned paths re-checked densely (world and
    // self-collision).
    std::vector<std::pair<std::string, burstar::PlanningProblem>> problems;
    for (const char *scene : {"box_panda", "bookshelf_small_panda", "table_pick_panda", "table_under_pick_panda"})
        problems.emplace_back(scene, burstar_test::loadPanda(scene));
    for (int dof : {2, 7})
        for (int scene = 1; scene <= 3; ++scene)
            problems.emplace_back(std::to_string(dof) + "-DoF scene " + std::to_string(scene),
                                  burstar_test::loadPlanar(dof, scene));
    std::size_t merged = 0, corners = 0;
    for (auto &[name, problem] : problems)
        for (std::uint32_t seed = 1; seed <= 4; ++seed)
        {
            SCOPED_TRACE(name + " seed " + std::to_string(seed));
            const auto si = problem.setup->getSpaceInformation();
            si->setup();
            burstar::GuideTree tree(si, problem.checker->jointMap(), seed, {});
            const auto path = tree.solve(problem.start, problem.goal, [] { return false; });
            ASSERT_FALSE(path.empty());
            merged += tree.statistics().straightShortcuts;
            corners += tree.statistics().cornersCut;
            for (std::size_t i = 0; i + 1 < path.size(); ++i)
            {
                std::vector<double> delta(path[i].size());
                for (std::size_t j = 0; j < delta.size(); ++j)
                    delta[j] = path[i + 1][j] - path[i][j];
                ASSERT_TRUE(denselyFree(*problem.checker, path[i], delta, 1.0)) << "edge " << i;
            }
        }
    EXPECT_GT(merged, 0u) << "no straight shortcut: they went untested";
    EXPECT_GT(corners, 0u) << "no corner cut: they went untested";
}

namespace
{
    // Every edge of the path passes the motion validator, and the path runs from start to goal.
    void expectCheckedPath(const std::vector<std::vector<double>> &path, const burstar::PlanningProblem &problem)
    {
        ASSERT_FALSE(path.empty());
        EXPECT_EQ(path.front(), problem.start);
        EXPECT_EQ(path.back(), problem.goal);
        const auto si = problem.setup->getSpaceInformation();
        ob::ScopedState<> a(si), b(si);
        for (std::size_t i = 0; i + 1 < path.size(); ++i)
        {
            problem.checker->jointMap().fromVector(path[i].data(), a.get());
            problem.checker->jointMap().fromVector(path[i + 1].data(), b.get());
            ASSERT_TRUE(si->checkMotion(a.get(), b.get())) << "edge " << i << " of " << path.size() - 1;
        }
    }
}  // namespace

TEST_F(GuideTest, ShortcutsTakenOnTheirCoarseStatesAreUndoneWhenBlocked)
{
    // A shortcut is taken on its coarse states and checked in full only if it is still on the path at the end;
    // so is a step of the trees. With no coarse states at all every shortcut is taken so, and the blocked ones
    // must give back what they replaced (perhaps other unchecked shortcuts, in turn); every step is taken on its
    // end state alone, and a blocked one on the trees' path must be cut from its tree and the trees grow on.
    std::vector<std::pair<std::string, burstar::PlanningProblem>> problems;
    problems.emplace_back("box_panda", burstar_test::loadPanda("box_panda"));
    for (int dof : {2, 7})
        for (int scene = 1; scene <= 3; ++scene)
            problems.emplace_back(std::to_string(dof) + "-DoF scene " + std::to_string(scene),
                                  burstar_test::loadPlanar(dof, scene));
    std::size_t shortcutsUndone = 0, stepsUndone = 0;
    for (auto &[name, problem] : problems)
        for (std::uint32_t seed = 1; seed <= 3; ++seed)
        {
            SCOPED_TRACE(name + " seed " + std::to_string(seed));
            const auto si = problem.setup->getSpaceInformation();
            si->setup();
            burstar::GuideTree::Options options;
            options.probeLevels = 0;
            options.lazySpacing = 1e9;
            burstar::GuideTree tree(si, problem.checker->jointMap(), seed, options);
            const auto path = tree.solve(problem.start, problem.goal, [] { return false; });
            expectCheckedPath(path, problem);
            shortcutsUndone += tree.statistics().shortcutsUndone;
            stepsUndone += tree.statistics().stepsUndone;
        }
    EXPECT_GT(shortcutsUndone, 0u) << "no shortcut was undone: that went untested";
    EXPECT_GT(stepsUndone, 0u) << "no step of the trees' path was found blocked: that went untested";
}

TEST_F(GuideTest, AGuideStoppedWhileShorteningReturnsACheckedPath)
{
    // A stop request in the shortcuts, in their final checks or in the corner cuts: the path returned is still
    // checked edge by edge (the unchecked shortcuts give back what they replaced), or empty if the trees had not
    // met. Without coarse states many shortcuts are taken that are blocked.
    auto problem = burstar_test::loadPlanar(7, 2);
    const auto si = problem.setup->getSpaceInformation();
    si->setup();
    burstar::GuideTree::Options options;
    options.probeLevels = 0;
    options.lazySpacing = 1e9;
    burstar::GuideTree tree(si, problem.checker->jointMap(), 1, options);
    std::size_t polls = 0;
    const auto whole = tree.solve(problem.start, problem.goal, [&] { return ++polls, false; });
    expectCheckedPath(whole, problem);
    ASSERT_GT(tree.statistics().shortcutsUndone, 0u);
    ASSERT_GT(tree.statistics().stepsUndone, 0u);
    std::size_t shorter = 0, returned = 0;
    for (std::size_t stopAt = 1; stopAt <= polls; ++stopAt)
    {
        SCOPED_TRACE("stop at poll " + std::to_string(stopAt) + " of " + std::to_string(polls));
        tree.reset(1, options);
        std::size_t poll = 0;
        const auto path = tree.solve(problem.start, problem.goal, [&] { return ++poll >= stopAt; });
        if (path.empty())
            continue;
        ++returned;
        expectCheckedPath(path, problem);
        shorter += path.size() < tree.unshortenedPath().size();
    }
    EXPECT_GT(returned, 0u);
    EXPECT_GT(shorter, 0u) << "no stopped guide was shortened at all: the stop came too early to test anything";
}

namespace
{
    // A generic provider: a point in R^n among balls. Each coordinate moves the point at unit speed, and no
    // coordinate changes another's radius, so the coupling has no distal pairs; the motion's displacement is
    // |delta| <= sum |delta_j|.
    struct Ball
    {
        std::vector<double> centre;
        double radius;
    };

    class BallChecker : public ob::StateValidityChecker
    {
    public:
        BallChecker(const ob::SpaceInformationPtr &si, std::vector<Ball> balls)
          : ob::StateValidityChecker(si), balls_(std::move(balls))
        {
        }
        bool isValid(const ob::State *state) const override
        {
            return si_->satisfiesBounds(state) && clearanceAt(state) > 0.0;
        }

    protected:
        double clearanceAt(const ob::State *state) const
        {
            const double *v = state->as<ob::RealVectorStateSpace::StateType>()->values;
            double d = std::numeric_limits<double>::infinity();
            for (const Ball &b : balls_)
            {
                double s = 0.0;
                for (std::size_t j = 0; j < b.centre.size(); ++j)
                    s += (v[j] - b.centre[j]) * (v[j] - b.centre[j]);
                d = std::min(d, std::sqrt(s) - b.radius);
            }
            return d;
        }
        std::vector<Ball> balls_;
    };

    // The clearance extension without the coupling: multi-joint spines cannot be certified from it.
    class BallClearanceChecker : public BallChecker, public burstar::ClearanceProvider
    {
    public:
        using BallChecker::BallChecker;
        bool computeClearance(const ob::State *state, burstar::ClearanceReport &report, double) const override
        {
            report.clearance = clearanceAt(state);
            report.stoppedEarly = false;
            report.jointRadii.assign(si_->getStateDimension(), 1.0);
            return report.clearance > 0.0;
        }
    };

    class CoupledBallChecker : public BallClearanceChecker
    {
    public:
        using BallClearanceChecker::BallClearanceChecker;
        bool jointCoupling(burstar::JointCoupling &coupling) const override
        {
            coupling.joints = si_->getStateDimension();
            coupling.distal.assign(coupling.joints * coupling.joints, 0);
            return true;
        }
    };

    constexpr std::size_t kBallDimension = 4;

    template <typename Checker>
    ob::SpaceInformationPtr ballWorld()
    {
        auto space = std::make_shared<ob::RealVectorStateSpace>(kBallDimension);
        space->setBounds(-1.0, 1.0);
        auto si = std::make_shared<ob::SpaceInformation>(space);
        // A wall of balls across the middle of the first coordinate, with one gap.
        std::vector<Ball> balls;
        for (double y : {-0.75, -0.25, 0.25, 0.75})
            for (double z : {-0.75, -0.25, 0.25, 0.75})
                if (!(y == 0.75 && z == -0.75))
                    balls.push_back({{0.0, y, z, 0.0}, 0.3});
        si->setStateValidityChecker(std::make_shared<Checker>(si, balls));
        si->setStateValidityCheckingResolution(0.001);
        si->setup();
        return si;
    }

    template <typename Checker>
    void expectBallGuide(bool burs)
    {
        const auto si = ballWorld<Checker>();
        burstar::JointVectorMap map(si->getStateSpace());
        const std::vector<double> start{-0.8, 0.0, 0.0, 0.0}, goal{0.8, 0.0, 0.0, 0.0};
        burstar::GuideTree tree(si, map, 3, {});
        const auto path = tree.solve(start, goal, [] { return false; });
        ASSERT_FALSE(path.empty());
        EXPECT_EQ(tree.statistics().burs, burs);
        EXPECT_EQ(tree.statistics().spines > 0, burs);
        EXPECT_EQ(tree.statistics().distanceQueries > 0, burs);
        const auto &raw = tree.unshortenedPath();
        ob::ScopedState<> s(si);
        for (std::size_t i = 0; i + 1 < raw.size(); ++i)
        {
            const double length = std::sqrt([&] {
                double sum = 0.0;
                for (std::size_t j = 0; j < kBallDimension; ++j)
                    sum += (raw[i + 1][j] - raw[i][j]) * (raw[i + 1][j] - raw[i][j]);
                return sum;
            }());
            const int samples = 1 + int(length / 0.0005);
            for (int k = 0; k <= samples; ++k)
            {
                for (std::size_t j = 0; j < kBallDimension; ++j)
                    s[j] = raw[i][j] + (raw[i + 1][j] - raw[i][j]) * k / samples;
                ASSERT_TRUE(si->isValid(s.get())) << "edge " << i << (tree.certifiedEdges()[i] ? " (certified)" : "");
            }
        }
        ob::ScopedState<> a(si), b(si);
        for (std::size_t i = 0; i + 1 < path.size(); ++i)
        {
            map.fromVector(path[i].data(), a.get());
            map.fromVector(path[i + 1].data(), b.get());
            ASSERT_TRUE(si->checkMotion(a.get(), b.get()));
        }
    }
}  // namespace

TEST_F(GuideTest, AGenericProviderGrowsBursOnlyWhenItGivesItsCoupling)
{
    // R^4: with the coupling, burs; with the clearance extension alone, or a plain checker, the checked
    // RRT-Connect tree. Every edge re-checked every 0.0005.
    expectBallGuide<CoupledBallChecker>(true);
    expectBallGuide<BallClearanceChecker>(false);
    expectBallGuide<BallChecker>(false);
}

TEST_F(GuideTest, ExperienceWeightMakesTheGuidePreferredOverEveryCutToALaterWaypoint)
{
    // A guide that goes up, across and back down past its start before it heads to the goal: from the start,
    // weight 5 x the 0.32 to the waypoint past it, plus the 1.7 left from there, is 3.28 < the guide's 3.9, and
    // the search would cut through whatever the guide went round. The goal alone (2.0 away) would not raise the
    // weight: 3.9 / 2.0 < 5.
    auto si = std::make_shared<ob::SpaceInformation>(std::make_shared<ob::RealVectorStateSpace>(2));
    si->getStateSpace()->as<ob::RealVectorStateSpace>()->setBounds(-3.0, 3.0);
    si->setStateValidityChecker([](const ob::State *) { return true; });
    si->setup();
    burstar::JointVectorMap map(si->getStateSpace());
    burstar::FixedPrimitives fixed;
    burstar::JointLatticeGraph graph(si, map, fixed);
    burstar::JointLatticeGraph::Options options;
    options.resolution = 0.1;
    const std::vector<double> start{0.0, 0.0}, goal{-2.0, 0.1};
    graph.reset(start.data(), {goal}, options);
    const auto guide = burstar::densifyPath(graph, {start, {0.0, 1.0}, {-0.3, 1.0}, {-0.3, 0.1}, goal}, 0.1);
    const auto firstWaypoint = burstar::StateId(graph.stateCount());
    graph.setGuide(guide, 0.2);

    std::vector<double> remaining(guide.size(), 0.0);
    for (std::size_t i = guide.size() - 1; i-- > 0;)
        remaining[i] = remaining[i + 1] + std::hypot(guide[i + 1][0] - guide[i][0], guide[i + 1][1] - guide[i][1]);
    ASSERT_NEAR(remaining[0], 3.9, 1e-9);
    const double straight = std::hypot(goal[0] - start[0], goal[1] - start[1]);
    ASSERT_LT(1.25 * remaining[0] / straight, 5.0);
    ASSERT_LT(5.0 * std::hypot(0.3, 0.1) + 1.7, 3.9);

    burstar::ExperienceHeuristic heuristic(graph, guide, 5.0, 0.1);
    EXPECT_GT(heuristic.weight(), 5.0);
    // Now from every waypoint the estimate is the guide's own length to the goal.
    EXPECT_NEAR(heuristic.costToGo(graph.startState()), remaining[0], 1e-9);
    for (std::size_t i = 1; i + 1 < guide.size(); ++i)
        EXPECT_NEAR(heuristic.costToGo(firstWaypoint + burstar::StateId(i - 1)), remaining[i], 1e-9) << i;
}

TEST_F(GuideTest, AFoundGuideIsAlwaysASolution)
{
    // The search is given no room (max_states 2: it stops at its first expansion's successors). With
    // publish_guide the guide is the first solution at once; without, it is published when the run ends.
    for (const bool publish : {true, false})
        for (const double repair : {0.0, 10.0})
        {
            SCOPED_TRACE(std::string("publish_guide ") + (publish ? "1" : "0") + ", repair_time " +
                         std::to_string(repair));
            auto problem = burstar_test::loadPlanar(7, 3);
            auto planner = std::make_shared<burstar::BurARAstar>(problem.setup->getSpaceInformation());
            planner->setPublishGuide(publish);
            planner->setRepairTime(repair);
            planner->setMaxStates(2);
            problem.setup->setPlanner(planner);
            problem.setup->setup();
            ASSERT_EQ(problem.setup->solve(30.0), ob::PlannerStatus::EXACT_SOLUTION);
            EXPECT_EQ(planner->memoryLimitReached(), !publish || repair > 0.0);
            EXPECT_LT(planner->searchSolutionTime(), 0.0) << "the search cannot have found a path";
            EXPECT_GT(planner->guideStatistics().spines, 0u);
            og::PathGeometric path = problem.setup->getSolutionPath();
            EXPECT_TRUE(path.check());
            EXPECT_EQ(problem.checker->jointMap().toVector(path.getState(0)), problem.start);
            EXPECT_EQ(problem.checker->jointMap().toVector(path.getState(path.getStateCount() - 1)), problem.goal);
            if (publish && repair == 0.0)
                EXPECT_EQ(planner->expansions(), 0u);
        }
}

namespace
{
    // Whether the planner takes this value for the parameter (a rejected one throws or is refused).
    bool acceptsParam(ob::Planner &planner, const std::string &name, const std::string &value)
    {
        try
        {
            return planner.params().setParam(name, value);
        }
        catch (const ompl::Exception &)
        {
            return false;
        }
    }
}  // namespace

TEST_F(GuideTest, GuideSpinesSetsTheSpinesPerBurOfThePlannersGuide)
{
    // guide_spines reaches the planner's guide tree: its guide is the tree's with that many spines per bur.
    auto problem = burstar_test::loadPlanar(7, 2);
    const auto si = problem.setup->getSpaceInformation();
    si->setup();
    for (const unsigned int spines : {1u, 2u, 7u})
    {
        SCOPED_TRACE(std::to_string(spines) + " spines");
        burstar::GuideTree::Options options;
        options.spines = spines;
        burstar::GuideTree tree(si, problem.checker->jointMap(), 3, options);
        tree.solve(problem.start, problem.goal, [] { return false; });
        ASSERT_GT(tree.statistics().burCount, 0u);

        auto planner = std::make_shared<burstar::BurARAstar>(si);
        ASSERT_TRUE(planner->params().setParam("guide_spines", std::to_string(spines)));
        ASSERT_TRUE(planner->params().setParam("seed", "3"));
        planner->setRepairTime(0.0);
        problem.setup->setPlanner(planner);
        problem.setup->setup();
        ASSERT_EQ(problem.setup->solve(30.0), ob::PlannerStatus::EXACT_SOLUTION);
        EXPECT_EQ(planner->guideStatistics().spines, tree.statistics().spines);
        EXPECT_EQ(planner->guideStatistics().nodes, tree.statistics().nodes);
        problem.setup->clear();
    }
    auto planner = std::make_shared<burstar::BurARAstar>(si);
    for (const char *bad : {"0", "65", "two", "-1"})
        EXPECT_FALSE(acceptsParam(*planner, "guide_spines", bad)) << bad;
    EXPECT_EQ(planner->getGuideSpines(), 2u);
}

TEST_F(GuideTest, GuideShortcutsSetsTheShortcutAttemptsOfThePlannersGuide)
{
    // guide_shortcuts reaches the planner's guide tree: its guide is the tree's with that many attempts, and with
    // none (and no corner cuts) it is the tree's path as grown.
    auto problem = burstar_test::loadPlanar(7, 2);
    const auto si = problem.setup->getSpaceInformation();
    si->setup();
    for (const unsigned int attempts : {0u, 10u, 100u})
    {
        SCOPED_TRACE(std::to_string(attempts) + " attempts");
        burstar::GuideTree::Options options;
        options.shortcutAttempts = attempts;
        options.cutCorners = false;
        burstar::GuideTree tree(si, problem.checker->jointMap(), 3, options);
        const auto path = tree.solve(problem.start, problem.goal, [] { return false; });
        ASSERT_FALSE(path.empty());
        EXPECT_EQ(path.size() == tree.unshortenedPath().size(), attempts == 0);

        auto planner = std::make_shared<burstar::BurARAstar>(si);
        ASSERT_TRUE(planner->params().setParam("guide_shortcuts", std::to_string(attempts)));
        ASSERT_TRUE(planner->params().setParam("guide_corners", "0"));
        EXPECT_EQ(planner->getGuideShortcuts(), attempts);
        ASSERT_TRUE(planner->params().setParam("seed", "3"));
        planner->setRepairTime(0.0);
        problem.setup->setPlanner(planner);
        problem.setup->setup();
        ASSERT_EQ(problem.setup->solve(30.0), ob::PlannerStatus::EXACT_SOLUTION);
        // The first solution is the guide path itself.
        EXPECT_EQ(problem.setup->getSolutionPath().getStateCount(), path.size());
        EXPECT_EQ(planner->guideStatistics().distanceQueries, tree.statistics().distanceQueries);
        problem.setup->clear();
    }
    auto planner = std::make_shared<burstar::BurARAstar>(si);
    for (const char *bad : {"100001", "many", "-1"})
        EXPECT_FALSE(acceptsParam(*planner, "guide_shortcuts", bad)) << bad;
    EXPECT_EQ(planner->getGuideShortcuts(), 100u);
}

TEST_F(GuideTest, GuideCornersTurnsTheGuidesCornerCutsOnAndOff)
{
    // guide_corners reaches the planner's guide tree: with it off the planner's guide is the tree's without cuts,
    // with it on (the default) corners are cut on this problem.
    auto problem = burstar_test::loadPanda("bookshelf_small_panda");
    const auto si = problem.setup->getSpaceInformation();
    si->setup();
    for (const bool corners : {true, false})
    {
        SCOPED_TRACE(corners ? "corners cut" : "corners kept");
        burstar::GuideTree::Options options;
        options.cutCorners = corners;
        burstar::GuideTree tree(si, problem.checker->jointMap(), 2, options);
        tree.solve(problem.start, problem.goal, [] { return false; });
        EXPECT_EQ(tree.statistics().cornersCut > 0, corners);

        auto planner = std::make_shared<burstar::BurARAstar>(si);
        if (!corners)
            ASSERT_TRUE(planner->params().setParam("guide_corners", "0"));
        EXPECT_EQ(planner->getGuideCorners(), corners);
        ASSERT_TRUE(planner->params().setParam("seed", "2"));
        planner->setRepairTime(0.0);
        problem.setup->setPlanner(planner);
        problem.setup->setup();
        ASSERT_EQ(problem.setup->solve(30.0), ob::PlannerStatus::EXACT_SOLUTION);
        EXPECT_EQ(planner->guideStatistics().cornersCut, tree.statistics().cornersCut);
        EXPECT_EQ(planner->guideStatistics().nodes, tree.statistics().nodes);
        problem.setup->clear();
    }
}

TEST_F(GuideTest, TheSearchFollowsAGuideThatLeavesTheCageAndComesBack)
{
    // tests/data/guide/cage_near_12.yaml: issue 9's guide tree (the checked RRT-Connect, seed 1) leaves the cage and
    // comes back in, 2.2 rad from its own start with 4.9 rad to go. Weighted only against the goal, the experience
    // heuristic preferred that cut from the start (h 17.9 < the guide's 20.4), and the search filled the pocket in
    // the cage's shadow: 113,570 expansions in 8 s without the goal. Weighted against every later waypoint, the
    // guide is the estimate from each of its waypoints, and the search follows it.
    auto problem = burstar::loadPlanningProblem(
        burstar_test::configsDir() + "robots/panda/panda_spherized.urdf",
        burstar_test::configsDir() + "robots/panda/panda.srdf",
        burstar_test::configsDir() + "scenarios/mbm_panda/cage_panda/scene0001.yaml",
        std::string(BURSTAR_SOURCE_DIR) + "/tests/data/guide/cage_near_12.yaml");
    const auto si = problem.setup->getSpaceInformation();
    si->setup();
    const auto &map = problem.checker->jointMap();
    burstar::GuideTree::Options checkedOnly;
    checkedOnly.useBurs = false;
    checkedOnly.cutCorners = false;  // as issue 9's guide was made
    burstar::GuideTree tree(si, map, 1, checkedOnly);
    const auto guide = tree.solve(problem.start, problem.goal, [] { return false; });
    ASSERT_EQ(guide.size(), 10u) << "not issue 9's guide: the test would prove nothing";

    burstar::BurPrimitives burs(si, *problem.checker, map, {});
    burstar::JointLatticeGraph graph(si, map, burs);
    burstar::JointLatticeGraph::Options options;
    options.resolution = 8.0 * M_PI / 180.0;
    graph.reset(problem.start.data(), {problem.goal}, options);
    const auto dense = burstar::densifyPath(graph, guide, options.resolution);
    std::vector<double> remaining(dense.size(), 0.0);
    for (std::size_t i = dense.size() - 1; i-- > 0;)
        remaining[i] = remaining[i + 1] + graph.distance(dense[i].data(), dense[i + 1].data());
    double goalOnly = 5.0;  // the weight of the rule before issue 15
    for (std::size_t i = 0; i + 1 < dense.size(); ++i)
    {
        const double straight = graph.distance(dense[i].data(), dense.back().data());
        if (straight > options.resolution)
            goalOnly = std::max(goalOnly, 1.25 * remaining[i] / straight);
    }
    double cut = std::numeric_limits<double>::infinity();
    for (const auto &w : dense)
        cut = std::min(cut, goalOnly * graph.distance(dense.front().data(), w.data()) +
                                remaining[std::size_t(&w - dense.data())]);
    ASSERT_LT(cut, remaining.front() - 1.0) << "the goal-only weight would not have cut: no regression to pin";

    const auto firstWaypoint = burstar::StateId(graph.stateCount());
    graph.setGuide(dense, 2.0 * options.resolution);
    burstar::ExperienceHeuristic heuristic(graph, dense, 5.0, options.resolution);
    EXPECT_NEAR(heuristic.costToGo(graph.startState()), remaining.front(), 1e-9);
    for (std::size_t i = 1; i + 1 < dense.size(); ++i)
        ASSERT_NEAR(heuristic.costToGo(firstWaypoint + burstar::StateId(i - 1)), remaining[i], 1e-9) << i;

    burstar::ARAStar search(graph, heuristic);
    search.reset({});
    const auto outcome = search.search([&] { return search.expansions() >= 20000; });
    ASSERT_EQ(outcome, burstar::ARAStar::Outcome::Solved);
    EXPECT_LT(search.expansions(), 1000u);
}
