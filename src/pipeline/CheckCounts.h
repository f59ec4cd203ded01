#pragma once

#include <ctopprm/HullValidator.h>

#include <ompl/base/SpaceInformation.h>

#include <cstdint>
#include <memory>

namespace ctopprm
{
    /// The validity and motion checks the planners ask of the space
    /// information, and the hulls they ask a HullValidator about, counted on
    /// the thread that asks: a solve runs on one thread, so a stage's checks
    /// are the change of these across it (StageTimer). Every check a stage
    /// makes goes through the three functions below.
    struct CheckCounts
    {
        std::uint64_t states{0};
        std::uint64_t motions{0};
        std::uint64_t hulls{0};
    };

/// A thread-local variable at a fixed offset from the thread pointer, read
/// and bumped in one instruction: in a shared library the default model calls
/// __tls_get_addr at every use, a call a check (windows-1-3-1's roadmap stage
/// 1.230 -> 1.218 ms without it; docs/benchmarks.md, "Session 27"). A program
/// that loads the library with dlopen() takes the few bytes from the static
/// TLS reserve glibc keeps for it.
#define CTOPPRM_FAST_THREAD_LOCAL thread_local __attribute__((tls_model("initial-exec")))

    /// This thread's counts since it started.
    inline CheckCounts &threadCheckCounts()
    {
        CTOPPRM_FAST_THREAD_LOCAL CheckCounts counts;
        return counts;
    }

    /// si.isValid(state), counted.
    inline bool countedIsValid(const ompl::base::SpaceInformation &si, const ompl::base::State *state)
    {
        ++threadCheckCounts().states;
        return si.isValid(state);
    }

    /// dynamic_cast<const Interface *>(owner.get()), remembered for the last
    /// owner asked on this thread: a cross cast costs a few hundred
    /// instructions, and every UVD check and shortening asks (1.1 % of a
    /// poles solve's instructions). The owner is known again by its control
    /// block, which the weak pointer keeps alive, so an object made later
    /// at the same address is never taken for it.
    template <typename Interface, typename Base> const Interface *interfaceOf(const std::shared_ptr<Base> &owner)
    {
        CTOPPRM_FAST_THREAD_LOCAL std::weak_ptr<Base> last;
        CTOPPRM_FAST_THREAD_LOCAL const Base *lastObject = nullptr;
        CTOPPRM_FAST_THREAD_LOCAL const Interface *cast = nullptr;
        if (owner.get() != lastObject || last.owner_before(owner) || owner.owner_before(last))
        {
            last = owner;
            lastObject = owner.get();
            cast = dynamic_cast<const Interface *>(lastObject);
        }
        return cast;
    }

    /// The space information's motion validator as a HullValidator, or null
    /// when it is not one.
    inline const HullValidator *hullValidatorOf(const ompl::base::SpaceInformation &si)
    {
        return interfaceOf<HullValidator>(si.getMotionValidator());
    }

    /// Whether a piece of a motion that passed passes too, unasked: \p
    /// hulls (hullValidatorOf()) checks motions exactly. The shortenings'
    /// paths are made of motions that passed, so their pieces need no check.
    inline bool piecesOfPassedMotionsPass(const HullValidator *hulls)
    {
        return hulls != nullptr && hulls->checksMotionsExactly();
    }

    /// validator.checkHull(states, count), counted.
    inline bool countedCheckHull(const HullValidator &validator, const ompl::base::State *const *states,
                                 std::size_t count)
    {
        ++threadCheckCounts().hulls;
        return validator.checkHull(states, count);
    }

    /// si.checkMotion(a, b), counted.
    inline bool countedCheckMotion(const ompl::base::SpaceInformation &si, const ompl::base::State *a,
                                   const ompl::base::State *b)
    {
        ++threadCheckCounts().motions;
        return si.checkMotion(a, b);
    }
} // namespace ctopprm
