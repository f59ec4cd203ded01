#pragma once

/// \file
/// Turns a scene and one of its queries into an OMPL problem: an R^2 or R^3
/// space with the scene's bounds, the FCL validity checker and a motion
/// validator, start, goal and a path-length objective.

#include <ctopprm/scene/CollisionWorld.h>
#include <ctopprm/scene/RobotPosition.h>
#include <ctopprm/scene/Scene.h>

#include <ompl/base/Planner.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/geometric/SimpleSetup.h>

#include <memory>

namespace ctopprm::scene
{
    /// A scene's planning space, with the collision world behind it.
    struct SceneSpace
    {
        /// Every obstacle of the scene: what the clearance measures. The
        /// validity and motion checks ask a world of only the obstacles in
        /// the robot's reach (the scene's bounds, a planar robot's plane,
        /// grown by its radius): the same verdicts in fewer tests (the
        /// windows maps, whose ground and wall pieces above and below the
        /// windows are out of reach: a motion check 0.056 -> 0.031 us).
        std::shared_ptr<const CollisionWorld> world;
        RobotPosition position;
        ompl::base::SpaceInformationPtr si;
    };

    /// Builds the space of \p scene with the given motion validator. The
    /// space's validity-checking resolution is set to the scene's resolution
    /// in metres, so OMPL's own discrete checks and CTopPRM's derived UVD
    /// resolution use the paper's Delta d.
    SceneSpace makeSceneSpace(const Scene &scene, MotionCheck motionCheck,
                              CollisionBackend backend = CollisionBackend::Analytic);

    /// Throws SceneError naming the query field when \p query's start or goal
    /// is closer to an obstacle than the robot radius. \p query must be one of \p scene's.
    void checkQuery(const Scene &scene, const Query &query, const CollisionWorld &world);

    /// checkQuery() for every query of \p scene.
    void checkQueries(const Scene &scene, const CollisionWorld &world);

    /// A SimpleSetup for \p query (one of \p scene's queries): start, goal and
    /// a path-length objective that any path satisfies (so OMPL's planners
    /// return their first solution).
    /// Throws SceneError when the query's start or goal is in collision.
    ompl::geometric::SimpleSetupPtr makeSimpleSetup(const Scene &scene, const Query &query, MotionCheck motionCheck,
                                                    CollisionBackend backend = CollisionBackend::Analytic);

    /// makeSimpleSetup() with the scene's own motion validator.
    ompl::geometric::SimpleSetupPtr makeSimpleSetup(const Scene &scene, const Query &query);
} // namespace ctopprm::scene
