#include "pipeline/SeededSampler.h"

#include "pipeline/CheckCounts.h"

#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/base/spaces/SO2StateSpace.h>
#include <ompl/base/spaces/SO3StateSpace.h>

#include <boost/math/constants/constants.hpp>

#include <algorithm>
#include <cmath>

namespace ctopprm
{
    namespace
    {
        bool supported(const ompl::base::StateSpace *space)
        {
            if (space->isCompound())
            {
                const auto *compound = space->as<ompl::base::CompoundStateSpace>();
                for (unsigned int i = 0; i < compound->getSubspaceCount(); ++i)
                    if (!supported(compound->getSubspace(i).get()))
                        return false;
                return true;
            }
            const int type = space->getType();
            return type == ompl::base::STATE_SPACE_REAL_VECTOR || type == ompl::base::STATE_SPACE_SO2 ||
                   type == ompl::base::STATE_SPACE_SO3;
        }
    } // namespace

    SeededSampler::SeededSampler(const ompl::base::SpaceInformationPtr &si, unsigned int seed)
        : si_(si)
        , rng_(seed)
        , repeatable_(supported(si->getStateSpace().get()))
        , regionMeasure_(si->getStateSpace()->getMeasure())
    {
        if (!repeatable_)
            fallback_ = si->allocStateSampler();
    }

    bool SeededSampler::setInformed(const ompl::base::State *start, const ompl::base::State *goal, double maxLength)
    {
        const auto &space = si_->getStateSpace();
        if (space->getType() != ompl::base::STATE_SPACE_REAL_VECTOR)
            return false;
        const unsigned int n = space->getDimension();
        const double *a = start->as<ompl::base::RealVectorStateSpace::StateType>()->values;
        const double *b = goal->as<ompl::base::RealVectorStateSpace::StateType>()->values;
        const double focalDistance = si_->distance(start, goal);
        if (!(maxLength > focalDistance))
            return false;
        Ellipsoid e{{a, a + n},
                    {b, b + n},
                    std::vector<double>(n),
                    std::vector<double>(n, 0.0),
                    maxLength / 2.0,
                    std::sqrt(maxLength * maxLength - focalDistance * focalDistance) / 2.0};
        for (unsigned int i = 0; i < n; ++i)
        {
            e.centre[i] = (a[i] + b[i]) / 2.0;
            if (focalDistance > 0.0)
                e.axis[i] = (b[i] - a[i]) / focalDistance;
        }
        const double halfN = static_cast<double>(n) / 2.0;
        const double unitBall = std::pow(boost::math::constants::pi<double>(), halfN) / std::tgamma(halfN + 1.0);
        const double volume = unitBall * e.transverseRadius * std::pow(e.conjugateRadius, static_cast<double>(n - 1));
        const auto &bounds = space->as<ompl::base::RealVectorStateSpace>()->getBounds();
        const double boundsVolume = bounds.getVolume();
        sampleBounds_ = boundsVolume < volume;
        regionMeasure_ = std::min(boundsVolume, volume);
        ellipsoid_ = std::move(e);
        boundsInside_ = sampleBounds_ && boundsWellInside(bounds);
        ball_.resize(n);
        return true;
    }

    bool SeededSampler::boundsWellInside(const ompl::base::RealVectorBounds &bounds) const
    {
        // Both are convex, so the box is inside when its corners are. The
        // margin is far above the rounding of the test and of a draw, so
        // every draw in the box would pass the test.
        const auto &e = *ellipsoid_;
        const std::size_t n = e.centre.size();
        if (n > maxCornerDimension)
            return false;
        double scale = 2.0 * e.transverseRadius;
        for (std::size_t i = 0; i < n; ++i)
            for (const double x : {bounds.low[i], bounds.high[i], e.focus1[i], e.focus2[i]})
                scale = std::max(scale, std::abs(x));
        const double margin = 1e-9 * scale;
        std::vector<double> corner(n);
        for (std::size_t mask = 0; mask < (std::size_t{1} << n); ++mask)
        {
            for (std::size_t i = 0; i < n; ++i)
                corner[i] = (mask >> i) & 1U ? bounds.high[i] : bounds.low[i];
            if (!(focalDistanceSum(corner.data()) <= 2.0 * e.transverseRadius - margin))
                return false;
        }
        return true;
    }

    bool SeededSampler::sample(ompl::base::State *out)
    {
        if (ellipsoid_)
        {
            double *values = out->as<ompl::base::RealVectorStateSpace::StateType>()->values;
            if (sampleBounds_)
            {
                sampleUniform(si_->getStateSpace().get(), out);
                return boundsInside_ || insideEllipsoid(values);
            }
            sampleEllipsoid(values);
            return si_->satisfiesBounds(out);
        }
        if (fallback_)
            fallback_->sampleUniform(out);
        else
            sampleUniform(si_->getStateSpace().get(), out);
        return true;
    }

    bool SeededSampler::sampleNear(const ompl::base::State *near, double deviation, ompl::base::State *out)
    {
        const auto &space = si_->getStateSpace();
        if (space->getType() == ompl::base::STATE_SPACE_REAL_VECTOR)
        {
            const double *from = near->as<ompl::base::RealVectorStateSpace::StateType>()->values;
            double *to = out->as<ompl::base::RealVectorStateSpace::StateType>()->values;
            for (unsigned int i = 0; i < space->getDimension(); ++i)
                to[i] = from[i] + deviation * rng_.gaussian01();
            return si_->satisfiesBounds(out);
        }
        // A space's interpolate() need not allow its output to be an input.
        ompl::base::State *towards = si_->allocState();
        if (fallback_)
            fallback_->sampleUniform(towards);
        else
            sampleUniform(space.get(), towards);
        const double length = si_->distance(near, towards);
        const double step = std::abs(deviation * rng_.gaussian01());
        if (length > step)
            space->interpolate(near, towards, step / length, out);
        else
            si_->copyState(out, towards);
        si_->freeState(towards);
        return si_->satisfiesBounds(out);
    }

