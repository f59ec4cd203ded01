#pragma once

#include <cstddef>
#include <optional>

namespace ctopprm
{
    /// The end of the longest part [reach, r] of a refused range [reach,
    /// refused] that \p certify(from, to) shows free, by halving: a part
    /// refused halves again, a part shown moves reach on. A certificate of a
    /// part stands for its sub-parts (the hull of fewer points lies in the
    /// hull of more), so the search stops within \p minPart of the end.
    /// Nothing when \p certify has no answer (the time is up).
    template <typename Certify>
    std::optional<std::size_t> halveRefused(std::size_t reach, std::size_t refused, std::size_t minPart,
                                            Certify &&certify)
    {
        while (refused >= reach + 2 * minPart)
        {
            const std::size_t middle = reach + (refused - reach) / 2;
            const std::optional<bool> shown = certify(reach, middle);
            if (!shown)
                return std::nullopt;
            if (*shown)
                reach = middle;
            else
                refused = middle;
        }
        return reach;
    }
} // namespace ctopprm
