// The sweep returns the rows a single Learner gives when measureGait() is evaluated every K
// iterations, with any number of threads.

#include <gtest/gtest.h>

#include <atomic>
#include <stdexcept>

#include "gaitprobe.h"
#include "gaitsweep.h"
#include "learner.h"
#include "seededrandom.h"

using namespace gaitlab;

// The thesis's body (SPEC §1): what these tests check against its numbers.
const int kSixLegs = gaitlab::LegLayout::hexapod().count();

namespace {

// The row the definition gives: a Learner, measureGait() at K, 2K, ..., iterations.
SweepRow singleLearnerRow(const SweepSpec &spec, double dphi, std::uint64_t seed)
{
    Learner learner(spec.method, spec.settings, dphi, seed);
    SweepRow row;
    row.dphi = dphi;
    row.seed = seed;
    for (std::int64_t done = 0; done < spec.iterations;) {
        const std::int64_t chunk = std::min(spec.checkEvery, spec.iterations - done);
        learner.step(chunk);
        done += chunk;
        const GaitMeasurement gait = learner.measureGait();
        if (!gait.correct)
            row.convergedIteration = -1;
        else if (row.convergedIteration < 0)
            row.convergedIteration = done;
        row.correct = gait.correct;
        row.mirrored = gait.mirrored;
        row.gaitError = gait.gaitError;
        row.mirroredError = gait.mirroredError;
        row.amplitude = gait.minimumAmplitude();
    }
    row.diverged = learner.divergence().has_value();
    return row;
}

void expectSameRow(const SweepRow &a, const SweepRow &b)
{
    SCOPED_TRACE("dphi " + std::to_string(b.dphi) + " seed " + std::to_string(b.seed));
    EXPECT_EQ(a.dphi, b.dphi);
    EXPECT_EQ(a.seed, b.seed);
    EXPECT_EQ(a.correct, b.correct);
    EXPECT_EQ(a.mirrored, b.mirrored);
    EXPECT_EQ(a.gaitError, b.gaitError);
    EXPECT_EQ(a.mirroredError, b.mirroredError);
    EXPECT_EQ(a.convergedIteration, b.convergedIteration);
    EXPECT_EQ(a.amplitude, b.amplitude);
    EXPECT_EQ(a.diverged, b.diverged);
}

SweepSpec threeOffsetsFourSeeds(Method method, std::int64_t iterations)
{
    SweepSpec spec;
    spec.method = method;
    spec.dphis = {kPi / 3.0, 2.0 * kPi / 3.0, kPi};
    spec.seedFrom = 1;
    spec.seedTo = 4;
    spec.iterations = iterations;
    spec.checkEvery = 250;
    return spec;
}

} // namespace

TEST(GaitSweep, PlmRowsAreTheSingleLearnerRows)
{
    const SweepSpec spec = threeOffsetsFourSeeds(Method::Plm, 10000);
    GaitSweep sweep(spec);
    const std::vector<SweepRow> rows = sweep.run();
    ASSERT_EQ(rows.size(), 12u);
    std::size_t i = 0;
    for (double dphi : spec.dphis)
        for (std::uint64_t seed = 1; seed <= 4; ++seed)
            expectSameRow(rows[i++], singleLearnerRow(spec, dphi, seed));
    // A correct gait has a convergence checkpoint, an incorrect one has none.
    int correct = 0;
    for (const SweepRow &row : rows) {
        correct += row.correct ? 1 : 0;
        if (row.correct) {
            EXPECT_GT(row.convergedIteration, 0);
            EXPECT_LE(row.convergedIteration, spec.iterations);
        } else {
            EXPECT_EQ(row.convergedIteration, -1);
        }
    }
    EXPECT_GT(correct, 0);
}

TEST(GaitSweep, SnmRowsAreTheSingleLearnerRows)
{
    const SweepSpec spec = threeOffsetsFourSeeds(Method::Snm, 3000);
    GaitSweep sweep(spec);
    const std::vector<SweepRow> rows = sweep.run();
    ASSERT_EQ(rows.size(), 12u);
    std::size_t i = 0;
    for (double dphi : spec.dphis)
        for (std::uint64_t seed = 1; seed <= 4; ++seed)
            expectSameRow(rows[i++], singleLearnerRow(spec, dphi, seed));
}

