#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <map>
#include <tuple>
#include <vector>

#include "hexapodwalk.h"
#include "hexapodworld.h"
#include "learner.h"
#include "seededrandom.h"

using namespace gaitlab;

// The thesis's body (SPEC §1): what these tests check against its numbers.
const int kSixLegs = gaitlab::LegLayout::hexapod().count();

namespace {

constexpr double kWave = kPi / 3;
constexpr double kTransition = 2 * kPi / 3;
constexpr double kTripod = kPi;
constexpr int kWalkIterations = 3000;  // 30 s at dt = 0.01
constexpr int kSettleIterations = 700; // one period watching, then one full cycle

struct Walked
{
    HexapodReport report;
    std::vector<int> swinging;                      // legs in swing after each iteration
    std::vector<std::array<bool, kMaxLegs>> stance; // footfall diagram
    std::vector<double> margin;
    std::vector<Point2> trunk;
    bool finite = true;
};

Walked walkUncached(double dphi, bool ideal, HexapodConfig config, std::uint64_t seed,
                    int iterations);

// PLM learns 20000 iterations (seed 1), then walks 30 s while it keeps learning. Walks with
// the default robot are computed once per test program.
Walked walk(double dphi, bool ideal, HexapodConfig config = {}, std::uint64_t seed = 1,
            int iterations = kWalkIterations)
{
    const HexapodConfig defaults;
    bool standard = config.stepLength == defaults.stepLength;
    for (int leg = 0; leg < kSixLegs; ++leg)
        standard = standard && !config.disabled[leg];
    if (!standard)
        return walkUncached(dphi, ideal, config, seed, iterations);
    static std::map<std::tuple<double, bool, std::uint64_t, int>, Walked> cache;
    const auto key = std::make_tuple(dphi, ideal, seed, iterations);
    auto found = cache.find(key);
    if (found == cache.end())
        found = cache.emplace(key, walkUncached(dphi, ideal, config, seed, iterations)).first;
    return found->second;
}

Walked walkUncached(double dphi, bool ideal, HexapodConfig config, std::uint64_t seed,
                    int iterations)
{
    Learner learner(Method::Plm, Settings{}, dphi, seed);
    learner.step(20000);
    HexapodWalk walker(config, ideal);
    Walked result;
    for (int k = 0; k < iterations; ++k) {
        EXPECT_TRUE(walker.step(learner));
        const HexapodWorld &world = walker.world();
        result.swinging.push_back(world.swingingCount());
        std::array<bool, kMaxLegs> stance{};
        for (int leg = 0; leg < kSixLegs; ++leg) {
            stance[leg] = world.inStance(leg);
            const Point2 foot = world.footPosition(leg);
            result.finite = result.finite && std::isfinite(foot.x) && std::isfinite(foot.y);
        }
        result.stance.push_back(stance);
        result.margin.push_back(world.stabilityMargin());
        result.trunk.push_back(world.trunkPosition());
    }
    result.report = walker.report();
    return result;
}

const char *gaitName(double dphi)
{
    return dphi == kWave ? "wave" : dphi == kTransition ? "transition" : "tripod";
}

} // namespace

TEST(HexapodWorld, StandsStillWithoutAGaitAndStartsStable)
{
    HexapodWorld world;
    EXPECT_TRUE(world.staticallyStable());
    EXPECT_EQ(world.supportPolygon().size(), 4u);     // middle feet lie on the edges
    EXPECT_NEAR(world.stabilityMargin(), 0.08, 1e-6); // centre to the front/hind foot line
    for (int k = 0; k < 500; ++k)
        world.step(0.01, GaitCommand{});
    EXPECT_LT(world.report().distance, 1e-6);
    EXPECT_EQ(world.report().unstableFraction, 0.0);
}

TEST(HexapodWorld, LearnedAndIdealGaitsWalkForwardsStraight)
{
    const double trunkLength = HexapodConfig{}.trunkLength;
    for (bool ideal : {false, true})
        for (double dphi : {kWave, kTransition, kTripod}) {
            const Walked w = walk(dphi, ideal);
            SCOPED_TRACE(std::string(gaitName(dphi)) + (ideal ? " ideal" : " learned"));
            EXPECT_GE(w.report.forwardDistance, 2.0 * trunkLength);
            EXPECT_LT(std::abs(w.report.headingDriftDeg), 10.0);
            EXPECT_LT(std::abs(w.report.travelDirectionDeg), 10.0);
            EXPECT_TRUE(w.finite);
            // The trunk is pushed, not teleported: no jump bigger than 5 mm per 10 ms.
            for (std::size_t k = 1; k < w.trunk.size(); ++k)
                ASSERT_LT(
                    std::hypot(w.trunk[k].x - w.trunk[k - 1].x, w.trunk[k].y - w.trunk[k - 1].y),
                    0.005);
            for (int leg = 0; leg < kSixLegs; ++leg)
                EXPECT_GE(w.report.steps[leg], 11) << leg; // about 30 s / 2.2 s per cycle
        }
}

