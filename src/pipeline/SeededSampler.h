#pragma once

#include "pipeline/PeriodicCheck.h"
#include "pipeline/RandomSource.h"

#include <ompl/base/SpaceInformation.h>
#include <ompl/base/StateSampler.h>
#include <ompl/base/spaces/RealVectorBounds.h>

#include <cstddef>
#include <memory>
#include <optional>
#include <vector>

namespace ctopprm
{
    /// Uniform and informed (prolate hyperspheroid) sampling from a random
    /// generator the planner owns and seeds. OMPL's own samplers draw their
    /// seeds from a process-wide sequence, so two solves in one process would
    /// differ; this one repeats bit for bit for the same seed. It knows
    /// R^n, SO(2), SO(3) and compounds of them (SE(2), SE(3)); any other space
    /// falls back to the space's sampler, which is not repeatable.
    class SeededSampler
    {
    public:
        SeededSampler(const ompl::base::SpaceInformationPtr &si, unsigned int seed);

        /// False when the space falls back to OMPL's sampler.
        bool repeatable() const { return repeatable_; }

        /// Restricts samples to the informed set of paths from \p start to
        /// \p goal no longer than \p maxLength (an ellipsoid with foci start and
        /// goal). Only for R^n spaces; returns false and stays uniform otherwise.
        bool setInformed(const ompl::base::State *start, const ompl::base::State *goal, double maxLength);

        /// Draws a state into \p out; false when an informed draw fell outside
        /// the bounds or the ellipsoid (the caller counts it as a failed
        /// attempt). Of the ellipsoid and the bounds, the smaller is sampled
        /// and the other rejects, as OMPL's direct informed sampler does;
        /// unlike OMPL's, a draw allocates nothing.
        bool sample(ompl::base::State *out);

        /// Draws into \p out a state near \p near: in R^n each coordinate
        /// moved by a normal step of deviation \p deviation; in any other
        /// space the motion towards a uniform draw, cut to the length of
        /// such a step. False when it fell outside the bounds.
        bool sampleNear(const ompl::base::State *near, double deviation, ompl::base::State *out);

        /// The measure of the region draws come from: the smaller of the
        /// ellipsoid and the bounds when informed, the space's otherwise.
        double regionMeasure() const { return regionMeasure_; }

    private:
        void sampleUniform(const ompl::base::StateSpace *space, ompl::base::State *out);
        void sampleEllipsoid(double *out);
        /// The distances from \p x to the ellipsoid's two foci, summed.
        double focalDistanceSum(const double *x) const;
        bool insideEllipsoid(const double *x) const;
        /// Whether the whole of \p bounds lies inside the ellipsoid by a margin.
        bool boundsWellInside(const ompl::base::RealVectorBounds &bounds) const;
        /// The most dimensions whose 2^n corners boundsWellInside() tries.
        static constexpr std::size_t maxCornerDimension = 16;

        /// The informed set: points whose distances to the two foci sum to at
        /// most 2 transverseRadius; an ellipsoid of that radius along the
        /// axis between them and conjugateRadius across it.
        struct Ellipsoid
        {
            std::vector<double> focus1;
            std::vector<double> focus2;
            std::vector<double> centre;
            std::vector<double> axis; ///< unit, from focus1 to focus2; zero when they coincide
            double transverseRadius;
            double conjugateRadius;
        };

        ompl::base::SpaceInformationPtr si_;
        RandomSource rng_;
        bool repeatable_;
        ompl::base::StateSamplerPtr fallback_;
        std::optional<Ellipsoid> ellipsoid_;
        bool sampleBounds_{false}; ///< the bounds are the smaller: draw in them, reject outside the ellipsoid
        /// The bounds lie inside the ellipsoid, so no draw in them is
        /// rejected (on windows-1-3-1 none of 10,500 a solve was): the test
        /// is left out. The informed set is then the whole space.
        bool boundsInside_{false};
        std::vector<double> ball_; ///< a draw in the unit ball, kept to allocate nothing per draw
        double regionMeasure_;
    };

    /// Draws until \p out is a valid state, each draw taken from \p budget;
    /// none once \p stop has fired. False when the budget ran out first.
    bool sampleValid(SeededSampler &sampler, const ompl::base::SpaceInformation &si, ompl::base::State *out,
                     unsigned long long &budget, PeriodicCheck &stop);

    /// Bridge tests until one passes, each taken from \p budget: a draw that
    /// is invalid, a state near it (SeededSampler::sampleNear, \p deviation)
    /// that is invalid too, and their midpoint, written to \p out, valid.
    /// None once \p stop has fired. False when the budget ran out first.
    bool sampleBridge(SeededSampler &sampler, const ompl::base::SpaceInformation &si, ompl::base::State *out,
                      double deviation, unsigned long long &budget, PeriodicCheck &stop);
} // namespace ctopprm
