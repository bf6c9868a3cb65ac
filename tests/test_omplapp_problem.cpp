// OMPL.app's problem files: OMPL.app's own (from ../shared/datasets/omplapp: burstar does not ship them, see
// configs/omplapp/README.md) read unchanged into SE2/SE3 problems with valid ends, the reader's refusals of bad
// input, and plan --config / bench on them; and a problem file with meshes the test writes, planned through the
// command line, for a clone without the shared material.
#include <cmath>
#include <filesystem>
#include <fstream>

#include <fcl/geometry/shape/box.h>
#include <fcl/narrowphase/collision.h>
#include <gtest/gtest.h>
#include <ompl/base/goals/GoalState.h>
#include <ompl/base/samplers/BridgeTestValidStateSampler.h>
#include <ompl/base/objectives/PathLengthOptimizationObjective.h>
#include <ompl/base/spaces/SE2StateSpace.h>
#include <ompl/base/spaces/SE3StateSpace.h>
#include <ompl/geometric/PathGeometric.h>

#include "burstar/error.h"
#include "burstar/planner_registry.h"
#include "burstar/problem/omplapp_problem.h"
#include "cli_runner.h"
#include "mesh_files.h"
#include "shared_material.h"
#include "temporary_directory.h"

namespace ob = ompl::base;
using burstar::InputError;
using burstar::OmplAppConfig;
using burstar::parseOmplAppConfig;

namespace
{
    const std::string kConfigs = burstar_test::sharedDir() + "/datasets/omplapp";

    struct Shipped
    {
        const char *file;
        bool spatial;
    };
    const Shipped kShipped[] = {{"2D/Barriers.cfg", false},
                                {"2D/RandomPolygons_planar.cfg", false},
                                {"2D/UniqueSolutionMaze.cfg", false},
                                {"3D/Abstract.cfg", true},
                                {"3D/Easy.cfg", true},
                                {"3D/Home.cfg", true},
                                {"3D/Twistycool.cfg", true}};

    // A 2D problem beside the shipped meshes, with one line changed by the caller.
    std::string easy2d(const std::string &extra = "", const std::string &drop = "")
    {
        std::string text = "[problem]\nname = T\nrobot = car2_planar_robot.dae\nworld = "
                           "RandomPolygons_planar_env.dae\n"
                           "start.x = -32.99\nstart.y = 42.85\nstart.theta = 0.0\n"
                           "goal.x = 14.01\ngoal.y = -43.15\ngoal.theta = 0.8\n"
                           "volume.min.x = -55.0\nvolume.min.y = -55.0\nvolume.max.x = "
                           "55.0\nvolume.max.y = 55.0\n" +
                           extra + "[benchmark]\ntime_limit = 2\n[planner]\nrrtconnect =\n";
        if (!drop.empty())
        {
            const auto at = text.find(drop);
            text.erase(at, text.find('\n', at) + 1 - at);
        }
        return text;
    }

    std::string in2d()
    {
        return kConfigs + "/2D/T.cfg";
    }

    // The InputError's message for a text read as if it were 2D/T.cfg.
    std::string refusal(const std::string &text)
    {
        try
        {
            parseOmplAppConfig(text, in2d());
        }
        catch (const InputError &e)
        {
            return e.what();
        }
        return "";
    }
}  // namespace

