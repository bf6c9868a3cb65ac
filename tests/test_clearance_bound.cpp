// The clearance extension's optional ClearanceBound, through a provider written here with no burstar robot
// model or checker: a planar arm of discs among disc obstacles whose bound comes from separating half-planes of
// its own. With it BurPrimitives makes layered (generalized) burs whose spines are free when re-checked densely;
// a provider without a bound keeps one layer.

#include <algorithm>
#include <cmath>
#include <limits>
#include <memory>
#include <random>
#include <vector>

#include <gtest/gtest.h>
#include <ompl/base/ScopedState.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/geometric/SimpleSetup.h>
#include <ompl/util/Console.h>

#include "burstar/collision/clearance_provider.h"
#include "burstar/planners/bur_arastar.h"
#include "burstar/search/bur_primitives.h"
#include "burstar/search/lattice.h"
#include "planar_point_world.h"
#include "spine_check.h"

namespace ob = ompl::base;
namespace og = ompl::geometric;
using namespace burstar;

namespace
{
    constexpr double kPi = 3.14159265358979323846;
    constexpr double kInf = std::numeric_limits<double>::infinity();
    constexpr double kDegree = kPi / 180.0;

    // Three links turning about z at their base joints, each a row of discs of one radius from just past its
    // joint to its tip; obstacles are discs too.
    constexpr std::size_t kJoints = 3;
    constexpr std::size_t kDiscsPerLink = 4;
    constexpr double kLinkLengths[kJoints] = {0.45, 0.35, 0.25};
    constexpr double kDiscRadius = 0.04;
    const std::vector<burstar_test::Disc> kObstacles = {
        {0.55, 0.55, 0.15}, {-0.35, 0.7, 0.12}, {0.2, -0.75, 0.2}, {-0.75, -0.3, 0.1}, {0.95, -0.15, 0.1}};

    struct ArmPlacement
    {
        Eigen::Vector2d joints[kJoints];                  // each joint's position
        Eigen::Vector2d discs[kJoints * kDiscsPerLink];  // link by link
    };

    ArmPlacement place(const double *q)
    {
        ArmPlacement at;
        Eigen::Vector2d base = Eigen::Vector2d::Zero();
        double angle = 0.0;
        for (std::size_t k = 0; k < kJoints; ++k)
        {
            angle += q[k];
            at.joints[k] = base;
            const Eigen::Vector2d along(std::cos(angle), std::sin(angle));
            for (std::size_t i = 0; i < kDiscsPerLink; ++i)
                at.discs[k * kDiscsPerLink + i] = base + kLinkLengths[k] * double(i + 1) / kDiscsPerLink * along;
            base += kLinkLengths[k] * along;
        }
        return at;
    }

    double discDistance(const Eigen::Vector2d &centre, const burstar_test::Disc &obstacle)
    {
        return std::hypot(centre.x() - obstacle.x, centre.y() - obstacle.y) - obstacle.r - kDiscRadius;
    }

    // Each link's distance to the obstacles, exactly.
    void linkDistances(const ArmPlacement &at, double *distance)
    {
        for (std::size_t k = 0; k < kJoints; ++k)
        {
            distance[k] = kInf;
            for (std::size_t i = 0; i < kDiscsPerLink; ++i)
                for (const auto &obstacle : kObstacles)
                    distance[k] = std::min(distance[k], discDistance(at.discs[k * kDiscsPerLink + i], obstacle));
        }
    }

    bool armFree(const double *q)
    {
        double distance[kJoints];
        linkDistances(place(q), distance);
        return *std::min_element(distance, distance + kJoints) > 0.0;
    }

    // The half-plane bound: at the root, per (robot disc, obstacle) the line through the obstacle's point nearest
    // to the disc's centre, normal to the way to it; the obstacle lies behind it. At q a disc is at least its
    // centre's signed distance to the line, less its radius, from the obstacle.
    class ArmHalfPlanes final : public ClearanceBound
    {
    public:
        ArmHalfPlanes() : planes_(kJoints * kDiscsPerLink * kObstacles.size()) {}

