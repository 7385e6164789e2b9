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
        BadLine{"sweep --dphi 1:2:0.1 --seeds 5:1", "--seeds"},
        // Issue 10: underflow named, enough digits, pi exactly, sweep resolution, repeats,
        // options of another command, one seed range, and work that cannot finish.
        BadLine{"learn --set dt=1e-400", "underflows"},
        BadLine{"learn --set dt=0.50000001", "dt = 0.50000001 is outside"},
        BadLine{"learn --dphi 3.141592653590", "(0, pi]"},
        BadLine{"sweep --dphi 1e-13:1e-13:1", "1e-12"}, BadLine{"sweep --dphi 1:2:1e-13", "1e-12"},
        BadLine{"learn --seed 1 --seed 2", "--seed is given more than once"},
        BadLine{"learn --method plm --method snm", "--method is given more than once"},
        BadLine{"learn --set mu=2 --set mu=3", "--set mu is given more than once"},
        BadLine{"walk --disable-leg 2 --disable-leg 2", "--disable-leg 2 is given more"},
        BadLine{"learn --cpgs 5", "--cpgs does not apply to learn"},
        BadLine{"learn --seeds 1:2", "--seeds does not apply to learn"},
        BadLine{"bench --trace x.csv", "--trace does not apply to bench"},
        BadLine{"sweep --dphi 1:1:1 --seed 3", "--seed does not apply to sweep"},
        BadLine{"learn --seed 18446744073709551616", "--seed"},
        BadLine{"learn --seed +5", "--seed"},
        BadLine{"bench --seed 18446744073709551615 --cpgs 2", "largest seed"},
        BadLine{"sweep --dphi 0.1:3.1:0.0003 --seeds 0:99999 --iterations 10000000000",
                "instance-iterations is more than the limit"},
        BadLine{"sweep --dphi 1:2:0.1 --seeds 0:99999 --iterations 100000",
                "instance-iterations is more than the limit"},
        BadLine{"bench --cpgs 1000000 --iterations 10000000", "limit of 1e+11"}));

TEST(CliArguments, OneSeedRangeEverywhere)
{
    const CliParseResult top = parse("learn --seed 18446744073709551615");
    ASSERT_TRUE(top.arguments) << top.error.toStdString();
    EXPECT_EQ(top.arguments->seed, 18446744073709551615ULL);
    const CliParseResult range =
        parse("sweep --dphi 1:1:1 --seeds 18446744073709551610:18446744073709551615");
    ASSERT_TRUE(range.arguments) << range.error.toStdString();
    EXPECT_EQ(range.arguments->seedTo, 18446744073709551615ULL);
}

TEST(CliArguments, PiItselfAndLargestWorkAreAccepted)
{
    EXPECT_EQ(parse("learn --dphi 3pi/3").arguments->dphi, gaitlab::kPi);
    EXPECT_TRUE(parse("sweep --dphi 0.1:pi:0.1 --seeds 1:32 --iterations 20000").arguments);
    EXPECT_TRUE(parse("bench --cpgs 1000000 --iterations 100000").arguments);
}

// Issue 10: sweep --every 1 used to become 100 silently.
TEST(CliArguments, SweepEveryIsTheCheckpointSpacing)
{
    EXPECT_EQ(parse("sweep --dphi 1:1:1 --every 1").arguments->checkEvery, 1);
    EXPECT_EQ(parse("sweep --dphi 1:1:1 --every 250").arguments->checkEvery, 250);
    EXPECT_EQ(parse("sweep --dphi 1:1:1").arguments->checkEvery, 100);
}
