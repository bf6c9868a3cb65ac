// The ARA* planners with goals and checkers of an application's own: several goal states and a custom sampleable
// region are solved exactly, a goal that cannot be sampled is refused as UNRECOGNIZED_GOAL_TYPE, the "fixed
// primitives only" warning comes once per planner, pure SO2 and nested compound spaces work, and the
// intermediate-solution callback sees start to goal with both ends.

#include <cmath>
#include <mutex>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <ompl/base/ProblemDefinition.h>
#include <ompl/base/ScopedState.h>
#include <ompl/base/goals/GoalRegion.h>
#include <ompl/base/goals/GoalSampleableRegion.h>
#include <ompl/base/goals/GoalStates.h>
#include <ompl/base/spaces/SO2StateSpace.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/util/Console.h>

#include "burstar/planner_registry.h"
#include "burstar/planners/bur_arastar.h"
#include "burstar/planners/lattice_arastar.h"
#include "planar_point_world.h"

namespace ob = ompl::base;
namespace og = ompl::geometric;
using namespace burstar_test;

namespace
{
    const std::vector<Disc> kDiscs = {{0.0, 0.0, 0.35}, {-0.5, 0.45, 0.2}, {0.55, -0.4, 0.25}};

    ob::SpaceInformationPtr makeDiscWorld(bool withClearance)
    {
        ob::SpaceInformationPtr si = makePlane();
        if (withClearance)
            si->setStateValidityChecker(std::make_shared<DiscClearanceChecker>(si, kDiscs));
        else
            si->setStateValidityChecker(std::make_shared<DiscChecker>(si, kDiscs));
        si->setStateValidityCheckingResolution(0.002);
        si->setup();
        return si;
    }

    void setPoint(ob::State *state, double x, double y)
    {
        double *v = state->as<ob::RealVectorStateSpace::StateType>()->values;
        v[0] = x;
        v[1] = y;
    }

    ob::ScopedState<> point(const ob::SpaceInformationPtr &si, double x, double y)
    {
        ob::ScopedState<> state(si);
        setPoint(state.get(), x, y);
        return state;
    }

    og::PathGeometric &solutionPath(const ob::ProblemDefinitionPtr &pdef)
    {
        return *pdef->getSolutionPath()->as<og::PathGeometric>();
    }

    /// A disc of goal positions: sampleable, and satisfied by any state within it (a lattice state may end the
    /// path as well as a sample).
    class DiscGoal : public ob::GoalSampleableRegion
    {
    public:
        DiscGoal(const ob::SpaceInformationPtr &si, double x, double y, double radius)
          : ob::GoalSampleableRegion(si), x_(x), y_(y), radius_(radius)
        {
            setThreshold(radius);
        }
        double distanceGoal(const ob::State *state) const override
        {
            const double *v = state->as<ob::RealVectorStateSpace::StateType>()->values;
            return std::hypot(v[0] - x_, v[1] - y_);
        }
        void sampleGoal(ob::State *state) const override
        {
            std::lock_guard<std::mutex> lock(rngMutex_);
            const double angle = rng_.uniformReal(-M_PI, M_PI);
            const double r = radius_ * std::sqrt(rng_.uniform01());
            setPoint(state, x_ + r * std::cos(angle), y_ + r * std::sin(angle));
            ++samples;
        }
        unsigned int maxSampleCount() const override { return 1000000; }

        mutable unsigned int samples{0};

    private:
        double x_, y_, radius_;
        mutable std::mutex rngMutex_;
        mutable ompl::RNG rng_;
    };

    /// A goal region that can only tell whether a state is in it: nothing to search towards.
    class RightEdgeRegion : public ob::GoalRegion
    {
    public:
        explicit RightEdgeRegion(const ob::SpaceInformationPtr &si) : ob::GoalRegion(si) {}
        double distanceGoal(const ob::State *state) const override
        {
            return std::max(0.0, 0.8 - state->as<ob::RealVectorStateSpace::StateType>()->values[0]);
        }
    };

    /// The most general goal: a predicate.
    class UpperHalfGoal : public ob::Goal
    {
    public:
        explicit UpperHalfGoal(const ob::SpaceInformationPtr &si) : ob::Goal(si) {}
        bool isSatisfied(const ob::State *state) const override
        {
            return state->as<ob::RealVectorStateSpace::StateType>()->values[1] > 0.8;
        }
    };

