#include <gtest/gtest.h>

#include "learner.h"

using namespace gaitlab;

// The thesis's body (SPEC §1): what these tests check against its numbers.
const int kSixLegs = gaitlab::LegLayout::hexapod().count();

namespace {

struct Outcome
{
    int correct = 0;
    int mirrored = 0;
    double minAmplitudeOfCorrect = 1.0;
};

Outcome learnSeeds(double dphi, int seeds)
{
    Outcome outcome;
    for (int seed = 1; seed <= seeds; ++seed) {
        Learner learner(Method::Snm, Settings{}, dphi, static_cast<std::uint64_t>(seed));
        learner.step(20000);
        EXPECT_FALSE(learner.divergence().has_value());
        const GaitMeasurement gait = learner.measureGait();
        outcome.correct += gait.correct;
        outcome.mirrored += gait.mirrored;
        if (gait.correct)
            outcome.minAmplitudeOfCorrect =
                std::min(outcome.minAmplitudeOfCorrect, gait.minimumAmplitude());
    }
    return outcome;
}

} // namespace

TEST(SpecialNormLearner, TripodIsCorrectForEverySeed)
{
    const Outcome outcome = learnSeeds(kPi, 16);
    EXPECT_EQ(outcome.correct, 16);
    EXPECT_GE(outcome.minAmplitudeOfCorrect, 0.98);
}

// SPEC §9: about 4 seeds in 5 give a stable gait for wave and transition, half of them in the
// reversed order, as the thesis saw (§5.2).
TEST(SpecialNormLearner, WaveAndTransitionAreMostlyStableSometimesMirrored)
{
    for (double dphi : {kPi / 3.0, 2.0 * kPi / 3.0}) {
        const Outcome outcome = learnSeeds(dphi, 16);
        EXPECT_GE(outcome.correct + outcome.mirrored, 10) << "dphi " << dphi; // >= 60%
        EXPECT_GE(outcome.correct, 3) << "dphi " << dphi;
        EXPECT_GE(outcome.mirrored, 1) << "dphi " << dphi;
        EXPECT_GE(outcome.minAmplitudeOfCorrect, 0.75) << "dphi " << dphi;
    }
}

TEST(SpecialNormLearner, WeightsSettleNearTheCycleWithShrunkVicinities)
{
    Learner learner(Method::Snm, Settings{}, kPi, 3);
    learner.step(20000);
    const LearnerState &state = learner.state();
    for (int leg = 0; leg < kSixLegs; ++leg) {
        EXPECT_GT(state.eps[leg], 0.0) << leg;
        EXPECT_LT(state.eps[leg], Settings{}.eps0) << leg;
    }
    EXPECT_GE(learner.measureGait().minimumAmplitude(), 0.98);
}
