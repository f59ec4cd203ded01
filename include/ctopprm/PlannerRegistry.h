#pragma once

/// \file
/// Planners and their settings by name, for the command line, scene files and
/// benchmarks.

#include <ctopprm/PlannerSettings.h>

#include <ompl/base/Planner.h>

#include <string>
#include <vector>

namespace ctopprm
{
    /// The names makePlanner() knows, the default first.
    std::vector<std::string> plannerNames();

    /// A new planner called \p name for \p si; throws std::invalid_argument
    /// listing the known names when \p name is not one.
    ompl::base::PlannerPtr makePlanner(const std::string &name, const ompl::base::SpaceInformationPtr &si);

    /// What applySettings() does with a setting the planner does not have.
    enum class OtherSettings
    {
        skip,  ///< leave it: it is another planner's (a scene's settings)
        refuse ///< throw: the user named it for this planner (--set)
    };

    /// Gives \p planner the settings of \p named, in order. ctopprm's planners
    /// parse each strictly; an OMPL planner gets those of its parameters of
    /// the same name. Throws std::invalid_argument naming the setting when a
    /// value is refused, or when \p others is refuse and the planner lacks one.
    void applySettings(ompl::base::Planner &planner, const NamedSettings &named, OtherSettings others);

    /// Throws std::invalid_argument naming the setting when \p name is a
    /// setting of none of ctopprm's planners, or \p value is not valid for one
    /// that has it.
    void checkSetting(const std::string &name, const std::string &value);

    /// Checks \p named as a scene carries it: every name must be a setting of
    /// one of ctopprm's planners, every value valid for each planner that has
    /// it, and the values together valid (min_clusters <= max_clusters).
    /// Throws std::invalid_argument naming the setting and the problem.
    void checkSettings(const NamedSettings &named);
} // namespace ctopprm
