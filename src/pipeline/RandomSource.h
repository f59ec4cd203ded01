#pragma once

#include <boost/random/normal_distribution.hpp>

#include <pcg_random.hpp>

#include <array>
#include <cstdint>

namespace ctopprm
{
    /// The planners' random numbers: a PCG generator (O'Neill 2014,
    /// pcg64) with draws defined here rather than by the standard library,
    /// so a seed gives the same numbers with any compiler and library. A
    /// uniform double costs 2 ns and a normal one 5 ns on the project's
    /// machine, where ompl::RNG's (std::mt19937 through the standard
    /// distributions) cost 20 and 39 ns: the bridge test's draws were a third
    /// of its time (docs/benchmarks.md, "Session 9").
    class RandomSource
    {
    public:
        explicit RandomSource(std::uint64_t seed);

        /// Uniform in [0, 1): the top 53 bits of a draw.
        double uniform01() { return static_cast<double>(engine_() >> 11) * 0x1.0p-53; }

        /// Uniform in [lower, upper).
        double uniformReal(double lower, double upper) { return lower + (upper - lower) * uniform01(); }

        /// Standard normal (Boost's ziggurat).
        double gaussian01() { return normal_(engine_); }

        /// A uniform unit quaternion (x, y, z, w), by Shoemake's subgroup
        /// algorithm.
        std::array<double, 4> quaternion();

    private:
        pcg64 engine_;
        boost::random::normal_distribution<double> normal_;
    };
} // namespace ctopprm