    /// Collects OMPL's warnings while it is installed; restores the previous handler when it goes.
    class WarningRecorder : public ompl::msg::OutputHandler
    {
    public:
        WarningRecorder()
          : previousLevel_(ompl::msg::getLogLevel())
        {
            ompl::msg::useOutputHandler(this);
            ompl::msg::setLogLevel(ompl::msg::LOG_WARN);
        }
        ~WarningRecorder() override
        {
            ompl::msg::restorePreviousOutputHandler();
            ompl::msg::setLogLevel(previousLevel_);
        }
        void log(const std::string &text, ompl::msg::LogLevel level, const char *, int) override
        {
            std::lock_guard<std::mutex> lock(mutex_);
            if (level == ompl::msg::LOG_WARN)
                warnings_.push_back(text);
        }
        std::size_t countContaining(const std::string &part) const
        {
            std::lock_guard<std::mutex> lock(mutex_);
            std::size_t count = 0;
            for (const std::string &text : warnings_)
                count += text.find(part) != std::string::npos ? 1 : 0;
            return count;
        }

    private:
        ompl::msg::LogLevel previousLevel_;
        mutable std::mutex mutex_;
        std::vector<std::string> warnings_;
    };

    constexpr const char *kNoClearanceWarning = "fixed primitives only";
}  // namespace

class GenericGoals : public ::testing::Test
{
protected:
    void SetUp() override { ompl::msg::setLogLevel(ompl::msg::LOG_ERROR); }
};

TEST_F(GenericGoals, SeveralGoalStatesAreSolvedExactlyToAValidOne)
{
    for (const std::string name : {"BurARAstar", "LatticeARAstar"})
    {
        ob::SpaceInformationPtr si = makeDiscWorld(true);
        auto pdef = std::make_shared<ob::ProblemDefinition>(si);
        pdef->addStartState(point(si, -0.8, -0.8));
        auto goals = std::make_shared<ob::GoalStates>(si);
        goals->addState(point(si, 0.0, 0.1));   // inside the central disc: never a target
        goals->addState(point(si, 0.83, 0.71));
        goals->addState(point(si, -0.75, 0.8));
        pdef->setGoal(goals);

        ob::PlannerPtr planner = burstar::allocatePlanner(name, si);
        planner->params().setParam("goal_samples", "3");
        planner->setProblemDefinition(pdef);
        planner->setup();
        ASSERT_EQ(planner->solve(10.0), ob::PlannerStatus::EXACT_SOLUTION) << name;
        ASSERT_TRUE(pdef->hasExactSolution()) << name;
        og::PathGeometric &path = solutionPath(pdef);
        EXPECT_TRUE(path.check()) << name;
        const ob::State *last = path.getStates().back();
        EXPECT_TRUE(goals->isSatisfied(last)) << name;
        EXPECT_GT(si->distance(last, goals->getState(0)), 0.1) << name << ": ended in the disc";
        EXPECT_LT(si->distance(path.getStates().front(), point(si, -0.8, -0.8).get()), 1e-12) << name;
    }
}

TEST_F(GenericGoals, ACustomSampleableRegionIsSolvedExactly)
{
    ob::SpaceInformationPtr si = makeDiscWorld(true);
    auto pdef = std::make_shared<ob::ProblemDefinition>(si);
    pdef->addStartState(point(si, -0.8, -0.8));
    auto goal = std::make_shared<DiscGoal>(si, 0.75, 0.75, 0.1);
    pdef->setGoal(goal);

    auto planner = std::make_shared<burstar::BurARAstar>(si);
    planner->params().setParam("goal_samples", "4");
    planner->setProblemDefinition(pdef);
    planner->setup();
    ASSERT_EQ(planner->solve(10.0), ob::PlannerStatus::EXACT_SOLUTION);
    EXPECT_TRUE(planner->usesBurs());
    EXPECT_GE(goal->samples, 4u);
    og::PathGeometric &path = solutionPath(pdef);
    EXPECT_TRUE(path.check());
    double distance = 0.0;
    EXPECT_TRUE(goal->isSatisfied(path.getStates().back(), &distance));
    EXPECT_LE(distance, 0.1);
}

