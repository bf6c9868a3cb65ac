// BurARAstar and LatticeARAstar on SE(2) and SE(3) in an application's own program with its own checker: the
// Euler-angle dimensions of SO(3), plans with a plain checker, and burs from a clearance provider written here,
// whose paths are re-checked densely along OMPL's own interpolation.

#include <cmath>
#include <limits>
#include <iostream>
#include <random>

#include <gtest/gtest.h>
#include <ompl/base/ProblemDefinition.h>
#include <ompl/base/objectives/PathLengthOptimizationObjective.h>
#include <ompl/base/spaces/DubinsStateSpace.h>
#include <ompl/base/spaces/SE2StateSpace.h>
#include <ompl/base/spaces/SE3StateSpace.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/util/Console.h>
#include <ompl/util/Exception.h>

#include "burstar/collision/clearance_provider.h"
#include "burstar/planner_registry.h"
#include "burstar/planners/arastar_planner.h"
#include "burstar/planners/bur_arastar.h"
#include "burstar/problem/euler_angles.h"
#include "burstar/problem/joint_vector.h"
#include "rigid_spaces.h"

namespace ob = ompl::base;
namespace og = ompl::geometric;

namespace
{
    constexpr double kPi = 3.14159265358979323846;

    struct Ball
    {
        Eigen::Vector3d centre;
        double radius;
    };

    // A rigid body made of balls among fixed balls, in SE(2) (the body in the plane z = 0) or SE(3): exact
    // distances, and the radii of burstar's clearance extension for the yaw-pitch-roll dimensions.
    class BallBodyChecker : public ob::StateValidityChecker, public burstar::ClearanceProvider
    {
    public:
        BallBodyChecker(const ob::SpaceInformationPtr &si, std::vector<Ball> body, std::vector<Ball> world)
          : ob::StateValidityChecker(si)
          , map_(si->getStateSpace())
          , planar_(si->getStateSpace()->getType() == ob::STATE_SPACE_SE2)
          , body_(std::move(body))
          , world_(std::move(world))
        {
        }

        bool isValid(const ob::State *state) const override
        {
            return si_->satisfiesBounds(state) && clearance(state) > 0.0;
        }

        double clearance(const ob::State *state) const override
        {
            Eigen::Isometry3d pose;
            poseOf(state, pose, nullptr);
            return clearanceAt(pose);
        }

        bool computeClearance(const ob::State *state, burstar::ClearanceReport &report, double) const override
        {
            Eigen::Isometry3d pose;
            double q[6];
            poseOf(state, pose, q);
            report.clearance = clearanceAt(pose);
            report.stoppedEarly = false;
            report.jointRadii.assign(map_.size(), 1.0);
            if (planar_)
                report.jointRadii[2] = radiusAbout(pose, Eigen::Vector3d::UnitZ());
            else
            {
                Eigen::Vector3d axes[3];
                burstar::euler::axes(q + 3, axes[0], axes[1], axes[2]);
                for (int k = 0; k < 3; ++k)
                    report.jointRadii[3 + k] = radiusAbout(pose, axes[k]);
            }
            return si_->satisfiesBounds(state) && report.clearance > 0.0;
        }

        bool isRevolute(std::size_t dimension) const override { return dimension >= (planar_ ? 2u : 3u); }

    private:
        void poseOf(const ob::State *state, Eigen::Isometry3d &pose, double *q) const
        {
            double local[6];
            double *v = q ? q : local;
            map_.toVector(state, v);
            pose = Eigen::Isometry3d::Identity();
            if (planar_)
            {
                pose.translation() = Eigen::Vector3d(v[0], v[1], 0.0);
                pose.linear() = Eigen::AngleAxisd(v[2], Eigen::Vector3d::UnitZ()).toRotationMatrix();
            }
            else
            {
                pose.translation() = Eigen::Vector3d(v[0], v[1], v[2]);
                pose.linear() = burstar::euler::toQuaternion(v + 3).toRotationMatrix();
            }
        }

        double clearanceAt(const Eigen::Isometry3d &pose) const
        {
            double best = std::numeric_limits<double>::infinity();
            for (const Ball &b : body_)
                for (const Ball &o : world_)
                    best = std::min(best, (pose * b.centre - o.centre).norm() - b.radius - o.radius);
            return best;
        }

