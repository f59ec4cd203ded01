#include <ctopprm/scene/SceneSetup.h>

#include <ctopprm/scene/ResolutionMotionValidator.h>
#include <ctopprm/scene/SceneError.h>
#include <ctopprm/scene/SceneValidityChecker.h>
#include <ctopprm/scene/SweptSphereMotionValidator.h>

#include "scene/PrimitiveDistance.h"

#include <ompl/base/objectives/PathLengthOptimizationObjective.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>

#include <utility>
#include <variant>

namespace ctopprm::scene
{
    namespace
    {
        /// The obstacles the robot's sphere can meet: those whose bounds meet
        /// the box its centre keeps to (the scene's bounds; a planar robot's
        /// plane height) grown by the radius, and by a tenth of a millimetre
        /// more, so an obstacle left out is farther than the radius from every
        /// state by more than any rounding or tolerance of the narrow phases
        /// (FCL's among them); a margin keeps more, never fewer. A motion
        /// between two states within the bounds stays within them. A mesh
        /// without vertices has empty bounds: it meets nothing.
        std::vector<Obstacle> obstaclesInReach(const Scene &scene)
        {
            constexpr double margin = 1e-4;
            AlignedBox reach = scene.bounds;
            if (scene.planar)
                reach.min.z() = reach.max.z() = scene.planeHeight;
            const Eigen::Vector3d grow = Eigen::Vector3d::Constant(scene.robotRadius + margin);
            reach.min -= grow;
            reach.max += grow;
            std::vector<Obstacle> result;
            for (const auto &o : scene.obstacles)
            {
                const AlignedBox b = std::visit([](const auto &shape) { return bounds(shape); }, o);
                if ((b.max.array() >= reach.min.array()).all() && (b.min.array() <= reach.max.array()).all())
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
        // The checks ask only the obstacles the robot can reach (a planar
        // robot never leaves its plane), with the same verdicts.
        auto inReach = obstaclesInReach(scene);
        const auto reachable = inReach.size() == scene.obstacles.size()
                                   ? result.world
                                   : std::make_shared<CollisionWorld>(std::move(inReach), backend);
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
