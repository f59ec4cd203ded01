#pragma once

#include <ompl/base/SpaceInformation.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/geometric/PathGeometric.h>

#include <cmath>
#include <limits>
#include <typeinfo>

namespace ctopprm
{
    /// Whether \p space is OMPL's R^n space itself, whose states are plain
    /// coordinates and whose distance is Euclidean (a subclass may measure
    /// otherwise).
    inline bool isPlainRealVectorSpace(const ompl::base::StateSpace &space)
    {
        return typeid(space) == typeid(ompl::base::RealVectorStateSpace);
    }

    /// si.distance(a, b), to the bit, with OMPL's R^n space (the class
    /// RealVectorStateSpace itself, not a subclass that may measure otherwise)
    /// summed here as OMPL sums it: the filtering and the UVD check ask
    /// millions of distances a second, and the virtual call with its loop
    /// was a twentieth of a poles solve. Any other space is asked.
    class StateDistance
    {
    public:
        explicit StateDistance(const ompl::base::SpaceInformation &si)
            : si_(si), dimension_(isPlainRealVectorSpace(*si.getStateSpace()) ? si.getStateDimension() : 0)
        {}

        double operator()(const ompl::base::State *a, const ompl::base::State *b) const
        {
            if (dimension_ == 0)
                return si_.distance(a, b);
            const double *x = a->as<ompl::base::RealVectorStateSpace::StateType>()->values;
            const double *y = b->as<ompl::base::RealVectorStateSpace::StateType>()->values;
            // The planes and the building unrolled, in OMPL's order of the sum.
            const double d0 = x[0] - y[0];
            double sum = d0 * d0;
            if (dimension_ == 2)
            {
                const double d1 = x[1] - y[1];
                return std::sqrt(sum + d1 * d1);
            }
            for (unsigned int i = 1; i < dimension_; ++i)
            {
                const double d = x[i] - y[i];
                sum += d * d;
            }
            return std::sqrt(sum);
        }

    private:
        const ompl::base::SpaceInformation &si_;
        unsigned int dimension_; ///< of the R^n space; 0 for any other
    };

    /// path.length(), to the bit: the same sum of the same distances, in
    /// its order.
    inline double pathLength(const ompl::geometric::PathGeometric &path)
    {
        const StateDistance distance(*path.getSpaceInformation());
        double length = 0.0;
        for (unsigned int i = 1; i < path.getStateCount(); ++i)
            length += distance(path.getState(i - 1), path.getState(i));
        return length;
    }

    /// si.getStateSpace()->equalStates(a, b), with OMPL's R^n space compared
    /// here as OMPL compares it (each coordinate within twice the machine
    /// epsilon), and a state equal to itself without a question: the pulls'
    /// tries compare ten thousand states a solve, many of them one state
    /// seen through two paths (the raw paths share the roadmap's states).
    class StateEquality
    {
    public:
        explicit StateEquality(const ompl::base::SpaceInformation &si)
            : space_(*si.getStateSpace()), dimension_(isPlainRealVectorSpace(space_) ? si.getStateDimension() : 0)
        {}

        bool operator()(const ompl::base::State *a, const ompl::base::State *b) const
        {
            if (a == b)
                return true;
            if (dimension_ == 0)
                return space_.equalStates(a, b);
            const double *x = a->as<ompl::base::RealVectorStateSpace::StateType>()->values;
            const double *y = b->as<ompl::base::RealVectorStateSpace::StateType>()->values;
            for (unsigned int i = 0; i < dimension_; ++i)
                if (std::fabs(x[i] - y[i]) > 2.0 * std::numeric_limits<double>::epsilon())
                    return false;
            return true;
        }

    private:
        const ompl::base::StateSpace &space_;
        unsigned int dimension_; ///< of the R^n space; 0 for any other
    };
} // namespace ctopprm
