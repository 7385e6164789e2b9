#include <gtest/gtest.h>

#include <cmath>

#include "vicinity.h"

using namespace gaitlab;

struct VicinityCase
{
    double distance;
    double eps;
    double expected; // eps' by Eq. 25-26 with psi = 8, sigma = 10, rho = 0.25
};

// Readable test names (ctest lists the parameter): "n=0.125,eps=0.5,expected=-1.25".
void PrintTo(const VicinityCase &c, std::ostream *os)
{
    *os << "n=" << c.distance << ",eps=" << c.eps << ",expected=" << c.expected;
}

class VicinityRateTest : public ::testing::TestWithParam<VicinityCase>
{};

TEST_P(VicinityRateTest, Equations25And26)
{
    const VicinityCase c = GetParam();
    EXPECT_NEAR(vicinityRate(c.distance, c.eps, Settings{}), c.expected, 1e-12)
        << "n = " << c.distance << ", eps = " << c.eps;
}

// c = 8 (clip(n/eps) - 1/2)^3; shrinking sigma c below half the radius, growing rho eps^2 c
// above it (Eq. 26 uses the weight's own eps_i squared).
INSTANTIATE_TEST_SUITE_P(
    Table, VicinityRateTest,
    ::testing::Values(VicinityCase{0.0, 0.5, -10.0}, VicinityCase{0.125, 0.5, -1.25},
                      VicinityCase{0.25, 0.5, 0.0}, VicinityCase{0.375, 0.5, 0.0078125},
                      VicinityCase{0.5, 0.5, 0.0625}, VicinityCase{2.0, 0.5, 0.0625},
                      VicinityCase{0.0, 0.1, -10.0}, VicinityCase{1.0, 0.2, 0.010000000000000002},
                      VicinityCase{0.3, 2.0, -3.4299999999999993}));

TEST(Vicinity, GrowthScalesWithTheSquareOfTheRadius)
{
    const Settings s;
    // Same relative distance (y outside), radii 0.1 and 0.2: growth differs by 4.
    EXPECT_NEAR(vicinityRate(1.0, 0.2, s), 4.0 * vicinityRate(0.5, 0.1, s), 1e-15);
    // Shrinking does not depend on the radius.
    EXPECT_NEAR(vicinityRate(0.0, 0.2, s), vicinityRate(0.0, 0.1, s), 1e-15);
    EXPECT_LT(vicinityRate(0.0, 0.2, s), 0.0);
}

TEST(LearningRate, DecaysAsEta0OverOnePlusTOverTauEta)
{
    const Settings s;
    EXPECT_EQ(learningRate(0.0, s), 1.0);
    EXPECT_DOUBLE_EQ(learningRate(1000.0, s), 0.5); // E3: tau_eta = 1000
    EXPECT_DOUBLE_EQ(learningRate(200.0, s), 1.0 / 1.2);
    Settings fast = s;
    fast.eta0 = 2.0;
    fast.tauEta = 50.0;
    EXPECT_DOUBLE_EQ(learningRate(50.0, fast), 1.0);
}