        void record(const double *root, const ClearanceReport &) override
        {
            const ArmPlacement at = place(root);
            std::size_t slot = 0;
            for (const Eigen::Vector2d &centre : at.discs)
                for (const auto &obstacle : kObstacles)
                {
                    const Eigen::Vector2d away = centre - Eigen::Vector2d(obstacle.x, obstacle.y);
                    const double length = away.norm();
                    Plane &plane = planes_[slot++];
                    if (!(length - obstacle.r > 1e-6))
                    {
                        plane = {Eigen::Vector2d::Zero(), kInf};  // no line: no bound
                        continue;
                    }
                    plane.normal = away / length;
                    plane.offset = plane.normal.dot(Eigen::Vector2d(obstacle.x, obstacle.y)) + obstacle.r;
                }
        }

        double bound(const double *q, double *linkBound) override
        {
            const ArmPlacement at = place(q);
            double best = kInf;
            std::size_t slot = 0;
            for (std::size_t k = 0; k < kJoints; ++k)
            {
                double link = kInf;
                for (std::size_t i = 0; i < kDiscsPerLink; ++i)
                    for (std::size_t o = 0; o < kObstacles.size(); ++o, ++slot)
                    {
                        const Plane &plane = planes_[slot];
                        link = std::min(link, plane.normal.dot(at.discs[k * kDiscsPerLink + i]) - plane.offset -
                                                  kDiscRadius);
                    }
                // Well above the rounding of these few products.
                link -= 1e-9;
                if (linkBound)
                    linkBound[k] = link;
                best = std::min(best, link);
            }
            ++evaluations;
            return best;
        }

        bool linkProfile() const override { return true; }

        std::size_t evaluations{0};

    private:
        struct Plane
        {
            Eigen::Vector2d normal;
            double offset;
        };
        std::vector<Plane> planes_;  // per robot disc, per obstacle
    };

    class ArmChecker : public ob::StateValidityChecker, public ClearanceProvider
    {
    public:
        explicit ArmChecker(const ob::SpaceInformationPtr &si) : ob::StateValidityChecker(si) {}

        bool isValid(const ob::State *state) const override
        {
            return si_->satisfiesBounds(state) && armFree(values(state));
        }

        bool computeClearance(const ob::State *state, ClearanceReport &report, double) const override
        {
            const ArmPlacement at = place(values(state));
            report.linkDistance.resize(kJoints);
            linkDistances(at, report.linkDistance.data());
            report.clearance = *std::min_element(report.linkDistance.begin(), report.linkDistance.end());
            report.stoppedEarly = false;
            // R_jk: the farthest point of link k from joint j; R_j the largest of them.
            report.jointRadii.assign(kJoints, 0.0);
            report.linkRadii.assign(kJoints * kJoints, 0.0);
            for (std::size_t j = 0; j < kJoints; ++j)
                for (std::size_t k = j; k < kJoints; ++k)
                {
                    double &radius = report.linkRadii[j * kJoints + k];
                    for (std::size_t i = 0; i < kDiscsPerLink; ++i)
                        radius =
                            std::max(radius, (at.discs[k * kDiscsPerLink + i] - at.joints[j]).norm() + kDiscRadius);
                    report.jointRadii[j] = std::max(report.jointRadii[j], radius);
                }
            report.linkNearestOnRobot.assign(kJoints, Eigen::Vector3d::Zero());
            report.linkNearestOnWorld.assign(kJoints, Eigen::Vector3d::Zero());
            report.selfClearance.clear();
            return si_->satisfiesBounds(state) && report.clearance > 0.0;
        }

        std::unique_ptr<ClearanceBound> makeClearanceBound() const override
        {
            return std::make_unique<ArmHalfPlanes>();
        }

        bool isRevolute(std::size_t) const override { return true; }

    private:
        static const double *values(const ob::State *state)
        {
            return state->as<ob::RealVectorStateSpace::StateType>()->values;
        }
    };

    struct ArmProblem
    {
        ob::SpaceInformationPtr si;
        std::shared_ptr<ArmChecker> checker;
        std::unique_ptr<JointVectorMap> map;
    };