        // The farthest any point of the body lies from the axis through the body's origin.
        double radiusAbout(const Eigen::Isometry3d &pose, const Eigen::Vector3d &axis) const
        {
            double r = 0.0;
            for (const Ball &b : body_)
            {
                const Eigen::Vector3d p = pose.linear() * b.centre;
                r = std::max(r, (p - p.dot(axis) * axis).norm() + b.radius);
            }
            return r;
        }

        burstar::JointVectorMap map_;
        bool planar_;
        std::vector<Ball> body_;
        std::vector<Ball> world_;
    };

    // A rod of three balls along the body's x axis.
    std::vector<Ball> rod() { return {{{-0.3, 0, 0}, 0.1}, {{0, 0, 0}, 0.1}, {{0.3, 0, 0}, 0.1}}; }

    // A wall of balls in the plane x = 0 with a gap around y = 0 that the rod passes only turned along x.
    std::vector<Ball> wall(bool planar)
    {
        std::vector<Ball> balls;
        for (double y = -2.0; y <= 2.0 + 1e-9; y += 0.2)
            for (double z = planar ? 0.0 : -2.0; z <= (planar ? 0.0 : 2.0) + 1e-9; z += 0.2)
                if (std::abs(y) > 0.35 || std::abs(z) > 0.35)
                    balls.push_back({{0.0, y, z}, 0.12});
        return balls;
    }

    ob::StateSpacePtr se2Space() { return burstar_test::cubeBoundedSpace<ob::SE2StateSpace>(2.0); }
    ob::StateSpacePtr se3Space() { return burstar_test::cubeBoundedSpace<ob::SE3StateSpace>(2.0); }

    struct Problem
    {
        ob::SpaceInformationPtr si;
        ob::ProblemDefinitionPtr pdef;
    };

    // From x = -1 to x = +1 through the wall, the rod turned across the gap (yaw pi/2) at both ends.
    Problem throughTheWall(const ob::StateSpacePtr &space, bool withClearance)
    {
        const bool planar = space->getType() == ob::STATE_SPACE_SE2;
        Problem p;
        p.si = std::make_shared<ob::SpaceInformation>(space);
        auto checker = std::make_shared<BallBodyChecker>(p.si, rod(), wall(planar));
        if (withClearance)
            p.si->setStateValidityChecker(checker);
        else  // the application's plain checker: validity only, nothing for burs
            p.si->setStateValidityChecker([checker](const ob::State *s) { return checker->isValid(s); });
        p.si->setStateValidityCheckingResolution(0.002);
        p.si->setup();
        p.pdef = std::make_shared<ob::ProblemDefinition>(p.si);
        burstar::JointVectorMap map(space);
        ob::ScopedState<> start(p.si), goal(p.si);
        std::vector<double> s(map.size(), 0.0), g(map.size(), 0.0);
        s[0] = -1.0;
        g[0] = 1.0;
        s[planar ? 2 : 3] = kPi / 2;
        g[planar ? 2 : 3] = kPi / 2;
        map.fromVector(s.data(), start.get());
        map.fromVector(g.data(), goal.get());
        p.pdef->setStartAndGoalStates(start, goal, 1e-6);
        auto objective = std::make_shared<ob::PathLengthOptimizationObjective>(p.si);
        objective->setCostThreshold(ob::Cost(std::numeric_limits<double>::infinity()));  // the first solution
        p.pdef->setOptimizationObjective(objective);
        return p;
    }

    // Every segment of the path, interpolated as OMPL interpolates it, at 1 mm or finer, is valid.
    void expectDenselyValid(const Problem &p, const og::PathGeometric &path)
    {
        const auto &checker = *p.si->getStateValidityChecker();
        ob::State *s = p.si->allocState();
        for (std::size_t i = 0; i + 1 < path.getStateCount(); ++i)
        {
            const double length = p.si->distance(path.getState(i), path.getState(i + 1));
            const int steps = std::max(2, int(std::ceil(length / 0.001)));
            for (int k = 0; k <= steps; ++k)
            {
                p.si->getStateSpace()->interpolate(path.getState(i), path.getState(i + 1), double(k) / steps, s);
                ASSERT_TRUE(checker.isValid(s)) << "segment " << i << " at " << double(k) / steps;
            }
        }
        p.si->freeState(s);
    }

