#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <tuple>
#include <utility>
#include <vector>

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

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kNan = std::numeric_limits<double>::quiet_NaN();

TEST(Matsuoka, ExactInverseOnlyForPowersOfTwo)
{
    for (double d : {0.5, 0.25, 1.0, 2.0, -4.0, 0x1p-1000, 0x1p1000})
        EXPECT_TRUE(hasExactInverse(d)) << d;
    for (double d : {0.3, 0.75, 3.0, 0.0, -0.0, kInf, kNan, 0x1p-1074, 0x1p1023, 0x1p-1023})
        EXPECT_FALSE(hasExactInverse(d)) << d;
}

// The lane pass multiplies by 1 / gamma and 1 / tau when they are exact (the defaults): every
// lane must still get the bits of the one-oscillator step, which divides. Lanes with values of
// every size, subnormal and non-finite ones included, and a tail past the last full vector.
class MatsuokaLanes : public ::testing::TestWithParam<std::pair<double, double>>
{};

TEST_P(MatsuokaLanes, EqualTheOneOscillatorStepBitForBit)
{
    MatsuokaParameters cpg;
    std::tie(cpg.tau, cpg.gamma) = GetParam();
    // dt = 1, so that a last-bit difference in a derivative is not lost in u + dt du.
    const double dt = 1.0;
    const std::size_t n = 1027;
    std::vector<double> cur[4], next[4];
    const double special[] = {0.0, -0.0, 0x1p-1060, -0x1p-1040, 1e300, -1e308, kInf, kNan};
    for (int k = 0; k < 4; ++k) {
        cur[k].resize(n);
        next[k].assign(n, 0.0);
        for (std::size_t i = 0; i < n; ++i)
            cur[k][i] = i % 9 == 8 ? special[(i / 9 + k) % 8]
                                   : std::sin(1.7 * static_cast<double>(i) + k) * (1.0 + k);
    }
    const double *curRows[4] = {cur[0].data(), cur[1].data(), cur[2].data(), cur[3].data()};
    double *nextRows[4] = {next[0].data(), next[1].data(), next[2].data(), next[3].data()};
    matsuokaStepLanes(curRows, nextRows, n, cpg, dt);
    for (std::size_t i = 0; i < n; ++i) {
        double y[4] = {cur[0][i], cur[1][i], cur[2][i], cur[3][i]};
        matsuokaStep(y[0], y[1], y[2], y[3], cpg, dt);
        for (int k = 0; k < 4; ++k)
            EXPECT_EQ(std::memcmp(&y[k], &next[k][i], sizeof(double)), 0)
                << "lane " << i << ", component " << k << ": " << y[k] << " vs " << next[k][i];
    }
}

// 0.7 and 0.55: x * (1 / d) differs from x / d for about a third of all x (for some divisors,
// 0.6 or 0.3, it never does, so they could not tell the two apart).
INSTANTIATE_TEST_SUITE_P(TauGamma, MatsuokaLanes,
                         ::testing::Values(std::make_pair(0.5, 0.25), // the thesis: by inverse
                                           std::make_pair(0.7, 0.25), // tau divides
                                           std::make_pair(0.5, 0.55), // gamma divides
                                           std::make_pair(0x1p-3, 0x1p4)));
