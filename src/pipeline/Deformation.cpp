#include "pipeline/Deformation.h"

#include "pipeline/PathSampling.h"

#include <algorithm>
#include <cmath>

namespace ctopprm
{
    std::vector<std::size_t> coarseToFineOrder(std::size_t n)
    {
        std::vector<std::size_t> order;
        if (n == 0)
            return order;
        std::vector<bool> queued(n, false);
        std::size_t step = 1;
        while (step * 2 < n)
            step *= 2;
        for (; step >= 1; step /= 2)
            for (std::size_t k = 0; k < n; k += step)
                if (!queued[k])
                {
                    queued[k] = true;
                    order.push_back(k);
                }
        return order;
    }

    std::optional<bool> uvdDeformable(const ompl::geometric::PathGeometric &a, const ompl::geometric::PathGeometric &b,
                                      double uvdResolution, const ompl::base::PlannerTerminationCondition &ptc)
    {
        const auto &si = a.getSpaceInformation();
        const double longest = std::max(a.length(), b.length());
        const auto n = static_cast<std::size_t>(std::ceil(longest / uvdResolution)) + 1;
        StateList pa(si);
        StateList pb(si);
        sampleByArcLength(a, std::max<std::size_t>(n, 2), pa);
        sampleByArcLength(b, std::max<std::size_t>(n, 2), pb);
        const std::size_t count = pa.size();
        const auto shift = static_cast<std::size_t>(std::ceil(std::abs(a.length() - b.length()) / uvdResolution)) + 1;
        auto matched = [&](std::size_t k) {
            if (si->checkMotion(pa[k], pb[k]))
                return true;
            for (std::size_t j = 1; j <= shift; ++j)
                if ((k + j < count && si->checkMotion(pa[k], pb[k + j])) ||
                    (k >= j && si->checkMotion(pa[k], pb[k - j])))
                    return true;
            return false;
        };
        std::size_t tested = 0;
        for (const std::size_t k : coarseToFineOrder(count))
        {
            if (++tested % 32 == 0 && ptc)
                return std::nullopt;
            if (!matched(k))
                return false;
        }
        return true;
    }
} // namespace ctopprm
