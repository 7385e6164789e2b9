// The learners beyond the thesis (SPEC §12): any body, any gait of the (dphi, theta) family,
// and legs that fail while the learner runs.

#include <gtest/gtest.h>

#include <cstring>
#include <string>

#include "gaitsweep.h"
#include "learner.h"
#include "phaselearnerbatch.h"

using namespace gaitlab;

namespace {

struct BodyGait
{
    int pairs;
    std::string name; // a named gait of the body, or "" for the (dphi, theta) below
    GaitSpec gait;
};

// gtest prints parameters through this, not as bytes.
void PrintTo(const BodyGait &c, std::ostream *out)
{
    *out << c.pairs * 2 << " legs " << (c.name.empty() ? "free" : c.name) << " (" << c.gait.dphi
         << ", " << c.gait.theta << ")";
}

GaitSpec specOf(const BodyGait &c)
{
    return c.name.empty() ? c.gait : *findGait(LegLayout::symmetric(c.pairs), c.name);
}

std::vector<SweepRow> learnSeeds(Method method, const BodyGait &c, std::uint64_t seeds,
                                 std::int64_t iterations)
{
    SweepSpec spec;
    spec.method = method;
    spec.legs = LegLayout::symmetric(c.pairs);
    const GaitSpec gait = specOf(c);
    spec.dphis = {gait.dphi};
    spec.thetas = {gait.theta};
    spec.seedFrom = 1;
    spec.seedTo = seeds;
    spec.iterations = iterations;
    spec.checkEvery = 500;
    spec.threads = 2;
    return GaitSweep(spec).run();
}

} // namespace

class EveryBodyEveryGait : public ::testing::TestWithParam<BodyGait>
{};

// SPEC §12: every gait on every body correct from random starts, 16 seeds. By 12000
// iterations: the slowest seed of the thesis's own wave gait settles at 10000.
TEST_P(EveryBodyEveryGait, PhaseLearningFindsIt)
{
    const BodyGait c = GetParam();
    for (const SweepRow &row : learnSeeds(Method::Plm, c, 16, 12000)) {
        EXPECT_TRUE(row.correct) << c.pairs * 2 << " legs, " << c.name << " seed " << row.seed
                                 << ": error " << row.gaitError;
        EXPECT_GT(row.amplitude, 0.8) << "seed " << row.seed;
    }
}

INSTANTIATE_TEST_SUITE_P(Gaits, EveryBodyEveryGait,
                         ::testing::Values(BodyGait{3, "ripple", {}}, BodyGait{3, "", {2.5, 2.0}},
                                           BodyGait{3, "wave", {}}, BodyGait{2, "walk", {}},
                                           BodyGait{2, "trot", {}}, BodyGait{2, "bound", {}},
                                           BodyGait{4, "wave", {}}, BodyGait{4, "alternating", {}},
                                           BodyGait{4, "", {1.2, 0.5}}),
                         [](const ::testing::TestParamInfo<BodyGait> &info) {
                             std::string name =
                                 std::to_string(info.param.pairs * 2) + "legs_" +
                                 (info.param.name.empty() ? "free" : info.param.name);
                             return name;
                         });

// The contralateral term is shifted by theta - pi; at theta = pi it is the thesis's, and the
// coupling table of six legs is Eq. 30-38: front and hind keep +-dphi from the middle leg.
TEST(PhaseCouplings, SixLegsAreEquations30To38)
{
    const LegLayout legs = LegLayout::hexapod();
    const double dphi = 2.0 * kPi / 3.0;
    const PhaseCouplings c = phaseCouplings(legs, {dphi, kPi}, {});
    EXPECT_EQ(c[0].neighbour, 4); // front left keeps +dphi from middle left
    EXPECT_EQ(c[0].offset, dphi);
    EXPECT_EQ(c[2].neighbour, 4); // hind left keeps -dphi from it
    EXPECT_EQ(c[2].offset, -dphi);
    EXPECT_EQ(c[4].neighbour, -1); // the middle leg is the hub
    for (int leg = 0; leg < 6; ++leg) {
        EXPECT_EQ(c[leg].twin, leg ^ 1);
        EXPECT_EQ(c[leg].shift, 0.0);
        EXPECT_FALSE(c[leg].frozen);
    }
}