    struct PlanRun
    {
        ob::PlannerStatus status;
        std::size_t expansions{0};
        bool burs{false};
    };

    PlanRun plan(const Problem &p, const std::string &name, bool guide)
    {
        auto planner = burstar::allocatePlanner(name, p.si);
        if (!guide)
            planner->params().setParam("heuristic", "joint");
        planner->setProblemDefinition(p.pdef);
        PlanRun run;
        run.status = planner->solve(30.0);
        const auto *arastar = dynamic_cast<burstar::ARAStarPlanner *>(planner.get());
        run.expansions = arastar->firstSolutionExpansions();
        if (const auto *bur = dynamic_cast<burstar::BurARAstar *>(planner.get()))
            run.burs = bur->usesBurs();
        if (run.status == ob::PlannerStatus::EXACT_SOLUTION)
        {
            const auto &path = *p.pdef->getSolutionPath()->as<og::PathGeometric>();
            EXPECT_TRUE(p.si->equalStates(path.getState(0), p.pdef->getStartState(0)));
            EXPECT_TRUE(p.pdef->getGoal()->isSatisfied(path.getState(path.getStateCount() - 1)));
            expectDenselyValid(p, path);
        }
        return run;
    }

    class RigidBodyPlanning : public ::testing::Test
    {
    protected:
        void SetUp() override { ompl::msg::setLogLevel(ompl::msg::LOG_WARN); }
    };
}  // namespace

TEST_F(RigidBodyPlanning, EulerAnglesRoundTripAndTurnAboutOneAxis)
{
    std::mt19937 rng(7);
    std::uniform_real_distribution<double> angle(-kPi, kPi);
    for (int i = 0; i < 2000; ++i)
    {
        double a[3] = {angle(rng), angle(rng) / 2, angle(rng)};
        if (i % 10 == 0)
            a[1] = (i % 20 ? 1 : -1) * kPi / 2;  // gimbal lock
        const Eigen::Quaterniond q = burstar::euler::toQuaternion(a);
        double back[3];
        burstar::euler::fromQuaternion(q, back);
        EXPECT_LT(q.angularDistance(burstar::euler::toQuaternion(back)), 1e-7) << i;
        EXPECT_LE(std::abs(back[1]), kPi / 2 + 1e-12);

        // Changing one angle alone turns the body about that angle's axis, as OMPL's slerp does.
        Eigen::Vector3d axes[3];
        burstar::euler::axes(a, axes[0], axes[1], axes[2]);
        for (int j = 0; j < 3; ++j)
        {
            double moved[3] = {a[0], a[1], a[2]};
            const double d = angle(rng) * 0.9;
            moved[j] += d;
            const Eigen::Quaterniond expected = Eigen::AngleAxisd(d, axes[j]) * q;
            EXPECT_LT(expected.angularDistance(burstar::euler::toQuaternion(moved)), 1e-9) << i << " " << j;
        }
    }
}

TEST_F(RigidBodyPlanning, SE3MapsToPositionAndThreeWrappingAngles)
{
    const auto space = se3Space();
    burstar::JointVectorMap map(space);
    ASSERT_EQ(map.size(), 6u);
    for (std::size_t j = 0; j < 6; ++j)
    {
        EXPECT_EQ(map.isTranslation(j), j < 3) << j;
        EXPECT_EQ(map.isEulerAngle(j), j >= 3) << j;
        EXPECT_EQ(map.wraps(j), j >= 3) << j;
    }
    auto si = std::make_shared<ob::SpaceInformation>(space);
    si->setStateValidityChecker([](const ob::State *) { return true; });
    si->setup();
    ob::ScopedState<> s(si), back(si), along(si), end(si);
    std::mt19937 rng(3);
    for (int i = 0; i < 500; ++i)
    {
        s.random();
        std::vector<double> q = map.toVector(s.get());
        map.fromVector(q.data(), back.get());
        EXPECT_LT(si->distance(s.get(), back.get()), 1e-9);
        // A step of one angle is the motion OMPL's interpolation makes between its ends.
        const std::size_t j = 3 + std::size_t(i % 3);
        const double d = std::uniform_real_distribution<double>(-3.0, 3.0)(rng);
        std::vector<double> moved = q;
        moved[j] += d;
        map.fromVector(moved.data(), end.get());
        for (double t : {0.25, 0.5, 0.75})
        {
            space->interpolate(s.get(), end.get(), t, along.get());
            std::vector<double> partial = q;
            partial[j] += t * d;
            map.fromVector(partial.data(), back.get());
            EXPECT_LT(si->distance(along.get(), back.get()), 1e-9) << i << " t " << t;
        }
    }
}

