#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "learner.h"
#include "statecsv.h"

using namespace gaitlab;

// The thesis's body (SPEC §1): what these tests check against its numbers.
const int kSixLegs = gaitlab::LegLayout::hexapod().count();

TEST(Learner, StateExposesEveryQuantityAfterEachStep)
{
    Learner learner(Method::Plm, Settings{}, kPi, 1);
    learner.step(3000);
    const LearnerState &s = learner.state();
    EXPECT_EQ(s.iteration, 3000);
    EXPECT_DOUBLE_EQ(s.time, 30.0);
    EXPECT_DOUBLE_EQ(s.eta, 1.0 / (1.0 + 30.0 / 1000.0));
    EXPECT_TRUE(s.started);
    EXPECT_NEAR(s.phiHat, std::fmod(kTwoPi * (1.0 - s.p) + 2 * kTwoPi, kTwoPi), 1e-12);
    for (int leg = 0; leg < kSixLegs; ++leg) {
        double d2 = 0.0;
        for (int k = 0; k < kCpgDim; ++k)
            d2 += (s.y[k] - s.w[leg][k]) * (s.y[k] - s.w[leg][k]);
        EXPECT_NEAR(s.pulses[leg], std::exp(-8.0 * d2), 1e-14);
    }
    EXPECT_GE(s.sHat, 0.0);
    EXPECT_LE(s.sHat, 1.0);
}

TEST(Learner, PerturbedCpgReturnsToTheSameCycle)
{
    Learner learner(Method::Plm, Settings{}, kPi, 1);
    learner.step(20000);
    const double period = learner.measureGait().period;
    learner.perturbCpg({0.3, -0.2, 0.1, 0.0});
    learner.step(3000);
    const GaitMeasurement gait = learner.measureGait();
    EXPECT_NEAR(gait.period, period, 1e-3);
    EXPECT_TRUE(gait.correct);
}

TEST(Learner, RestoreReplaysTheSameFuture)
{
    Learner learner(Method::Plm, Settings{}, 2.0 * kPi / 3.0, 5);
    learner.step(4000);
    const LearnerState snapshot = learner.state();
    learner.step(1000);
    const LearnerState expected = learner.state();

    Learner other(Method::Plm, Settings{}, 2.0 * kPi / 3.0, 99);
    ASSERT_FALSE(other.restore(snapshot).has_value());
    other.step(1000);
    EXPECT_EQ(other.state().y, expected.y);
    EXPECT_EQ(other.state().w, expected.w);
    EXPECT_EQ(other.state().m, expected.m);
    EXPECT_EQ(other.state().a, expected.a);
    EXPECT_EQ(other.state().iteration, expected.iteration);

    LearnerState broken = snapshot;
    broken.a = std::nan("");
    EXPECT_TRUE(other.restore(broken).has_value());
    EXPECT_EQ(other.state().y, expected.y);
    LearnerState foreign = snapshot;
    foreign.method = Method::Snm;
    EXPECT_TRUE(other.restore(foreign).has_value());
}

TEST(Learner, LearnedPeriodIsMinusOneOverA)
{
    Learner learner(Method::Plm, Settings{}, kPi, 2);
    learner.step(20000);
    EXPECT_DOUBLE_EQ(learner.learnedPeriod(), -1.0 / learner.state().a);
    EXPECT_NEAR(learner.learnedPeriod(), learner.cpgPeriod(), 0.03);
    Learner snm(Method::Snm, Settings{}, kPi, 2);
    snm.step(2000);
    EXPECT_NEAR(snm.learnedPeriod(), 2.216, 0.005);
}

TEST(StateCsv, OneColumnPerQuantity)
{
    Learner learner(Method::Plm, Settings{}, kPi, 2);
    learner.step(10);
    const std::string header = stateCsvHeader(kSixLegs);
    const std::string row = stateCsvRow(learner.state());
    const auto columns = [](const std::string &line) {
        return std::count(line.begin(), line.end(), ',') + 1;
    };
    EXPECT_EQ(columns(header), columns(row));
    EXPECT_EQ(columns(header), 3 + 4 + 24 + 6 + 6 + 6 + 4 + 8);
    EXPECT_EQ(row.rfind("10,", 0), 0u);
    EXPECT_NE(header.find(",a,"), std::string::npos);
}

