#include "pipeline/PathSampling.h"

#include "pipeline/StateDistance.h"

#include <algorithm>
#include <cmath>

namespace ctopprm
{
    namespace
    {
        /// std::upper_bound(v.begin(), v.end(), x) - v.begin() for a sorted
        /// \p v, searched from \p hint (< v.size()) on: the samples and
        /// points are mostly asked for in increasing order, a few apart, so a
        /// search starts where the last one ended.
        template <typename T> std::size_t upperBoundFrom(const PerVertex<T> &v, T x, std::size_t hint)
        {
            const auto at = [&](std::size_t i) { return v.begin() + static_cast<std::ptrdiff_t>(i); };
            if (x < v[hint])
                return static_cast<std::size_t>(std::upper_bound(v.begin(), at(hint), x) - v.begin());
            const std::size_t stop = std::min(v.size(), hint + 4);
            std::size_t after = hint;
            while (after < stop && !(x < v[after]))
                ++after;
            if (after == stop && after < v.size())
                after = static_cast<std::size_t>(std::upper_bound(at(after), v.end(), x) - v.begin());
            return after;
        }
    } // namespace

    ArcLengthSamples::ArcLengthSamples(const ompl::geometric::PathGeometric &path, std::size_t count)
        : path_(path), cumulative_(path.getStateCount(), 0.0), count_(count)
    {
        const StateDistance distance(*path.getSpaceInformation());
        for (std::size_t i = 1; i < cumulative_.size(); ++i)
            cumulative_[i] = cumulative_[i - 1] + distance(path.getState(static_cast<unsigned int>(i - 1)),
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
        double at = 0.0;
        const std::size_t segment = segmentOf(k, at);
        const double length = cumulative_[segment + 1] - cumulative_[segment];
        const double t = length > 0.0 ? std::clamp((at - cumulative_[segment]) / length, 0.0, 1.0) : 0.0;
        si->getStateSpace()->interpolate(path_.getState(static_cast<unsigned int>(segment)),
                                         path_.getState(static_cast<unsigned int>(segment + 1)), t, out);
    }

    std::size_t ArcLengthSamples::segmentOf(std::size_t k, double &at) const
    {
        at = cumulative_.back() * static_cast<double>(k) / static_cast<double>(count_ - 1);
        // The last s with cumulative_[s] <= at.
        const std::size_t after = upperBoundFrom(cumulative_, at, segmentHint_);
        segmentHint_ = static_cast<std::size_t>(std::clamp<std::ptrdiff_t>(
            static_cast<std::ptrdiff_t>(after) - 1, 0, static_cast<std::ptrdiff_t>(cumulative_.size()) - 2));
        return segmentHint_;
    }

    std::pair<std::size_t, std::size_t> ArcLengthSamples::onSegment(std::size_t k) const
    {
        if (cumulative_.size() < 2)
            return {0, count_ - 1};
        double at = 0.0;
        const std::size_t segment = segmentOf(k, at);
        const double total = cumulative_.back();
        const double scale = static_cast<double>(count_ - 1);
        // A sample is on the segment when cumulative_[segment] <= at <
        // cumulative_[segment + 1] (the last segment takes the rest), with
        // at computed as segmentOf() computes it: a guess from the
        // segment's ends, then corrected by those comparisons.
        auto position = [&](std::size_t i) { return total * static_cast<double>(i) / scale; };
        // The sample at or before arc length \p length, roughly.
        auto near = [&](double length) {
            return static_cast<std::size_t>(std::max(0.0, std::floor(length / total * scale)));
        };
        std::size_t first = segment == 0 || total <= 0.0 ? 0 : std::min(near(cumulative_[segment]), k);
        while (first > 0 && !(position(first - 1) < cumulative_[segment]))
            --first;
        while (first < k && position(first) < cumulative_[segment])
            ++first;
        std::size_t last = count_ - 1;
        if (segment + 2 < cumulative_.size())
        {
            const double end = cumulative_[segment + 1];
            last = std::clamp(near(end), k, count_ - 1);
            while (last > k && !(position(last) < end))
                --last;
            while (last + 1 < count_ && position(last + 1) < end)
                ++last;
        }
        return {first, last};
    }

    DensePoints::DensePoints(const ompl::geometric::PathGeometric &path, double spacing) : path_(path)
    {
        if (path.getStateCount() == 0)
            return;
        const StateDistance distance(*path.getSpaceInformation());
        first_.reserve(path.getStateCount());
        first_.push_back(0);
        for (unsigned int i = 0; i + 1 < path.getStateCount(); ++i)
        {
            const double pieces = std::max(1.0, std::ceil(distance(path.getState(i), path.getState(i + 1)) / spacing));
            first_.push_back(first_.back() + static_cast<std::size_t>(pieces));
        }
    }

    std::size_t DensePoints::vertexAt(std::size_t k) const
    {
        vertexHint_ = upperBoundFrom(first_, k, vertexHint_) - 1;
        return vertexHint_;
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