    ArmProblem makeArm()
    {
        auto space = std::make_shared<ob::RealVectorStateSpace>(kJoints);
        space->setBounds(-kPi, kPi);
        ArmProblem problem;
        problem.si = std::make_shared<ob::SpaceInformation>(space);
        problem.checker = std::make_shared<ArmChecker>(problem.si);
        problem.si->setStateValidityChecker(problem.checker);
        problem.si->setup();
        problem.map = std::make_unique<JointVectorMap>(space);
        return problem;
    }

    std::vector<std::vector<double>> freeStates(std::size_t count, unsigned seed)
    {
        std::mt19937 random(seed);
        std::uniform_real_distribution<double> angle(-kPi, kPi);
        std::vector<std::vector<double>> states;
        while (states.size() < count)
        {
            std::vector<double> q{angle(random), angle(random), angle(random)};
            if (armFree(q.data()))
                states.push_back(q);
        }
        return states;
    }
}  // namespace

class ClearanceBoundTest : public ::testing::Test
{
protected:
    void SetUp() override { ompl::msg::setLogLevel(ompl::msg::LOG_ERROR); }
};

TEST_F(ClearanceBoundTest, TheTestProvidersBoundNeverExceedsTheClearance)
{
    // Not vacuous: the layers below rely on this provider being right.
    ArmProblem arm = makeArm();
    ArmHalfPlanes bound;
    ClearanceReport report;
    ob::ScopedState<> state(arm.si);
    std::mt19937 random(3u);
    std::uniform_real_distribution<double> step(-0.6, 0.6);
    std::size_t positive = 0, tested = 0;
    for (const auto &root : freeStates(40, 1u))
    {
        arm.map->fromVector(root.data(), state.get());
        arm.checker->computeClearance(state.get(), report, -kInf);
        bound.record(root.data(), report);
        double linkBound[kJoints];
        EXPECT_NEAR(bound.bound(root.data(), linkBound), report.clearance, 1e-8) << "tight at the root";
        for (int k = 0; k < 30; ++k)
        {
            std::vector<double> q = root;
            q[std::size_t(k) % kJoints] += step(random);
            arm.map->fromVector(q.data(), state.get());
            arm.checker->computeClearance(state.get(), report, -kInf);
            const double lower = bound.bound(q.data(), linkBound);
            ASSERT_LE(lower, report.clearance);
            for (std::size_t link = 0; link < kJoints; ++link)
                ASSERT_LE(linkBound[link], report.linkDistance[link]);
            positive += lower > 0.0;
            ++tested;
        }
    }
    EXPECT_GT(positive, tested / 4);
}

TEST_F(ClearanceBoundTest, ATestProviderGetsLayeredBursThatAreFree)
{
    ArmProblem arm = makeArm();
    BurPrimitives::Options one, five;
    one.criticalDistance = five.criticalDistance = 0.01;
    five.layers = 5;
    BurPrimitives paper(arm.si, *arm.checker, *arm.map, one), layered(arm.si, *arm.checker, *arm.map, five);
    ASSERT_TRUE(layered.layered());
    ASSERT_FALSE(paper.layered());

    // Never shorter than the paper's spines, and often longer.
    const double spacing = 4.0 * kDegree;
    const auto states = freeStates(150, 7u);
    JointLattice lattice;
    JointLattice::Joints joints{arm.map->lower(), arm.map->upper(), std::vector<char>(kJoints, 0), {}};
    std::vector<Move> a, b;
    std::size_t longer = 0;
    for (const auto &q : states)
    {
        lattice.reset(joints, q.data(), spacing);
        a.clear();
        b.clear();
        paper.moves(q.data(), lattice, a);
        layered.moves(q.data(), lattice, b);
        ASSERT_EQ(a.size(), b.size());
        for (std::size_t m = 0; m < a.size(); ++m)
        {
            ASSERT_EQ(a[m].joint, b[m].joint);
            ASSERT_GE(std::abs(b[m].steps), std::abs(a[m].steps));
            longer += std::abs(b[m].steps) > std::abs(a[m].steps);
        }
    }
    EXPECT_GT(longer, 50u);
    EXPECT_GT(layered.layerEvaluations(), 0u);
    EXPECT_EQ(layered.distanceQueries(), paper.distanceQueries());

    // Every certified spine is free, checked every 0.002 rad: with the whole-arm bound and the first-order
    // spine, and with the per-link bounds and the iterated spine (the provider says its joints are revolute).
    for (const bool profile : {false, true})
    {
        SCOPED_TRACE(profile ? "link profile, iterated spine" : "whole arm");
        BurPrimitives::Options options = five;
        options.linkProfile = profile;
        options.spineIterations = profile ? 0 : 1;
        const auto checked = burstar_test::checkSpinesDensely(arm.si, *arm.checker, *arm.map, armFree, states,
                                                             spacing, options, 40);
        EXPECT_TRUE(checked.passed);
        EXPECT_GT(checked.certified, 100u);
        EXPECT_GT(checked.layeredSpines, 20u);
    }
}

