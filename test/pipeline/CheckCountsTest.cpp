#include "pipeline/CheckCounts.h"

#include "TestWorlds.h"

#include <gtest/gtest.h>

#include <ompl/base/DiscreteMotionValidator.h>

#include <memory>

using ctopprm::hullValidatorOf;
using ctopprm::test::RectangleHullValidator;

TEST(CheckCounts, FindsTheHullValidatorOfTheValidatorSetNow)
{
    // The lookup is remembered, so each replacement must be seen: a
    // validator that is one, one that is not, and one made after the first
    // was freed (possibly at its address).
    const auto si = ctopprm::test::planarWorld(5, 4, {});
    auto hulls = std::make_shared<RectangleHullValidator>(si, std::vector<ctopprm::test::Rect>{});
    si->setMotionValidator(hulls);
    EXPECT_EQ(hullValidatorOf(*si), hulls.get());
    EXPECT_EQ(hullValidatorOf(*si), hulls.get());
    si->setMotionValidator(std::make_shared<ompl::base::DiscreteMotionValidator>(si));
    hulls.reset();
    EXPECT_EQ(hullValidatorOf(*si), nullptr);
    for (int k = 0; k < 3; ++k)
    {
        auto next = std::make_shared<RectangleHullValidator>(si, std::vector<ctopprm::test::Rect>{});
        si->setMotionValidator(next);
        EXPECT_EQ(hullValidatorOf(*si), next.get());
        si->setMotionValidator(std::make_shared<ompl::base::DiscreteMotionValidator>(si));
        next.reset();
        EXPECT_EQ(hullValidatorOf(*si), nullptr);
    }
}
