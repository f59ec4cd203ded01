#include "pipeline/StateArena.h"

#include "pipeline/StateDistance.h"

#include <algorithm>
#include <memory>
#include <new>

namespace ctopprm
{
    StateArena::StateArena(ompl::base::SpaceInformationPtr si)
        : si_(std::move(si)), dimension_(isPlainRealVectorSpace(*si_->getStateSpace()) ? si_->getStateDimension() : 0)
    {}

    StateArena::~StateArena()
    {
        for (ompl::base::State *state : clones_)
            si_->freeState(state);
        std::allocator<VectorState> allocator;
        for (Block &block : blocks_)
        {
            std::destroy_n(block.states, block.size);
            allocator.deallocate(block.states, block.capacity);
        }
    }

    void StateArena::addBlock(std::size_t capacity)
    {
        // Room in the list first, so that nothing leaks when an allocation fails.
        blocks_.reserve(blocks_.size() + 1);
        std::unique_ptr<double[]> coordinates(new double[capacity * dimension_]);
        VectorState *states = std::allocator<VectorState>().allocate(capacity);
        blocks_.push_back({states, std::move(coordinates), 0, capacity});
    }

    void StateArena::reserve(std::size_t count)
    {
        if (dimension_ == 0)
        {
            clones_.reserve(clones_.size() + count);
            return;
        }
        const std::size_t room = blocks_.empty() ? 0 : blocks_.back().capacity - blocks_.back().size;
        if (room < count)
            addBlock(count);
    }

    ompl::base::State *StateArena::copy(const ompl::base::State *state)
    {
        if (dimension_ == 0)
        {
            clones_.push_back(si_->cloneState(state));
            return clones_.back();
        }
        if (blocks_.empty() || blocks_.back().size == blocks_.back().capacity)
            addBlock(std::max<std::size_t>(64, blocks_.empty() ? 0 : 2 * blocks_.back().capacity));
        Block &block = blocks_.back();
        auto *copy = new (block.states + block.size) VectorState;
        copy->values = &block.coordinates[block.size * dimension_];
        const double *values = state->as<VectorState>()->values;
        std::copy(values, values + dimension_, copy->values);
        ++block.size;
        return copy;
    }
} // namespace ctopprm
