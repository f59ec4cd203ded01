#include <ctopprm/PlannerRegistry.h>

#include <ctopprm/BlockingSpheresPRM.h>
#include <ctopprm/CTopPRM.h>
#include <ctopprm/PathDeformationPRM.h>
#include <ctopprm/RaptorTopoPRM.h>

#include <ompl/geometric/planners/prm/LazyPRM.h>
#include <ompl/geometric/planners/prm/LazyPRMstar.h>
#include <ompl/geometric/planners/prm/PRM.h>
#include <ompl/geometric/planners/prm/PRMstar.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>

#include <functional>
#include <stdexcept>
#include <utility>

namespace ctopprm
{
    namespace
    {
        using Factory = std::function<ompl::base::PlannerPtr(const ompl::base::SpaceInformationPtr &)>;

        template <typename P> Factory factory()
        {
            return [](const ompl::base::SpaceInformationPtr &si) { return std::make_shared<P>(si); };
        }

        const std::vector<std::pair<std::string, Factory>> &registry()
        {
            static const std::vector<std::pair<std::string, Factory>> planners{
                {"CTopPRM", factory<CTopPRM>()},
                {"RAPTOR", factory<RaptorTopoPRM>()},
                {"BlockingSpheres", factory<BlockingSpheresPRM>()},
                {"P-D-PRM", factory<PathDeformationPRM>()},
                {"PRM", factory<ompl::geometric::PRM>()},
                {"LazyPRM", factory<ompl::geometric::LazyPRM>()},
                {"PRMstar", factory<ompl::geometric::PRMstar>()},
                {"LazyPRMstar", factory<ompl::geometric::LazyPRMstar>()},
                {"RRTConnect", factory<ompl::geometric::RRTConnect>()},
            };
            return planners;
        }
    } // namespace

    std::vector<std::string> plannerNames()
    {
        std::vector<std::string> names;
        for (const auto &entry : registry())
            names.push_back(entry.first);
        return names;
    }

    ompl::base::PlannerPtr makePlanner(const std::string &name, const ompl::base::SpaceInformationPtr &si)
    {
        std::string known;
        for (const auto &[plannerName, make] : registry())
        {
            if (plannerName == name)
                return make(si);
            known += (known.empty() ? "" : ", ") + plannerName;
        }
        throw std::invalid_argument("makePlanner: unknown planner '" + name + "' (known: " + known + ")");
    }
} // namespace ctopprm
