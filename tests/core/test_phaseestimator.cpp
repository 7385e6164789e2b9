#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "leglayout.h"
#include "phaseestimator.h"

using namespace gaitlab;

namespace {

struct PulseRun
{
    int pulses = 0;
    double resets = 0.0;
    double a = 0.0;
    std::vector<double> pBeforeReset;
    std::vector<int> resetIterations;
};

// Drives the phase learner with a clean pulse train of the given period (in iterations):
// s peaks at 1 exactly at iterations k * period - 17.
PulseRun drive(double periodIterations, int iterations)
{
    const PhaseEstimatorParameters parameters{0.01, 0.02, -0.4, 0.9, 10.0};
    const auto signal = [&](int i) {
        return std::exp(-40.0 * (1.0 - std::cos(kTwoPi * (i + 17) / periodIterations)));
    };
    PulseRun run;
    // The pulses whose peak falls inside (1, iterations - 1), from the known period.
    for (int k = 1; k * periodIterations - 17 < iterations - 1; ++k)
        if (k * periodIterations - 17 > 1)
            ++run.pulses;
    double p = 0.0, a = 0.0, started = 0.0;
    for (int i = 2; i < iterations; ++i) {
        const double before = run.resets;
        const double pBefore = p + parameters.dt * a;
        phaseEstimatorStep(p, a, started, run.resets, signal(i - 2), signal(i - 1), signal(i),
                           parameters);
        if (run.resets != before) {
            EXPECT_EQ(p, 1.0);
            run.resetIterations.push_back(i);
            if (run.resets > 1.0)
                run.pBeforeReset.push_back(pBefore);
        }
    }
    run.a = a;
    return run;
}

} // namespace

class PhaseEstimatorTest : public ::testing::TestWithParam<double>
{};

TEST_P(PhaseEstimatorTest, OneResetPerPulseAndConvergesToMinusOneOverT)
{
    const double periodIterations = GetParam();
    const PulseRun run = drive(periodIterations, 60000);
    const double period = periodIterations * 0.01;
    ASSERT_GT(run.pulses, 100);
    EXPECT_EQ(run.resets, run.pulses);
    // Every gap between resets is the period, to the iteration.
    for (std::size_t k = 1; k < run.resetIterations.size(); ++k) {
        const int gap = run.resetIterations[k] - run.resetIterations[k - 1];
        EXPECT_LE(std::fabs(gap - periodIterations), 1.0) << "gap " << k;
    }
    EXPECT_NEAR(run.a, -1.0 / period, 0.02 / period);
    // p(t-) at the resets tends to 0: the last ten are all within 0.02 (one iteration of
    // a non-integer period moves p(t-) by about 1/222).
    ASSERT_GE(run.pBeforeReset.size(), 10u);
    for (std::size_t k = run.pBeforeReset.size() - 10; k < run.pBeforeReset.size(); ++k)
        EXPECT_LT(std::fabs(run.pBeforeReset[k]), 0.02) << k;
    EXPECT_GT(std::fabs(run.pBeforeReset.front()), 0.05); // it did have to learn
}

INSTANTIATE_TEST_SUITE_P(Periods, PhaseEstimatorTest,
                         ::testing::Values(200.0, 221.6, 300.0, 150.5));

TEST(PhaseEstimator, FirstResetOnlyStartsWithA0)
{
    const PhaseEstimatorParameters parameters{0.01, 0.02, -0.4, 0.9, 10.0};
    double p = 0.0, a = 0.0, started = 0.0, resets = 0.0;
    // No pulse: nothing moves, not started.
    phaseEstimatorStep(p, a, started, resets, 0.1, 0.2, 0.3, parameters);
    EXPECT_EQ(p, 0.0);
    EXPECT_EQ(a, 0.0);
    EXPECT_EQ(started, 0.0);
    // A peak one step ago: first reset.
    phaseEstimatorStep(p, a, started, resets, 0.97, 0.99, 0.98, parameters);
    EXPECT_EQ(p, 1.0);
    EXPECT_EQ(a, -0.4);
    EXPECT_EQ(started, 1.0);
    EXPECT_EQ(resets, 1.0);
    // A peak below the gate (s-hat <= 0.5) does not reset.
    phaseEstimatorStep(p, a, started, resets, 0.90, 0.94, 0.93, parameters);
    EXPECT_EQ(resets, 1.0);
    EXPECT_DOUBLE_EQ(p, 1.0 - 0.004);
    // A plateau of s-hat = 1 resets once, at its end (E2), not at every step.
    double plateauResets = resets;
    phaseEstimatorStep(p, a, started, plateauResets, 0.999, 0.999, 0.999, parameters);
    EXPECT_EQ(plateauResets, 1.0);
}
