// CTopPRM on the paper's scenes, through the scene library's OMPL setup:
// the properties a user relies on, for several seeds on every query.

#include <ctopprm/CTopPRM.h>
#include <ctopprm/HullValidator.h>
#include <ctopprm/scene/GateLabeller.h>
#include <ctopprm/scene/SceneLoader.h>
#include <ctopprm/scene/SceneSetup.h>

#include "IndependentClearance.h"
#include "pipeline/CheckCounts.h"
#include "pipeline/Deformation.h"

#include <ompl/base/goals/GoalState.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>

#include <gtest/gtest.h>

#include <algorithm>
#include <cstring>
#include <optional>
#include <set>

using namespace ctopprm;
namespace og = ompl::geometric;

namespace
{
    std::string scenePath(const std::string &name)
    {
        return std::string(CTOPPRM_SCENES_DIR) + "/" + name + ".yaml";
    }

    struct Outcome
    {
        std::vector<og::PathGeometric> paths;
        std::vector<std::string> labels;
        double kappaS{};
    };

    /// A motion validator's answers and certificates, but never saying its
    /// motion check is exact: the planner then asks every motion it needs.
    class NotSaidExact : public ompl::base::MotionValidator, public HullValidator
    {
    public:
        NotSaidExact(const ompl::base::SpaceInformationPtr &si, ompl::base::MotionValidatorPtr inner)
            : ompl::base::MotionValidator(si)
            , inner_(std::move(inner))
            , hulls_(dynamic_cast<const HullValidator &>(*inner_))
        {}
        bool checkMotion(const ompl::base::State *s1, const ompl::base::State *s2) const override
        {
            return inner_->checkMotion(s1, s2);
        }
        bool checkMotion(const ompl::base::State *s1, const ompl::base::State *s2,
                         std::pair<ompl::base::State *, double> &lastValid) const override
        {
            return inner_->checkMotion(s1, s2, lastValid);
        }
        bool checkHull(const ompl::base::State *const *states, std::size_t count) const override
        {
            return hulls_.checkHull(states, count);
        }

    private:
        ompl::base::MotionValidatorPtr inner_;
        const HullValidator &hulls_;
    };

    Outcome plan(const scene::Scene &scene, const scene::Query &query, unsigned int seed, double kappaS = 0.0,
                 std::optional<scene::MotionCheck> motionCheck = std::nullopt, bool sayExact = true)
    {
        auto ss = scene::makeSimpleSetup(scene, query, motionCheck.value_or(scene.motionCheck));
        if (!sayExact)
        {
            const auto &si = ss->getSpaceInformation();
            si->setMotionValidator(std::make_shared<NotSaidExact>(si, si->getMotionValidator()));
        }
        auto planner = std::make_shared<CTopPRM>(ss->getSpaceInformation());
        CTopPRMSettings settings;
        setKnownSettings(settings, query.settings);
        settings.seed = seed;
        if (kappaS > 0.0)
            settings.kappaS = kappaS;
        planner->setSettings(settings);
        ss->setPlanner(planner);
        EXPECT_EQ(ss->solve(30.0), ompl::base::PlannerStatus::EXACT_SOLUTION) << scene.name << " " << query.name;
        Outcome out;
        out.kappaS = settings.kappaS;
        const scene::RobotPosition position = scene.robotPosition();
        for (const auto &s : ss->getProblemDefinition()->getSolutions())
        {
            out.paths.push_back(*s.path_->as<og::PathGeometric>());
            out.labels.push_back(scene::labelText(scene::gateLabel(out.paths.back(), position, scene.gates)));
        }
        return out;
    }

    void expectUsableDistinctPaths(const scene::Scene &scene, const scene::Query &query, const Outcome &out,
                                   double resolution)
    {
        ASSERT_FALSE(out.paths.empty());
        const scene::RobotPosition position = scene.robotPosition();
        const auto never = ompl::base::plannerNonTerminatingCondition();
        for (std::size_t i = 0; i < out.paths.size(); ++i)
        {
            const auto &p = out.paths[i];
            EXPECT_TRUE(p.check()) << scene.name << " path " << i;
            EXPECT_GE(scene::testing::pathClearance(scene, p), scene.robotRadius - 1e-3) << scene.name << " path " << i;
            EXPECT_TRUE(position(p.getState(0)).isApprox(query.start));
            EXPECT_TRUE(position(p.getState(static_cast<unsigned int>(p.getStateCount() - 1))).isApprox(query.goal));
            EXPECT_LE(p.length(), out.kappaS * out.paths.front().length() + 1e-9);
            if (i > 0)
                EXPECT_LE(out.paths[i - 1].length(), p.length());
            for (std::size_t j = 0; j < i; ++j)
                EXPECT_EQ(uvdDeformable(p, out.paths[j], resolution, never), false)
                    << scene.name << " paths " << j << " and " << i;
        }
    }
} // namespace

