#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "gaitreadout.h"
#include "matsuoka.h"
#include "perioddetector.h"

using namespace gaitlab;

namespace {

// Iterations between consecutive upward crossings of u1 - u2 after the CPG settled.
std::vector<int> crossingIntervals(const Settings &settings, int iterations)
{
    const MatsuokaParameters cpg = MatsuokaParameters::from(settings);
    Vec4 y = kMatsuokaInitialState;
    std::vector<int> intervals;
    int last = -1;
    double previous = y[0] - y[1];
    for (int i = 1; i <= iterations; ++i) {
        y = matsuokaStep(y, cpg, settings.dt);
        const double now = y[0] - y[1];
        if (previous < 0.0 && now >= 0.0) {
            if (last >= 0 && i > 2000)
                intervals.push_back(i - last);
            last = i;
        }
        previous = now;
    }
    return intervals;
}

} // namespace

TEST(Matsuoka, PeriodIs221To222IterationsAtTheDefaults)
{
    const std::vector<int> intervals = crossingIntervals(Settings{}, 20000);
    ASSERT_GT(intervals.size(), 50u);
    for (int interval : intervals) {
        EXPECT_GE(interval, 221);
        EXPECT_LE(interval, 222);
    }
    const double period = measureCpgPeriod(kMatsuokaInitialState, Settings{});
    EXPECT_NEAR(period, 2.216, 0.002);
}

TEST(Matsuoka, StateStaysInTheRangesOfSpec)
{
    const Settings settings;
    const MatsuokaParameters cpg = MatsuokaParameters::from(settings);
    Vec4 y = kMatsuokaInitialState;
    for (int i = 0; i < 3000; ++i)
        y = matsuokaStep(y, cpg, settings.dt);
    Vec4 lo{1e9, 1e9, 1e9, 1e9}, hi{-1e9, -1e9, -1e9, -1e9};
    for (int i = 0; i < 5000; ++i) {
        y = matsuokaStep(y, cpg, settings.dt);
        for (int k = 0; k < kCpgDim; ++k) {
            lo[k] = std::min(lo[k], y[k]);
            hi[k] = std::max(hi[k], y[k]);
        }
    }
    for (int k : {0, 1}) {
        EXPECT_NEAR(lo[k], -0.417, 0.005);
        EXPECT_NEAR(hi[k], 0.488, 0.005);
    }
    for (int k : {2, 3}) {
        EXPECT_NEAR(lo[k], 0.043, 0.005);
        EXPECT_NEAR(hi[k], 0.314, 0.005);
    }
}

TEST(Matsuoka, PeriodDetectorInterpolatesBetweenIterations)
{
    PeriodDetector detector;
    const double period = 2.2163;
    for (int i = 0; i < 2000; ++i) {
        const double t = i * 0.01;
        detector.feed(std::sin(kTwoPi * t / period), t);
    }
    ASSERT_TRUE(detector.hasPeriod());
    EXPECT_NEAR(detector.period(), period, 1e-4);
}

TEST(Matsuoka, NoOscillationGivesNoPeriod)
{
    Settings settings;
    settings.beta = 0.0; // no adaptation: the pair settles to a fixed point
    settings.alpha = 0.5;
    EXPECT_EQ(measureCpgPeriod(kMatsuokaInitialState, settings), 0.0);
}
