#pragma once

/// \file
/// The scene model: a world of obstacles for a sphere (3D) or disc (planar)
/// robot, with named gates that label topological classes and named queries.
/// The planners never see this; it is turned into an OMPL SpaceInformation by
/// SceneSetup.h.

#include <ctopprm/PlannerSettings.h>
#include <ctopprm/scene/RobotPosition.h>

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <array>
#include <map>
#include <optional>
#include <string>
#include <variant>
#include <vector>

namespace ctopprm::scene
{
    /// An axis-aligned box [min, max].
    struct AlignedBox
    {
        Eigen::Vector3d min;
        Eigen::Vector3d max;

        bool contains(const Eigen::Vector3d &p) const;
        /// Whether the two closed boxes share a point (inline: the collision
        /// back end's broad phase asks it several times a check).
        bool overlaps(const AlignedBox &other) const
        {
            return !((min.array() > other.max.array()).any() || (max.array() < other.min.array()).any());
        }
        Eigen::Vector3d size() const { return max - min; }
        Eigen::Vector3d center() const { return 0.5 * (min + max); }
    };

    /// A box of the given size centred on \c center and rotated by \c rotation.
    struct Box
    {
        Eigen::Vector3d center;
        Eigen::Vector3d size;
        Eigen::Matrix3d rotation{Eigen::Matrix3d::Identity()};
    };

    /// A vertical (z-aligned) cylinder.
    struct Cylinder
    {
        Eigen::Vector2d center;
        double radius{};
        double zMin{};
        double zMax{};
    };

    struct Sphere
    {
        Eigen::Vector3d center;
        double radius{};
    };

    /// A triangle mesh, already transformed into scene coordinates.
    struct Mesh
    {
        std::string file; ///< the file it was loaded from, as resolved
        std::vector<Eigen::Vector3d> vertices;
        std::vector<std::array<int, 3>> triangles;
    };

    using Obstacle = std::variant<Box, Cylinder, Sphere, Mesh>;

    /// A named region used to label paths: a path passes the gate when one of
    /// its segments meets the region.
    struct Gate
    {
        std::string name;
        AlignedBox region;
    };

    /// A start/goal pair with the planner settings it was tuned with.
    struct Query
    {
        std::string name;
        Eigen::Vector3d start; ///< z is the plane height for planar scenes
        Eigen::Vector3d goal;
        /// The scene's settings with the query's overrides, as the file wrote
        /// them (checked at load time against ctopprm's planners' settings);
        /// ctopprm::applySettings() gives a planner those it has.
        NamedSettings settings;
    };

    /// Which motion validator a scene's SpaceInformation uses.
    enum class MotionCheck
    {
        SweptSphere, ///< exact: one capsule query per motion
        /// spheres every `resolution` metres, inflated so that no motion it
        /// accepts comes closer to an obstacle than the robot radius
        Discrete,
        /// the paper's check: spheres of the robot radius every `resolution`
        /// metres; a motion can graze an obstacle by up to
        /// r - sqrt(r^2 - resolution^2 / 4)
        DiscreteUninflated
    };

    /// The scene-file and command-line names of the motion checks, in enum order.
    inline constexpr std::array<const char *, 3> motionCheckNames{"swept_sphere", "discrete", "discrete_uninflated"};

    /// The name of \p check, as motionCheckNames spells it.
    const char *motionCheckName(MotionCheck check);

    /// The check named \p name, or nothing when no check has that name.
    std::optional<MotionCheck> parseMotionCheck(const std::string &name);

    struct Scene
    {
        std::string name;
        std::string file; ///< where it was loaded from, for messages
        bool planar{false};
        double planeHeight{0.0}; ///< z of a planar scene's robot
        AlignedBox bounds;
        double robotRadius{0.0};
        double resolution{0.1}; ///< the paper's Delta d, metres
        MotionCheck motionCheck{MotionCheck::SweptSphere};
        std::vector<Obstacle> obstacles;
        std::vector<Gate> gates;
        std::vector<Query> queries;
        /// The scene's known classes as gate labels ("A1 B2 C1"), ordered by the
        /// length of each class's shortest path (the paper's pi_1, pi_2, ...);
        /// empty where the scene does not know them.
        std::vector<std::string> classes;
        /// 1-based line of each key path ("queries[0].start") in the file, for messages.
        std::map<std::string, int> keyLines;

        /// The line of \p key in the file, 0 when unknown.
        int lineOf(const std::string &key) const;

        /// Dimension of the planning space: 2 when planar, 3 otherwise.
        unsigned int dimension() const { return planar ? 2u : 3u; }
        /// Where the robot's centre is for a state of this scene's space.
        RobotPosition robotPosition() const { return {dimension(), planeHeight}; }
        /// The query named \p name; throws std::invalid_argument listing the names when absent.
        const Query &query(const std::string &name) const;
        /// The first query, the default of the command line.
        const Query &defaultQuery() const;
    };
} // namespace ctopprm::scene
