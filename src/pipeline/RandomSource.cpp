#include "pipeline/RandomSource.h"

#include <boost/math/constants/constants.hpp>

#include <cmath>
#include <random>

namespace ctopprm
{
    // Through a seed sequence, seeds 1, 2, 3 do not start the generator at
    // states a unit apart (pcg64 takes an integer seed as its state).
    RandomSource::RandomSource(std::uint64_t seed)
        : engine_([seed] {
            std::seed_seq spread{static_cast<std::uint32_t>(seed), static_cast<std::uint32_t>(seed >> 32)};
            return pcg64(spread);
        }())
    {}

    std::array<double, 4> RandomSource::quaternion()
    {
        const double twoPi = boost::math::constants::two_pi<double>();
        const double u = uniform01();
        const double a = twoPi * uniform01();
        const double b = twoPi * uniform01();
        const double r1 = std::sqrt(1.0 - u);
        const double r2 = std::sqrt(u);
        return {r1 * std::sin(a), r1 * std::cos(a), r2 * std::sin(b), r2 * std::cos(b)};
    }
} // namespace ctopprm
