#pragma once

// Tiny planar worlds for the unit tests: a rectangle of free space with
// axis-aligned rectangular obstacles, checked by a lambda and OMPL's own
// discrete motion validator (so the stages are tested on OMPL's interfaces,
// not on ctopprm's FCL model).

#include <ctopprm/HullValidator.h>

#include <ompl/base/DiscreteMotionValidator.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/geometric/SimpleSetup.h>

#include <algorithm>
#include <stdexcept>
#include <utility>
#include <vector>

namespace ctopprm::test
{
    struct Rect
    {
        double x0, y0, x1, y1;
        bool contains(double x, double y) const { return x >= x0 && x <= x1 && y >= y0 && y <= y1; }
    };

    /// [0, width] x [0, height] with rectangular obstacles, in \p space (an
    /// R^2 space of OMPL's when none is given).
    inline ompl::base::SpaceInformationPtr planarWorld(double width, double height, std::vector<Rect> obstacles,
                                                       double resolution = 0.01,
                                                       std::shared_ptr<ompl::base::RealVectorStateSpace> space = {})
    {
        if (!space)
            space = std::make_shared<ompl::base::RealVectorStateSpace>(2);
        ompl::base::RealVectorBounds bounds(2);
        bounds.setLow(0, 0.0);
        bounds.setHigh(0, width);
        bounds.setLow(1, 0.0);
        bounds.setHigh(1, height);
        space->setBounds(bounds);
        auto si = std::make_shared<ompl::base::SpaceInformation>(space);
        // A raw pointer: the checker is owned by si, and a shared one would keep si alive forever.
        const ompl::base::SpaceInformation *raw = si.get();
        si->setStateValidityChecker([raw, obstacles](const ompl::base::State *s) {
            const auto *v = s->as<ompl::base::RealVectorStateSpace::StateType>();
            if (!raw->satisfiesBounds(s))
                return false;
            for (const auto &r : obstacles)
                if (r.contains(v->values[0], v->values[1]))
                    return false;
            return true;
        });
        si->setStateValidityCheckingResolution(resolution / space->getMaximumExtent());
        si->setup();
        return si;
    }

    inline ompl::geometric::PathGeometric polyline(const ompl::base::SpaceInformationPtr &si,
                                                   const std::vector<std::pair<double, double>> &points)
    {
        ompl::geometric::PathGeometric path(si);
        ompl::base::State *s = si->allocState();
        for (const auto &[x, y] : points)
        {
            s->as<ompl::base::RealVectorStateSpace::StateType>()->values[0] = x;
            s->as<ompl::base::RealVectorStateSpace::StateType>()->values[1] = y;
            path.append(s);
        }
        si->freeState(s);
        return path;
    }

    //  y
    //  6 +------------------------------+
    //    |                              |
    //  4 |        +-------------+       |   one block between start and
    //    S        |      X      |       G   goal: two ways, above and below
    //  2 |        +-------------+       |
    //    |                              |
    //  0 +------------------------------+ x
    //    0        3             7      10
    /// The block world as an OMPL problem, without a planner.
    inline ompl::geometric::SimpleSetupPtr blockProblem()
    {
        auto ss = std::make_shared<ompl::geometric::SimpleSetup>(planarWorld(10, 6, {{3, 2, 7, 4}}, 0.02));
        const auto ends = polyline(ss->getSpaceInformation(), {{0.5, 3}, {9.5, 3}});
        ompl::base::ScopedState<> start(ss->getStateSpace(), ends.getState(0));
        ompl::base::ScopedState<> goal(ss->getStateSpace(), ends.getState(1));
        ss->setStartAndGoalStates(start, goal);
        return ss;
    }

    //  y
    // 16 +--------------------------------------+
    //    |                                  G   |   two walls with tunnels:
    // 11 |##| |#######################| |#######|   the upper has a second
    //    |  |_|                      (|_|)      |   tunnel when asked
    //  6 |############################| |#######|
    //    |   S                                  |
    //  0 +--------------------------------------+ x
    //    0  1 3.4                   15 17.4     20
    /// The walls world: x in [0, 20], y in [0, 16]; the lower wall's tunnel
    /// is x in (15, 17.4), the upper wall's x in (1, 3.4) and, with
    /// \p secondUpperTunnel, x in (16, 18.4).
    inline ompl::base::SpaceInformationPtr tunnelWalls(bool secondUpperTunnel)
    {
        std::vector<Rect> walls{{0, 6, 15, 7.5}, {17.4, 6, 20, 7.5}, {0, 11, 1, 12.5}};
        if (secondUpperTunnel)
        {
            walls.push_back({3.4, 11, 16, 12.5});
            walls.push_back({18.4, 11, 20, 12.5});
        }
        else
            walls.push_back({3.4, 11, 20, 12.5});
        return planarWorld(20, 16, walls, 0.001);
    }