TEST_F(GenericGoals, GoalsWithoutSamplingAreUnrecognized)
{
    for (const std::string name : {"BurARAstar", "LatticeARAstar"})
    {
        for (int kind = 0; kind < 2; ++kind)
        {
            ob::SpaceInformationPtr si = makeDiscWorld(true);
            auto pdef = std::make_shared<ob::ProblemDefinition>(si);
            pdef->addStartState(point(si, -0.8, -0.8));
            if (kind == 0)
                pdef->setGoal(std::make_shared<RightEdgeRegion>(si));
            else
                pdef->setGoal(std::make_shared<UpperHalfGoal>(si));
            ob::PlannerPtr planner = burstar::allocatePlanner(name, si);
            planner->setProblemDefinition(pdef);
            planner->setup();
            EXPECT_EQ(planner->solve(1.0), ob::PlannerStatus::UNRECOGNIZED_GOAL_TYPE) << name << " kind " << kind;
            EXPECT_FALSE(pdef->hasSolution());
        }
    }
}

TEST_F(GenericGoals, FixedPrimitivesWarningIsLoggedOncePerPlanner)
{
    WarningRecorder recorder;
    ob::SpaceInformationPtr si = makeDiscWorld(false);
    auto pdef = std::make_shared<ob::ProblemDefinition>(si);
    pdef->setStartAndGoalStates(point(si, -0.8, -0.8), point(si, 0.83, 0.71));
    ob::PlannerPtr planner = burstar::allocatePlanner("BurARAstar", si);
    planner->setProblemDefinition(pdef);
    planner->setup();
    ASSERT_EQ(planner->solve(10.0), ob::PlannerStatus::EXACT_SOLUTION);
    EXPECT_FALSE(std::static_pointer_cast<burstar::BurARAstar>(planner)->usesBurs());

    // A new search on the same planner (as a benchmark's runs are) does not repeat it.
    planner->clear();
    ASSERT_EQ(planner->solve(10.0), ob::PlannerStatus::EXACT_SOLUTION);
    pdef->clearSolutionPaths();
    planner->clear();
    planner->setup();
    ASSERT_EQ(planner->solve(10.0), ob::PlannerStatus::EXACT_SOLUTION);
    EXPECT_EQ(recorder.countContaining(kNoClearanceWarning), 1u);

    // With a clearance provider there is nothing to warn about.
    ob::SpaceInformationPtr withClearance = makeDiscWorld(true);
    auto pdef2 = std::make_shared<ob::ProblemDefinition>(withClearance);
    pdef2->setStartAndGoalStates(point(withClearance, -0.8, -0.8), point(withClearance, 0.83, 0.71));
    auto burs = std::make_shared<burstar::BurARAstar>(withClearance);
    burs->setProblemDefinition(pdef2);
    burs->setup();
    ASSERT_EQ(burs->solve(10.0), ob::PlannerStatus::EXACT_SOLUTION);
    EXPECT_TRUE(burs->usesBurs());
    EXPECT_EQ(recorder.countContaining(kNoClearanceWarning), 1u);

    // LatticeARAstar never needs clearance, so never warns.
    auto pdef3 = std::make_shared<ob::ProblemDefinition>(si);
    pdef3->setStartAndGoalStates(point(si, -0.8, -0.8), point(si, 0.83, 0.71));
    ob::PlannerPtr lattice = burstar::allocatePlanner("LatticeARAstar", si);
    lattice->setProblemDefinition(pdef3);
    lattice->setup();
    ASSERT_EQ(lattice->solve(10.0), ob::PlannerStatus::EXACT_SOLUTION);
    EXPECT_EQ(recorder.countContaining(kNoClearanceWarning), 1u);
}

