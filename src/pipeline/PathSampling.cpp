#include "pipeline/PathSampling.h"

#include <algorithm>
#include <cmath>

namespace ctopprm
{
    StateList::~StateList()
    {
        for (auto *s : states_)
            si_->freeState(s);
    }

    ompl::base::State *StateList::add()
    {
        states_.push_back(si_->allocState());
        return states_.back();
    }

    void sampleByArcLength(const ompl::geometric::PathGeometric &path, std::size_t count, StateList &out,
                           const ompl::base::PlannerTerminationCondition &ptc)
    {
        PeriodicCheck stop(ptc);
        const auto &si = path.getSpaceInformation();
        const auto &space = si->getStateSpace();
        const std::size_t m = path.getStateCount();
        std::vector<double> cumulative(m, 0.0);
        for (std::size_t i = 1; i < m; ++i)
            cumulative[i] = cumulative[i - 1] + si->distance(path.getState(static_cast<unsigned int>(i - 1)),
                                                             path.getState(static_cast<unsigned int>(i)));
        const double total = cumulative.back();
        std::size_t segment = 0;
        for (std::size_t k = 0; k < count && !stop.fired(); ++k)
        {
            const double at = total * static_cast<double>(k) / static_cast<double>(count - 1);
            while (segment + 2 < m && cumulative[segment + 1] < at)
                ++segment;
            ompl::base::State *s = out.add();
            if (m == 1)
            {
                si->copyState(s, path.getState(0));
                continue;
            }
            const double length = cumulative[segment + 1] - cumulative[segment];
            const double t = length > 0.0 ? std::clamp((at - cumulative[segment]) / length, 0.0, 1.0) : 0.0;
            space->interpolate(path.getState(static_cast<unsigned int>(segment)),
                               path.getState(static_cast<unsigned int>(segment + 1)), t, s);
        }
    }

    ompl::geometric::PathGeometric densify(const ompl::geometric::PathGeometric &path, double spacing,
                                           const ompl::base::PlannerTerminationCondition &ptc)
    {
        PeriodicCheck stop(ptc);
        const auto &si = path.getSpaceInformation();
        ompl::geometric::PathGeometric dense(si);
        if (path.getStateCount() == 0)
            return dense;
        dense.append(path.getState(0));
        ompl::base::State *between = si->allocState();
        for (unsigned int i = 0; i + 1 < path.getStateCount(); ++i)
        {
            const auto *a = path.getState(i);
            const auto *b = path.getState(i + 1);
            const auto pieces = static_cast<unsigned int>(std::max(1.0, std::ceil(si->distance(a, b) / spacing)));
            for (unsigned int j = 1; j < pieces; ++j)
            {
                if (stop.fired())
                    break;
                si->getStateSpace()->interpolate(a, b, static_cast<double>(j) / pieces, between);
                dense.append(between);
            }
            dense.append(b);
        }
        si->freeState(between);
        return dense;
    }
} // namespace ctopprm
