#pragma once

#include <ompl/util/Time.h>

namespace ctopprm
{
    /// Milliseconds since \p start.
    inline double millisecondsSince(ompl::time::point start)
    {
        return 1000.0 * ompl::time::seconds(ompl::time::now() - start);
    }
} // namespace ctopprm
