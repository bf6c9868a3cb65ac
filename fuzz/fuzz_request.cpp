// MoveIt MotionPlanRequest YAML (parseRequest). A request that loads is also made into a planning problem for
// the planar 2-DoF arm, which matches its joints by name and checks its numbers.
// InputError is the expected answer to a bad file; anything else escaping, or any sanitizer report, is a bug.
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
    try
    {
        burstar::PlanRequest request = burstar::parseRequest(burstar::fuzz::text(data, size), "fuzz.yaml");
        burstar::makePlanningProblem(burstar::fuzz::planarRobot(), burstar::Scene{}, std::move(request), {},
                                     "fuzz.yaml");
    }
    catch (const burstar::InputError &)
    {
    }
    return 0;
}
