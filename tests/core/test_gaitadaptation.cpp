// The gait generator meets a lost leg (SPEC §12): the fastest statically stable gait for the
// legs that are left, judged on the nominal foot positions, and the walk that follows.

#include <gtest/gtest.h>

#include "gaitadaptation.h"
#include "hexapodwalk.h"
#include "learner.h"

using namespace gaitlab;

namespace {

LegMask legs(std::initializer_list<int> numbers)
{
    LegMask mask;
    for (int n : numbers)
        mask.set(static_cast<std::size_t>(n - 1));
    return mask;
}

} // namespace

TEST(NominalStability, TheIntactTripodStandsAndLosingALegTipsIt)
{
    const HexapodConfig robot;
    const GaitSpec tripod{kPi, kPi};
    EXPECT_GT(nominalStabilityMargin(robot, tripod, {}), kRequiredMargin);
    // With a leg of a tripod gone, its two partners stand alone half of the cycle: a line.
    EXPECT_LT(nominalStabilityMargin(robot, tripod, legs({5})), 0.0);
    // The wave keeps five feet down: stable for six legs.
    EXPECT_GT(nominalStabilityMargin(robot, {kPi / 3.0, kPi}, {}), 0.02);
}

TEST(GaitAdaptation, IntactBodiesKeepTheFastestStableGait)
{
    for (int pairs = 3; pairs <= 4; ++pairs) {
        const HexapodConfig robot = HexapodConfig::forLegs(LegLayout::symmetric(pairs));
        const GaitChoice choice = chooseStableGait(robot, {}, {kPi / 3.0, kPi});
        EXPECT_TRUE(choice.stable) << pairs;
        EXPECT_EQ(choice.gait.dphi, kPi) << pairs; // the alternating gait: the fastest
        for (double shift : choice.footShift)
            EXPECT_EQ(shift, 0.0);
    }
    // A trot stands on a diagonal: never statically stable. A stable quadruped gait has at
    // most one foot in the air.
    const HexapodConfig quadruped = HexapodConfig::forLegs(LegLayout::symmetric(2));
    EXPECT_LT(nominalStabilityMargin(quadruped, {kPi, kPi}, {}), 0.0);
    const GaitChoice choice = chooseStableGait(quadruped, {}, {kPi, kPi});
    EXPECT_TRUE(choice.stable);
    EXPECT_LE(choice.gait.dphi, kPi / 2.0);
}

class HexapodLosesALeg : public ::testing::TestWithParam<int>
{};

TEST_P(HexapodLosesALeg, AStableGaitIsFoundSlowerThanTheTripod)
{
    const HexapodConfig robot;
    const LegMask failed = legs({GetParam()});
    const GaitChoice choice = chooseStableGait(robot, failed, {kPi, kPi});
    EXPECT_TRUE(choice.stable);
    EXPECT_GE(choice.margin, kRequiredMargin);
    EXPECT_LT(choice.gait.dphi, kPi);
    EXPECT_LT(choice.relativeSpeed, 1.0);
    EXPECT_GT(choice.relativeSpeed, 0.5);
    HexapodConfig shifted = robot;
    shifted.footShift = choice.footShift;
    EXPECT_DOUBLE_EQ(nominalStabilityMargin(shifted, choice.gait, failed), choice.margin);
    EXPECT_EQ(choice.footShift[GetParam() - 1], 0.0); // the lost leg is not moved
}

INSTANTIATE_TEST_SUITE_P(EachLeg, HexapodLosesALeg, ::testing::Range(1, 7));

TEST(GaitAdaptation, AQuadrupedWithThreeLegsHasNoStableGait)
{
    const HexapodConfig robot = HexapodConfig::forLegs(LegLayout::symmetric(2));
    const GaitChoice choice = chooseStableGait(robot, legs({2}), {kPi, kPi});
    EXPECT_FALSE(choice.stable);
    EXPECT_LT(choice.margin, kRequiredMargin);
    EXPECT_GT(choice.candidates, 100);
}

// The walk itself (Box2D): a hexapod that loses the middle left leg at iteration 8000 while
// learning the tripod. Adapted, it stays statically stable and walks on; kept on the tripod
// it tips over about half the time.
TEST(GaitAdaptation, TheAdaptedWalkStaysStable)
{
    double unstable[2] = {0.0, 0.0};
    for (int adapt = 0; adapt < 2; ++adapt) {
        Learner learner(Method::Plm, Settings{}, LegLayout::hexapod(), {kPi, kPi}, 1);
        HexapodConfig robot;
        learner.step(8000);
        const auto choice = failLegs(learner, robot, legs({5}), adapt == 1);
        EXPECT_EQ(choice.has_value(), adapt == 1);
        learner.step(12000);
        HexapodWalk walk(robot);
        for (int i = 0; i < 2000; ++i)
            ASSERT_TRUE(walk.step(learner));
        EXPECT_FALSE(walk.world().legEnabled(4));
        EXPECT_EQ(walk.report().steps[4], 0);
        EXPECT_GT(walk.report().forwardDistance, 0.3);
        unstable[adapt] = walk.report().unstableFraction;
    }
    EXPECT_GT(unstable[0], 0.3);
    EXPECT_LT(unstable[1], 0.05);
}