    /// One state at (x, y) of a planar world; the caller frees it.
    inline ompl::base::State *point(const ompl::base::SpaceInformationPtr &si, double x, double y)
    {
        ompl::base::State *s = si->allocState();
        s->as<ompl::base::RealVectorStateSpace::StateType>()->values[0] = x;
        s->as<ompl::base::RealVectorStateSpace::StateType>()->values[1] = y;
        return s;
    }

    inline std::pair<double, double> xy(const ompl::base::State *s)
    {
        const auto *v = s->as<ompl::base::RealVectorStateSpace::StateType>();
        return {v->values[0], v->values[1]};
    }

    /// OMPL's discrete motion check among rectangles, and hulls certified
    /// when their bounding box is within the bounds and meets no rectangle:
    /// every state of such a hull is valid, so every motion in it passes.
    class RectangleHullValidator : public ompl::base::DiscreteMotionValidator, public HullValidator
    {
    public:
        RectangleHullValidator(const ompl::base::SpaceInformationPtr &si, std::vector<Rect> rectangles)
            : ompl::base::DiscreteMotionValidator(si), rectangles_(std::move(rectangles))
        {}

        bool checkHull(const ompl::base::State *const *states, std::size_t count) const override
        {
            Rect box{1e9, 1e9, -1e9, -1e9};
            for (std::size_t i = 0; i < count; ++i)
            {
                if (!si_->satisfiesBounds(states[i]))
                    return false;
                const auto [x, y] = xy(states[i]);
                box = {std::min(box.x0, x), std::min(box.y0, y), std::max(box.x1, x), std::max(box.y1, y)};
            }
            for (const auto &r : rectangles_)
                if (box.x0 <= r.x1 && box.x1 >= r.x0 && box.y0 <= r.y1 && box.y1 >= r.y0)
                    return false;
            return true;
        }

    protected:
        const std::vector<Rect> &rectangles() const { return rectangles_; }

    private:
        std::vector<Rect> rectangles_;
    };

    /// RectangleHullValidator with an exact motion check: a segment is free
    /// when both ends are within the bounds and it meets no rectangle
    /// (clipped against each, Liang-Barsky). It says it checks motions
    /// exactly only when \p declaresExact, so that a test can compare.
    class ExactRectangleValidator : public RectangleHullValidator
    {
    public:
        ExactRectangleValidator(const ompl::base::SpaceInformationPtr &si, std::vector<Rect> rectangles,
                                bool declaresExact)
            : RectangleHullValidator(si, std::move(rectangles)), declaresExact_(declaresExact)
        {}

        bool checkMotion(const ompl::base::State *s1, const ompl::base::State *s2) const override
        {
            if (!si_->satisfiesBounds(s1) || !si_->satisfiesBounds(s2))
                return false;
            const auto [ax, ay] = xy(s1);
            const auto [bx, by] = xy(s2);
            for (const auto &r : rectangles())
            {
                double low = 0.0;
                double high = 1.0;
                auto clip = [&](double from, double delta, double min, double max) {
                    if (delta == 0.0)
                        return from >= min && from <= max;
                    double t0 = (min - from) / delta;
                    double t1 = (max - from) / delta;
                    if (t0 > t1)
                        std::swap(t0, t1);
                    low = std::max(low, t0);
                    high = std::min(high, t1);
                    return low <= high;
                };
                if (clip(ax, bx - ax, r.x0, r.x1) && clip(ay, by - ay, r.y0, r.y1))
                    return false;
            }
            return true;
        }

        bool checksMotionsExactly() const override { return declaresExact_; }

    private:
        bool declaresExact_;
    };

    /// The discrete check that throws from its \p limit-th motion on, as a
    /// user's validator may in the middle of a stage.
    class ThrowingMotionValidator : public ompl::base::DiscreteMotionValidator
    {
    public:
        ThrowingMotionValidator(const ompl::base::SpaceInformationPtr &si, int limit)
            : ompl::base::DiscreteMotionValidator(si), left_(limit)
        {}

        bool checkMotion(const ompl::base::State *s1, const ompl::base::State *s2) const override
        {
            if (--left_ <= 0)
                throw std::runtime_error("ThrowingMotionValidator: the motion check failed");
            return ompl::base::DiscreteMotionValidator::checkMotion(s1, s2);
        }

    private:
        mutable int left_;
    };
} // namespace ctopprm::test