TEST(OmplAppProblem, ShippedFilesMakeProblemsWithValidEnds)
{
    BURSTAR_NEEDS_SHARED_DIR();
    for (const Shipped &shipped : kShipped)
    {
        SCOPED_TRACE(shipped.file);
        const burstar::OmplAppProblem problem = burstar::loadOmplAppProblem(kConfigs + "/" + shipped.file);
        EXPECT_EQ(problem.config.spatial, shipped.spatial);
        const ob::StateSpacePtr &space = problem.setup->getStateSpace();
        if (shipped.spatial)
            EXPECT_NE(dynamic_cast<ob::SE3StateSpace *>(space.get()), nullptr);
        else
            EXPECT_NE(dynamic_cast<ob::SE2StateSpace *>(space.get()), nullptr);
        const ob::SpaceInformationPtr &si = problem.setup->getSpaceInformation();
        EXPECT_EQ(si->getStateValidityCheckingResolution(), 0.01);
        EXPECT_EQ(si->getStateValidityChecker(), problem.checker);
        const auto *goal = dynamic_cast<const ob::GoalState *>(problem.setup->getGoal().get());
        ASSERT_NE(goal, nullptr);
        EXPECT_EQ(goal->getThreshold(), 1e-6);
        const ob::State *start = problem.setup->getProblemDefinition()->getStartState(0);
        EXPECT_TRUE(problem.checker->isValid(start));
        EXPECT_TRUE(problem.checker->isValid(goal->getState()));
        EXPECT_GT(problem.checker->clearance(start), 0.0);
        // The robot's body origin is OMPL.app's vertex centre: inside its bounding
        // box.
        EXPECT_TRUE(problem.robot->bounds().contains(Eigen::Vector3d(0.0, 0.0, problem.robot->bounds().center().z())));
        if (!shipped.spatial)
            EXPECT_EQ(problem.robotCentre.z(), 0.0);
        // OMPL.app's bounds: the volume's translations.
        const ob::RealVectorBounds bounds =
            shipped.spatial ? space->as<ob::SE3StateSpace>()->getBounds() : space->as<ob::SE2StateSpace>()->getBounds();
        EXPECT_EQ(bounds.low[0], problem.config.volumeMin->x());
        EXPECT_EQ(bounds.high[1], problem.config.volumeMax->y());
    }
}

TEST(OmplAppProblem, ReadsPosesObjectivesAndPlannersAsOmplAppDoes)
{
    BURSTAR_NEEDS_SHARED_DIR();
    const OmplAppConfig home = burstar::loadOmplAppConfig(kConfigs + "/3D/Home.cfg");
    EXPECT_TRUE(home.spatial);
    EXPECT_EQ(home.name, "Home");
    EXPECT_EQ(home.objective, "length");
    ASSERT_TRUE(home.objectiveThreshold);
    EXPECT_EQ(*home.objectiveThreshold, 0.0);
    EXPECT_EQ(home.startPosition, Eigen::Vector3d(252.95, -214.95, 46.19));
    EXPECT_EQ(home.startAxis, Eigen::Vector3d(1.0, 0.0, 0.0));
    EXPECT_EQ(*home.timeLimit, 300.0);
    EXPECT_EQ(*home.runCount, 50u);
    // prm, prmstar (PRM*), rrtstar (RRT*), lbtrrt, spars, spars2, aps x2, rrtstar
    // (RRT*prune), cforest x2.
    ASSERT_EQ(home.planners.size(), 11u);
    EXPECT_EQ(home.planners[1].type, "PRMstar");
    EXPECT_EQ(home.planners[1].name, "PRM*");
    EXPECT_EQ(home.planners[5].type, "SPARStwo");
    EXPECT_EQ(home.planners[5].parameters.size(), 3u);
    EXPECT_EQ(home.planners[6].key, "aps");
    EXPECT_EQ(home.planners[6].type, "");
    EXPECT_EQ(home.planners[8].name, "RRT*prune");
    EXPECT_EQ(std::get<0>(home.planners[8].parameters.at(0)), "tree_pruning");
    EXPECT_EQ(burstar::omplAppPlannerType("kpiece"), "KPIECE1");
    EXPECT_EQ(burstar::omplAppPlannerType("rrtconnect"), "RRTConnect");
    EXPECT_EQ(burstar::omplAppPlannerType("burarastar"), "BurARAstar");
    EXPECT_EQ(burstar::omplAppPlannerType("cforest"), "");

    // The 3D pose: an axis and an angle; the objective and its threshold reach
    // the problem.
    const burstar::OmplAppProblem abstractProblem = burstar::loadOmplAppProblem(kConfigs + "/3D/Abstract.cfg");
    const auto *goal =
        abstractProblem.setup->getGoal()->as<ob::GoalState>()->getState()->as<ob::SE3StateSpace::StateType>();
    EXPECT_NEAR(goal->rotation().x, std::sin(1.57079632679 / 2), 1e-12);
    EXPECT_NEAR(goal->rotation().w, std::cos(1.57079632679 / 2), 1e-12);
    EXPECT_EQ(goal->getZ(), 153.16);
    const burstar::OmplAppProblem barriers = burstar::loadOmplAppProblem(kConfigs + "/2D/Barriers.cfg");
    ASSERT_TRUE(barriers.setup->getProblemDefinition()->hasOptimizationObjective());
    EXPECT_EQ(barriers.setup->getProblemDefinition()->getOptimizationObjective()->getCostThreshold().value(), 0.0);
    const auto *goal2 = barriers.setup->getGoal()->as<ob::GoalState>()->getState()->as<ob::SE2StateSpace::StateType>();
    EXPECT_EQ(goal2->getYaw(), -3.141592653589793);

    // Without a volume, OMPL.app's inferred bounds: the world's box widened by
    // its size on every side.
    std::string noVolume = easy2d();
    for (const char *key : {"volume.min.x", "volume.min.y", "volume.max.x", "volume.max.y"})
    {
        const auto at = noVolume.find(key);
        noVolume.erase(at, noVolume.find('\n', at) + 1 - at);
    }
    const burstar::OmplAppProblem inferred = burstar::makeOmplAppProblem(parseOmplAppConfig(noVolume, in2d()));
    const ob::RealVectorBounds bounds = inferred.setup->getStateSpace()->as<ob::SE2StateSpace>()->getBounds();
    const Eigen::AlignedBox3d &box = inferred.world->bounds();
    EXPECT_NEAR(bounds.low[0], box.min().x() - box.sizes().x(), 1e-9);
    EXPECT_NEAR(bounds.high[1], box.max().y() + box.sizes().y(), 1e-9);
    // problem.threshold sets the GoalState's.
    const burstar::OmplAppProblem loose =
        burstar::makeOmplAppProblem(parseOmplAppConfig(easy2d("threshold = 0.5\n"), in2d()));
    EXPECT_EQ(loose.setup->getGoal()->as<ob::GoalState>()->getThreshold(), 0.5);
}