// The AVX-512 PLM kernel of a whole body takes each leg's neighbour from towardsHub at compile
// time (plmlanes.h); it must be the one phaseCouplings finds.
TEST(PhaseCouplings, AWholeBodysNeighbourIsTheNextLegTowardsTheHub)
{
    static_assert(LegLayout::hexapod().towardsHub(0) == 4, "front left -> middle left");
    static_assert(LegLayout::hexapod().towardsHub(4) == -1, "middle left is the hub");
    for (int pairs : {2, 3, 4}) {
        const LegLayout legs = LegLayout::symmetric(pairs);
        const double dphi = 1.0, theta = 2.0;
        const PhaseCouplings c = phaseCouplings(legs, {dphi, theta}, {});
        int hubs = 0;
        for (int leg = 0; leg < legs.count(); ++leg) {
            EXPECT_EQ(legs.towardsHub(leg), c[leg].neighbour) << pairs << " pairs, leg " << leg;
            hubs += legs.towardsHub(leg) < 0;
            // The kernel also keeps one shift per side and one offset per side of the hub.
            EXPECT_EQ(c[leg].shift, legs.isLeft(leg) ? theta - kPi : kPi - theta);
            if (legs.towardsHub(leg) >= 0)
                EXPECT_EQ(c[leg].offset, legs.rank(leg) < legs.hubRank() ? -dphi : dphi);
        }
        EXPECT_EQ(hubs, 2) << "one hub per side";
    }
    // The octopod's chain: hind -> hind middle -> front middle (the hub) <- front.
    const LegLayout octopod = LegLayout::symmetric(4);
    EXPECT_EQ(octopod.towardsHub(2), 6);
    EXPECT_EQ(octopod.towardsHub(6), 4);
    EXPECT_EQ(octopod.towardsHub(0), 4);
    EXPECT_EQ(octopod.towardsHub(4), -1);
}

TEST(PhaseCouplings, AFailedHubHandsOverAndNeighboursCoupleAcrossTheGap)
{
    const LegLayout legs = LegLayout::hexapod();
    LegMask failed;
    failed.set(4); // middle left
    const double dphi = 1.0;
    const PhaseCouplings c = phaseCouplings(legs, {dphi, 4.0}, failed);
    EXPECT_TRUE(c[4].frozen);
    EXPECT_EQ(c[5].twin, -1);      // middle right loses its twin
    EXPECT_EQ(c[2].neighbour, -1); // hind left is the new hub
    EXPECT_EQ(c[0].neighbour, 2);  // front left keeps 2 dphi from it
    EXPECT_DOUBLE_EQ(c[0].offset, 2.0 * dphi);
    EXPECT_DOUBLE_EQ(c[0].shift, 4.0 - kPi);
    EXPECT_DOUBLE_EQ(c[1].shift, kPi - 4.0);
    // An offset across the gap beyond pi is taken the short way round.
    const PhaseCouplings tripod = phaseCouplings(legs, {kPi, kPi}, failed);
    EXPECT_NEAR(tripod[0].offset, 0.0, 1e-12);
}

// A failed leg's neuron falls silent and its weights freeze; the others carry on without a
// reset and keep the gait over the legs that are left.
TEST(FailedLegs, FreezeSilenceAndTheRestKeepTheGait)
{
    for (Method method : {Method::Plm, Method::Snm}) {
        Learner learner(method, Settings{}, LegLayout::hexapod(), {kPi, kPi}, 1);
        learner.step(8000);
        LegMask failed;
        failed.set(1); // front right
        ASSERT_FALSE(learner.setFailedLegs(failed));
        const LearnerState before = learner.state();
        EXPECT_EQ(before.pulses[1], 0.0);
        learner.step(6000);
        const LearnerState &after = learner.state();
        EXPECT_EQ(after.iteration, 14000); // no reset
        EXPECT_EQ(std::memcmp(&after.w[1], &before.w[1], sizeof(Vec4)), 0);
        EXPECT_EQ(after.m[1], before.m[1]);
        EXPECT_EQ(after.eps[1], before.eps[1]);
        EXPECT_EQ(after.pulses[1], 0.0);
        EXPECT_TRUE(after.failed[1]);
        const GaitMeasurement gait = learner.measureGait();
        EXPECT_TRUE(gait.failed[1]);
        if (method == Method::Plm) // SNM's tripod is correct too, but is not the claim here
            EXPECT_TRUE(gait.correct) << "error " << gait.gaitError;
    }
}

