#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>
#include <vector>

#include "circular.h"
#include "cycleweights.h"
#include "phaseweights.h"
#include "settings.h"

using namespace gaitlab;

struct CircularCase
{
    double x;
    double expected;
};

// Readable test names (ctest lists the parameter): "x=1.5pi,expected=-0.5pi".
void PrintTo(const CircularCase &c, std::ostream *os)
{
    *os << "x=" << c.x / kPi << "pi,expected=" << c.expected / kPi << "pi";
}

class CircularDifferenceTest : public ::testing::TestWithParam<CircularCase>
{};

TEST_P(CircularDifferenceTest, SignedDifferenceInMinusPiPi)
{
    const CircularCase c = GetParam();
    EXPECT_NEAR(circularDifference(c.x), c.expected, 1e-12) << "x = " << c.x;
}

// E1: the thesis's sign(x)(2pi - |x|) gives +0.5pi for 1.5pi; the signed difference is -0.5pi.
INSTANTIATE_TEST_SUITE_P(
    Table, CircularDifferenceTest,
    ::testing::Values(CircularCase{1.5 * kPi, -0.5 * kPi}, CircularCase{-1.5 * kPi, 0.5 * kPi},
                      CircularCase{0.0, 0.0}, CircularCase{0.25 * kPi, 0.25 * kPi},
                      CircularCase{-0.25 * kPi, -0.25 * kPi}, CircularCase{kPi, kPi},
                      CircularCase{-kPi, kPi}, CircularCase{1.9 * kPi, -0.1 * kPi},
                      CircularCase{-1.9 * kPi, 0.1 * kPi},
                      CircularCase{1.0001 * kPi, -0.9999 * kPi}));

TEST(CircularDifference, StaysInHalfOpenInterval)
{
    for (int i = -1000; i <= 1000; ++i) {
        const double x = 1.999 * kPi * i / 1000.0;
        const double g = circularDifference(x);
        EXPECT_GT(g, -kPi - 1e-12);
        EXPECT_LE(g, kPi + 1e-12);
        // g(x) differs from x by a whole number of turns.
        const double turns = (x - g) / kTwoPi;
        EXPECT_NEAR(turns, std::round(turns), 1e-12);
    }
}

struct ChordCase
{
    double b;
    double expected;
};

void PrintTo(const ChordCase &c, std::ostream *os)
{
    *os << "b=" << c.b << ",expected=" << c.expected;
}

class ChordDistanceTest : public ::testing::TestWithParam<ChordCase>
{};

TEST_P(ChordDistanceTest, ChordOfTheUnitCircle)
{
    EXPECT_NEAR(chordDistance(GetParam().b), GetParam().expected, 1e-12);
}

INSTANTIATE_TEST_SUITE_P(Table, ChordDistanceTest,
                         ::testing::Values(ChordCase{0.0, 0.0}, ChordCase{kPi, 2.0},
                                           ChordCase{kPi / 3.0, 1.0},
                                           ChordCase{2.0 * kPi / 3.0, std::sqrt(3.0)},
                                           ChordCase{5.0 * kPi / 3.0, 1.0},
                                           ChordCase{kTwoPi, 0.0}));

TEST(Clip, BoundsAndPassThrough)
{
    EXPECT_EQ(clip(-3.0, -2.0, 2.0), -2.0);
    EXPECT_EQ(clip(3.0, -2.0, 2.0), 2.0);
    EXPECT_EQ(clip(0.5, -2.0, 2.0), 0.5);
    EXPECT_EQ(clip(-2.0, -2.0, 2.0), -2.0);
    EXPECT_EQ(clip(1.0, 0.0, 1.0), 1.0);
}

TEST(Bump, OneMinusSquareInsideZeroOutside)
{
    EXPECT_EQ(bump(0.0), 1.0);
    EXPECT_DOUBLE_EQ(bump(0.5), 0.75);
    EXPECT_EQ(bump(1.0), 0.0);
    EXPECT_EQ(bump(1.5), 0.0);
    EXPECT_EQ(bump(10.0), 0.0);
}

TEST(WrapTwoPi, IntoZeroTwoPi)
{
    EXPECT_NEAR(wrapTwoPi(-0.5), kTwoPi - 0.5, 1e-12);
    EXPECT_NEAR(wrapTwoPi(kTwoPi + 0.25), 0.25, 1e-12);
    EXPECT_EQ(wrapTwoPi(0.0), 0.0);
    EXPECT_LT(wrapTwoPi(kTwoPi), kTwoPi);
    EXPECT_GE(wrapTwoPi(-1e-300), 0.0);
    EXPECT_LT(wrapTwoPi(-1e-300), kTwoPi);
}

// The PLM writes two of its equations more cheaply than the thesis does (cycleweights.h,
// phaseweights.h). They must give the thesis's bits for every finite or infinite input: the
// circular boundaries exactly, just beside them, zeros of both signs and a sweep of values.
TEST(PlmCheaperForms, GiveTheFormulasBits)
{
    const auto bits = [](double v) {
        std::uint64_t b;
        std::memcpy(&b, &v, sizeof b);
        return b;
    };
    std::vector<double> xs = {0.0,
                              -0.0,
                              kPi,
                              -kPi,
                              kTwoPi,
                              -kTwoPi,
                              1e-300,
                              -1e-300,
                              3.0,
                              -3.0,
                              6.0,
                              -6.0,
                              std::numeric_limits<double>::infinity(),
                              -std::numeric_limits<double>::infinity()};
    for (double edge : {kPi, -kPi, kTwoPi, -kTwoPi, 0.0})
        for (int k = 1; k <= 4; ++k) {
            double up = edge, down = edge;
            for (int j = 0; j < k; ++j) {
                up = std::nextafter(up, INFINITY);
                down = std::nextafter(down, -INFINITY);
            }
            xs.push_back(up);
            xs.push_back(down);
        }
    for (int i = -2000; i <= 2000; ++i)
        xs.push_back(i * (kTwoPi / 1999.0));
    const double minusEpsPhase = -Settings{}.epsPhase;
    for (double x : xs) {
        // cycleExponent(m, phi_hat) of m - phi_hat = x against -eps g(x)^2, Eq. 49.
        const double g = circularDifference(x);
        EXPECT_EQ(bits(cycleExponent(x, 0.0, minusEpsPhase)), bits(minusEpsPhase * g * g))
            << "x = " << x;
        // The gates against clip(|d / pi|, 0, 1), Eq. 30-38.
        EXPECT_EQ(bits(offsetGate(x)), bits(clip(absOf(x / kPi), 0.0, 1.0))) << "d = " << x;
        EXPECT_EQ(bits(repulsionGate(x)), bits(1.0 - clip(absOf(x / kPi), 0.0, 1.0)))
            << "d = " << x;
    }
    // A NaN stays a NaN (its sign is not kept: the lane diverges at that step).
    EXPECT_TRUE(std::isnan(cycleExponent(std::nan(""), 0.0, minusEpsPhase)));
    EXPECT_TRUE(std::isnan(offsetGate(std::nan(""))));
}