TEST_F(GenericGoals, PureSO2AndNestedCompoundSpaces)
{
    {
        // One continuous joint: the short way from 3 to -3 rad crosses the seam.
        auto si = std::make_shared<ob::SpaceInformation>(std::make_shared<ob::SO2StateSpace>());
        si->setStateValidityChecker([](const ob::State *) { return true; });
        si->setup();
        auto pdef = std::make_shared<ob::ProblemDefinition>(si);
        ob::ScopedState<ob::SO2StateSpace> start(si), goal(si);
        start->value = 3.0;
        goal->value = -3.0;
        pdef->setStartAndGoalStates(start, goal);
        ob::PlannerPtr planner = burstar::allocatePlanner("BurARAstar", si);
        planner->setProblemDefinition(pdef);
        planner->setup();
        ASSERT_EQ(planner->solve(5.0), ob::PlannerStatus::EXACT_SOLUTION);
        EXPECT_LT(solutionPath(pdef).length(), 0.3);
    }
    {
        // compound(compound(R^1, SO2), R^1): dimensions are flattened in order, at any depth.
        auto inner = std::make_shared<ob::CompoundStateSpace>();
        auto line = std::make_shared<ob::RealVectorStateSpace>(1);
        line->setBounds(-1.0, 1.0);
        inner->addSubspace(line, 1.0);
        inner->addSubspace(std::make_shared<ob::SO2StateSpace>(), 1.0);
        auto outer = std::make_shared<ob::CompoundStateSpace>();
        outer->addSubspace(inner, 1.0);
        auto height = std::make_shared<ob::RealVectorStateSpace>(1);
        height->setBounds(0.0, 1.0);
        outer->addSubspace(height, 1.0);
        auto si = std::make_shared<ob::SpaceInformation>(outer);
        si->setStateValidityChecker([](const ob::State *s) {
            const double z = s->as<ob::CompoundState>()->as<ob::RealVectorStateSpace::StateType>(1)->values[0];
            const double x = s->as<ob::CompoundState>()
                                 ->as<ob::CompoundState>(0)
                                 ->as<ob::RealVectorStateSpace::StateType>(0)
                                 ->values[0];
            return !(std::abs(x) < 0.3 && z < 0.7);  // a wall to climb over
        });
        si->setStateValidityCheckingResolution(0.002);
        si->setup();
        auto pdef = std::make_shared<ob::ProblemDefinition>(si);
        ob::ScopedState<> start(si), goal(si);
        start[0] = -0.6;
        start[1] = 1.0;
        start[2] = 0.1;
        goal[0] = 0.6;
        goal[1] = -1.0;
        goal[2] = 0.1;
        pdef->setStartAndGoalStates(start, goal);
        ob::PlannerPtr planner = burstar::allocatePlanner("LatticeARAstar", si);
        planner->params().setParam("primitive_length", "0.1");
        planner->setProblemDefinition(pdef);
        planner->setup();
        ASSERT_EQ(planner->solve(10.0), ob::PlannerStatus::EXACT_SOLUTION);
        og::PathGeometric &path = solutionPath(pdef);
        EXPECT_TRUE(path.check());
        EXPECT_LT(si->distance(path.getStates().back(), goal.get()), 1e-12);
    }
}

TEST_F(GenericGoals, IntermediateSolutionsRunFromStartToGoal)
{
    ob::SpaceInformationPtr si = makeDiscWorld(true);
    auto pdef = std::make_shared<ob::ProblemDefinition>(si);
    const ob::ScopedState<> start = point(si, -0.8, -0.8), goal = point(si, 0.83, 0.71);
    pdef->setStartAndGoalStates(start, goal);
    std::vector<double> costs;
    bool endsRight = true;
    pdef->setIntermediateSolutionCallback(
        [&](const ob::Planner *, const std::vector<const ob::State *> &states, const ob::Cost cost) {
            costs.push_back(cost.value());
            endsRight = endsRight && states.size() >= 2 && si->distance(states.front(), start.get()) < 1e-12 &&
                        si->distance(states.back(), goal.get()) < 1e-12;
        });
    auto planner = std::make_shared<burstar::BurARAstar>(si);
    planner->params().setParam("epsilon", "10");
    planner->params().setParam("primitive_length", "0.05");
    planner->setProblemDefinition(pdef);
    planner->setup();
    ASSERT_EQ(planner->solve(10.0), ob::PlannerStatus::EXACT_SOLUTION);
    ASSERT_FALSE(costs.empty());
    EXPECT_TRUE(endsRight);
    for (std::size_t i = 1; i < costs.size(); ++i)
        EXPECT_LE(costs[i], costs[i - 1]);
}
