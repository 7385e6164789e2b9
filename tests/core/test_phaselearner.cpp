#include <gtest/gtest.h>

#include <cmath>

#include "circular.h"
#include "learner.h"

using namespace gaitlab;

// The thesis's body (SPEC §1): what these tests check against its numbers.
const int kSixLegs = gaitlab::LegLayout::hexapod().count();

namespace {

// The largest |g((m_i - m_4) - target_i)| over legs: m relative to leg 4, as the readout.
double phaseWeightError(const LearnerState &state, double dphi)
{
    const auto target = targetPhases(LegLayout::hexapod(), {dphi, kPi});
    double worst = 0.0;
    for (int leg = 0; leg < kSixLegs; ++leg) {
        const double relative = wrapTwoPi(state.m[leg] - state.m[LegLayout::hexapod().reference()]);
        const double wanted = wrapTwoPi(target[leg] - target[LegLayout::hexapod().reference()]);
        worst = std::max(worst, std::fabs(circularDifference(relative - wanted)));
    }
    return worst;
}

struct Gait
{
    const char *name;
    double dphi;
};

// Readable test names (ctest lists the parameter).
void PrintTo(const Gait &gait, std::ostream *os)
{
    *os << gait.name << ",dphi=" << gait.dphi;
}

} // namespace

class PhaseLearnerGaits : public ::testing::TestWithParam<Gait>
{};

// Table 5 for every seed: the legs fire in the order of the gait, with full pulses, m_i at
// their targets by iteration 2000, and a at -1/T by 20000.
TEST_P(PhaseLearnerGaits, EverySeedLearnsTheGait)
{
    const double dphi = GetParam().dphi;
    for (std::uint64_t seed = 1; seed <= 16; ++seed) {
        Learner learner(Method::Plm, Settings{}, dphi, seed);
        learner.step(2000);
        EXPECT_LT(phaseWeightError(learner.state(), dphi), 0.1) << "seed " << seed;
        learner.step(18000);
        ASSERT_FALSE(learner.divergence().has_value());
        const LearnerState &state = learner.state();
        const GaitMeasurement gait = learner.measureGait();
        EXPECT_TRUE(gait.valid);
        EXPECT_TRUE(gait.correct) << "seed " << seed << " error " << gait.gaitError;
        EXPECT_LT(gait.gaitError, 0.35) << "seed " << seed;
        EXPECT_GE(gait.minimumAmplitude(), 0.98) << "seed " << seed;
        ASSERT_TRUE(state.started);
        EXPECT_NEAR(state.a, -1.0 / gait.period, 0.02 / gait.period) << "seed " << seed;
        EXPECT_LT(phaseWeightError(state, dphi), 0.01) << "seed " << seed;
    }
}

INSTANTIATE_TEST_SUITE_P(Table5, PhaseLearnerGaits,
                         ::testing::Values(Gait{"wave", kPi / 3.0},
                                           Gait{"transition", 2.0 * kPi / 3.0},
                                           Gait{"tripod", kPi}),
                         [](const auto &info) { return std::string(info.param.name); });

// Δφ is continuous: offsets between the named gaits are learned too.
TEST(PhaseLearner, LearnsOffsetsBetweenTheNamedGaits)
{
    for (double dphi : {0.3, 1.5, 2.5, 3.0}) {
        Learner learner(Method::Plm, Settings{}, dphi, 3);
        learner.step(20000);
        EXPECT_TRUE(learner.measureGait().correct) << "dphi " << dphi;
    }
}

TEST(PhaseLearner, RetargetsFromWaveToTripodWithoutAReset)
{
    Learner learner(Method::Plm, Settings{}, kPi / 3.0, 5);
    learner.step(10000);
    ASSERT_TRUE(learner.measureGait().correct);
    const std::int64_t resetsBefore = learner.state().resets;
    ASSERT_FALSE(learner.setDphi(kPi).has_value());
    learner.step(2000);
    EXPECT_LT(phaseWeightError(learner.state(), kPi), 0.1);
    learner.step(8000);
    EXPECT_EQ(learner.iteration(), 20000);
    EXPECT_GT(learner.state().resets, resetsBefore); // the same run went on
    const GaitMeasurement gait = learner.measureGait();
    EXPECT_TRUE(gait.correct) << gait.gaitError;
    EXPECT_GE(gait.minimumAmplitude(), 0.98);
}

// E6: the weights on the limit cycle stay where they were drawn until phase learning starts.
TEST(PhaseLearner, CycleWeightsAreGatedUntilPhaseLearningStarts)
{
    Learner learner(Method::Plm, Settings{}, kPi, 9);
    const auto initial = learner.state().w;
    int steps = 0;
    while (!learner.state().started && steps < 20000) {
        EXPECT_EQ(learner.state().w, initial) << "iteration " << steps;
        learner.step(1);
        ++steps;
    }
    ASSERT_TRUE(learner.state().started);
    // E4: with eps0 = 0.5 the first pulse comes within the first few cycles, not at ~9000.
    EXPECT_LT(steps, 3000);
    learner.step(100);
    EXPECT_NE(learner.state().w, initial);
}

// E4 the other way round: the small eps0 that the thesis leaves open delays the first pulse.
TEST(PhaseLearner, SmallEps0DelaysTheFirstPulse)
{
    Settings settings;
    settings.eps0 = 0.05;
    Learner learner(Method::Plm, settings, kPi, 9);
    learner.step(5000);
    EXPECT_FALSE(learner.state().started);
}

TEST(PhaseLearner, OneResetPerCpgCycle)
{
    Learner learner(Method::Plm, Settings{}, 2.0 * kPi / 3.0, 2);
    learner.step(5000);
    const std::int64_t resets = learner.state().resets;
    learner.step(22160); // 100 periods
    EXPECT_NEAR(static_cast<double>(learner.state().resets - resets), 100.0, 1.0);
}

TEST(PhaseLearner, HyperparametersChangeWithoutAReset)
{
    Learner learner(Method::Plm, Settings{}, kPi, 4);
    learner.step(5000);
    Settings faster = learner.settings();
    faster.mu = 10.0;
    faster.kappa = 0.05;
    ASSERT_FALSE(learner.setSettings(faster).has_value());
    EXPECT_EQ(learner.iteration(), 5000);
    learner.step(5000);
    EXPECT_EQ(learner.settings().mu, 10.0);
    EXPECT_TRUE(learner.measureGait().correct);
}

TEST(PhaseLearner, RefusedSettingsChangeNothing)
{
    Learner learner(Method::Plm, Settings{}, kPi, 4);
    learner.step(100);
    const LearnerState before = learner.state();
    Settings bad = learner.settings();
    bad.mu = std::nan("");
    const auto error = learner.setSettings(bad);
    ASSERT_TRUE(error.has_value());
    EXPECT_NE(error->find("mu"), std::string::npos);
    EXPECT_EQ(learner.settings().mu, 5.0);
    EXPECT_TRUE(learner.setDphi(0.0).has_value());
    EXPECT_TRUE(learner.setDphi(4.0).has_value());
    EXPECT_EQ(learner.dphi(), kPi);
    EXPECT_EQ(learner.state().m, before.m);
}
