// MoveIt PlanningScene YAML (parseScene). A scene that loads has its meshes queried (inside test, distance, farthest
// vertex from a line) and is handed to the clearance checker with the planar 2-DoF arm, and one state is measured
// against it: the checker takes every shape and pose the file gave, meshes
// included. InputError is the expected answer to a bad file; anything else escaping, or any sanitizer report,
// is a bug.
#include <ompl/base/ScopedState.h>
#include <ompl/base/SpaceInformation.h>

#include "burstar/collision/clearance_checker.h"
#include "burstar/error.h"
#include "burstar/problem/planning_problem.h"
#include "burstar/scene/scene.h"
#include "fuzz_common.h"

extern "C" int LLVMFuzzerInitialize(int *, char ***)
{
    burstar::fuzz::quietLibraries();
    burstar::fuzz::planarRobot();
    return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t *data, std::size_t size)
{
    burstar::Scene scene;
    try
    {
        scene = burstar::parseScene(burstar::fuzz::text(data, size), "fuzz.yaml");
    }
    catch (const burstar::InputError &)
    {
        return 0;
    }
    for (const burstar::Obstacle &obstacle : scene.obstacles)
        if (const auto &mesh = obstacle.shape.mesh)
        {
            const Eigen::Vector3d probe = mesh->boundingSphere().centre;
            mesh->distanceToSolid(probe);
            mesh->farthestFromLine(obstacle.shape.pose, probe, Eigen::Vector3d::UnitZ());
        }
    const auto robot = burstar::fuzz::planarRobot();
    auto si = std::make_shared<ompl::base::SpaceInformation>(burstar::makeJointStateSpace(*robot));
    std::unique_ptr<burstar::ClearanceValidityChecker> made;
    try
    {
        made = std::make_unique<burstar::ClearanceValidityChecker>(si, robot, scene);
    }
    catch (const burstar::InputError &)
    {
        return 0;
    }
    const burstar::ClearanceValidityChecker &checker = *made;
    ompl::base::ScopedState<> state(si->getStateSpace());
    const double q[2] = {0.5, -0.3};
    checker.jointMap().fromVector(q, state.get());
    burstar::ClearanceReport report;
    checker.computeClearance(state.get(), report);
    checker.isValid(state.get());
    return 0;
}