TEST(OmplAppProblem, BadInputIsRefusedNamingTheFileTheKeyAndWhatWasExpected)
{
    BURSTAR_NEEDS_SHARED_DIR();
    EXPECT_EQ(refusal(easy2d()), "");
    struct Case
    {
        std::string text;
        std::string says;
    };
    const Case cases[] = {
        {easy2d("", "start.y"), "problem.start.y: the key"},
        {easy2d("", "world ="), "problem.world: the key"},
        {easy2d("", "goal.theta"), "problem.goal.theta: the key"},
        {easy2d("start.z = 3\n"), "problem.start.axis.x, problem.start.axis.y"},
        {easy2d("control = kinematic_car\n"), "problem.control: a geometric rigid-body problem"},
        {easy2d("statespace = dubins\n"), "problem.statespace"},
        {easy2d("objective = speed\n"), "problem.objective: length, max_min_clearance or mechanical_work"},
        {easy2d("volume.min.z = 0\n"), "no z bound in an SE(2) problem"},
        {easy2d("", "volume.max.y"), "problem.volume.max.y: the key"},
        {easy2d("threshold = -1\n"), "problem.threshold: a finite number > 0"},
        {easy2d("sampler = clever\n"), "problem.sampler: uniform, gaussian, obstacle_based"},
        {easy2d("start.x = 1\n"), "the key only once (also on line 5)"},
        {easy2d().replace(easy2d().find("start.x = -32.99"), 16, "start.x = far"),
         "T.cfg:5: problem.start.x: a finite number, got 'far'"},
        {easy2d().replace(easy2d().find("car2_planar_robot.dae"), 21, "nothere.dae"),
         "T.cfg:3: problem.robot: an existing mesh file; '" + kConfigs + "/2D/nothere.dae' does not exist"},
        {easy2d() + "rrtconnect.problem.sampler = x\n", "planner.rrtconnect.problem.sampler"},
        {"[world]\nx = 1\n", "[world]: a section of OMPL.app's format"},
    };
    for (const Case &c : cases)
    {
        const std::string message = refusal(c.text);
        EXPECT_NE(message.find(c.says), std::string::npos) << "expected '" << c.says << "' in '" << message << "'";
        EXPECT_EQ(message.rfind(in2d(), 0), 0u) << message;
    }
    // OMPL.app's valid state sampler reaches the SpaceInformation.
    const burstar::OmplAppProblem bridged =
        burstar::makeOmplAppProblem(parseOmplAppConfig(easy2d("sampler=bridge_test\n"), in2d()));
    EXPECT_EQ(bridged.config.sampler, "bridge_test");
    EXPECT_NE(dynamic_cast<ob::BridgeTestValidStateSampler *>(
                  bridged.setup->getSpaceInformation()->allocValidStateSampler().get()),
              nullptr);
    // OMPL.app's output keys are read and said to be ignored (as in Twistycooler.cfg), not refused.
    const OmplAppConfig saving = parseOmplAppConfig(easy2d("[benchmark]\nsave_paths=shortest\n"), in2d());
    ASSERT_EQ(saving.ignoredKeys.size(), 1u);
    EXPECT_NE(saving.ignoredKeys[0].find("T.cfg:16: benchmark.save_paths: ignored"), std::string::npos)
        << saving.ignoredKeys[0] << "\n";
    // A [problem] key OMPL.app gives to the SpaceInformation: accepted when it is
    // one of its parameters.
    const burstar::OmplAppProblem fraction =
        burstar::makeOmplAppProblem(parseOmplAppConfig(easy2d("longest_valid_segment_fraction = 0.005\n"), in2d()));
    EXPECT_EQ(fraction.setup->getSpaceInformation()->getStateValidityCheckingResolution(), 0.005);
    try
    {
        burstar::makeOmplAppProblem(parseOmplAppConfig(easy2d("no_such_thing = 1\n"), in2d()));
        ADD_FAILURE() << "an unknown [problem] key was accepted";
    }
    catch (const InputError &e)
    {
        EXPECT_NE(std::string(e.what()).find("problem.no_such_thing"), std::string::npos) << e.what();
    }
}

