#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "constants.h"
#include "matsuoka.h"
#include "signalphaseestimator.h"

using namespace gaitlab;

namespace {

struct SineRun
{
    double a = 0.0;
    std::int64_t resets = 0;
    std::int64_t firstReset = -1;
    double lastPBefore = 0.0;
    double minGate = 1.0, maxGate = 0.0;
};

SineRun runSine(double a0, std::int64_t iterations)
{
    const PhaseEstimatorParameters parameters = SignalPhaseEstimator::sineParameters(a0);
    SignalPhaseEstimator estimator(parameters);
    SineRun run;
    for (std::int64_t i = 0; i < iterations; ++i) {
        if (estimator.push(SignalPhaseEstimator::sineSignal(i, parameters.dt)) &&
            run.firstReset < 0)
            run.firstReset = i;
        run.minGate = std::min(run.minGate, estimator.gatedSignal());
        run.maxGate = std::max(run.maxGate, estimator.gatedSignal());
        if (!estimator.started()) {
            EXPECT_EQ(estimator.p(), 0.0);
            EXPECT_EQ(estimator.a(), 0.0);
        }
    }
    run.a = estimator.a();
    run.resets = estimator.resets();
    run.lastPBefore = estimator.pBeforeLastReset();
    return run;
}

} // namespace

TEST(SignalPhaseEstimator, SineGateIsTheThesisClip)
{
    const PhaseEstimatorParameters parameters = SignalPhaseEstimator::sineParameters(-0.4);
    EXPECT_DOUBLE_EQ(signalGate(0.98, parameters.sigThreshold, parameters.sigGain), 0.0);
    EXPECT_DOUBLE_EQ(signalGate(0.99, parameters.sigThreshold, parameters.sigGain), 0.5);
    EXPECT_DOUBLE_EQ(signalGate(1.0, parameters.sigThreshold, parameters.sigGain), 1.0);
    EXPECT_DOUBLE_EQ(signalGate(-1.0, parameters.sigThreshold, parameters.sigGain), 0.0);
}

TEST(SignalPhaseEstimator, FirstResetAtTheFirstSinePeakStartsWithA0)
{
    const PhaseEstimatorParameters parameters = SignalPhaseEstimator::sineParameters(-0.7);
    SignalPhaseEstimator estimator(parameters);
    std::int64_t i = 0;
    while (!estimator.started())
        estimator.push(SignalPhaseEstimator::sineSignal(i++, parameters.dt));
    // sin t peaks at t = pi/2 (iteration 157.08): the reset is the step after the peak sample.
    EXPECT_EQ(i - 1, 158);
    EXPECT_EQ(estimator.a(), -0.7);
    EXPECT_EQ(estimator.p(), 1.0);
    EXPECT_EQ(estimator.resets(), 1);
    EXPECT_NEAR(estimator.phase(), 0.0, 1e-12);
}

class SinePhaseLearning : public ::testing::TestWithParam<double>
{};

// Thesis Fig. 12/13 (right): from every a0, a converges to -1/T with T = 2 pi, one reset per
// period, and p just before a reset goes to 0.
TEST_P(SinePhaseLearning, ConvergesToMinusOneOverTwoPi)
{
    const std::int64_t iterations = 60000;
    const SineRun run = runSine(GetParam(), iterations);
    const double target = -1.0 / kTwoPi;
    EXPECT_NEAR(run.a, target, 0.005 * std::abs(target));
    EXPECT_NEAR(run.lastPBefore, 0.0, 0.01);
    const double periods = (iterations - 158) * 0.01 / kTwoPi;
    EXPECT_NEAR(double(run.resets), std::floor(periods) + 1.0, 1.0);
    EXPECT_EQ(run.minGate, 0.0);
    EXPECT_GT(run.maxGate, 0.99);
    EXPECT_LE(run.maxGate, 1.0);
}

INSTANTIATE_TEST_SUITE_P(ThesisInitialisations, SinePhaseLearning,
                         ::testing::Values(-0.1, -0.4, -0.7, -1.0));

// Thesis Fig. 11/13 (left): the same estimator on the CPG's RBF signal with a weight on the
// limit cycle learns -1/T of the Matsuoka period, T = 2.216.
TEST(SignalPhaseEstimator, LearnsTheMatsuokaPeriodFromAnRbfOnTheCycle)
{
    const MatsuokaParameters cpg;
    const double dt = 0.01;
    Vec4 y = kMatsuokaInitialState;
    for (int i = 0; i < 3000; ++i)
        y = matsuokaStep(y, cpg, dt);
    const Vec4 wSig = y;
    SignalPhaseEstimator estimator(PhaseEstimatorParameters{dt, 0.02, -0.4, 0.9, 10.0});
    for (int i = 0; i < 40000; ++i) {
        double d2 = 0.0;
        for (int k = 0; k < kCpgDim; ++k)
            d2 += (y[k] - wSig[k]) * (y[k] - wSig[k]);
        estimator.push(std::exp(-8.0 * d2));
        y = matsuokaStep(y, cpg, dt);
    }
    EXPECT_NEAR(estimator.a(), -1.0 / 2.216, 0.01);
    EXPECT_NEAR(estimator.pBeforeLastReset(), 0.0, 0.02);
    EXPECT_GT(estimator.resets(), 170);
}
