#include "pipeline/PathSampling.h"

#include <algorithm>
#include <cmath>

namespace ctopprm
{
    ArcLengthSamples::ArcLengthSamples(const ompl::geometric::PathGeometric &path, std::size_t count)
        : path_(path), cumulative_(path.getStateCount(), 0.0), count_(count)
    {
        const auto &si = path.getSpaceInformation();
        for (std::size_t i = 1; i < cumulative_.size(); ++i)
            cumulative_[i] = cumulative_[i - 1] + si->distance(path.getState(static_cast<unsigned int>(i - 1)),
                                                               path.getState(static_cast<unsigned int>(i)));
    }

    void ArcLengthSamples::state(std::size_t k, ompl::base::State *out) const
    {
        const auto &si = path_.getSpaceInformation();
        const std::size_t m = cumulative_.size();
        if (m == 1)
        {
            si->copyState(out, path_.getState(0));
            return;
        }
        const double at = cumulative_.back() * static_cast<double>(k) / static_cast<double>(count_ - 1);
        // The segment [cumulative_[s], cumulative_[s + 1]] that holds it.
        const auto after = std::upper_bound(cumulative_.begin(), cumulative_.end(), at);
        const auto segment = static_cast<std::size_t>(
            std::clamp<std::ptrdiff_t>(after - cumulative_.begin() - 1, 0, static_cast<std::ptrdiff_t>(m) - 2));
        const double length = cumulative_[segment + 1] - cumulative_[segment];
        const double t = length > 0.0 ? std::clamp((at - cumulative_[segment]) / length, 0.0, 1.0) : 0.0;
        si->getStateSpace()->interpolate(path_.getState(static_cast<unsigned int>(segment)),
                                         path_.getState(static_cast<unsigned int>(segment + 1)), t, out);
    }

    DensePoints::DensePoints(const ompl::geometric::PathGeometric &path, double spacing) : path_(path)
    {
        const auto &si = path.getSpaceInformation();
        if (path.getStateCount() == 0)
            return;
        first_.push_back(0);
        for (unsigned int i = 0; i + 1 < path.getStateCount(); ++i)
        {
            const double pieces =
                std::max(1.0, std::ceil(si->distance(path.getState(i), path.getState(i + 1)) / spacing));
            first_.push_back(first_.back() + static_cast<std::size_t>(pieces));
        }
    }

    std::size_t DensePoints::vertexAt(std::size_t k) const
    {
        return static_cast<std::size_t>(std::upper_bound(first_.begin(), first_.end(), k) - first_.begin()) - 1;
    }

    void DensePoints::state(std::size_t k, ompl::base::State *out) const
    {
        const auto &si = path_.getSpaceInformation();
        const auto vertex = vertexAt(k);
        if (first_[vertex] == k)
        {
            si->copyState(out, path_.getState(static_cast<unsigned int>(vertex)));
            return;
        }
        const auto pieces = static_cast<double>(first_[vertex + 1] - first_[vertex]);
        si->getStateSpace()->interpolate(path_.getState(static_cast<unsigned int>(vertex)),
                                         path_.getState(static_cast<unsigned int>(vertex + 1)),
                                         static_cast<double>(k - first_[vertex]) / pieces, out);
    }
} // namespace ctopprm
