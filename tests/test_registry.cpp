// The planner registry (ompl_plugins/planner_registry.cpp) as an application or a plugin host sees it: every
// name allocates a planner that sets up on a plain real-vector problem, the ARA* planners and RRTConnect solve
// it, names are found in any letter case, unknown names are refused with the list of known ones, and the
// extern "C" entry points work when the shared library is opened with dlopen.

#include <dlfcn.h>

#include <algorithm>
#include <memory>
#include <string>
#include <vector>

#include <gtest/gtest.h>
#include <ompl/base/ProblemDefinition.h>
#include <ompl/base/ScopedState.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/util/Console.h>
#include <ompl/util/Exception.h>

#include "burstar/planner_registry.h"
#include "planar_point_world.h"

namespace ob = ompl::base;
using namespace burstar_test;

namespace
{
    struct TrivialProblem
    {
        ob::SpaceInformationPtr si;
        ob::ProblemDefinitionPtr pdef;
    };

    // One disc beside the straight line from start to goal: a problem every planner solves at once.
    TrivialProblem makeTrivialProblem()
    {
        TrivialProblem p;
        p.si = makePlane();
        p.si->setStateValidityChecker(
            std::make_shared<DiscClearanceChecker>(p.si, std::vector<Disc>{{0.0, 0.6, 0.1}}));
        p.si->setStateValidityCheckingResolution(0.005);
        p.si->setup();
        p.pdef = std::make_shared<ob::ProblemDefinition>(p.si);
        ob::ScopedState<> start(p.si), goal(p.si);
        start[0] = -0.5;
        start[1] = -0.5;
        goal[0] = 0.5;
        goal[1] = 0.5;
        p.pdef->setStartAndGoalStates(start, goal);
        return p;
    }

    void expectSolves(const ob::PlannerPtr &planner, const TrivialProblem &p)
    {
        planner->setProblemDefinition(p.pdef);
        planner->setup();
        ASSERT_EQ(planner->solve(10.0), ob::PlannerStatus::EXACT_SOLUTION) << planner->getName();
        EXPECT_TRUE(p.pdef->getSolutionPath()->as<ompl::geometric::PathGeometric>()->check())
            << planner->getName();
    }

    std::string joined(const std::vector<std::string> &names, const std::string &separator)
    {
        std::string all;
        for (const std::string &name : names)
            all += (all.empty() ? "" : separator) + name;
        return all;
    }
}  // namespace

class Registry : public ::testing::Test
{
protected:
    void SetUp() override { ompl::msg::setLogLevel(ompl::msg::LOG_ERROR); }
};

TEST_F(Registry, NamesAreSortedAndHoldTheBaselines)
{
    const std::vector<std::string> names = burstar::plannerNames();
    EXPECT_TRUE(std::is_sorted(names.begin(), names.end()));
    for (const char *wanted : {"BurARAstar", "LatticeARAstar", "RRTConnect", "RRTstar", "BITstar", "LazyPRM"})
        EXPECT_NE(std::find(names.begin(), names.end(), wanted), names.end()) << wanted;
    EXPECT_EQ(std::string(burstar_planner_names()), joined(names, ","));
}

TEST_F(Registry, EveryNameAllocatesAPlannerThatSetsUp)
{
    for (const std::string &name : burstar::plannerNames())
    {
        const TrivialProblem p = makeTrivialProblem();
        ob::PlannerPtr planner;
        ASSERT_NO_THROW(planner = burstar::allocatePlanner(name, p.si)) << name;
        ASSERT_TRUE(planner) << name;
        EXPECT_EQ(planner->getSpaceInformation(), p.si) << name;
        planner->setProblemDefinition(p.pdef);
        EXPECT_NO_THROW(planner->setup()) << name;
        // OMPL 1.5.2's FMT and BFMT never mark themselves set up (their setup() skips Planner::setup()).
        if (name == "BurARAstar" || name == "LatticeARAstar")
            EXPECT_TRUE(planner->isSetup()) << name;
        // The allocator is the same function a host registers (SimpleSetup, Benchmark, MoveIt).
        EXPECT_TRUE(burstar::plannerAllocator(name)(p.si)) << name;
    }
}

