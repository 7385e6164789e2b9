#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "circular.h"
#include "gaitreadout.h"
#include "matsuoka.h"

using namespace gaitlab;

// The thesis's body (SPEC §1): what these tests check against its numbers.
const int kSixLegs = gaitlab::LegLayout::hexapod().count();

namespace {

// One settled cycle of the CPG: the states at iterations 0 .. period-1 after y0.
struct Cycle
{
    Vec4 y0;
    std::vector<Vec4> states;
};

Cycle settledCycle(const Settings &settings)
{
    const MatsuokaParameters cpg = MatsuokaParameters::from(settings);
    Vec4 y = kMatsuokaInitialState;
    for (int i = 0; i < 3000; ++i)
        y = matsuokaStep(y, cpg, settings.dt);
    Cycle cycle{y, {}};
    const double period = measureCpgPeriod(y, settings);
    const int steps = static_cast<int>(std::lround(period / settings.dt));
    for (int i = 0; i < steps; ++i) {
        cycle.states.push_back(y);
        y = matsuokaStep(y, cpg, settings.dt);
    }
    return cycle;
}

// Weights on the cycle at the given phases (relative to leg 4, which sits at offset 40).
std::array<Vec4, kMaxLegs> weightsAt(const Cycle &cycle, const std::array<double, kMaxLegs> &phase)
{
    const int n = static_cast<int>(cycle.states.size());
    std::array<Vec4, kMaxLegs> w;
    for (int leg = 0; leg < kSixLegs; ++leg) {
        const int k = (40 + static_cast<int>(std::lround(phase[leg] / kTwoPi * n))) % n;
        w[leg] = cycle.states[static_cast<std::size_t>(k)];
    }
    return w;
}

} // namespace

class GaitReadoutTest : public ::testing::TestWithParam<double>
{};

TEST_P(GaitReadoutTest, WeightsAtTheTargetPhasesReadAsCorrect)
{
    const double dphi = GetParam();
    const Settings settings;
    const Cycle cycle = settledCycle(settings);
    const auto target = targetPhases(LegLayout::hexapod(), {dphi, kPi});
    const GaitMeasurement gait = measureGait(cycle.y0, weightsAt(cycle, target), settings,
                                             LegLayout::hexapod(), {dphi, kPi});
    ASSERT_TRUE(gait.valid);
    EXPECT_NEAR(gait.period, 2.216, 0.002);
    EXPECT_TRUE(gait.correct);
    EXPECT_FALSE(gait.mirrored);
    EXPECT_LT(gait.gaitError, 2.0 * kTwoPi / 221.0); // the one-iteration resolution, twice
    for (int leg = 0; leg < kSixLegs; ++leg) {
        EXPECT_NEAR(gait.amplitude[leg], 1.0, 1e-3);
        EXPECT_NEAR(gait.target[leg],
                    wrapTwoPi(target[leg] - target[LegLayout::hexapod().reference()]), 1e-12);
    }
}

// The tripod is its own mirror image, so it is not among these offsets.
class MirroredReadoutTest : public ::testing::TestWithParam<double>
{};

TEST_P(MirroredReadoutTest, ReversedOrderReadsAsMirrored)
{
    const double dphi = GetParam();
    const Settings settings;
    const Cycle cycle = settledCycle(settings);
    auto reversed = targetPhases(LegLayout::hexapod(), {dphi, kPi});
    for (double &phase : reversed)
        phase = wrapTwoPi(-phase);
    const GaitMeasurement gait = measureGait(cycle.y0, weightsAt(cycle, reversed), settings,
                                             LegLayout::hexapod(), {dphi, kPi});
    EXPECT_FALSE(gait.correct);
    EXPECT_TRUE(gait.mirrored);
    EXPECT_LT(gait.mirroredError, 0.06);
    EXPECT_GT(gait.gaitError, 0.35);
}

INSTANTIATE_TEST_SUITE_P(Offsets, GaitReadoutTest,
                         ::testing::Values(kPi / 3.0, 2.0 * kPi / 3.0, kPi, 0.4, 1.3, 2.9));
INSTANTIATE_TEST_SUITE_P(Offsets, MirroredReadoutTest,
                         ::testing::Values(kPi / 3.0, 2.0 * kPi / 3.0, 0.4, 1.3, 2.5));

TEST(GaitReadout, WeightsOffTheCycleGiveSmallAmplitudes)
{
    const Settings settings;
    const Cycle cycle = settledCycle(settings);
    std::array<Vec4, kMaxLegs> far;
    far.fill(Vec4{3.0, 3.0, 3.0, 3.0});
    const GaitMeasurement gait =
        measureGait(cycle.y0, far, settings, LegLayout::hexapod(), {kPi, kPi});
    EXPECT_LT(gait.minimumAmplitude(), 1e-10);
}

TEST(GaitReadout, TargetsFollowTable5)
{
    const double dphi = 2.0 * kPi / 3.0;
    const auto phi = targetPhases(LegLayout::hexapod(), {dphi, kPi});
    EXPECT_NEAR(phi[3], 0.0, 1e-12);                       // 4 hind right
    EXPECT_NEAR(phi[5], dphi, 1e-12);                      // 6 middle right
    EXPECT_NEAR(phi[1], 2.0 * dphi, 1e-12);                // 2 front right
    EXPECT_NEAR(phi[2], kPi, 1e-12);                       // 3 hind left
    EXPECT_NEAR(phi[4], wrapTwoPi(dphi + kPi), 1e-12);     // 5 middle left
    EXPECT_NEAR(phi[0], wrapTwoPi(2 * dphi + kPi), 1e-12); // 1 front left
}