class OmplAppCli : public burstar_test::TemporaryDirectoryTest
{
};

TEST_F(OmplAppCli, PlanConfigSolvesAnSe2AndAnSe3ProblemAndPrintsTheSpacesValues)
{
    BURSTAR_NEEDS_SHARED_DIR();
    for (const auto &[file, planner, width] :
         {std::tuple<std::string, std::string, std::size_t>{"2D/RandomPolygons_planar.cfg", "BurARAstar", 3},
          {"2D/RandomPolygons_planar.cfg", "RRTConnect", 3},
          {"3D/Easy.cfg", "RRTConnect", 7}})
    {
        const std::string json = (dir_ / "plan.json").string();
        const burstar_test::CliResult result = burstar_test::runCliIn(
            dir_.string(),
            {"plan", "--config", kConfigs + "/" + file, "--planner", planner, "--time", "5", "--json", json}, 120.0);
        EXPECT_EQ(result.exitCode, 0) << file << " " << planner << ": " << result.err;
        const std::string text = burstar_test::readWholeFile(json);
        EXPECT_NE(text.find("\"solved\": true"), std::string::npos) << text;
        EXPECT_NE(text.find("\"planner\": \"" + planner + "\""), std::string::npos) << text;
        // ARA* planners say how large their lattice grew: at least the start and the goal.
        const auto states = text.find("\"lattice_states\": ");
        EXPECT_EQ(states != std::string::npos, planner == "BurARAstar") << text;
        if (states != std::string::npos)
            EXPECT_GE(std::stoul(text.substr(states + 18)), 2ul) << text;
        // The first state is the start, with the space's width of values.
        const auto path = text.find("\"path\": [");
        ASSERT_NE(path, std::string::npos);
        const auto first = text.find('[', path + 9);
        const std::string state = text.substr(first, text.find(']', first) - first);
        EXPECT_EQ(std::size_t(std::count(state.begin(), state.end(), ',')), width - 1) << state;
    }
    const burstar_test::CliResult mixed = burstar_test::runCliIn(
        dir_.string(), {"plan", "--config", kConfigs + "/2D/Barriers.cfg", "--scene", "s.yaml"}, 60.0);
    EXPECT_EQ(mixed.exitCode, 2) << mixed.err;
    const burstar_test::CliResult missing =
        burstar_test::runCliIn(dir_.string(), {"plan", "--config", (dir_ / "none.cfg").string()}, 60.0);
    EXPECT_EQ(missing.exitCode, 1) << missing.err;
}