TEST_F(Registry, BurARAstarLatticeARAstarAndRRTConnectSolveATrivialProblem)
{
    for (const char *name : {"BurARAstar", "LatticeARAstar", "RRTConnect"})
    {
        const TrivialProblem p = makeTrivialProblem();
        const ob::PlannerPtr planner = burstar::allocatePlanner(name, p.si);
        EXPECT_EQ(planner->getName(), name);
        expectSolves(planner, p);
    }
}

TEST_F(Registry, LookupIgnoresLetterCase)
{
    const TrivialProblem p = makeTrivialProblem();
    EXPECT_EQ(burstar::allocatePlanner("burarastar", p.si)->getName(), "BurARAstar");
    EXPECT_EQ(burstar::allocatePlanner("LATTICEARASTAR", p.si)->getName(), "LatticeARAstar");
    EXPECT_EQ(burstar::allocatePlanner("rrtConnect", p.si)->getName(), "RRTConnect");
    EXPECT_EQ(burstar::canonicalPlannerName("rrtstar"), "RRTstar");
    EXPECT_EQ(burstar::canonicalPlannerName("BurARAstar"), "BurARAstar");
    EXPECT_EQ(burstar::canonicalPlannerName("no-such-planner"), "");
    EXPECT_TRUE(burstar::hasPlanner("bitSTAR"));
    EXPECT_FALSE(burstar::hasPlanner(""));
}

TEST_F(Registry, UnknownNamesAreRefusedWithTheKnownOnes)
{
    const TrivialProblem p = makeTrivialProblem();
    for (const std::string name : {"BurAstar", "", "RRT Connect"})
    {
        try
        {
            burstar::allocatePlanner(name, p.si);
            FAIL() << "'" << name << "' was accepted";
        }
        catch (const ompl::Exception &e)
        {
            const std::string message = e.what();
            EXPECT_NE(message.find("'" + name + "'"), std::string::npos) << message;
            EXPECT_NE(message.find(joined(burstar::plannerNames(), ", ")), std::string::npos) << message;
        }
        EXPECT_THROW(burstar::plannerAllocator(name), ompl::Exception);
        EXPECT_EQ(burstar_allocate_planner(name.c_str(), &p.si), nullptr);
    }
    EXPECT_EQ(burstar_allocate_planner(nullptr, &p.si), nullptr);
    EXPECT_EQ(burstar_allocate_planner("BurARAstar", nullptr), nullptr);
}

TEST_F(Registry, EntryPointsWorkThroughDlopen)
{
    // BURSTAR_LIBRARY is the built libburstar.so: a host that knows only its path finds the entry points.
    void *library = dlopen(BURSTAR_LIBRARY, RTLD_NOW | RTLD_LOCAL);
    ASSERT_NE(library, nullptr) << dlerror();
    using Allocate = void *(*)(const char *, const void *);
    using Names = const char *(*)();
    const auto allocate = reinterpret_cast<Allocate>(dlsym(library, "burstar_allocate_planner"));
    const auto names = reinterpret_cast<Names>(dlsym(library, "burstar_planner_names"));
    ASSERT_NE(allocate, nullptr);
    ASSERT_NE(names, nullptr);
    EXPECT_NE(std::string(names()).find("BurARAstar"), std::string::npos);

    for (const char *name : {"BurARAstar", "latticearastar"})
    {
        const TrivialProblem p = makeTrivialProblem();
        // The entry point hands over a heap-allocated PlannerPtr: the caller owns it.
        std::unique_ptr<ob::PlannerPtr> owned(static_cast<ob::PlannerPtr *>(allocate(name, &p.si)));
        ASSERT_TRUE(owned && *owned) << name;
        EXPECT_EQ((*owned)->getName(), burstar::canonicalPlannerName(name));
        expectSolves(*owned, p);
    }
    EXPECT_EQ(allocate("NoSuchPlanner", nullptr), nullptr);
    EXPECT_EQ(dlclose(library), 0);
}
