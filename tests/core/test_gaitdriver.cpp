#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "gaitdriver.h"

using namespace gaitlab;

// The thesis's body (SPEC §1): what these tests check against its numbers.
const int kSixLegs = gaitlab::LegLayout::hexapod().count();

namespace {

constexpr double kDt = 0.01;
constexpr double kPeriod = 2.2;

// A periodic pulse of leg `leg`: a main bump peaking at phase `phase` of each cycle and an
// optional lower side bump (height `side`) half a cycle later.
double pulse(double t, double phase, double side = 0.0)
{
    const double x = std::remainder(t / kPeriod - phase / kTwoPi, 1.0);
    const double y = std::remainder(t / kPeriod - phase / kTwoPi - 0.5, 1.0);
    return std::exp(-60.0 * x * x) + side * std::exp(-200.0 * y * y);
}

} // namespace

TEST(GaitDriver, SwingDurationIsDphiOverTwoPiTimesPeriod)
{
    EXPECT_DOUBLE_EQ(GaitDriver::swingDuration(2.4, kPi / 3), 0.4);
    EXPECT_DOUBLE_EQ(GaitDriver::swingDuration(2.4, kPi), 1.2);
    EXPECT_EQ(GaitDriver::swingDuration(0.0, kPi), 0.0);
    EXPECT_EQ(GaitDriver::swingDuration(std::nan(""), kPi), 0.0);
}

TEST(GaitDriver, TriggersOncePerCycleAtThePeakIgnoringSideMaxima)
{
    GaitDriver driver;
    const std::array<double, kMaxLegs> phases = targetPhases(LegLayout::hexapod(), {kPi / 3, kPi});
    std::array<std::vector<double>, kMaxLegs> triggerTimes;
    for (int k = 1; k <= 2000; ++k) {
        const double t = k * kDt;
        std::array<double, kMaxLegs> p{};
        for (int leg = 0; leg < kSixLegs; ++leg)
            p[leg] = pulse(t, phases[leg], 0.6); // side maxima of 0.6 > 0.5
        const GaitCommand command = driver.step(p, kPeriod, kPi / 3, kDt);
        if (std::abs(t - kPeriod) > kDt)
            EXPECT_EQ(command.stanceDuration > 0.0, t > kPeriod) << t;
        for (int leg = 0; leg < kSixLegs; ++leg) {
            if (!command.swing[leg])
                continue;
            triggerTimes[leg].push_back(t);
            // Lands within one iteration of the nominal swing duration (0.3667 s).
            EXPECT_NEAR(command.swingTime[leg], kPeriod / 6, kDt);
        }
    }
    for (int leg = 0; leg < kSixLegs; ++leg) {
        ASSERT_GE(triggerTimes[leg].size(), 7u) << leg;
        for (std::size_t n = 0; n < triggerTimes[leg].size(); ++n) {
            const double t = triggerTimes[leg][n];
            // The main peak, seen one iteration late: never the side bump half a cycle off.
            const double error = std::remainder(t - kDt - phases[leg] / kTwoPi * kPeriod, kPeriod);
            EXPECT_LE(std::abs(error), 0.5 * kDt + 1e-9) << "leg " << leg << " t " << t;
            if (n > 0)
                EXPECT_NEAR(t - triggerTimes[leg][n - 1], kPeriod, 1.5 * kDt);
        }
    }
}

TEST(GaitDriver, IdealTriggersFollowTheTargetPhasesWithExactHandovers)
{
    for (double dphi : {kPi / 3, 2 * kPi / 3, kPi}) {
        GaitDriver driver;
        const std::array<double, kMaxLegs> phases = targetPhases(LegLayout::hexapod(), {dphi, kPi});
        std::array<std::int64_t, kMaxLegs> lastLift{};
        std::array<std::int64_t, kMaxLegs> landing{};
        for (std::int64_t k = 1; k <= 1500; ++k) {
            const GaitCommand command = driver.stepIdeal(kPeriod, {dphi, kPi}, kDt);
            for (int leg = 0; leg < kSixLegs; ++leg) {
                if (!command.swing[leg])
                    continue;
                const double t = k * kDt;
                const double late = std::remainder(t - phases[leg] / kTwoPi * kPeriod, kPeriod);
                EXPECT_GE(late, -1e-9);
                EXPECT_LT(late, kDt + 1e-9);
                if (lastLift[leg] > 0)
                    EXPECT_NEAR(static_cast<double>(k - lastLift[leg]) * kDt, kPeriod, 1.01 * kDt);
                lastLift[leg] = k;
                landing[leg] = k + std::llround(command.swingTime[leg] / kDt);
            }
            // The leg following in the sequence lifts exactly when its predecessor lands.
            for (int leg = 0; leg < kSixLegs; ++leg)
                if (command.swing[leg] && k > 300) {
                    bool handover = false;
                    for (int other = 0; other < kSixLegs; ++other)
                        handover = handover || landing[other] == k;
                    EXPECT_TRUE(handover) << "dphi " << dphi << " leg " << leg << " k " << k;
                }
        }
    }
}

TEST(GaitDriver, NoTriggersWithoutAUsablePeriod)
{
    GaitDriver driver;
    for (int k = 0; k < 1000; ++k) {
        std::array<double, kMaxLegs> p{};
        p.fill(0.5 + 0.5 * std::sin(k * 0.05));
        const GaitCommand command = driver.step(p, 0.0, kPi, kDt);
        for (bool swing : command.swing)
            EXPECT_FALSE(swing);
        EXPECT_EQ(command.stanceDuration, 0.0);
    }
}
