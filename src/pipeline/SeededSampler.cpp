#include "pipeline/SeededSampler.h"

#include "pipeline/CheckCounts.h"

#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/base/spaces/SO2StateSpace.h>
#include <ompl/base/spaces/SO3StateSpace.h>

#include <boost/math/constants/constants.hpp>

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
        : si_(si), rng_(seed), repeatable_(supported(si->getStateSpace().get()))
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
        const auto *a = start->as<ompl::base::RealVectorStateSpace::StateType>();
        const auto *b = goal->as<ompl::base::RealVectorStateSpace::StateType>();
        if (!(maxLength > si_->distance(start, goal)))
            return false;
        ellipsoid_ = std::make_shared<ompl::ProlateHyperspheroid>(n, a->values, b->values);
        ellipsoid_->setTransverseDiameter(maxLength);
        sampleBounds_ =
            space->as<ompl::base::RealVectorStateSpace>()->getBounds().getVolume() < ellipsoid_->getPhsMeasure();
        return true;
    }

    bool SeededSampler::sample(ompl::base::State *out)
    {
        if (ellipsoid_)
        {
            rng_.uniformProlateHyperspheroid(ellipsoid_,
                                             out->as<ompl::base::RealVectorStateSpace::StateType>()->values);
            return si_->satisfiesBounds(out);
        }
        if (fallback_)
            fallback_->sampleUniform(out);
        else
            sampleUniform(si_->getStateSpace().get(), out);
        return true;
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
            double value[4];
            rng_.quaternion(value);
            q->x = value[0];
            q->y = value[1];
            q->z = value[2];
            q->w = value[3];
            break;
        }
        }
    }

    bool sampleValid(SeededSampler &sampler, const ompl::base::SpaceInformation &si, ompl::base::State *out,
                     unsigned long long &budget, const ompl::base::PlannerTerminationCondition &ptc)
    {
        while (budget > 0 && !ptc)
        {
            --budget;
            if (sampler.sample(out) && countedIsValid(si, out))
                return true;
        }
        return false;
    }
} // namespace ctopprm