TEST_F(RigidBodyPlanning, SubclassesOfSE2WithTheirOwnCurvesAreRefused)
{
    auto space = std::make_shared<ob::DubinsStateSpace>(0.5);
    ob::RealVectorBounds bounds(2);
    bounds.setLow(-1);
    bounds.setHigh(1);
    space->setBounds(bounds);
    std::string name;
    EXPECT_FALSE(burstar::JointVectorMap::supports(space, &name));
    EXPECT_NE(name.find("interpolation of its own"), std::string::npos) << name;
    EXPECT_THROW(burstar::JointVectorMap{space}, ompl::Exception);
}

TEST_F(RigidBodyPlanning, BothPlannersPlanSE2AndSE3WithAPlainChecker)
{
    for (const auto &space : {se2Space(), se3Space()})
        for (const char *name : {"BurARAstar", "LatticeARAstar"})
        {
            SCOPED_TRACE(space->getName() + " " + name);
            const Problem p = throughTheWall(space, false);
            const PlanRun run = plan(p, name, false);
            EXPECT_EQ(run.status, ob::PlannerStatus::EXACT_SOLUTION);
            EXPECT_FALSE(run.burs);
        }
}

TEST_F(RigidBodyPlanning, BursFromTheApplicationsProviderSaveExpansions)
{
    for (const auto &space : {se2Space(), se3Space()})
    {
        SCOPED_TRACE(space->getName());
        const PlanRun lattice = plan(throughTheWall(space, true), "LatticeARAstar", false);
        const PlanRun bur = plan(throughTheWall(space, true), "BurARAstar", false);
        ASSERT_EQ(lattice.status, ob::PlannerStatus::EXACT_SOLUTION);
        ASSERT_EQ(bur.status, ob::PlannerStatus::EXACT_SOLUTION);
        EXPECT_TRUE(bur.burs);
        EXPECT_LT(bur.expansions, lattice.expansions);
        std::cout << space->getName() << ": expansions to the first solution, lattice " << lattice.expansions << ", burs " << bur.expansions << "\n";
        // The defaults, with the guide, too.
        EXPECT_EQ(plan(throughTheWall(space, true), "BurARAstar", true).status,
                  ob::PlannerStatus::EXACT_SOLUTION);
    }
}

TEST_F(RigidBodyPlanning, TranslationStepSetsThePositionSpacing)
{
    const Problem p = throughTheWall(se3Space(), false);
    auto planner = burstar::allocatePlanner("LatticeARAstar", p.si);
    planner->params().setParam("heuristic", "joint");
    planner->params().setParam("translation_step", "0.1");
    planner->setProblemDefinition(p.pdef);
    bool accepted = true;
    try
    {
        accepted = planner->params().setParam("translation_step", "-1");
    }
    catch (const ompl::Exception &)
    {
        accepted = false;
    }
    EXPECT_FALSE(accepted);
    EXPECT_EQ(planner->params().getParam("translation_step")->getValue(), "0.1");
    // A generous limit: the run stops at its first solution (the objective's threshold), under sanitizers too.
    ASSERT_EQ(planner->solve(300.0), ob::PlannerStatus::EXACT_SOLUTION);
    burstar::JointVectorMap map(p.si->getStateSpace());
    const auto &path = *p.pdef->getSolutionPath()->as<og::PathGeometric>();
    ASSERT_GE(path.getStateCount(), 3u);
    // Lattice moves change the position by whole steps; the last segment may be the goal connection.
    for (std::size_t i = 0; i + 2 < path.getStateCount(); ++i)
    {
        const auto a = map.toVector(path.getState(i)), b = map.toVector(path.getState(i + 1));
        for (std::size_t j = 0; j < 3; ++j)
        {
            const double cells = (b[j] - a[j]) / 0.1;
            EXPECT_NEAR(cells, std::round(cells), 1e-6) << "waypoint " << i << " dimension " << j;
        }
    }
}
