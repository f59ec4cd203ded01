#include <ctopprm/RawPaths.h>

#include <stdexcept>
#include <string>

namespace ctopprm
{
    RawPaths::RawPaths(std::vector<ompl::geometric::PathGeometric> owned) : paths_(std::move(owned)) {}

    RawPaths::RawPaths(std::vector<std::shared_ptr<const ompl::geometric::PathGeometric>> holders, std::size_t count)
        : holders_(std::move(holders)), views_(true)
    {
        paths_.reserve(count);
    }

    void RawPaths::addView(const ompl::base::SpaceInformationPtr &si,
                           const std::vector<const ompl::base::State *> &states)
    {
        if (!views_)
            throw std::invalid_argument(
                "RawPaths::addView: these raw paths own their states; a view needs raw paths made with holders");
        // Growing, the vector would copy its paths and so free the views' states.
        if (paths_.size() == paths_.capacity())
            throw std::invalid_argument("RawPaths::addView: view " + std::to_string(paths_.size() + 1) +
                                        " beyond the room made for " + std::to_string(paths_.capacity()));
        paths_.emplace_back(si);
        // Released, never freed, by releaseViews().
        auto &viewed = paths_.back().getStates();
        viewed.reserve(states.size());
        for (const auto *state : states)
            viewed.push_back(const_cast<ompl::base::State *>(state));
    }

    RawPaths::RawPaths(RawPaths &&other) noexcept
        : paths_(std::move(other.paths_)), holders_(std::move(other.holders_)), views_(other.views_)
    {
        other.paths_.clear();
        other.views_ = false;
    }

    RawPaths &RawPaths::operator=(RawPaths &&other) noexcept
    {
        if (this == &other)
            return *this;
        releaseViews();
        paths_ = std::move(other.paths_);
        holders_ = std::move(other.holders_);
        views_ = other.views_;
        other.paths_.clear();
        other.views_ = false;
        return *this;
    }

    RawPaths::~RawPaths()
    {
        releaseViews();
    }

    void RawPaths::releaseViews()
    {
        if (views_)
            for (auto &path : paths_)
                path.getStates().clear();
        paths_.clear();
        holders_.clear();
        views_ = false;
    }
} // namespace ctopprm
