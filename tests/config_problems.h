#pragma once

// The problems the tests plan on, loaded from configs/: the paper's planar arms and the MotionBenchMaker Panda.

#include <string>

#include "burstar/problem/planning_problem.h"

namespace burstar_test
{
    inline std::string configsDir()
    {
        return std::string(BURSTAR_SOURCE_DIR) + "/configs/";
    }

    inline std::string planarRobotFile(int dof)
    {
        const std::string arm = "planar_" + std::to_string(dof) + "dof";
        return configsDir() + "robots/" + arm + "/" + arm + ".urdf";
    }

    /// kind is "scene" or "request"; scene 1..3 is EASY, MEDIUM, HARD.
    inline std::string planarScenarioFile(int dof, const std::string &kind, int scene)
    {
        return configsDir() + "scenarios/planar_" + std::to_string(dof) + "dof/" + kind + "000" +
               std::to_string(scene) + ".yaml";
    }

    inline burstar::PlanningProblem loadPlanar(int dof, int scene)
    {
        return burstar::loadPlanningProblem(planarRobotFile(dof), "", planarScenarioFile(dof, "scene", scene),
                                            planarScenarioFile(dof, "request", scene));
    }

    /// A MotionBenchMaker development problem, e.g. ("box_panda", "0001").
    inline burstar::PlanningProblem loadPanda(const std::string &scene, const std::string &number = "0001")
    {
        const std::string dir = configsDir() + "scenarios/mbm_panda/" + scene + "/";
        return burstar::loadPlanningProblem(configsDir() + "robots/panda/panda_spherized.urdf",
                                            configsDir() + "robots/panda/panda.srdf", dir + "scene" + number + ".yaml",
                                            dir + "request" + number + ".yaml");
    }
}  // namespace burstar_test
