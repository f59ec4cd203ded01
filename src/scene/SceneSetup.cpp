#include <ctopprm/scene/SceneSetup.h>

#include <ctopprm/scene/ResolutionMotionValidator.h>
#include <ctopprm/scene/SceneError.h>
#include <ctopprm/scene/SceneValidityChecker.h>
#include <ctopprm/scene/SweptSphereMotionValidator.h>

#include "scene/PrimitiveDistance.h"

#include <ompl/base/objectives/PathLengthOptimizationObjective.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>

#include <algorithm>
#include <limits>
#include <type_traits>
#include <utility>

namespace ctopprm::scene
{
    namespace
    {
        /// The lowest and highest z of \p obstacle.
        std::pair<double, double> heightRange(const Obstacle &obstacle)
        {
            return std::visit(
                [](const auto &shape) {
                    if constexpr (std::is_same_v<std::decay_t<decltype(shape)>, Mesh>)
                    {
                        // Nothing to measure: kept, as if it spanned every height.
                        if (shape.vertices.empty())
                            return std::make_pair(-std::numeric_limits<double>::infinity(),
                                                  std::numeric_limits<double>::infinity());
                        auto [low, high] = std::minmax_element(
                            shape.vertices.begin(), shape.vertices.end(),
                            [](const Eigen::Vector3d &a, const Eigen::Vector3d &b) { return a.z() < b.z(); });
                        return std::make_pair(low->z(), high->z());
                    }
                    else
                    {
                        const AlignedBox b = bounds(shape);
                        return std::make_pair(b.min.z(), b.max.z());
                    }
                },
                obstacle);
        }

        /// The obstacles a planar robot's sphere can meet: those that reach
        /// into the slab of the plane height +- the radius, and a tenth of a
        /// millimetre more, so an obstacle left out is farther than the
        /// radius from every state by more than any rounding or tolerance of
        /// the narrow phases (FCL's among them); a margin keeps more, never fewer.
        std::vector<Obstacle> obstaclesInReach(const Scene &scene)
        {
            constexpr double margin = 1e-4;
            const double low = scene.planeHeight - scene.robotRadius - margin;
            const double high = scene.planeHeight + scene.robotRadius + margin;
            std::vector<Obstacle> result;
            for (const auto &o : scene.obstacles)
            {
                const auto [bottom, top] = heightRange(o);
                if (top >= low && bottom <= high)
                    result.push_back(o);
            }
            return result;
        }

        void setPoint(const Scene &scene, const Eigen::Vector3d &p, ompl::base::State *state)
        {
            auto *v = state->as<ompl::base::RealVectorStateSpace::StateType>();
            for (unsigned int i = 0; i < scene.dimension(); ++i)
                v->values[i] = p[i];
        }
    } // namespace

    SceneSpace makeSceneSpace(const Scene &scene, MotionCheck motionCheck, CollisionBackend backend)
    {
        const unsigned int dim = scene.dimension();
        auto space = std::make_shared<ompl::base::RealVectorStateSpace>(dim);
        ompl::base::RealVectorBounds bounds(dim);
        for (unsigned int i = 0; i < dim; ++i)
        {
            bounds.setLow(i, scene.bounds.min[i]);
            bounds.setHigh(i, scene.bounds.max[i]);
        }
        space->setBounds(bounds);
        space->setLongestValidSegmentFraction(std::min(1.0, scene.resolution / space->getMaximumExtent()));

        SceneSpace result;
        result.world = std::make_shared<CollisionWorld>(scene.obstacles, backend);
        // A planar robot never leaves its plane: the checks ask only the
        // obstacles it can reach, with the same verdicts.
        const auto reachable =
            scene.planar ? std::make_shared<CollisionWorld>(obstaclesInReach(scene), backend) : result.world;
        result.position = scene.robotPosition();
        result.si = std::make_shared<ompl::base::SpaceInformation>(space);
        result.si->setStateValidityChecker(std::make_shared<SceneValidityChecker>(
            result.si, result.world, scene.robotRadius, result.position, reachable));
        if (motionCheck == MotionCheck::SweptSphere)
            result.si->setMotionValidator(
                std::make_shared<SweptSphereMotionValidator>(result.si, reachable, scene.robotRadius, result.position));
        else
            result.si->setMotionValidator(std::make_shared<ResolutionMotionValidator>(
                result.si, reachable, scene.robotRadius, result.position, scene.resolution,
                motionCheck == MotionCheck::Discrete ? ResolutionMotionValidator::Inflation::Exact
                                                     : ResolutionMotionValidator::Inflation::None));
        result.si->setup();
        return result;
    }

    void checkQuery(const Scene &scene, const Query &query, const CollisionWorld &world)
    {
        const auto index = static_cast<std::size_t>(&query - scene.queries.data());
        for (const auto &[field, point] : {std::pair{"start", query.start}, std::pair{"goal", query.goal}})
        {
            if (world.sphereFree(point, scene.robotRadius))
                continue;
            const auto key = "queries[" + std::to_string(index) + "]." + field;
            throw SceneError(scene.file, scene.lineOf(key), key,
                             "query '" + query.name + "': the robot (radius " + std::to_string(scene.robotRadius) +
                                 ") is in collision there");
        }
    }

    void checkQueries(const Scene &scene, const CollisionWorld &world)
    {
        for (const auto &q : scene.queries)
            checkQuery(scene, q, world);
    }

    ompl::geometric::SimpleSetupPtr makeSimpleSetup(const Scene &scene, const Query &query, MotionCheck motionCheck,
                                                    CollisionBackend backend)
    {
        auto space = makeSceneSpace(scene, motionCheck, backend);
        checkQuery(scene, query, *space.world);
        auto setup = std::make_shared<ompl::geometric::SimpleSetup>(space.si);
        ompl::base::ScopedState<> start(space.si->getStateSpace());
        ompl::base::ScopedState<> goal(space.si->getStateSpace());
        setPoint(scene, query.start, start.get());
        setPoint(scene, query.goal, goal.get());
        setup->setStartAndGoalStates(start, goal);
        // Any path satisfies it, so OMPL's planners stop at their first solution
        // instead of using the whole time limit; CTopPRM reads it only to know
        // that path length is what counts (informed sampling).
        auto objective = std::make_shared<ompl::base::PathLengthOptimizationObjective>(space.si);
        objective->setCostThreshold(objective->infiniteCost());
        setup->setOptimizationObjective(objective);
        return setup;
    }

    ompl::geometric::SimpleSetupPtr makeSimpleSetup(const Scene &scene, const Query &query)
    {
        return makeSimpleSetup(scene, query, scene.motionCheck);
    }
} // namespace ctopprm::scene
