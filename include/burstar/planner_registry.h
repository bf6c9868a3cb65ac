#pragma once

#include <string>
#include <vector>

#include <ompl/base/Planner.h>

namespace burstar
{
    /// Names allocatePlanner knows: BurARAstar, LatticeARAstar and OMPL's geometric planners by class name
    /// (RRTConnect, RRTstar, BITstar, LazyPRM, ...), sorted.
    std::vector<std::string> plannerNames();

    /// True when name (exact, or any letter case) is a known planner.
    bool hasPlanner(const std::string &name);

    /// The allocator for a planner name (exact, or any letter case); throws ompl::Exception listing the known
    /// names for an unknown one.
    ompl::base::PlannerAllocator plannerAllocator(const std::string &name);

    /// A new planner of that name on si.
    ompl::base::PlannerPtr allocatePlanner(const std::string &name, const ompl::base::SpaceInformationPtr &si);

    /// The canonical spelling of a name given in any letter case ("rrtconnect" -> "RRTConnect").
    std::string canonicalPlannerName(const std::string &name);
}  // namespace burstar

extern "C"
{
    /// Entry points for hosts that load planners from a shared library with dlopen/dlsym; they mirror the
    /// functions above. burstar_allocate_planner returns a heap-allocated ompl::base::PlannerPtr (cast the
    /// void* back, take ownership, delete it), or null for an unknown name. burstar_planner_names returns a
    /// static, comma-separated list.
    void *burstar_allocate_planner(const char *name, const void *spaceInformationPtr);
    const char *burstar_planner_names();
}
