#pragma once

#include <ompl/base/PlannerTerminationCondition.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/geometric/PathGeometric.h>

#include <vector>

namespace ctopprm
{
    /// States owned together and freed together.
    class StateList
    {
    public:
        explicit StateList(ompl::base::SpaceInformationPtr si) : si_(std::move(si)) {}
        ~StateList();
        StateList(const StateList &) = delete;
        StateList &operator=(const StateList &) = delete;

        ompl::base::State *add();
        const ompl::base::State *operator[](std::size_t i) const { return states_[i]; }
        std::size_t size() const { return states_.size(); }
        const ompl::base::SpaceInformationPtr &spaceInformation() const { return si_; }

    private:
        ompl::base::SpaceInformationPtr si_;
        std::vector<ompl::base::State *> states_;
    };

    /// \p count states at evenly spaced arc-length fractions 0, 1/(count-1), ..., 1
    /// of \p path (the paper's UVD parametrisation). \p count >= 2. When
    /// \p ptc fires it stops, with fewer states in \p out.
    void sampleByArcLength(const ompl::geometric::PathGeometric &path, std::size_t count, StateList &out,
                           const ompl::base::PlannerTerminationCondition &ptc);

    /// \p path with every segment split into pieces no longer than \p spacing;
    /// the original vertices are kept, so each piece lies on a checked motion.
    /// The interior points are not checked: a discrete motion validator may
    /// have passed a motion that grazes an obstacle between its checks, so a
    /// caller that keeps one must check it (the shortening keeps only points
    /// that ended a checked motion). When \p ptc fires it stops, with the
    /// points so far.
    ompl::geometric::PathGeometric densify(const ompl::geometric::PathGeometric &path, double spacing,
                                           const ompl::base::PlannerTerminationCondition &ptc);

    /// Whether \p ptc has fired, asked every \p period calls (a loop of
    /// cheap steps would spend more on the question than on the work).
    class PeriodicCheck
    {
    public:
        PeriodicCheck(const ompl::base::PlannerTerminationCondition &ptc, unsigned int period = 1024)
            : ptc_(ptc), period_(period)
        {}
        bool fired()
        {
            if (++calls_ % period_ == 0)
                fired_ = fired_ || ptc_;
            return fired_;
        }

    private:
        const ompl::base::PlannerTerminationCondition &ptc_;
        unsigned int period_;
        unsigned int calls_{0};
        bool fired_{false};
    };
} // namespace ctopprm