TEST(ScenePlanning, EveryQueryGivesValidDistinctSortedPaths)
{
    for (const auto *name : {"windows-0-2-0", "windows-0-3-0", "windows-1-2-0", "windows-1-2-1", "windows-1-3-0",
                             "windows-1-3-1", "windows-1s-2-1s", "windows-1s-3-1s", "poles", "building"})
    {
        const auto scene = scene::loadScene(scenePath(name));
        for (const auto &query : scene.queries)
            for (unsigned int seed = 1; seed <= 3; ++seed)
            {
                SCOPED_TRACE(std::string(name) + " " + query.name + " seed " + std::to_string(seed));
                const auto out = plan(scene, query, seed);
                expectUsableDistinctPaths(scene, query, out, scene.resolution);
                if (!scene.gates.empty())
                {
                    const std::set<std::string> labels(out.labels.begin(), out.labels.end());
                    EXPECT_EQ(labels.size(), out.labels.size()) << "two paths through the same windows";
                }
            }
    }
}

TEST(ScenePlanning, DiscreteMotionCheckKeepsEveryPathARobotRadiusFromEveryObstacle)
{
    // The discrete validator checks every resolution metres; inflated, no
    // path may come closer to an obstacle than the robot radius (1 mm slack
    // for the oracle's sampling), as with the exact swept sphere.
    for (const auto *name : {"windows-1-3-1", "windows-1s-3-1s", "poles", "building"})
    {
        const auto scene = scene::loadScene(scenePath(name));
        for (const auto &query : scene.queries)
            for (unsigned int seed = 1; seed <= 2; ++seed)
            {
                SCOPED_TRACE(std::string(name) + " " + query.name + " seed " + std::to_string(seed));
                const auto out = plan(scene, query, seed, 0.0, scene::MotionCheck::Discrete);
                expectUsableDistinctPaths(scene, query, out, scene.resolution);
            }
    }
}

TEST(ScenePlanning, AnExactMotionCheckChangesTheChecksNotThePaths)
{
    // The swept-sphere check says it is exact, so the shortenings do not ask
    // it again for pieces of motions it passed: the same paths, state for
    // state, with fewer motion checks than when it does not say so.
    for (const auto *name : {"windows-1-3-1", "poles", "building"})
    {
        const auto scene = scene::loadScene(scenePath(name));
        ASSERT_EQ(scene.motionCheck, scene::MotionCheck::SweptSphere);
        for (const auto &query : scene.queries)
        {
            SCOPED_TRACE(std::string(name) + " " + query.name);
            const auto before = threadCheckCounts().motions;
            const auto trusted = plan(scene, query, 1);
            const auto middle = threadCheckCounts().motions;
            const auto asked = plan(scene, query, 1, 0.0, std::nullopt, false);
            const auto after = threadCheckCounts().motions;
            ASSERT_EQ(trusted.paths.size(), asked.paths.size());
            for (std::size_t i = 0; i < trusted.paths.size(); ++i)
            {
                const auto &a = trusted.paths[i];
                const auto &b = asked.paths[i];
                ASSERT_EQ(a.getStateCount(), b.getStateCount()) << "path " << i;
                const unsigned int dimension = a.getSpaceInformation()->getStateDimension();
                for (unsigned int k = 0; k < a.getStateCount(); ++k)
                    for (unsigned int d = 0; d < dimension; ++d)
                        EXPECT_EQ(a.getState(k)->as<ompl::base::RealVectorStateSpace::StateType>()->values[d],
                                  b.getState(k)->as<ompl::base::RealVectorStateSpace::StateType>()->values[d])
                            << "path " << i << " state " << k;
            }
            EXPECT_LT(middle - before, after - middle);
        }
    }
}

TEST(ScenePlanning, FindsEveryWindowsClassInRepeatedRuns)
{
    // kappa_s admits every ground-truth class (1-3-0's third class is 1.49x
    // the first, 1s-3-1s's 1.72x): the released 1.4 on 1-3-0 prunes them by
    // design. Each class must turn up in at least 3 of 8 runs; the paper-table
    // benchmark measures the rates over 100 runs.
    const int runs = 8;
    for (const auto *map : {"0-2-0", "0-3-0", "1-2-0", "1-2-1", "1-3-0", "1-3-1", "1s-2-1s", "1s-3-1s"})
    {
        const auto scene = scene::loadScene(scenePath(std::string("windows-") + map));
        const auto walls = static_cast<std::size_t>(std::count(map, map + std::strlen(map), '-') + 1 -
                                                    std::count(map, map + std::strlen(map), '0'));
        std::map<std::string, int> found;
        for (unsigned int seed = 1; seed <= runs; ++seed)
            for (const auto &label : plan(scene, scene.defaultQuery(), seed, 1.8).labels)
                // A generous kappa_s also admits paths that cross a wall three
                // times; they are distinct, but not one of the map's classes.
                if (static_cast<std::size_t>(std::count(label.begin(), label.end(), ' ') + 1) == walls)
                    ++found[label];
        EXPECT_EQ(found.size(), scene.classes.size()) << map;
        for (const auto &label : scene.classes)
            EXPECT_EQ(found.count(label), 1u) << map << " never found " << label;
        for (const auto &[label, count] : found)
            EXPECT_GE(count, 3) << map << " class " << label << " found in " << count << " of " << runs;
    }
}
