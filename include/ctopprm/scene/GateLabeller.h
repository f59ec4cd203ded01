#pragma once

/// \file
/// Names the topological class of a path by the gates it passes.

#include <ctopprm/scene/RobotPosition.h>
#include <ctopprm/scene/Scene.h>

#include <ompl/geometric/PathGeometric.h>

#include <string>
#include <vector>

namespace ctopprm::scene
{
    /// The gates a polyline passes, in the order it first enters them; a gate
    /// entered again right after itself is listed once. Two paths with the
    /// same label are in the same class.
    std::vector<std::string> gateLabel(const std::vector<Eigen::Vector3d> &polyline, const std::vector<Gate> &gates);

    /// gateLabel() of an OMPL path of a scene's space.
    std::vector<std::string> gateLabel(const ompl::geometric::PathGeometric &path, const RobotPosition &position,
                                       const std::vector<Gate> &gates);

    /// A label as one word list, "A1 B2 C1", or "-" for a path through no gate.
    std::string labelText(const std::vector<std::string> &label);
} // namespace ctopprm::scene