// The legs push the trunk through springs, not rails: a robot pushing with one side only turns
// away from it, the mirror image the other way, while an intact one keeps its heading.
TEST(HexapodWorld, OneSidedThrustTurnsTheTrunk)
{
    const auto heading = [](std::initializer_list<int> disabled) {
        HexapodConfig config;
        for (int leg : disabled)
            config.disabled[leg] = true;
        HexapodWalk walk(config, true);
        for (int i = 0; i < 1000; ++i) // 10 s of the ideal wave
            walk.step({}, 2.2167, {kWave, kPi}, 0.01);
        return walk.report().headingDriftDeg;
    };
    const double leftOnly = heading({1, 3, 4, 5});  // L1 and L3 push
    const double rightOnly = heading({0, 2, 4, 5}); // R1 and R3 push
    const double intact = heading({});
    EXPECT_LT(leftOnly, -10.0); // clockwise: the pushing side is on the left
    EXPECT_GT(rightOnly, 10.0);
    EXPECT_NEAR(leftOnly, -rightOnly, 0.25 * std::abs(rightOnly)); // the sides step at other times
    EXPECT_LT(std::abs(intact), 2.0);
}

TEST(HexapodWorld, FasterGaitsWithLessSwingOverlapAreFaster)
{
    for (bool ideal : {false, true}) {
        const double wave = walk(kWave, ideal).report.speed;
        const double transition = walk(kTransition, ideal).report.speed;
        const double tripod = walk(kTripod, ideal).report.speed;
        EXPECT_GT(tripod, transition * 1.15) << ideal;
        EXPECT_GT(transition, wave * 1.1) << ideal;
        // Stance speed L / (T - swing): wave 1.2 L/T, transition 1.5 L/T, tripod 2 L/T.
        const double unit = HexapodConfig{}.stepLength / 2.22;
        EXPECT_NEAR(walk(kTripod, ideal, {}, 1, 6000).report.speed, 2.0 * unit, 0.1 * unit);
    }
}

TEST(HexapodWorld, WaveIsNeverUnstableAndKeepsALargerMarginThanTripod)
{
    for (bool ideal : {false, true}) {
        const Walked wave = walk(kWave, ideal);
        const Walked tripod = walk(kTripod, ideal);
        SCOPED_TRACE(ideal ? "ideal" : "learned");
        EXPECT_EQ(wave.report.unstableFraction, 0.0);
        EXPECT_GT(wave.report.minStabilityMargin, 0.02);
        EXPECT_GT(wave.report.minStabilityMargin, tripod.report.minStabilityMargin + 0.01);
        for (double m : wave.margin)
            ASSERT_GT(m, 0.0);
    }
}

TEST(HexapodWorld, WaveSwingsOneLegAtATimeTripodThree)
{
    for (bool ideal : {false, true}) {
        SCOPED_TRACE(ideal ? "ideal" : "learned");
        const Walked wave = walk(kWave, ideal);
        const Walked tripod = walk(kTripod, ideal);
        int waveOne = 0, tripodThree = 0, settled = 0;
        for (std::size_t k = kSettleIterations; k < wave.swinging.size(); ++k) {
            ++settled;
            ASSERT_LE(wave.swinging[k], 1) << k;
            ASSERT_LE(tripod.swinging[k], 3) << k;
            waveOne += wave.swinging[k] == 1;
            tripodThree += tripod.swinging[k] == 3;
            // A tripod off by one iteration: a leg of the group lifts one iteration late;
            // never two iterations in a row.
            if (tripod.swinging[k] != 3)
                ASSERT_EQ(tripod.swinging[k - 1], 3) << k;
        }
        if (ideal) { // target phases: exact handovers at every iteration
            EXPECT_EQ(waveOne, settled);
            EXPECT_EQ(tripodThree, settled);
        } else { // learned phases are exact to about one iteration (SPEC §7)
            EXPECT_GE(waveOne, 0.98 * settled);
            EXPECT_GE(tripodThree, 0.98 * settled);
        }
    }
}