TEST_F(OmplAppCli, BenchReadsTheShippedFilesUnchangedAndSkipsPlannersItLacks)
{
    BURSTAR_NEEDS_SHARED_DIR();
    EXPECT_TRUE(burstar::isOmplAppConfig(easy2d()));
    EXPECT_FALSE(burstar::isOmplAppConfig("[problem]\nrobot = r.urdf\nscene = s.yaml\n"));
    const burstar_test::CliResult result = burstar_test::runCliIn(
        dir_.string(), {"bench", kConfigs + "/2D/Barriers.cfg", kConfigs + "/3D/Home.cfg", "--dry-run"}, 120.0);
    ASSERT_EQ(result.exitCode, 0) << result.err;
    EXPECT_NE(result.err.find("Barriers.cfg:39: planner.aps (APS1): skipped, "
                              "burstar has no such planner"),
              std::string::npos)
        << result.err;
    EXPECT_NE(result.err.find("Home.cfg:62: planner.cforest (CForest8): skipped"), std::string::npos) << result.err;
    EXPECT_NE(result.out.find("Barriers, 50 runs x {PRM, PRM*, RRT*, LBTRRT, "
                              "SPARS, SPARS2, RRT*prune}, at most 300 s"),
              std::string::npos)
        << result.out;
    std::string none = easy2d();
    none.replace(none.find("rrtconnect ="), 12, "cforest =");
    none.replace(none.find("robot = "), 8, "robot = " + kConfigs + "/2D/");
    none.replace(none.find("world = "), 8, "world = " + kConfigs + "/2D/");
    std::ofstream((dir_ / "none.cfg").string()) << none;
    const burstar_test::CliResult refused =
        burstar_test::runCliIn(dir_.string(), {"bench", "none.cfg", "--dry-run"}, 60.0);
    EXPECT_EQ(refused.exitCode, 1) << refused.err;
    EXPECT_NE(refused.err.find("at least one planner burstar has"), std::string::npos) << refused.err;
}

TEST_F(OmplAppCli, BenchRunsAnOmplAppFileUnchangedButForItsLimits)
{
    BURSTAR_NEEDS_SHARED_DIR();
    // RandomPolygons.cfg's planners as OMPL.app lists them, one run each of at
    // most 1 s.
    std::ifstream in(kConfigs + "/2D/RandomPolygons_planar.cfg");
    std::stringstream text;
    text << in.rdbuf();
    std::string cfg = text.str();
    cfg.replace(cfg.find("time_limit=20.0"), 15, "time_limit=1.0");
    cfg.replace(cfg.find("robot = "), 8, "robot = " + kConfigs + "/2D/");
    cfg.replace(cfg.find("world = "), 8, "world = " + kConfigs + "/2D/");
    std::ofstream((dir_ / "rp.cfg").string()) << cfg;
    const burstar_test::CliResult result =
        burstar_test::runCliIn(dir_.string(), {"bench", "rp.cfg", "--runs", "1", "--out", "out", "--no-db"}, 300.0);
    ASSERT_EQ(result.exitCode, 0) << result.err;
    const std::string log = burstar_test::readWholeFile((dir_ / "out" / "rp.log").string());
    for (const char *planner : {"geometric_EST", "geometric_RRT", "geometric_SBL", "geometric_PRM", "geometric_KPIECE1",
                                "geometric_BKPIECE1", "geometric_LBKPIECE1"})
        EXPECT_NE(log.find(planner), std::string::npos) << planner;
    EXPECT_NE(log.find("RandomPolygons"), std::string::npos);
}

