#include "pipeline/StatePool.h"

#include <stdexcept>

namespace ctopprm
{
    StatePool::StatePool(ompl::base::SpaceInformationPtr si) : si_(std::move(si)) {}

    StatePool::~StatePool()
    {
        for (auto *state : free_)
            si_->freeState(state);
    }

    ompl::base::State *StatePool::take()
    {
        if (free_.empty())
        {
            if (!si_)
                throw std::invalid_argument("StatePool::take: a pool without a space information has no states");
            return si_->allocState();
        }
        auto *state = free_.back();
        free_.pop_back();
        return state;
    }

    ompl::base::State *StatePool::copy(const ompl::base::State *state)
    {
        auto *result = take();
        si_->copyState(result, state);
        return result;
    }

    void StatePool::give(ompl::base::State *state)
    {
        free_.push_back(state);
    }

    void StatePool::give(ompl::geometric::PathGeometric &path)
    {
        if (path.getStateCount() == 0)
            return;
        if (!si_ || path.getSpaceInformation()->getStateSpace() != si_->getStateSpace())
            throw std::invalid_argument("StatePool::give: the path's states belong to another space");
        auto &states = path.getStates();
        free_.insert(free_.end(), states.begin(), states.end());
        states.clear();
    }

    void StatePool::assign(ompl::geometric::PathGeometric &path, const ompl::geometric::PathGeometric &source)
    {
        if (&path == &source)
            return;
        give(path);
        path.getStates().reserve(source.getStateCount());
        for (std::size_t i = 0; i < source.getStateCount(); ++i)
            append(path, source.getState(static_cast<unsigned int>(i)));
    }
} // namespace ctopprm
