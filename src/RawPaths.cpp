#include <ctopprm/RawPaths.h>

#include <stdexcept>
#include <string>

namespace ctopprm
{
    RawPaths::RawPaths(std::vector<ompl::geometric::PathGeometric> owned) : paths_(std::move(owned)) {}

    RawPaths::RawPaths(std::vector<std::shared_ptr<const ompl::geometric::PathGeometric>> holders, std::size_t count)
        : holders_(std::move(holders)), views_(true), room_(count)
    {
        paths_.reserve(count);
    }

    void RawPaths::addView(const ompl::base::SpaceInformationPtr &si,
                           const std::vector<const ompl::base::State *> &states)
    {
        if (!views_)
            throw std::invalid_argument(
                "RawPaths::addView: these raw paths own their states; a view needs raw paths made with holders");
        if (paths_.size() == room_)
            throw std::invalid_argument("RawPaths::addView: view " + std::to_string(room_ + 1) +
                                        " beyond the room made for " + std::to_string(room_));
        paths_.emplace_back(si);
        // Released, never freed, by releaseViews().
        auto &viewed = paths_.back().getStates();
        viewed.reserve(states.size());
        for (const auto *state : states)
            viewed.push_back(const_cast<ompl::base::State *>(state));
    }

    RawPaths::RawPaths(RawPaths &&other) noexcept
        : paths_(std::move(other.paths_)), holders_(std::move(other.holders_)), views_(other.views_), room_(other.room_)
    {
        other.paths_.clear();
        other.views_ = false;
        other.room_ = 0;
    }

    RawPaths &RawPaths::operator=(RawPaths &&other) noexcept
    {
        if (this == &other)
            return *this;
        releaseViews();
        paths_ = std::move(other.paths_);
        holders_ = std::move(other.holders_);
        views_ = other.views_;
        room_ = other.room_;
        other.paths_.clear();
        other.views_ = false;
        other.room_ = 0;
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
        room_ = 0;
    }
} // namespace ctopprm
