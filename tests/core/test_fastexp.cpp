#include <gtest/gtest.h>

#include <cmath>

#include "fastexp.h"

using namespace gaitlab;

TEST(DeterministicExp, AgreesWithLibmToAFewUlp)
{
    for (int i = -7000; i <= 700; ++i) {
        const double x = i * 0.1;
        const double reference = std::exp(x);
        const double ours = deterministicExp(x);
        EXPECT_NEAR(ours / reference, 1.0, 1e-14) << "x = " << x;
    }
}

TEST(DeterministicExp, ExactAtZeroAndTinyFarBelow)
{
    EXPECT_EQ(deterministicExp(0.0), 1.0);
    EXPECT_GT(deterministicExp(-1e6), 0.0);
    EXPECT_LT(deterministicExp(-1e6), 1e-300);
}
