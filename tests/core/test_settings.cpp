#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "leglayout.h"
#include "settings.h"

using namespace gaitlab;

TEST(Settings, DefaultsAreTheSpecValues)
{
    const Settings s;
    EXPECT_EQ(s.dt, 0.01);
    EXPECT_EQ(s.tau, 0.5);
    EXPECT_EQ(s.gamma, 0.25);
    EXPECT_EQ(s.alpha, 2.5);
    EXPECT_EQ(s.beta, 2.5);
    EXPECT_EQ(s.psi, 8.0);
    EXPECT_EQ(s.sigma, 10.0);
    EXPECT_EQ(s.rho, 0.25);
    EXPECT_EQ(s.eps0, 0.5);    // E4
    EXPECT_EQ(s.tauEta, 1000); // E3
    EXPECT_EQ(s.eta0, 1.0);
    EXPECT_EQ(s.mu, 5.0);
    EXPECT_EQ(s.kappa, 0.02);
    EXPECT_EQ(s.a0, -0.4);
    EXPECT_EQ(s.epsOut, 8.0); // E7
    EXPECT_EQ(s.epsPhase, 24.0);
    EXPECT_EQ(s.epsSig, 8.0);
    EXPECT_EQ(s.contralateral, 1.0);
    EXPECT_FALSE(validate(s).has_value());
}

TEST(Settings, EveryFieldHasARangeContainingItsDefault)
{
    const Settings defaults;
    for (const ParameterInfo &info : parameterTable()) {
        const double value = defaults.*info.field;
        EXPECT_LE(info.min, value) << info.key;
        EXPECT_GE(info.max, value) << info.key;
        EXPECT_LT(info.min, info.max) << info.key;
        EXPECT_EQ(findParameter(info.key), &info);
    }
    for (const char *key : {"dt", "mu", "kappa", "a0", "psi", "sigma", "rho", "eps0", "eta0",
                            "tau_eta", "eps_out", "tau", "gamma", "alpha", "beta", "contralateral"})
        EXPECT_NE(findParameter(key), nullptr) << key;
    EXPECT_EQ(findParameter("nonsense"), nullptr);
}

TEST(Settings, RefusesNonFiniteAndOutOfRangeNamingTheFieldAndRange)
{
    for (const ParameterInfo &info : parameterTable()) {
        for (double bad :
             {std::nan(""), std::numeric_limits<double>::infinity(),
              -std::numeric_limits<double>::infinity(), info.max + 1.0 + std::fabs(info.max),
              info.min - 1.0 - std::fabs(info.min)}) {
            Settings s;
            s.*info.field = bad;
            const auto error = validate(s);
            ASSERT_TRUE(error.has_value()) << info.key << " = " << bad;
            EXPECT_NE(error->find(info.key), std::string::npos) << *error;
            EXPECT_NE(error->find(formatRange(info)), std::string::npos) << *error;
        }
    }
}

TEST(Settings, DphiRangeIsZeroExclusiveToPi)
{
    EXPECT_FALSE(validateDphi(kPi).has_value());
    EXPECT_FALSE(validateDphi(1e-6).has_value());
    EXPECT_TRUE(validateDphi(0.0).has_value());
    EXPECT_TRUE(validateDphi(-1.0).has_value());
    EXPECT_TRUE(validateDphi(3.2).has_value());
    EXPECT_TRUE(validateDphi(std::nan("")).has_value());
}

TEST(Settings, ParsesDphiForms)
{
    EXPECT_DOUBLE_EQ(*parseDphi("wave"), kPi / 3.0);
    EXPECT_DOUBLE_EQ(*parseDphi("transition"), 2.0 * kPi / 3.0);
    EXPECT_DOUBLE_EQ(*parseDphi("tripod"), kPi);
    EXPECT_DOUBLE_EQ(*parseDphi("pi/3"), kPi / 3.0);
    EXPECT_DOUBLE_EQ(*parseDphi("2pi/3"), 2.0 * kPi / 3.0);
    EXPECT_DOUBLE_EQ(*parseDphi("2*pi/3"), 2.0 * kPi / 3.0);
    EXPECT_DOUBLE_EQ(*parseDphi("pi"), kPi);
    EXPECT_DOUBLE_EQ(*parseDphi("1.047"), 1.047);
    EXPECT_FALSE(parseDphi("pi/0").has_value());
    EXPECT_FALSE(parseDphi("bogus").has_value());
    EXPECT_FALSE(parseDphi("").has_value());
    EXPECT_FALSE(parseDphi("1.0x").has_value());
    EXPECT_FALSE(parseDphi("pix").has_value());
}

// Settings is all doubles; the table must have a row for every one of them, each field once.
TEST(Settings, TableCoversEveryField)
{
    EXPECT_EQ(parameterTable().size() * sizeof(double), sizeof(Settings));
    Settings marked;
    double *first = reinterpret_cast<double *>(&marked);
    for (std::size_t k = 0; k < sizeof(Settings) / sizeof(double); ++k)
        first[k] = -12345.0;
    for (const ParameterInfo &info : parameterTable()) {
        EXPECT_EQ(marked.*info.field, -12345.0) << info.key << " appears twice";
        marked.*info.field = 0.0;
    }
    for (std::size_t k = 0; k < sizeof(Settings) / sizeof(double); ++k)
        EXPECT_EQ(first[k], 0.0) << "field " << k << " has no row";
}

TEST(Settings, ParsesNumbersIndependentlyOfTheLocale)
{
    EXPECT_EQ(*parseNumber("0.02"), 0.02);
    EXPECT_EQ(*parseNumber("+1.5"), 1.5);
    EXPECT_EQ(*parseNumber("-3e-2"), -0.03);
    EXPECT_TRUE(std::isnan(*parseNumber("nan")));
    EXPECT_TRUE(std::isinf(*parseNumber("1e400")));
    EXPECT_FALSE(parseNumber("0,02").has_value());
    EXPECT_FALSE(parseNumber(" 1").has_value());
    EXPECT_FALSE(parseNumber("1 ").has_value());
    EXPECT_FALSE(parseNumber("").has_value());
    EXPECT_FALSE(parseNumber("abc").has_value());
    EXPECT_FALSE(parseNumber("0x1p3").has_value());
}
