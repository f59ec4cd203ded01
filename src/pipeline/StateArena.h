#pragma once

#include <ompl/base/SpaceInformation.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>

#include <cstddef>
#include <memory>
#include <vector>

namespace ctopprm
{
    /// Copies of states that live as long as the arena: a roadmap's
    /// vertices, the filtering's kept profiles. In OMPL's R^n space (the class itself) they are made a block
    /// at a time, coordinates side by side: a state from
    /// SpaceInformation::cloneState() is two allocations and two frees, a
    /// thousand a windows roadmap, and its coordinates lie wherever the heap
    /// put them. Any other space's states are the space's own clones. The
    /// states never move, and are freed with the arena, never one by one.
    class StateArena
    {
    public:
        explicit StateArena(ompl::base::SpaceInformationPtr si);
        ~StateArena();
        StateArena(const StateArena &) = delete;
        StateArena &operator=(const StateArena &) = delete;

        /// Room for \p count more states in one block.
        void reserve(std::size_t count);
        /// A copy of \p state, owned by the arena.
        ompl::base::State *copy(const ompl::base::State *state);

    private:
        using VectorState = ompl::base::RealVectorStateSpace::StateType;

        /// Storage for capacity states, the first size of them made. Neither
        /// array is filled ahead: a large roadmap's pages are touched a vertex
        /// at a time (Roadmap::reserve()).
        struct Block
        {
            VectorState *states;
            std::unique_ptr<double[]> coordinates;
            std::size_t size;
            std::size_t capacity;
        };

        void addBlock(std::size_t capacity);

        ompl::base::SpaceInformationPtr si_;
        unsigned int dimension_; ///< of the R^n space; 0 for any other
        std::vector<Block> blocks_;
        std::vector<ompl::base::State *> clones_; ///< any other space's states
    };
} // namespace ctopprm
