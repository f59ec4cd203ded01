#include <ctopprm/scene/GateLabeller.h>

#include <algorithm>
#include <limits>
#include <optional>

namespace ctopprm::scene
{
    namespace
    {
        /// Parameter in [0, 1] where segment a-b enters \p box, if it meets it (slab method).
        std::optional<double> entry(const Eigen::Vector3d &a, const Eigen::Vector3d &b, const AlignedBox &box)
        {
            double lo = 0.0;
            double hi = 1.0;
            const Eigen::Vector3d d = b - a;
            for (int i = 0; i < 3; ++i)
            {
                if (std::abs(d[i]) < 1e-15)
                {
                    if (a[i] < box.min[i] || a[i] > box.max[i])
                        return std::nullopt;
                    continue;
                }
                double t0 = (box.min[i] - a[i]) / d[i];
                double t1 = (box.max[i] - a[i]) / d[i];
                if (t0 > t1)
                    std::swap(t0, t1);
                lo = std::max(lo, t0);
                hi = std::min(hi, t1);
                if (lo > hi)
                    return std::nullopt;
            }
            return lo;
        }
    } // namespace

    std::vector<std::string> gateLabel(const std::vector<Eigen::Vector3d> &polyline, const std::vector<Gate> &gates)
    {
        std::vector<std::string> label;
        auto add = [&](const std::string &name) {
            if (label.empty() || label.back() != name)
                label.push_back(name);
        };
        if (polyline.size() == 1)
            for (const auto &g : gates)
                if (g.region.contains(polyline.front()))
                    add(g.name);
        for (std::size_t i = 0; i + 1 < polyline.size(); ++i)
        {
            std::vector<std::pair<double, std::size_t>> hits;
            for (std::size_t g = 0; g < gates.size(); ++g)
                if (const auto t = entry(polyline[i], polyline[i + 1], gates[g].region))
                    hits.emplace_back(*t, g);
            std::sort(hits.begin(), hits.end());
            for (const auto &hit : hits)
                add(gates[hit.second].name);
        }
        return label;
    }

    std::vector<std::string> gateLabel(const ompl::geometric::PathGeometric &path, const RobotPosition &position,
                                       const std::vector<Gate> &gates)
    {
        std::vector<Eigen::Vector3d> points;
        for (std::size_t i = 0; i < path.getStateCount(); ++i)
            points.push_back(position(path.getState(static_cast<unsigned int>(i))));
        return gateLabel(points, gates);
    }

    std::string labelText(const std::vector<std::string> &label)
    {
        if (label.empty())
            return "-";
        std::string text;
        for (const auto &g : label)
            text += (text.empty() ? "" : " ") + g;
        return text;
    }
} // namespace ctopprm::scene