TEST(GaitSweep, ThreadsGiveTheRowsOfOneThread)
{
    SweepSpec spec = threeOffsetsFourSeeds(Method::Plm, 2000);
    spec.seedTo = 40;
    const std::vector<SweepRow> one = GaitSweep(spec).run();
    spec.threads = 2;
    const std::vector<SweepRow> two = GaitSweep(spec).run();
    spec.threads = 5;
    const std::vector<SweepRow> five = GaitSweep(spec).run();
    ASSERT_EQ(one.size(), 120u);
    ASSERT_EQ(two.size(), one.size());
    ASSERT_EQ(five.size(), one.size());
    for (std::size_t i = 0; i < one.size(); ++i) {
        expectSameRow(two[i], one[i]);
        expectSameRow(five[i], one[i]);
    }
}

TEST(GaitSweep, ReportsProgressAndHonoursCancel)
{
    SweepSpec spec = threeOffsetsFourSeeds(Method::Plm, 1000);
    std::atomic<std::int64_t> last{0};
    GaitSweep sweep(spec);
    sweep.run([&](std::int64_t done, std::int64_t total) {
        EXPECT_EQ(total, 12 * 1000);
        last = std::max<std::int64_t>(last, done);
    });
    EXPECT_EQ(last.load(), 12 * 1000);
    EXPECT_FALSE(sweep.wasCancelled());

    std::atomic<bool> cancel{true};
    const std::vector<SweepRow> rows = sweep.run({}, &cancel);
    EXPECT_TRUE(rows.empty());
    EXPECT_TRUE(sweep.wasCancelled());
}

// Issue 10: once every lane of a block has diverged the batch clock stops; the sweep must
// still end, with diverged rows, and never report more work than it has. Progress past the
// total throws, which ends a sweep that would otherwise spin for ever.
TEST(GaitSweep, EndsWhenEveryLaneDiverged)
{
    for (const std::int64_t iterations : {1, 1000}) {
        SweepSpec spec;
        spec.method = Method::Snm;
        spec.settings.dt = 0.5;
        spec.dphis = {1.0};
        spec.seedFrom = 1;
        spec.seedTo = 3;
        spec.iterations = iterations;
        GaitSweep sweep(spec);
        std::atomic<std::int64_t> last{0};
        const std::vector<SweepRow> rows = sweep.run([&](std::int64_t done, std::int64_t total) {
            if (done > total)
                throw std::runtime_error("progress past the total");
            last = std::max<std::int64_t>(last, done);
        });
        ASSERT_EQ(rows.size(), 3u);
        for (const SweepRow &row : rows) {
            EXPECT_TRUE(row.diverged);
            EXPECT_FALSE(row.correct);
        }
        EXPECT_EQ(last.load(), 3 * iterations);
    }
}

TEST(GaitSweep, DphiValuesIncludeBothEnds)
{
    const std::vector<double> values = GaitSweep::dphiValues(0.1, 3.1, 0.1);
    ASSERT_EQ(values.size(), 31u);
    EXPECT_DOUBLE_EQ(values.front(), 0.1);
    EXPECT_NEAR(values.back(), 3.1, 1e-12);
    EXPECT_EQ(GaitSweep::dphiValues(1.0, 1.0, 0.5).size(), 1u);
    EXPECT_TRUE(GaitSweep::dphiValues(2.0, 1.0, 0.5).empty());
}

// The probe is measureGait() with the trajectory shared: the same bits for any weights,
// near the cycle (a learned gait) or anywhere (random weights, far weights).
TEST(GaitProbe, MeasuresWhatMeasureGaitMeasures)
{
    const Settings settings;
    Learner learner(Method::Plm, settings, 2.0 * kPi / 3.0, 3);
    learner.step(5000);
    const Vec4 y = learner.state().y;
    const GaitProbe probe(y, settings);
    SeededRandom random(42);
    for (int trial = 0; trial < 40; ++trial) {
        std::array<Vec4, kMaxLegs> w = learner.state().w;
        const double spread = trial < 10 ? 0.0 : (trial < 30 ? 0.5 : 40.0);
        for (auto &leg : w)
            for (double &v : leg)
                v += spread * random.uniform(-1.0, 1.0);
        const GaitMeasurement expected =
            measureGait(y, w, settings, LegLayout::hexapod(), {2.0 * kPi / 3.0, kPi});
        const GaitMeasurement got = probe.measure(w, LegLayout::hexapod(), {2.0 * kPi / 3.0, kPi});
        SCOPED_TRACE(trial);
        EXPECT_EQ(got.valid, expected.valid);
        EXPECT_EQ(got.period, expected.period);
        for (int leg = 0; leg < kSixLegs; ++leg) {
            EXPECT_EQ(got.phase[leg], expected.phase[leg]);
            EXPECT_EQ(got.amplitude[leg], expected.amplitude[leg]);
        }
        EXPECT_EQ(got.gaitError, expected.gaitError);
        EXPECT_EQ(got.mirroredError, expected.mirroredError);
        EXPECT_EQ(got.correct, expected.correct);
    }
}
