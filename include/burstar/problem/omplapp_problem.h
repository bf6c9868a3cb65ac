#pragma once

#include <map>
#include <memory>
#include <optional>
#include <string>
#include <tuple>
#include <vector>

#include <Eigen/Core>
#include <ompl/geometric/SimpleSetup.h>

#include "burstar/collision/rigid_body_checker.h"
#include "burstar/robot/mesh.h"

namespace burstar
{
    /// One planner instance of an OMPL.app config's [planner] section ("rrtconnect =", "rrtstar.range = 5").
    struct OmplAppPlanner
    {
        std::string key;   ///< as the file spells it, lower-cased ("kpiece")
        std::string type;  ///< the planner registry's name ("KPIECE1"); empty when burstar has no such planner
        std::string name;  ///< from "X.name = ..."; empty keeps the planner's own name
        int line{0};
        /// (parameter, value, line) in file order, without "name".
        std::vector<std::tuple<std::string, std::string, int>> parameters;
    };

    /// An OMPL.app problem file (.cfg, OMPL.app's benchmark format: OMPL.app's own resources/2D and 3D), read
    /// the way OMPL.app's ompl_benchmark reads it. docs/formats.md lists what is read and what is refused.
    struct OmplAppConfig
    {
        std::string file;  ///< as given
        std::map<std::string, int> lines;  ///< "problem.start.x" -> its line, for messages

        // [problem]
        std::string name;   ///< problem.name; the file's stem when absent
        std::string robot;  ///< mesh paths, resolved against the file's directory, checked to exist
        std::string world;
        /// SE(3) when start.z, start.axis.* and goal's are given; SE(2) when none of them is (OMPL.app's rule).
        bool spatial{false};
        Eigen::Vector3d startPosition{Eigen::Vector3d::Zero()}, goalPosition{Eigen::Vector3d::Zero()};
        double startTheta{0.0}, goalTheta{0.0};  ///< SE2: yaw; SE3: the angle about the axis
        Eigen::Vector3d startAxis{Eigen::Vector3d::UnitX()}, goalAxis{Eigen::Vector3d::UnitX()};
        /// volume.min/max.*: the translation bounds. Absent: OMPL.app's inferred bounds, the world's box
        /// widened by its own size on every side.
        std::optional<Eigen::Vector3d> volumeMin, volumeMax;
        std::string objective;  ///< "length", "max_min_clearance", "mechanical_work" or empty
        std::optional<double> objectiveThreshold;
        double goalThreshold{1e-6};  ///< problem.threshold: OMPL.app's GoalState threshold, 1e-6 by default
        /// Other [problem] keys, which OMPL.app hands to the SpaceInformation's parameters
        /// (longest_valid_segment_fraction, ...); checked when the problem is made.
        std::vector<std::pair<std::string, std::string>> spaceParameters;
        /// problem.sampler: OMPL.app's valid state sampler (uniform, gaussian, obstacle_based, max_clearance,
        /// bridge_test), set on the SpaceInformation; empty: OMPL's default.
        std::string sampler;
        /// [benchmark] keys of OMPL.app's that burstar reads but does not act on (output, save_paths): one line
        /// each, naming file, line and key, for burstar bench to say.
        std::vector<std::string> ignoredKeys;

        // [benchmark]
        std::optional<double> timeLimit, memoryLimit;
        std::optional<unsigned> runCount;
        std::optional<bool> simplify;

        // [planner]
        std::vector<OmplAppPlanner> planners;
    };

    /// True when text is an OMPL.app problem file: its [problem] section has a "world" key (burstar's own
    /// benchmark configs name a scene and a request instead).
    bool isOmplAppConfig(const std::string &text);

    /// Reads and checks an OMPL.app config. A missing or non-numeric key, a missing mesh file, a control-based
    /// problem (problem.control, problem.statespace) or a key OMPL.app does not read either is an InputError
    /// naming the file and line, the key and what was expected.
    OmplAppConfig loadOmplAppConfig(const std::string &path);
    OmplAppConfig parseOmplAppConfig(const std::string &text, const std::string &path);

    /// The registry's name for an OMPL.app planner key ("rrtconnect" -> "RRTConnect", "kpiece" -> "KPIECE1",
    /// "spars2" -> "SPARStwo", and burstar's own "burarastar", "latticearastar"); empty when there is none.
    std::string omplAppPlannerType(const std::string &key);

    /// An OMPL.app config made into an OMPL problem as OMPL.app makes it: SE2StateSpace or SE3StateSpace with
    /// the volume's bounds (rotations unbounded), the RigidBodyChecker on the robot mesh moved so that
    /// OMPL.app's vertex centre is its origin (z kept in 2D) and the world mesh as it stands, both in assimp's
    /// y-up frame; OMPL's default validity-checking resolution (1% of the space's extent; OMPL.app sets none);
    /// start and goal as a GoalState with problem.threshold; the objective with its threshold.
    struct OmplAppProblem
    {
        OmplAppConfig config;
        std::shared_ptr<const Mesh> robot;  ///< body frame
        std::shared_ptr<const Mesh> world;
        Eigen::Vector3d robotCentre{Eigen::Vector3d::Zero()};  ///< subtracted from the robot file's vertices
        std::shared_ptr<ompl::geometric::SimpleSetup> setup;
        std::shared_ptr<RigidBodyChecker> checker;
    };

    OmplAppProblem makeOmplAppProblem(OmplAppConfig config);
    OmplAppProblem loadOmplAppProblem(const std::string &path);
}  // namespace burstar
