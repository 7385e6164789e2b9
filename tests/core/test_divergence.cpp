// Divergence (issue 6): a setting that drives a learner to non-finite values stops it with a
// report of the quantity and the iteration, the last finite state stays readable, and a reset
// (after fixing the setting) runs normally again.

#include <gtest/gtest.h>

#include <cmath>
#include <cstring>

#include "learner.h"

using namespace gaitlab;

// The thesis's body (SPEC §1): what these tests check against its numbers.
const int kSixLegs = gaitlab::LegLayout::hexapod().count();

namespace {

template <typename Array> bool allFinite(const Array &values)
{
    for (double v : values)
        if (!std::isfinite(v))
            return false;
    return true;
}

bool finite(const LearnerState &s)
{
    bool ok = allFinite(s.y) && allFinite(s.eps) && allFinite(s.m) && allFinite(s.pulses) &&
              allFinite(s.wSig);
    for (const Vec4 &w : s.w)
        ok = ok && allFinite(w);
    for (double v : {s.time, s.eta, s.epsSig, s.s, s.sPrev, s.sPrev2, s.sHat, s.p, s.a, s.phiHat})
        ok = ok && std::isfinite(v);
    return ok;
}

bool sameBits(const Vec4 &a, const Vec4 &b)
{
    return std::memcmp(&a, &b, sizeof a) == 0;
}

struct DivergingCase
{
    const char *name;
    Method method;
    Settings settings;
};

// Readable test names (ctest lists the parameter).
void PrintTo(const DivergingCase &c, std::ostream *os)
{
    *os << c.name;
}

Settings with(double dt, double Settings::*field, double value)
{
    Settings s;
    s.dt = dt;
    s.*field = value;
    return s;
}

class DivergingSettings : public ::testing::TestWithParam<DivergingCase>
{};

} // namespace

TEST_P(DivergingSettings, StopsReportsKeepsTheLastFiniteStateAndResets)
{
    const DivergingCase &c = GetParam();
    ASSERT_FALSE(validate(c.settings)) << "the diverging settings are inside their ranges";
    Learner learner(c.method, c.settings, 2.0 * kPi / 3.0, 11);

    const std::int64_t done = learner.step(20000);
    ASSERT_LT(done, 20000) << "these settings are expected to diverge";
    ASSERT_TRUE(learner.divergence().has_value());
    const gaitlab::Divergence report = *learner.divergence();
    EXPECT_FALSE(report.quantity.empty());
    EXPECT_GE(report.iteration, 0);
    EXPECT_LE(report.iteration, done);

    // The report names the step that diverged (0-based, the one from iteration N to N + 1);
    // that step is undone, so the steps done stop short of it and the state kept holds the
    // values from before it: those of a twin run stopped just short of it.
    EXPECT_EQ(done, report.iteration);
    const LearnerState kept = learner.state();
    EXPECT_TRUE(finite(kept));
    EXPECT_EQ(learner.iteration(), done);
    Learner twin(c.method, c.settings, 2.0 * kPi / 3.0, 11);
    twin.step(report.iteration);
    EXPECT_FALSE(twin.divergence().has_value());
    EXPECT_TRUE(sameBits(kept.y, twin.state().y));
    for (int leg = 0; leg < kSixLegs; ++leg)
        EXPECT_TRUE(sameBits(kept.w[leg], twin.state().w[leg]));

    // Stepping on does nothing: the run stays paused on that state.
    EXPECT_EQ(learner.step(100), 0);
    EXPECT_EQ(learner.state().iteration, kept.iteration);
    EXPECT_TRUE(sameBits(learner.state().y, kept.y));
    ASSERT_TRUE(learner.divergence().has_value());
    EXPECT_EQ(learner.divergence()->quantity, report.quantity);
    EXPECT_EQ(learner.divergence()->iteration, report.iteration);

    // A reset with the same settings diverges the same way (deterministic, not random).
    learner.reset();
    EXPECT_FALSE(learner.divergence().has_value());
    EXPECT_EQ(learner.iteration(), 0);
    learner.step(20000);
    ASSERT_TRUE(learner.divergence().has_value());
    EXPECT_EQ(learner.divergence()->quantity, report.quantity);
    EXPECT_EQ(learner.divergence()->iteration, report.iteration);

    // Fixing the setting and resetting runs normally.
    ASSERT_FALSE(learner.setSettings(Settings{}));
    learner.reset();
    EXPECT_FALSE(learner.divergence().has_value());
    EXPECT_EQ(learner.step(5000), 5000);
    EXPECT_FALSE(learner.divergence().has_value());
    EXPECT_TRUE(finite(learner.state()));
    EXPECT_EQ(learner.state().iteration, 5000);
}

TEST_P(DivergingSettings, RestoringTheKeptStateClearsTheReport)
{
    const DivergingCase &c = GetParam();
    Learner learner(c.method, c.settings, 2.0 * kPi / 3.0, 11);
    learner.step(20000);
    ASSERT_TRUE(learner.divergence().has_value());
    const LearnerState kept = learner.state();
    // The kept state is a valid state: it restores (it can sit next to an overflow, so only a
    // reset, not a change of setting, is sure to run on).
    Learner other(c.method, Settings{}, 2.0 * kPi / 3.0, 11);
    ASSERT_FALSE(other.restore(kept));
    EXPECT_EQ(other.iteration(), kept.iteration);
    EXPECT_FALSE(other.divergence().has_value());
    ASSERT_FALSE(learner.restore(kept));
    EXPECT_FALSE(learner.divergence().has_value());
}

INSTANTIATE_TEST_SUITE_P(
    LargeSteps, DivergingSettings,
    ::testing::Values(
        DivergingCase{"PlmLargeDtFastPhase", Method::Plm, with(0.5, &Settings::mu, 100.0)},
        DivergingCase{"SnmLargeDtFastPhase", Method::Snm, with(0.5, &Settings::mu, 100.0)},
        DivergingCase{"PlmLargeDtFastMembrane", Method::Plm, with(0.5, &Settings::gamma, 0.01)},
        DivergingCase{"SnmLargeDtFastMembrane", Method::Snm, with(0.5, &Settings::gamma, 0.01)}),
    [](const ::testing::TestParamInfo<DivergingCase> &info) { return info.param.name; });

TEST(DivergingSettings, RestoreRefusesNonFiniteStates)
{
    Learner learner(Method::Plm, Settings{}, kPi, 1);
    learner.step(100);
    const LearnerState good = learner.state();
    LearnerState bad = good;
    bad.w[3][2] = std::nan("");
    EXPECT_TRUE(learner.restore(bad).has_value());
    bad = good;
    bad.a = INFINITY;
    EXPECT_TRUE(learner.restore(bad).has_value());
    bad = good;
    bad.iteration = -1;
    EXPECT_TRUE(learner.restore(bad).has_value());
    bad = good;
    bad.method = Method::Snm;
    EXPECT_TRUE(learner.restore(bad).has_value());
    // Refused input changes nothing.
    EXPECT_EQ(learner.iteration(), 100);
    EXPECT_TRUE(sameBits(learner.state().y, good.y));
}