TEST(FailedLegs, RestoredLegsLearnAgain)
{
    Learner learner(Method::Plm, Settings{}, LegLayout::hexapod(), {2.0 * kPi / 3.0, kPi}, 2);
    LegMask failed;
    failed.set(4);
    ASSERT_FALSE(learner.setFailedLegs(failed));
    learner.step(4000);
    ASSERT_FALSE(learner.setFailedLegs({}));
    learner.step(8000);
    const GaitMeasurement gait = learner.measureGait();
    EXPECT_TRUE(gait.correct) << gait.gaitError;
    EXPECT_FALSE(gait.failed.any());
}

TEST(FailedLegs, BadMasksAreRefusedAndChangeNothing)
{
    Learner learner(Method::Plm, Settings{}, LegLayout::symmetric(2), {kPi, kPi}, 1);
    LegMask outside;
    outside.set(5); // a quadruped has legs 1-4
    EXPECT_TRUE(learner.setFailedLegs(outside));
    EXPECT_TRUE(learner.setFailedLegs(learner.legs().all()));
    EXPECT_FALSE(learner.failedLegs().any());
}

TEST(FailedLegs, ReferenceLegFailureMovesTheReadout)
{
    Learner learner(Method::Plm, Settings{}, LegLayout::hexapod(), {kPi / 3.0, kPi}, 3);
    learner.step(6000);
    LegMask failed;
    failed.set(3); // leg 4, the reference
    ASSERT_FALSE(learner.setFailedLegs(failed));
    learner.step(4000);
    const GaitMeasurement gait = learner.measureGait();
    EXPECT_EQ(gait.reference, 2);
    EXPECT_EQ(gait.phase[2], 0.0);
    EXPECT_TRUE(gait.correct) << gait.gaitError;
}

// SNM for any body: the target distances of §5 from this table's phases. It need not be
// perfect; it must learn (amplitudes) and stay finite on every body.
TEST(SpecialNormBodies, LearnsOnEveryBody)
{
    for (int pairs = 2; pairs <= 4; ++pairs) {
        const LegLayout legs = LegLayout::symmetric(pairs);
        Learner learner(Method::Snm, Settings{}, legs, {kPi, kPi}, 1);
        learner.step(20000);
        ASSERT_FALSE(learner.divergence());
        const GaitMeasurement gait = learner.measureGait();
        EXPECT_TRUE(gait.valid);
        EXPECT_GT(gait.minimumAmplitude(), 0.5) << pairs * 2 << " legs";
    }
}

// Sweeping theta: rows carry it, every (dphi, theta, seed) is a lane, and threads do not
// change a bit.
TEST(SweepTheta, TwoAnglesDeterministicOverThreads)
{
    SweepSpec spec;
    spec.legs = LegLayout::symmetric(2);
    spec.dphis = {kPi / 2.0, kPi};
    spec.thetas = {0.0, kPi};
    spec.seedFrom = 1;
    spec.seedTo = 6;
    spec.iterations = 3000;
    spec.checkEvery = 1000;
    spec.threads = 1;
    const std::vector<SweepRow> one = GaitSweep(spec).run();
    spec.threads = 2;
    const std::vector<SweepRow> two = GaitSweep(spec).run();
    ASSERT_EQ(one.size(), 2u * 2u * 6u);
    for (std::size_t i = 0; i < one.size(); ++i) {
        EXPECT_EQ(one[i].theta, two[i].theta);
        EXPECT_EQ(one[i].gaitError, two[i].gaitError);
    }
    EXPECT_EQ(one[0].theta, 0.0);
    EXPECT_EQ(one[6].theta, kPi);
    const auto summaries = GaitSweep::summarize(one);
    ASSERT_EQ(summaries.size(), 4u);
    EXPECT_EQ(summaries[1].theta, kPi);
    // The same lane alone: a Learner of that body and gait gives the same error.
    Learner learner(Method::Plm, Settings{}, spec.legs, {kPi / 2.0, kPi}, 3);
    learner.step(3000);
    EXPECT_EQ(learner.measureGait().gaitError, one[6 + 2].gaitError);
}
