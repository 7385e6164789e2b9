// The leg layout and the gait family (SPEC §1, §12): the one type every part asks about legs.

#include <gtest/gtest.h>

#include <cmath>

#include "circular.h"
#include "gaitspec.h"
#include "leglayout.h"

using namespace gaitlab;

TEST(LegLayout, SixLegsAreTheThesisTable)
{
    const LegLayout legs = LegLayout::hexapod();
    ASSERT_EQ(legs.count(), 6);
    // L1 R1 L3 R3 L2 R2: front, hind, middle pairs; odd legs left.
    const int rank[6] = {2, 2, 0, 0, 1, 1};
    const char *names[6] = {"front left", "front right", "hind left",
                            "hind right", "middle left", "middle right"};
    const char *shortNames[6] = {"L1", "R1", "L3", "R3", "L2", "R2"};
    for (int leg = 0; leg < 6; ++leg) {
        EXPECT_EQ(legs.rank(leg), rank[leg]) << leg;
        EXPECT_EQ(legs.isLeft(leg), leg % 2 == 0) << leg;
        EXPECT_EQ(legs.name(leg), names[leg]);
        EXPECT_EQ(legs.shortName(leg), shortNames[leg]);
        EXPECT_EQ(legs.contralateral(legs.contralateral(leg)), leg);
        EXPECT_EQ(legs.rank(legs.contralateral(leg)), legs.rank(leg));
    }
    EXPECT_EQ(legs.reference(), 3);  // leg 4, hind right
    EXPECT_EQ(legs.hubRank(), 1);    // the middle leg
    EXPECT_EQ(legs.posterior(4), 2); // middle left -> hind left
    EXPECT_EQ(legs.anterior(4), 0);  // middle left -> front left
    EXPECT_EQ(legs.posterior(2), -1);
    EXPECT_EQ(legs.anterior(0), -1);
}

TEST(LegLayout, OctopodNumbersMiddlePairsFromFrontToHind)
{
    const LegLayout legs = LegLayout::symmetric(4);
    ASSERT_EQ(legs.count(), 8);
    const int rank[8] = {3, 3, 0, 0, 2, 2, 1, 1};
    for (int leg = 0; leg < 8; ++leg)
        EXPECT_EQ(legs.rank(leg), rank[leg]) << leg;
    EXPECT_EQ(legs.shortName(0), "L1");
    EXPECT_EQ(legs.shortName(3), "R4");
    EXPECT_EQ(legs.shortName(6), "L3");
    EXPECT_EQ(legs.hubRank(), 2);
    EXPECT_EQ(legs.legAt(Side::Right, 1), 7);
    EXPECT_EQ(legs.bodyName(), "octopod");
}

TEST(LegLayout, QuadrupedHasFrontAndHindOnly)
{
    const LegLayout legs = LegLayout::symmetric(2);
    ASSERT_EQ(legs.count(), 4);
    EXPECT_EQ(legs.rank(0), 1);
    EXPECT_EQ(legs.rank(3), 0);
    EXPECT_EQ(legs.hubRank(), 1); // the front leg: the hind keeps -dphi from it
    EXPECT_EQ(legs.anterior(3), 1);
}

TEST(LegLayout, OnlyFourSixOrEightLegs)
{
    for (int legs = 0; legs <= 10; ++legs)
        EXPECT_EQ(LegLayout::validLegCount(legs), legs == 4 || legs == 6 || legs == 8) << legs;
}

TEST(LegLayout, ReferenceMovesToTheNextWorkingLeg)
{
    const LegLayout legs = LegLayout::hexapod();
    LegMask failed;
    failed.set(3);                        // hind right
    EXPECT_EQ(legs.reference(failed), 2); // hind left
    failed.set(2);
    EXPECT_EQ(legs.reference(failed), 5); // middle right
    EXPECT_EQ(legs.reference(legs.all()), -1);
}

TEST(GaitSpec, SixLegsAtThetaPiAreTable5)
{
    const LegLayout legs = LegLayout::hexapod();
    for (double dphi : {kPi / 3.0, 2.0 * kPi / 3.0, kPi, 0.7}) {
        const auto phase = targetPhases(legs, {dphi, kPi});
        // Right side: hind 0, middle dphi, front 2 dphi; left = right + pi.
        EXPECT_EQ(phase[3], 0.0);
        EXPECT_EQ(phase[5], wrapTwoPi(dphi));
        EXPECT_EQ(phase[1], wrapTwoPi(2.0 * dphi));
        for (int right : {1, 3, 5})
            EXPECT_NEAR(std::fabs(circularDifference(phase[right - 1] - phase[right])), kPi, 1e-12);
    }
}

TEST(GaitSpec, ThetaShiftsTheLeftSide)
{
    for (int pairs = 2; pairs <= 4; ++pairs) {
        const LegLayout legs = LegLayout::symmetric(pairs);
        const GaitSpec gait{2.5, 2.0};
        const auto phase = targetPhases(legs, gait);
        for (int leg = 0; leg < legs.count(); ++leg) {
            const double expected =
                wrapTwoPi(legs.rank(leg) * gait.dphi + (legs.isLeft(leg) ? gait.theta : 0.0));
            EXPECT_DOUBLE_EQ(phase[leg], expected) << pairs << " pairs, leg " << leg;
        }
    }
}

TEST(GaitSpec, NamedGaitsFitTheirBodies)
{
    const LegLayout four = LegLayout::symmetric(2), six = LegLayout::hexapod(),
                    eight = LegLayout::symmetric(4);
    EXPECT_EQ(findGait(six, "ripple")->theta, 4.0 * kPi / 3.0);
    EXPECT_EQ(findGait(six, "tripod")->dphi, kPi);
    EXPECT_EQ(findGait(six, "wave")->dphi, kPi / 3.0); // the thesis's value, bit for bit
    EXPECT_EQ(findGait(four, "bound")->theta, 0.0);
    EXPECT_EQ(findGait(four, "walk")->dphi, kPi / 2.0);
    EXPECT_EQ(findGait(eight, "wave")->dphi, kPi / 4.0);
    EXPECT_FALSE(findGait(six, "bound"));
    EXPECT_FALSE(findGait(eight, "tripod"));
    EXPECT_TRUE(isGaitName("bound"));
    EXPECT_FALSE(isGaitName("gallop"));
    EXPECT_EQ(gaitName(six, {kPi, kPi}), "tripod");
    EXPECT_EQ(gaitName(four, {kPi, kPi}), "trot");
    EXPECT_EQ(gaitName(eight, {kPi, kPi}), "alternating");
}

TEST(GaitSpec, ThetaRange)
{
    EXPECT_FALSE(validateTheta(0.0));
    EXPECT_FALSE(validateTheta(kPi));
    EXPECT_TRUE(validateTheta(kTwoPi));
    EXPECT_TRUE(validateTheta(-0.1));
    EXPECT_TRUE(validateTheta(std::nan("")));
}