namespace
{
    burstar_test::TriangleSoup boxes(const std::vector<std::pair<Eigen::Vector3d, Eigen::Vector3d>> &sidesAndCentres)
    {
        burstar_test::TriangleSoup all;
        for (const auto &[sides, centre] : sidesAndCentres)
        {
            const burstar_test::TriangleSoup box = burstar_test::boxMesh(sides, centre);
            const auto offset = static_cast<std::uint32_t>(all.vertices.size());
            all.vertices.insert(all.vertices.end(), box.vertices.begin(), box.vertices.end());
            for (const auto &t : box.triangles)
                all.triangles.push_back({t[0] + offset, t[1] + offset, t[2] + offset});
        }
        return all;
    }

    // A wall at x = 0 with a 1.6 x 1.6 hole (3D) or a gap of 1.6 (2D) about the x axis, which the 1 x 2 x 1 robot
    // box passes only turned (it starts and ends with its long side across the hole); the problem file in
    // OMPL.app's format, beside the meshes it names.
    template <class Path>
    void writeWallProblem(const Path &dir, bool spatial)
    {
        using V = Eigen::Vector3d;
        burstar_test::writeBinaryStl((dir / "robot.stl").string(), burstar_test::boxMesh(V(1, 2, 1)));
        const burstar_test::TriangleSoup wall =
            spatial ? boxes({{V(1, 20, 8.5), V(0, 0, 5.05)},
                             {V(1, 20, 8.5), V(0, 0, -5.05)},
                             {V(1, 8.5, 1.6), V(0, 5.05, 0)},
                             {V(1, 8.5, 1.6), V(0, -5.05, 0)}})
                    : boxes({{V(1, 8.5, 1), V(0, 5.05, 0)}, {V(1, 8.5, 1), V(0, -5.05, 0)}});
        burstar_test::writeAsciiStl((dir / "wall.stl").string(), wall);
        std::string text = "[problem]\nname = Wall\nrobot = robot.stl\nworld = wall.stl\n";
        for (const char *end : {"start", "goal"})
        {
            text += std::string(end) + ".x = " + (std::string(end) == "start" ? "-5" : "5") + "\n" + end +
                    ".y = 0.2\n" + end + ".theta = 0.0\n";
            if (spatial)
                text += std::string(end) + ".z = -0.1\n" + end + ".axis.x = 0\n" + end + ".axis.y = 0.6\n" + end +
                        ".axis.z = 0.8\n";
        }
        // Any path meets the threshold: the planners stop at their first solution.
        text += "objective = length\nobjective.threshold = 1e12\n";
        text += "volume.min.x = -10\nvolume.min.y = -10\nvolume.max.x = 10\nvolume.max.y = 10\n";
        if (spatial)
            text += "volume.min.z = -10\nvolume.max.z = 10\n";
        text += "[benchmark]\ntime_limit = 10\n[planner]\nrrtconnect =\n";
        std::ofstream((dir / "wall.cfg").string()) << text;
    }

    // The robot box against the wall's boxes, by FCL on primitives (not the meshes the checker uses).
    bool boxesTouch(const Eigen::Isometry3d &robotPose, bool spatial)
    {
        using V = Eigen::Vector3d;
        const std::vector<std::pair<V, V>> wall =
            spatial ? std::vector<std::pair<V, V>>{{V(1, 20, 8.5), V(0, 0, 5.05)},
                                                   {V(1, 20, 8.5), V(0, 0, -5.05)},
                                                   {V(1, 8.5, 1.6), V(0, 5.05, 0)},
                                                   {V(1, 8.5, 1.6), V(0, -5.05, 0)}}
                    : std::vector<std::pair<V, V>>{{V(1, 8.5, 1), V(0, 5.05, 0)}, {V(1, 8.5, 1), V(0, -5.05, 0)}};
        const fcl::Boxd robot(1, 2, 1);
        for (const auto &[sides, centre] : wall)
        {
            const fcl::Boxd box(sides);
            Eigen::Isometry3d at = Eigen::Isometry3d::Identity();
            at.translation() = centre;
            fcl::CollisionRequestd request;
            fcl::CollisionResultd result;
            if (fcl::collide(&robot, robotPose, &box, at, request, result) > 0)
                return true;
        }
        return false;
    }
}  // namespace

