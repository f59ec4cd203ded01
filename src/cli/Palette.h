#pragma once

#include <cstddef>

namespace ctopprm::cli
{
    /// The colour of path (or cluster) \p i in every drawing, as "#rrggbb".
    inline const char *paletteColour(std::size_t i)
    {
        static const char *const palette[] = {"#d62728", "#1f77b4", "#2ca02c", "#ff7f0e", "#9467bd", "#8c564b",
                                              "#e377c2", "#17becf", "#bcbd22", "#7f7f7f", "#393b79", "#637939"};
        return palette[i % (sizeof(palette) / sizeof(palette[0]))];
    }
} // namespace ctopprm::cli
