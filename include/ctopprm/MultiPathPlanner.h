#pragma once

/// \file
/// What ctopprm's multi-path planners share: the solve outline, the query,
/// seeded sampling, the filtering pipeline, the solutions, the settings as
/// OMPL parameters and the statistics.

#include <ctopprm/PathStage.h>
#include <ctopprm/PlannerSettings.h>
#include <ctopprm/PlannerStatistics.h>
#include <ctopprm/RawPaths.h>

#include <ompl/base/Planner.h>
#include <ompl/geometric/PathGeometric.h>

#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace ctopprm
{
    class SeededSampler;
    struct FilterSettings;

    /**
     * \brief Base of the planners that return several topologically distinct
     * paths (CTopPRM and the paper's comparison methods).
     *
     * It owns the one solve outline: read the query, build the planner's
     * roadmap, run the stages that prepare its search, search it for raw
     * paths, then shorten, prune by kappa_s and keep one path per UVD class
     * (Novosad, Penicka and Vonasek, "CTopPRM", IEEE RA-L 2023, Algorithm 1,
     * filterPaths). A derived planner supplies its roadmap and its raw paths.
     *
     * A solve reads one start and one goal (sampled from a
     * GoalSampleableRegion) from the ProblemDefinition, so a new query is
     * taken without clearQuery(). Every returned path goes into the
     * ProblemDefinition as an exact solution, shortest first. When the
     * termination condition fires the paths finished so far are returned; if
     * none is, a roadmap path, if there is one.
     */
    class MultiPathPlanner : public ompl::base::Planner
    {
    public:
        ~MultiPathPlanner() override;

        /// The solve outline above; every stage honours \p ptc.
        ompl::base::PlannerStatus solve(const ompl::base::PlannerTerminationCondition &ptc) final;
        /// Checks the settings; throws ompl::Exception naming the bad one (so
        /// does solve(), for a parameter set after setup(), and for a UVD
        /// resolution finer than a millionth of the space's extent).
        void setup() override;
        void clear() override;
        /// Everything these planners build belongs to one query, so this frees as much as clear().
        void clearQuery() override;

        /// The statistics of the last (or the running) solve.
        const PlannerStatistics &statistics() const { return statistics_; }

        /// Shows \p observer the candidate paths after each stage of every
        /// later solve (the raw paths, then each filtering step), to follow
        /// where a class is lost; an empty function stops it.
        void setPathsObserver(PathsObserver observer) { observer_ = std::move(observer); }

        /// Sets the setting called \p name from its text, parsed strictly;
        /// throws std::invalid_argument naming the setting and the problem.
        virtual void setSetting(const std::string &name, const std::string &value) = 0;
        /// Whether this planner has a setting called \p name.
        virtual bool hasSetting(const std::string &name) const = 0;

    protected:
        /// \p clusters: the planner clusters its roadmap and reports the clustering statistics.
        MultiPathPlanner(const ompl::base::SpaceInformationPtr &si, const std::string &name, bool clusters);

        /// What every stage of a solve reads and reports into.
        struct SolveContext
        {
            const ompl::base::State *start;
            const ompl::base::State *goal;
            SeededSampler &sampler;
            /// Delta d of the UVD check and of shortening, resolved (> 0).
            double uvdResolution;
            const ompl::base::PlannerTerminationCondition &ptc;
            PlannerStatistics &statistics;
        };

        /// Builds the planner's roadmap for the query; true once start and goal are connected.
        virtual bool buildRoadmap(const SolveContext &context) = 0;
        /// The stages between the roadmap and the search (CTopPRM's clustering); none by default.
        virtual void prepareSearch(const SolveContext &context);
        /// The candidate paths, start to goal, before filtering; each motion
        /// between two consecutive states one that passed si->checkMotion
        /// (the filtering's shortenings trust an exact check with its pieces).
        virtual RawPaths findRawPaths(const SolveContext &context) = 0;
        /// The most passes of a solve, the first included. Beyond one, the
        /// solve plans anytime: rounds of growRoadmap() -> prepareSearch() ->
        /// findRawPaths() -> filtering, each merging its classes into the
        /// solutions, while time is left. One by default (the paper's one pass).
        virtual unsigned int passLimit() const;
        /// Grows the roadmap of this solve for another anytime round; false
        /// (the default) when the planner cannot, which ends the rounds.
        virtual bool growRoadmap(const SolveContext &context);
        /// A start-goal path of the roadmap to return when no raw path finishes
        /// filtering in time; none by default (the first raw path then serves).
        virtual std::optional<ompl::geometric::PathGeometric> roadmapPath() const;
        /// Frees what the derived planner built for the last query.
        virtual void releaseRun() = 0;

        /// The settings every multi-path planner has.
        virtual const MultiPathSettings &sharedSettings() const = 0;
        /// Throws std::invalid_argument naming the first bad setting.
        virtual void validateSettings() const = 0;

        /// Registers one setting as an OMPL parameter whose text is parsed
        /// strictly by \p set (which throws std::invalid_argument on bad text).
        void declareSetting(const std::string &name, const std::string &suggestion,
                            std::function<void(const std::string &)> set, std::function<std::string()> get);

    private:
        /// validateSettings(), its error as an ompl::Exception from \p caller.
        void checkSettings(const char *caller) const;
        /// Reads start and goal; the failure status when one is missing or invalid.
        std::optional<ompl::base::PlannerStatus> readQuery(const ompl::base::PlannerTerminationCondition &ptc);
        std::unique_ptr<SeededSampler> makeSampler() const;
        /// uvd_resolution, or the space's validity-checking resolution when it
        /// is 0; throws ompl::Exception when the space's maximum extent holds
        /// more than maxSamplesAcrossSpace of it.
        double resolveUvdResolution() const;
        static constexpr double maxSamplesAcrossSpace = 1e6;
        /// The first pass's distinct paths from \p raw (a roadmap path when none finishes in time).
        std::vector<ompl::geometric::PathGeometric> firstClasses(const RawPaths &raw,
                                                                 std::optional<ompl::geometric::PathGeometric> fallback,
                                                                 double uvdResolution,
                                                                 const ompl::base::PlannerTerminationCondition &ptc);
        /// Anytime rounds while \p ptc allows, merging into \p classes.
        void anytimeRounds(const SolveContext &context, std::vector<ompl::geometric::PathGeometric> &classes);
        FilterSettings filterSettings(double uvdResolution) const;
        /// Reports \p path to the ProblemDefinition's intermediate-solution callback, if it has one.
        void reportNewClass(const ompl::geometric::PathGeometric &path) const;
        /// Puts \p classes into the ProblemDefinition, replacing those of earlier rounds.
        void publish(const std::vector<ompl::geometric::PathGeometric> &classes, bool replace);
        void release();

        ompl::base::State *start_{nullptr};
        ompl::base::State *goal_{nullptr};
        PlannerStatistics statistics_;
        PathsObserver observer_;
    };

    /**
     * \brief A multi-path planner configured by the settings struct \p S (a
     * MultiPathSettings with the planner's own fields and forEachField()).
     * Every field is an OMPL parameter, parsed strictly and range-checked;
     * settings()/setSettings() read and replace them all at once.
     */
    template <typename S> class PlannerWithSettings : public MultiPathPlanner
    {
    public:
        const S &settings() const { return settings_; }
        /// Replaces every setting; throws std::invalid_argument when one is out of range.
        void setSettings(const S &settings)
        {
            settings.validate();
            settings_ = settings;
        }
        void setSetting(const std::string &name, const std::string &value) override
        {
            ctopprm::setSetting(settings_, name, value);
        }
        bool hasSetting(const std::string &name) const override { return ctopprm::hasSetting<S>(name); }

    protected:
        PlannerWithSettings(const ompl::base::SpaceInformationPtr &si, const std::string &name, bool clusters)
            : MultiPathPlanner(si, name, clusters)
        {
            S::forEachField([this](const auto &field) {
                const std::string fieldName = field.name;
                declareSetting(
                    fieldName, field.suggestion,
                    [this, fieldName](const std::string &text) { ctopprm::setSetting(settings_, fieldName, text); },
                    [this, fieldName] { return getSetting(settings_, fieldName); });
            });
        }

        const MultiPathSettings &sharedSettings() const override { return settings_; }
        void validateSettings() const override { settings_.validate(); }

        S settings_;
    };
} // namespace ctopprm