TEST_F(ClearanceBoundTest, BurARAstarPlansWithTheTestProvidersLayers)
{
    ArmProblem arm = makeArm();
    og::SimpleSetup setup(arm.si);
    ob::ScopedState<> start(arm.si), goal(arm.si);
    const std::vector<double> from{-2.6, 0.4, 0.3}, to{1.9, -0.8, 1.2};
    ASSERT_TRUE(armFree(from.data()) && armFree(to.data()));
    arm.map->fromVector(from.data(), start.get());
    arm.map->fromVector(to.data(), goal.get());
    setup.setStartAndGoalStates(start, goal);
    auto planner = std::make_shared<BurARAstar>(arm.si);
    planner->setHeuristic("joint");
    planner->setBurLayers(5);
    planner->setCriticalDistance(0.01);
    planner->setPrimitiveLength(4.0 * kDegree);
    planner->setRepairTime(0.0);
    setup.setPlanner(planner);
    ASSERT_EQ(setup.solve(20.0), ob::PlannerStatus::EXACT_SOLUTION);
    ASSERT_NE(planner->burPrimitives(), nullptr);
    EXPECT_TRUE(planner->burPrimitives()->layered());
    EXPECT_GT(planner->burPrimitives()->layeredSpines(), 0u);
    // The path, bur edges included, is free at 0.002 rad steps.
    const auto &states = setup.getSolutionPath().getStates();
    for (std::size_t i = 1; i < states.size(); ++i)
    {
        const std::vector<double> a = arm.map->toVector(states[i - 1]), b = arm.map->toVector(states[i]);
        double length = 0.0;
        for (std::size_t j = 0; j < kJoints; ++j)
            length = std::max(length, std::abs(b[j] - a[j]));
        const int samples = 1 + int(length / 0.002);
        std::vector<double> q(kJoints);
        for (int k = 0; k <= samples; ++k)
        {
            for (std::size_t j = 0; j < kJoints; ++j)
                q[j] = a[j] + (b[j] - a[j]) * k / samples;
            ASSERT_TRUE(armFree(q.data())) << "segment " << i << " sample " << k;
        }
    }
}

TEST_F(ClearanceBoundTest, AProviderWithoutABoundKeepsOneLayer)
{
    const ob::SpaceInformationPtr si = burstar_test::makePlane();
    auto checker = std::make_shared<burstar_test::DiscClearanceChecker>(
        si, std::vector<burstar_test::Disc>{{0.0, 0.0, 0.3}});
    si->setStateValidityChecker(checker);
    si->setup();
    const JointVectorMap map(si->getStateSpace());
    BurPrimitives::Options options;
    options.layers = 5;
    BurPrimitives burs(si, *checker, map, options);
    EXPECT_FALSE(burs.layered());
    JointLattice lattice;
    JointLattice::Joints joints{map.lower(), map.upper(), std::vector<char>(2, 0), {}};
    const double q[2] = {0.7, 0.7};
    lattice.reset(joints, q, 0.01);
    std::vector<Move> moves;
    burs.moves(q, lattice, moves);
    EXPECT_EQ(moves.size(), 4u);
    EXPECT_EQ(burs.layerEvaluations(), 0u);
}
