#include "burstar/planner_registry.h"

#include <algorithm>
#include <cctype>
#include <map>

#include <ompl/geometric/planners/est/BiEST.h>
#include <ompl/geometric/planners/est/EST.h>
#include <ompl/geometric/planners/est/ProjEST.h>
#include <ompl/geometric/planners/fmt/BFMT.h>
#include <ompl/geometric/planners/fmt/FMT.h>
#include <ompl/geometric/planners/informedtrees/ABITstar.h>
#include <ompl/geometric/planners/informedtrees/AITstar.h>
#include <ompl/geometric/planners/informedtrees/BITstar.h>
#include <ompl/geometric/planners/kpiece/BKPIECE1.h>
#include <ompl/geometric/planners/kpiece/KPIECE1.h>
#include <ompl/geometric/planners/kpiece/LBKPIECE1.h>
#include <ompl/geometric/planners/pdst/PDST.h>
#include <ompl/geometric/planners/prm/LazyPRM.h>
#include <ompl/geometric/planners/prm/LazyPRMstar.h>
#include <ompl/geometric/planners/prm/PRM.h>
#include <ompl/geometric/planners/prm/PRMstar.h>
#include <ompl/geometric/planners/prm/SPARS.h>
#include <ompl/geometric/planners/prm/SPARStwo.h>
#include <ompl/geometric/planners/rrt/BiTRRT.h>
#include <ompl/geometric/planners/rrt/InformedRRTstar.h>
#include <ompl/geometric/planners/rrt/LBTRRT.h>
#include <ompl/geometric/planners/rrt/LazyRRT.h>
#include <ompl/geometric/planners/rrt/RRT.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>
#include <ompl/geometric/planners/rrt/RRTXstatic.h>
#include <ompl/geometric/planners/rrt/RRTsharp.h>
#include <ompl/geometric/planners/rrt/RRTstar.h>
#include <ompl/geometric/planners/rrt/SORRTstar.h>
#include <ompl/geometric/planners/rrt/TRRT.h>
#include <ompl/geometric/planners/sbl/SBL.h>
#include <ompl/geometric/planners/sst/SST.h>
#include <ompl/geometric/planners/stride/STRIDE.h>
#include <ompl/util/Exception.h>

#include "burstar/planners/bur_arastar.h"
#include "burstar/planners/lattice_arastar.h"

namespace ob = ompl::base;
namespace og = ompl::geometric;

namespace burstar
{
    namespace
    {
        template <typename T>
        ob::PlannerPtr make(const ob::SpaceInformationPtr &si)
        {
            return std::make_shared<T>(si);
        }

        const std::map<std::string, ob::PlannerAllocator> &registry()
        {
            static const std::map<std::string, ob::PlannerAllocator> planners = {
                {"BurARAstar", make<BurARAstar>},
                {"LatticeARAstar", make<LatticeARAstar>},
                {"ABITstar", make<og::ABITstar>},
                {"AITstar", make<og::AITstar>},
                {"BFMT", make<og::BFMT>},
                {"BiEST", make<og::BiEST>},
                {"BiTRRT", make<og::BiTRRT>},
                {"BITstar", make<og::BITstar>},
                {"BKPIECE1", make<og::BKPIECE1>},
                {"EST", make<og::EST>},
                {"FMT", make<og::FMT>},
                {"InformedRRTstar", make<og::InformedRRTstar>},
                {"KPIECE1", make<og::KPIECE1>},
                {"LazyPRM", make<og::LazyPRM>},
                {"LazyPRMstar", make<og::LazyPRMstar>},
                {"LazyRRT", make<og::LazyRRT>},
                {"LBKPIECE1", make<og::LBKPIECE1>},
                {"LBTRRT", make<og::LBTRRT>},
                {"PDST", make<og::PDST>},
                {"PRM", make<og::PRM>},
                {"PRMstar", make<og::PRMstar>},
                {"ProjEST", make<og::ProjEST>},
                {"RRT", make<og::RRT>},
                {"RRTConnect", make<og::RRTConnect>},
                {"RRTsharp", make<og::RRTsharp>},
                {"RRTstar", make<og::RRTstar>},
                {"RRTXstatic", make<og::RRTXstatic>},
                {"SBL", make<og::SBL>},
                {"SORRTstar", make<og::SORRTstar>},
                {"SPARS", make<og::SPARS>},
                {"SPARStwo", make<og::SPARStwo>},
                {"SST", make<og::SST>},
                {"STRIDE", make<og::STRIDE>},
                {"TRRT", make<og::TRRT>},
            };
            return planners;
        }

        std::string lower(std::string s)
        {
            std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return std::tolower(c); });
            return s;
        }

        std::string joinedNames()
        {
            std::string all;
            for (const std::string &name : plannerNames())
                all += (all.empty() ? "" : ", ") + name;
            return all;
        }
    }  // namespace

    std::vector<std::string> plannerNames()
    {
        std::vector<std::string> names;
        for (const auto &entry : registry())
            names.push_back(entry.first);
        std::sort(names.begin(), names.end());
        return names;
    }

    std::string canonicalPlannerName(const std::string &name)
    {
        if (registry().count(name))
            return name;
        const std::string wanted = lower(name);
        for (const auto &entry : registry())
            if (lower(entry.first) == wanted)
                return entry.first;
        return "";
    }

    bool hasPlanner(const std::string &name)
    {
        return !canonicalPlannerName(name).empty();
    }

    ob::PlannerAllocator plannerAllocator(const std::string &name)
    {
        const std::string canonical = canonicalPlannerName(name);
        if (canonical.empty())
            throw ompl::Exception("unknown planner '" + name + "': expected one of " + joinedNames());
        return registry().at(canonical);
    }

    ob::PlannerPtr allocatePlanner(const std::string &name, const ob::SpaceInformationPtr &si)
    {
        return plannerAllocator(name)(si);
    }
}  // namespace burstar

extern "C"
{
    void *burstar_allocate_planner(const char *name, const void *spaceInformationPtr)
    {
        if (!name || !spaceInformationPtr || !burstar::hasPlanner(name))
            return nullptr;
        const auto &si = *static_cast<const ob::SpaceInformationPtr *>(spaceInformationPtr);
        try
        {
            return new ob::PlannerPtr(burstar::allocatePlanner(name, si));
        }
        catch (const std::exception &)
        {
            return nullptr;
        }
    }

    const char *burstar_planner_names()
    {
        static const std::string names = [] {
            std::string all;
            for (const std::string &name : burstar::plannerNames())
                all += (all.empty() ? "" : ",") + name;
            return all;
        }();
        return names.c_str();
    }
}