TEST(HexapodWorld, DisabledLegNeverTouchesDownAndChangesTheFootfall)
{
    HexapodConfig config;
    config.disabled[4] = true; // leg 5, middle left
    const Walked normal = walk(kWave, false);
    const Walked lame = walk(kWave, false, config);
    EXPECT_EQ(lame.report.steps[4], 0);
    EXPECT_EQ(lame.report.stanceFraction[4], 0.0);
    EXPECT_GT(normal.report.stanceFraction[4], 0.7);
    int differences = 0;
    for (std::size_t k = 0; k < lame.stance.size(); ++k) {
        ASSERT_FALSE(lame.stance[k][4]) << k;
        differences += lame.stance[k] != normal.stance[k];
    }
    EXPECT_GT(differences, 1000);
    for (int leg = 0; leg < kSixLegs; ++leg)
        if (leg != 4)
            EXPECT_GE(lame.report.steps[leg], 11) << leg;
    EXPECT_TRUE(lame.finite);
    EXPECT_GT(lame.report.forwardDistance, 0.4);
    // Five legs: the support polygon never has more than five corners and is smaller.
    EXPECT_LT(lame.report.minStabilityMargin, normal.report.minStabilityMargin);
}

TEST(HexapodWorld, RuntimeDisableLiftsTheFootAndResetRestoresIt)
{
    HexapodWalk walker;
    Learner learner(Method::Plm, Settings{}, kTripod, 2);
    learner.step(20000);
    for (int k = 0; k < 500; ++k)
        walker.step(learner);
    walker.world().setLegEnabled(0, false);
    EXPECT_FALSE(walker.world().inStance(0));
    const auto stepsBefore = walker.report().steps[0];
    for (int k = 0; k < 800; ++k) {
        walker.step(learner);
        ASSERT_FALSE(walker.world().inStance(0));
    }
    EXPECT_EQ(walker.report().steps[0], stepsBefore);
    walker.world().setLegEnabled(0, true);
    for (int k = 0; k < 400; ++k)
        walker.step(learner);
    EXPECT_GT(walker.report().steps[0], stepsBefore); // swings again on its next trigger
    walker.reset();
    EXPECT_EQ(walker.report().iterations, 0);
    EXPECT_DOUBLE_EQ(walker.world().trunkPosition().x, HexapodWorld().trunkPosition().x);
    for (int leg = 0; leg < kSixLegs; ++leg)
        EXPECT_TRUE(walker.world().inStance(leg));
}

TEST(HexapodWorld, StepLengthScalesTheSpeedAndIsValidated)
{
    HexapodConfig shortSteps;
    shortSteps.stepLength = 0.02;
    HexapodConfig longSteps;
    longSteps.stepLength = 0.08;
    const double slow = walk(kTransition, true, shortSteps).report.speed;
    const double fast = walk(kTransition, true, longSteps).report.speed;
    EXPECT_NEAR(fast / slow, 4.0, 0.2);
    HexapodWorld world;
    EXPECT_TRUE(world.setStepLength(0.2).has_value());
    EXPECT_TRUE(world.setStepLength(std::nan("")).has_value());
    EXPECT_FALSE(world.setStepLength(0.1).has_value());
    EXPECT_DOUBLE_EQ(world.config().stepLength, 0.1);
    HexapodConfig bad;
    bad.trunkMass = -1.0;
    EXPECT_TRUE(HexapodWorld::validate(bad).has_value());
    EXPECT_TRUE(world.reset(bad).has_value());
    EXPECT_DOUBLE_EQ(world.config().trunkMass, HexapodConfig{}.trunkMass);
}

