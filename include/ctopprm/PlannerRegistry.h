#pragma once

/// \file
/// Planners by name, for the command line, scene files and benchmarks.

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
} // namespace ctopprm
