#pragma once

#include <ompl/geometric/PathGeometric.h>

#include <vector>

namespace ctopprm
{
    /// OMPL 1.5's PathGeometric declares a copy constructor and no move
    /// constructor, so std::move, std::sort and a vector's growth copy every
    /// state of every path (allocation and copying were a fifth of the poles'
    /// solve time). These hand the states over instead; both paths must
    /// belong to the same space information.
    inline void swapStates(ompl::geometric::PathGeometric &a, ompl::geometric::PathGeometric &b)
    {
        a.getStates().swap(b.getStates());
    }

    /// Appends \p from's states to \p to as a new path, leaving \p from empty.
    /// \p to must have room for it (reserve()): growing, the vector would
    /// copy the paths it holds.
    inline void appendMoved(std::vector<ompl::geometric::PathGeometric> &to, ompl::geometric::PathGeometric &from)
    {
        to.emplace_back(from.getSpaceInformation());
        swapStates(to.back(), from);
    }
} // namespace ctopprm