TEST(HexapodWorld, NeverProducesNanUnderExtremeValidSettings)
{
    SeededRandom random(7);
    struct Case
    {
        double stepLength, dt, period, dphi, mass, damping, force;
    };
    const Case cases[] = {
        {0.1, 0.5, 0.05, kPi, 0.75, 0.0, 1000.0},   {0.005, 1e-4, 1000.0, 1e-6, 50.0, 100.0, 1.0},
        {0.1, 0.01, 0.02, 1e-3, 0.75, 0.0, 1000.0}, {0.1, 0.2, 2.2, kPi, 50.0, 0.0, 1000.0},
        {0.05, 0.01, 1e9, kPi / 2, 2.0, 4.0, 50.0}, {0.1, 0.05, 0.3, 3.0, 0.75, 100.0, 1000.0},
        {0.1, 0.5, 0.6, kPi, 2.0, 4.0, 50.0},       {0.005, 0.5, 1e-3, kPi, 2.0, 0.0, 1000.0},
    };
    for (const Case &c : cases) {
        HexapodConfig config;
        config.stepLength = c.stepLength;
        config.trunkMass = c.mass;
        config.linearDamping = c.damping;
        config.angularDamping = c.damping;
        config.maxLegForce = c.force;
        config.disabled[1] = random.uniform01() < 0.5;
        ASSERT_FALSE(HexapodWorld::validate(config).has_value());
        HexapodWalk walker(config, false);
        const int iterations = c.dt >= 0.1 ? 400 : 2000; // 100 substeps per iteration at 0.5
        for (int k = 0; k < iterations; ++k) {
            std::array<double, kMaxLegs> pulses{};
            for (double &p : pulses)
                p = random.uniform01();
            walker.setIdealPhases(k % 200 < 50);
            walker.step(pulses, c.period, {c.dphi, kPi}, c.dt);
            const HexapodWorld &world = walker.world();
            const Point2 p = world.trunkPosition();
            const Point2 v = world.trunkVelocity();
            ASSERT_TRUE(std::isfinite(p.x) && std::isfinite(p.y) && std::isfinite(v.x) &&
                        std::isfinite(v.y) && std::isfinite(world.trunkHeading()) &&
                        std::isfinite(world.stabilityMargin()))
                << "step " << c.stepLength << " dt " << c.dt << " k " << k;
            for (int leg = 0; leg < kSixLegs; ++leg) {
                const Point2 foot = world.footPosition(leg);
                ASSERT_TRUE(std::isfinite(foot.x) && std::isfinite(foot.y));
                // The feet stay on their legs (a leg is ~0.1 m, the step at most 0.1 m).
                const Point2 hip = world.hipPosition(leg);
                ASSERT_LT(std::hypot(foot.x - hip.x, foot.y - hip.y), 0.2)
                    << "step " << c.stepLength << " dt " << c.dt << " k " << k << " leg " << leg;
            }
        }
        const HexapodReport &r = walker.report();
        EXPECT_TRUE(std::isfinite(r.distance) && std::isfinite(r.speed) &&
                    std::isfinite(r.minStabilityMargin) && std::isfinite(r.headingDriftDeg) &&
                    std::isfinite(r.unstableFraction));
    }
}

TEST(HexapodWorld, SameSeedSameTrajectoryBitForBit)
{
    HexapodConfig config;
    config.disabled[2] = true;
    const Walked a = walk(kTransition, false, config, 5, 1500);
    const Walked b = walk(kTransition, false, config, 5, 1500);
    ASSERT_EQ(a.trunk.size(), b.trunk.size());
    EXPECT_EQ(std::memcmp(a.trunk.data(), b.trunk.data(), a.trunk.size() * sizeof(Point2)), 0);
    EXPECT_EQ(a.stance, b.stance);
    EXPECT_EQ(std::memcmp(&a.report.distance, &b.report.distance, sizeof(double)), 0);
    EXPECT_EQ(
        std::memcmp(&a.report.minStabilityMargin, &b.report.minStabilityMargin, sizeof(double)), 0);
    const Walked other = walk(kTransition, false, config, 6, 1500);
    EXPECT_NE(std::memcmp(a.trunk.data(), other.trunk.data(), a.trunk.size() * sizeof(Point2)), 0);
}

namespace {

struct Recorder : HexapodDraw
{
    int polygons = 0, trunks = 0, legs = 0, feet = 0, ranges = 0, centres = 0;
    int stanceFeet = 0, hullSize = -1;
    void drawSupportPolygon(const std::vector<Point2> &hull, bool) override
    {
        ++polygons;
        hullSize = static_cast<int>(hull.size());
    }
    void drawTrunk(const std::vector<Point2> &outline, Point2, double) override
    {
        trunks += outline.size() == 4 ? 1 : 100;
    }
    void drawLeg(int, Point2, Point2, bool, bool) override { ++legs; }
    void drawFoot(int, Point2, bool stance, bool) override
    {
        ++feet;
        stanceFeet += stance;
    }
    void drawStepRange(int, Point2, Point2) override { ++ranges; }
    void drawCentreOfMass(Point2, double) override { ++centres; }
};

} // namespace

TEST(HexapodWorld, DrawReportsEveryPartOnce)
{
    HexapodConfig config;
    config.disabled[0] = true;
    HexapodWorld world(config);
    Recorder recorder;
    world.draw(recorder);
    EXPECT_EQ(recorder.polygons, 1);
    EXPECT_EQ(recorder.trunks, 1);
    EXPECT_EQ(recorder.legs, 6);
    EXPECT_EQ(recorder.feet, 6);
    EXPECT_EQ(recorder.ranges, 6);
    EXPECT_EQ(recorder.centres, 1);
    EXPECT_EQ(recorder.stanceFeet, 5);
    EXPECT_EQ(recorder.hullSize, 4);
}
