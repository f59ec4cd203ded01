#include <ctopprm/scene/SceneSetup.h>

#include <ctopprm/scene/ResolutionMotionValidator.h>
#include <ctopprm/scene/SceneError.h>
#include <ctopprm/scene/SceneValidityChecker.h>
#include <ctopprm/scene/SweptSphereMotionValidator.h>

#include <ompl/base/objectives/PathLengthOptimizationObjective.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>

namespace ctopprm::scene
{
    namespace
    {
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
        result.position = scene.robotPosition();
        result.si = std::make_shared<ompl::base::SpaceInformation>(space);
        result.si->setStateValidityChecker(
            std::make_shared<SceneValidityChecker>(result.si, result.world, scene.robotRadius, result.position));
        if (motionCheck == MotionCheck::SweptSphere)
            result.si->setMotionValidator(std::make_shared<SweptSphereMotionValidator>(
                result.si, result.world, scene.robotRadius, result.position));
        else
            result.si->setMotionValidator(std::make_shared<ResolutionMotionValidator>(
                result.si, result.world, scene.robotRadius, result.position, scene.resolution,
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