TEST_F(OmplAppCli, AProblemFileWithItsOwnMeshesPlansThroughThePlannersAndTheCommandLine)
{
    for (const bool spatial : {false, true})
    {
        SCOPED_TRACE(spatial ? "SE3" : "SE2");
        writeWallProblem(dir_, spatial);
        const std::string cfg = (dir_ / "wall.cfg").string();
        burstar::OmplAppProblem problem = burstar::loadOmplAppProblem(cfg);
        ASSERT_EQ(problem.config.spatial, spatial);
        EXPECT_TRUE(problem.robotCentre.isZero(1e-12)) << problem.robotCentre.transpose();

        auto planner = burstar::allocatePlanner("BurARAstar", problem.setup->getSpaceInformation());
        problem.setup->setPlanner(planner);
        ASSERT_EQ(problem.setup->solve(30.0), ob::PlannerStatus::EXACT_SOLUTION);
        auto path = problem.setup->getSolutionPath();
        path.interpolate(std::max<unsigned int>(400, 40 * path.getStateCount()));
        for (const ob::State *state : path.getStates())
        {
            Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
            if (spatial)
            {
                const auto *s = state->as<ob::SE3StateSpace::StateType>();
                pose.translation() = Eigen::Vector3d(s->getX(), s->getY(), s->getZ());
                pose.linear() = Eigen::Quaterniond(s->rotation().w, s->rotation().x, s->rotation().y,
                                                   s->rotation().z)
                                    .normalized()
                                    .toRotationMatrix();
            }
            else
            {
                const auto *s = state->as<ob::SE2StateSpace::StateType>();
                pose.translation() = Eigen::Vector3d(s->getX(), s->getY(), 0.0);
                pose.linear() = Eigen::AngleAxisd(s->getYaw(), Eigen::Vector3d::UnitZ()).toRotationMatrix();
            }
            ASSERT_FALSE(boxesTouch(pose, spatial)) << pose.translation().transpose();
        }

        const std::string json = (dir_ / "wall.json").string(), svg = (dir_ / "wall.svg").string();
        const burstar_test::CliResult result = burstar_test::runCliIn(
            dir_.string(),
            {"plan", "--config", cfg, "--planner", "BurARAstar", "--time", "30", "--json", json, "--svg", svg}, 120.0);
        if (spatial)
        {
            // The top view is for SE(2) problems: an SE(3) one is refused before planning, naming the file.
            EXPECT_EQ(result.exitCode, 1) << result.err;
            EXPECT_NE(result.err.find("wall.cfg: --svg: an SE(2) problem"), std::string::npos) << result.err;
            continue;
        }
        ASSERT_EQ(result.exitCode, 0) << result.err;
        EXPECT_NE(burstar_test::readWholeFile(json).find("\"solved\": true"), std::string::npos);
        // The world's 24 triangles, the robot's 12 at each of the 10 poses (minus those seen edge-on), the path.
        const std::string picture = burstar_test::readWholeFile(svg);
        std::size_t polygons = 0;
        for (auto at = picture.find("<polygon"); at != std::string::npos; at = picture.find("<polygon", at + 1))
            ++polygons;
        EXPECT_GE(polygons, 12u + 10u * 2u) << picture.substr(0, 400);
        EXPECT_NE(picture.find("<polyline"), std::string::npos);
        // burstar bench on the same file: its report shows the problem from above too.
        const burstar_test::CliResult bench =
            burstar_test::runCliIn(dir_.string(), {"bench", cfg, "--runs", "1", "--out", "bench"}, 300.0);
        ASSERT_EQ(bench.exitCode, 0) << bench.err;
        EXPECT_NE(burstar_test::readWholeFile((dir_ / "bench" / "plots" / "Wall_topview.svg").string()).find("<svg"),
                  std::string::npos);
        EXPECT_NE(burstar_test::readWholeFile((dir_ / "bench" / "report.md").string()).find("plots/Wall_topview.svg"),
                  std::string::npos);
    }
}
