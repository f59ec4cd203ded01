#pragma once

#include <ctopprm/HullValidator.h>
#include <ctopprm/scene/CollisionWorld.h>
#include <ctopprm/scene/RobotPosition.h>

#include <ompl/base/MotionValidator.h>
#include <ompl/base/spaces/RealVectorBounds.h>

#include <memory>
#include <utility>
#include <vector>

namespace ctopprm::scene
{
    /// The paper's discrete motion check: spheres at most \c resolution
    /// metres apart along the segment.
    ///
    /// Checked as the paper does (Inflation::None), spheres of the robot
    /// radius r at both ends and every \c resolution metres can miss the
    /// corner of an obstacle between two of them by up to
    /// r - sqrt(r^2 - resolution^2 / 4), and an obstacle thinner than that
    /// altogether. Inflation::Exact fails closed instead: the ends keep
    /// radius r (they are states the validity checker accepted), the
    /// interior spheres sit at the middles of n = ceil(length / resolution)
    /// equal steps, so the end pieces are at most resolution / 2 long, and
    /// have radius sqrt(r^2 + resolution^2 / 4). Every point of an accepted
    /// segment is then at least r from every obstacle: for an obstacle
    /// point at height h above the segment's line, two spheres at most
    /// resolution apart that both miss it give h^2 >= r'^2 - resolution^2 / 4
    /// = r^2, and an end with a sphere at most resolution / 2 away gives
    /// the same.
    class ResolutionMotionValidator : public ompl::base::MotionValidator, public HullValidator
    {
    public:
        enum class Inflation
        {
            Exact, ///< no accepted motion closer than r to an obstacle
            None   ///< the paper's check, spheres of radius r
        };

        /// Throws std::invalid_argument when \p resolution or \p robotRadius
        /// is not positive and finite.
        ResolutionMotionValidator(const ompl::base::SpaceInformationPtr &si,
                                  std::shared_ptr<const CollisionWorld> world, double robotRadius,
                                  RobotPosition position, double resolution, Inflation inflation);

        bool checkMotion(const ompl::base::State *s1, const ompl::base::State *s2) const override;
        bool checkMotion(const ompl::base::State *s1, const ompl::base::State *s2,
                         std::pair<ompl::base::State *, double> &lastValid) const override;
        /// Every state of the hull within the bounds, and the hull of the
        /// robot's positions farther than the larger sphere radius (the
        /// interior one when inflated) from every obstacle: each sphere the
        /// discrete check places is then free (CollisionWorld::hullFree()).
        bool checkHull(const ompl::base::State *const *states, std::size_t count) const override;

    private:
        /// Where along the segment (0..1) the checked spheres sit, in order, with their radii.
        std::vector<std::pair<double, double>> checkedSpheres(const ompl::base::State *s1,
                                                              const ompl::base::State *s2) const;
        /// Index into \p spheres of the first blocked one, or spheres.size() when all are free.
        std::size_t firstBlocked(const ompl::base::State *s1, const ompl::base::State *s2,
                                 const std::vector<std::pair<double, double>> &spheres) const;

        std::shared_ptr<const CollisionWorld> world_;
        double robotRadius_;
        double interiorRadius_;
        RobotPosition position_;
        double resolution_;
        Inflation inflation_;
        const ompl::base::RealVectorBounds *plainBounds_; ///< for the bounds test without a virtual call
    };
} // namespace ctopprm::scene
