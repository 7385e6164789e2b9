#include <gtest/gtest.h>

#include <cmath>

#include "cliarguments.h"

namespace {

CliParseResult parse(const QString &line)
{
    return parseCliArguments(line.split(' ', Qt::SkipEmptyParts));
}

} // namespace

TEST(CliArguments, LearnWithEveryOption)
{
    const CliParseResult r = parse("learn --method snm --dphi pi/3 --seed 12 --iterations 500 "
                                   "--set mu=2.5 --set kappa=0.01 --trace out.csv --every 10");
    ASSERT_TRUE(r.arguments.has_value()) << r.error.toStdString();
    const CliArguments &a = *r.arguments;
    EXPECT_EQ(a.command, "learn");
    EXPECT_EQ(a.method, gaitlab::Method::Snm);
    EXPECT_DOUBLE_EQ(a.dphi, gaitlab::kPi / 3.0);
    EXPECT_EQ(a.seed, 12u);
    EXPECT_EQ(a.iterations, 500);
    EXPECT_EQ(a.settings.mu, 2.5);
    EXPECT_EQ(a.settings.kappa, 0.01);
    EXPECT_EQ(a.tracePath, "out.csv");
    EXPECT_EQ(a.every, 10);
}

TEST(CliArguments, GaitNamesAndRadians)
{
    EXPECT_DOUBLE_EQ(parse("learn --dphi tripod").arguments->dphi, gaitlab::kPi);
    EXPECT_DOUBLE_EQ(parse("learn --dphi 1.047").arguments->dphi, 1.047);
    EXPECT_DOUBLE_EQ(parse("learn --dphi 2pi/3").arguments->dphi, 2.0 * gaitlab::kPi / 3.0);
}

struct BadLine
{
    const char *line;
    const char *mentions; // the message must name what is wrong
};

void PrintTo(const BadLine &bad, std::ostream *out)
{
    *out << '"' << bad.line << '"';
}

class CliArgumentsRefused : public ::testing::TestWithParam<BadLine>
{};

TEST_P(CliArgumentsRefused, WithAMessageNamingTheProblem)
{
    const CliParseResult r = parse(GetParam().line);
    EXPECT_FALSE(r.arguments.has_value()) << GetParam().line;
    EXPECT_TRUE(r.error.contains(GetParam().mentions))
        << GetParam().line << " -> " << r.error.toStdString();
    EXPECT_FALSE(r.error.contains('\n'));
}

INSTANTIATE_TEST_SUITE_P(
    Table, CliArgumentsRefused,
    ::testing::Values(
        BadLine{"", "no command"}, BadLine{"fly", "unknown command"},
        BadLine{"learn --method xyz", "unknown method"}, BadLine{"learn --dphi 4", "(0, pi]"},
        BadLine{"learn --dphi 0", "(0, pi]"}, BadLine{"learn --dphi -1", "(0, pi]"},
        BadLine{"learn --dphi nan", "(0, pi]"}, BadLine{"learn --dphi inf", "(0, pi]"},
        BadLine{"learn --dphi banana", "--dphi"}, BadLine{"learn --iterations -5", "--iterations"},
        BadLine{"learn --iterations 1e3", "--iterations"}, BadLine{"learn --seed -1", "--seed"},
        BadLine{"learn --set nosuch=1", "unknown key 'nosuch'"},
        BadLine{"learn --set mu", "KEY=VALUE"}, BadLine{"learn --set mu=abc", "not a number"},
        BadLine{"learn --set mu=1000", "mu"}, BadLine{"learn --set dt=nan", "dt"},
        BadLine{"learn --set dt=0", "dt"}, BadLine{"learn --every 0", "--every"},
        BadLine{"bench --cpgs 0", "--cpgs"}, BadLine{"learn --bogus", "bogus"},
        BadLine{"learn extra", "unexpected"}, BadLine{"walk --seconds -1", "--seconds"},
        BadLine{"walk --disable-leg 7", "--disable-leg"},
        BadLine{"sweep --dphi 1:2", "FROM:TO:STEP"}, BadLine{"sweep --dphi 2:1:0.1", "TO"},
        BadLine{"sweep --dphi 1:2:0", "STEP"},
        BadLine{"sweep --dphi 1:2:0.1 --seeds 5:1", "--seeds"}));
