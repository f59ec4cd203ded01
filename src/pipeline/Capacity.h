#pragma once

#include <algorithm>
#include <cstddef>

namespace ctopprm
{
    /// Room in \p v for \p more elements beyond its size. The capacity at
    /// least doubles, so reserving before each of many small batches still
    /// moves every element O(1) times; a large reservation touches no page
    /// until the elements are added, one at a time.
    template <typename Vector> void reserveMore(Vector &v, std::size_t more)
    {
        const std::size_t needed = v.size() + more;
        if (needed > v.capacity())
            v.reserve(std::max(needed, 2 * v.capacity()));
    }
} // namespace ctopprm
