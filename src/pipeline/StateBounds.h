#pragma once

#include "pipeline/StateDistance.h"

#include <ompl/base/SpaceInformation.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>

#include <cstddef>
#include <limits>

namespace ctopprm
{
    /// The bounds of \p si's space when it is OMPL's R^n space itself (not a
    /// subclass, which may bound otherwise), where the space keeps them, so
    /// bounds set later count; null for any other space.
    inline const ompl::base::RealVectorBounds *plainRealVectorBounds(const ompl::base::SpaceInformation &si)
    {
        return isPlainRealVectorSpace(*si.getStateSpace())
                   ? &si.getStateSpace()->as<ompl::base::RealVectorStateSpace>()->getBounds()
                   : nullptr;
    }

    /// si.satisfiesBounds(state), to the bit, given \p plainBounds =
    /// plainRealVectorBounds(si): R^n tested here as OMPL tests it (each
    /// coordinate within the machine epsilon of its bounds), any other space
    /// asked. The scene's validators ask it of every state, of both ends of
    /// every motion and of every hull's states, and the virtual call with its
    /// loop was a twentieth of windows-1-3-1's roadmap stage in a profile.
    inline bool satisfiesBounds(const ompl::base::SpaceInformation &si, const ompl::base::RealVectorBounds *plainBounds,
                                const ompl::base::State *state)
    {
        if (plainBounds == nullptr)
            return si.satisfiesBounds(state);
        const double *x = state->as<ompl::base::RealVectorStateSpace::StateType>()->values;
        const double *low = plainBounds->low.data();
        const double *high = plainBounds->high.data();
        const std::size_t n = plainBounds->low.size();
        constexpr double epsilon = std::numeric_limits<double>::epsilon();
        for (std::size_t i = 0; i < n; ++i)
            if (x[i] - epsilon > high[i] || x[i] + epsilon < low[i])
                return false;
        return true;
    }
} // namespace ctopprm
