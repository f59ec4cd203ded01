#include "pipeline/SharedStatePaths.h"

#include <stdexcept>
#include <string>

namespace ctopprm
{
    SharedStatePaths::~SharedStatePaths()
    {
        // Emptied, the paths free nothing they share.
        for (auto &path : paths_)
            path.getStates().clear();
        for (auto *state : held_)
            pool_.give(state);
    }

    ompl::base::State *SharedStatePaths::hold(const ompl::base::State *state)
    {
        // Room first, so that a copy once made is held.
        if (held_.size() == held_.capacity())
            held_.reserve(2 * held_.size() + 64);
        auto *copy = pool_.copy(state);
        held_.push_back(copy);
        return copy;
    }

    void SharedStatePaths::addView(const ompl::geometric::PathGeometric &path)
    {
        if (paths_.size() == paths_.capacity())
            throw std::invalid_argument("SharedStatePaths::addView: view " + std::to_string(paths_.size() + 1) +
                                        " beyond the room reserved for " + std::to_string(paths_.capacity()));
        paths_.emplace_back(path.getSpaceInformation());
        viewStates(paths_.back(), path);
    }

    void viewStates(ompl::geometric::PathGeometric &view, const ompl::geometric::PathGeometric &path)
    {
        auto &states = view.getStates();
        states.reserve(path.getStateCount());
        for (std::size_t i = 0; i < path.getStateCount(); ++i)
            states.push_back(const_cast<ompl::base::State *>(path.getState(static_cast<unsigned int>(i))));
    }
} // namespace ctopprm