// The ends of the validated ranges: one Euler step of shrinking can exceed the radius, which
// must stay a positive radius (SPEC §4) rather than run off below zero.
TEST(Learner, VicinityRadiiStayPositiveAtTheEndsOfTheRanges)
{
    for (Method method : {Method::Snm, Method::Plm}) {
        for (const char *key : {"psi", "sigma"}) {
            Settings settings;
            settings.*(findParameter(key)->field) = findParameter(key)->max;
            Learner learner(method, settings, kPi, 1);
            learner.step(5000);
            ASSERT_FALSE(learner.divergence().has_value()) << key;
            const LearnerState &s = learner.state();
            if (method == Method::Snm) {
                for (int leg = 0; leg < s.legCount; ++leg)
                    EXPECT_GT(s.eps[leg], 0.0) << key;
            } else {
                EXPECT_GT(s.epsSig, 0.0) << key;
            }
        }
    }
}

TEST(Learner, ClockStopsAtTheLastFiniteState)
{
    Settings settings;
    settings.dt = 0.5;
    settings.gamma = 0.01;
    Learner learner(Method::Plm, settings, kPi, 1);
    learner.step(1000);
    ASSERT_TRUE(learner.divergence().has_value());
    EXPECT_EQ(learner.iteration(), learner.divergence()->iteration);
    EXPECT_EQ(learner.state().iteration, learner.divergence()->iteration);
}

TEST(Learner, SpecialNormOfADivergingCpgIsNamed)
{
    Settings settings;
    settings.dt = 0.5;
    Learner learner(Method::Snm, settings, kPi, 1);
    learner.step(100);
    ASSERT_TRUE(learner.divergence().has_value());
    EXPECT_NE(learner.divergence()->quantity.find("special norm"), std::string::npos)
        << learner.divergence()->quantity;
}

// Issue 10: a state whose every field a session can hold must stay savable. A finite but huge
// p used to give phiHat = NaN (2 pi (1 - p) overflowed), so the state read from a file, and
// the last finite state after the divergence that followed, could not be written back.
TEST(Learner, ExtremeFiniteStateStaysFiniteInEveryField)
{
    Learner learner(Method::Plm, Settings{}, kPi, 1);
    learner.step(50);
    LearnerState extreme = learner.state();
    extreme.p = -1e308;
    extreme.a = 1e300;
    ASSERT_FALSE(learner.restore(extreme));
    EXPECT_EQ(firstNonFiniteField(learner.state()), "");
    EXPECT_TRUE(std::isfinite(learner.state().phiHat));
    learner.step(1000);
    EXPECT_EQ(firstNonFiniteField(learner.state()), "") << learner.state().phiHat;
}

// Issue 10: iterations beyond 2^53 cannot be written to a session file exactly; a learner
// stops there and refuses a state past it.
TEST(Learner, NeverStepsPast2To53)
{
    Learner learner(Method::Snm, Settings{}, kPi / 3.0, 2);
    LearnerState state = learner.state();
    state.iteration = kMaxIteration - 3;
    state.time = static_cast<double>(state.iteration) * Settings{}.dt;
    ASSERT_FALSE(learner.restore(state));
    EXPECT_EQ(learner.step(10), 3);
    EXPECT_EQ(learner.iteration(), kMaxIteration);
    EXPECT_EQ(learner.step(10), 0);
    state.iteration = kMaxIteration + 1;
    const auto refusal = learner.restore(state);
    ASSERT_TRUE(refusal);
    EXPECT_NE(refusal->find("2^53"), std::string::npos) << *refusal;
    EXPECT_EQ(learner.iteration(), kMaxIteration);
}
