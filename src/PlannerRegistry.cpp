#include <ctopprm/PlannerRegistry.h>

#include <ctopprm/CTopPRM.h>
#include <ctopprm/comparison/BlockingSpheresPRM.h>
#include <ctopprm/comparison/PathDeformationPRM.h>
#include <ctopprm/comparison/RaptorTopoPRM.h>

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

        /// Whether S has setting \p name; throws when \p value is not valid for it.
        template <typename S> bool checkValueFor(const std::string &name, const std::string &value)
        {
            return visitSetting<S>(name, [&](const auto &field) { parseSetting(field, value); });
        }

        /// Applies the settings S has to S's defaults and validates them together.
        template <typename S> void checkCombinationFor(const NamedSettings &named)
        {
            S settings;
            setKnownSettings(settings, named);
            settings.validate();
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

    void applySettings(ompl::base::Planner &planner, const NamedSettings &named, OtherSettings others)
    {
        auto *multiPath = dynamic_cast<MultiPathPlanner *>(&planner);
        auto &params = planner.params();
        for (const auto &[name, value] : named)
        {
            if (multiPath != nullptr && multiPath->hasSetting(name))
                multiPath->setSetting(name, value);
            else if (multiPath == nullptr && params.hasParam(name))
            {
                if (!params.setParam(name, value))
                    throw std::invalid_argument("setting " + name + ": planner " + planner.getName() + " refused '" +
                                                value + "'");
            }
            else if (others == OtherSettings::refuse)
                throw std::invalid_argument("planner " + planner.getName() + " has no setting '" + name + "'");
        }
    }

    void checkSetting(const std::string &name, const std::string &value)
    {
        // Every table with the name checks the value, so no short circuit.
        const bool ctopprm = checkValueFor<CTopPRMSettings>(name, value);
        const bool blockingSpheres = checkValueFor<BlockingSpheresSettings>(name, value);
        const bool visibility = checkValueFor<VisibilityPRMSettings>(name, value);
        if (!ctopprm && !blockingSpheres && !visibility)
            throw std::invalid_argument("unknown setting '" + name + "'");
    }

    void checkSettings(const NamedSettings &named)
    {
        for (const auto &[name, value] : named)
            checkSetting(name, value);
        checkCombinationFor<CTopPRMSettings>(named);
        checkCombinationFor<BlockingSpheresSettings>(named);
        checkCombinationFor<VisibilityPRMSettings>(named);
    }
} // namespace ctopprm