    namespace
    {
        /// u^(1/n), the radius of a uniform point of the n-ball for a uniform
        /// u; the planes and the building ask it of every informed sample, and
        /// a square or a cube root costs a fraction of a pow (1.2 % of a poles
        /// solve's instructions).
        double unitBallRadius(double u, std::size_t n)
        {
            switch (n)
            {
            case 1:
                return u;
            case 2:
                return std::sqrt(u);
            case 3:
                return std::cbrt(u);
            default:
                return std::pow(u, 1.0 / static_cast<double>(n));
            }
        }
    } // namespace

    void SeededSampler::sampleEllipsoid(double *out)
    {
        // A uniform point s of the unit ball (a normal direction, a radius
        // u^(1/n)), stretched to the transverse radius along the axis and the
        // conjugate radius across it.
        const auto &e = *ellipsoid_;
        const std::size_t n = ball_.size();
        double norm2 = 0.0;
        while (!(norm2 > 0.0))
        {
            norm2 = 0.0;
            for (double &x : ball_)
            {
                x = rng_.gaussian01();
                norm2 += x * x;
            }
        }
        const double scale = unitBallRadius(rng_.uniform01(), n) / std::sqrt(norm2);
        double along = 0.0;
        for (std::size_t i = 0; i < n; ++i)
        {
            ball_[i] *= scale;
            along += ball_[i] * e.axis[i];
        }
        const double stretch = (e.transverseRadius - e.conjugateRadius) * along;
        for (std::size_t i = 0; i < n; ++i)
            out[i] = e.centre[i] + e.conjugateRadius * ball_[i] + stretch * e.axis[i];
    }

    double SeededSampler::focalDistanceSum(const double *x) const
    {
        const auto &e = *ellipsoid_;
        double d1 = 0.0;
        double d2 = 0.0;
        for (std::size_t i = 0; i < e.centre.size(); ++i)
        {
            d1 += (x[i] - e.focus1[i]) * (x[i] - e.focus1[i]);
            d2 += (x[i] - e.focus2[i]) * (x[i] - e.focus2[i]);
        }
        return std::sqrt(d1) + std::sqrt(d2);
    }

    bool SeededSampler::insideEllipsoid(const double *x) const
    {
        return focalDistanceSum(x) <= 2.0 * ellipsoid_->transverseRadius;
    }

    void SeededSampler::sampleUniform(const ompl::base::StateSpace *space, ompl::base::State *out)
    {
        if (space->isCompound())
        {
            const auto *compound = space->as<ompl::base::CompoundStateSpace>();
            auto *parts = out->as<ompl::base::CompoundState>();
            for (unsigned int i = 0; i < compound->getSubspaceCount(); ++i)
                sampleUniform(compound->getSubspace(i).get(), parts->components[i]);
            return;
        }
        switch (space->getType())
        {
        case ompl::base::STATE_SPACE_REAL_VECTOR:
        {
            const auto &bounds = space->as<ompl::base::RealVectorStateSpace>()->getBounds();
            auto *v = out->as<ompl::base::RealVectorStateSpace::StateType>();
            for (unsigned int i = 0; i < space->getDimension(); ++i)
                v->values[i] = rng_.uniformReal(bounds.low[i], bounds.high[i]);
            break;
        }
        case ompl::base::STATE_SPACE_SO2:
        {
            const double pi = boost::math::constants::pi<double>();
            out->as<ompl::base::SO2StateSpace::StateType>()->value = rng_.uniformReal(-pi, pi);
            break;
        }
        default: // SO(3); supported() admits nothing else
        {
            auto *q = out->as<ompl::base::SO3StateSpace::StateType>();
            const auto value = rng_.quaternion();
            q->x = value[0];
            q->y = value[1];
            q->z = value[2];
            q->w = value[3];
            break;
        }
        }
    }

    bool sampleValid(SeededSampler &sampler, const ompl::base::SpaceInformation &si, ompl::base::State *out,
                     unsigned long long &budget, PeriodicCheck &stop)
    {
        while (budget > 0 && !stop.fired())
        {
            --budget;
            if (sampler.sample(out) && countedIsValid(si, out))
                return true;
        }
        return false;
    }

    bool sampleBridge(SeededSampler &sampler, const ompl::base::SpaceInformation &si, ompl::base::State *out,
                      double deviation, unsigned long long &budget, PeriodicCheck &stop)
    {
        ompl::base::State *end = si.allocState();
        ompl::base::State *other = si.allocState();
        bool found = false;
        while (!found && budget > 0 && !stop.fired())
        {
            --budget;
            if (!sampler.sample(end) || countedIsValid(si, end))
                continue;
            if (!sampler.sampleNear(end, deviation, other) || countedIsValid(si, other))
                continue;
            si.getStateSpace()->interpolate(end, other, 0.5, out);
            found = countedIsValid(si, out);
        }
        si.freeState(end);
        si.freeState(other);
        return found;
    }
} // namespace ctopprm
