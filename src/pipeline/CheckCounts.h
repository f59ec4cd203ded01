#pragma once

#include <ompl/base/SpaceInformation.h>

#include <cstdint>

namespace ctopprm
{
    /// The validity and motion checks the planners ask of the space
    /// information, counted on the thread that asks: a solve runs on one
    /// thread, so a stage's checks are the change of these across it
    /// (StageTimer). Every check a stage makes goes through the two functions below.
    struct CheckCounts
    {
        std::uint64_t states{0};
        std::uint64_t motions{0};
    };

    /// This thread's counts since it started.
    inline CheckCounts &threadCheckCounts()
    {
        thread_local CheckCounts counts;
        return counts;
    }

    /// si.isValid(state), counted.
    inline bool countedIsValid(const ompl::base::SpaceInformation &si, const ompl::base::State *state)
    {
        ++threadCheckCounts().states;
        return si.isValid(state);
    }

    /// si.checkMotion(a, b), counted.
    inline bool countedCheckMotion(const ompl::base::SpaceInformation &si, const ompl::base::State *a,
                                   const ompl::base::State *b)
    {
        ++threadCheckCounts().motions;
        return si.checkMotion(a, b);
    }
} // namespace ctopprm
