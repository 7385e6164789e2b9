// The batch engine gives every lane the bits a single Learner with that seed gives, for any
// N (vector lanes, scalar tails, several lane blocks, padded strides) and any thread count.

#include <gtest/gtest.h>

#include <numeric>
#include <vector>

#include "batchrunner.h"
#include "learner.h"
#include "learnerbatch.h"

using namespace gaitlab;

// The thesis's body (SPEC §1): what these tests check against its numbers.
const int kSixLegs = gaitlab::LegLayout::hexapod().count();

namespace {

// Exact equality (==) of every quantity of the state; names the first that differs.
void expectSameState(const LearnerState &a, const LearnerState &b, const std::string &where)
{
    SCOPED_TRACE(where);
    ASSERT_EQ(a.iteration, b.iteration);
    for (int k = 0; k < kCpgDim; ++k) {
        ASSERT_EQ(a.y[k], b.y[k]) << "y" << k;
        ASSERT_EQ(a.wSig[k], b.wSig[k]) << "w_sig" << k;
    }
    for (int leg = 0; leg < kSixLegs; ++leg) {
        for (int k = 0; k < kCpgDim; ++k)
            ASSERT_EQ(a.w[leg][k], b.w[leg][k]) << "w" << leg << "," << k;
        ASSERT_EQ(a.eps[leg], b.eps[leg]) << "eps" << leg;
        ASSERT_EQ(a.m[leg], b.m[leg]) << "m" << leg;
        ASSERT_EQ(a.pulses[leg], b.pulses[leg]) << "pulse" << leg;
    }
    ASSERT_EQ(a.epsSig, b.epsSig);
    ASSERT_EQ(a.s, b.s);
    ASSERT_EQ(a.sPrev, b.sPrev);
    ASSERT_EQ(a.sPrev2, b.sPrev2);
    ASSERT_EQ(a.p, b.p);
    ASSERT_EQ(a.a, b.a);
    ASSERT_EQ(a.started, b.started);
    ASSERT_EQ(a.resets, b.resets);
}

std::vector<std::uint64_t> seedsFrom(std::uint64_t first, std::size_t count)
{
    std::vector<std::uint64_t> seeds(count);
    std::iota(seeds.begin(), seeds.end(), first);
    return seeds;
}

struct Case
{
    Method method;
    double dphi;
};

// Readable test names (ctest lists the parameter).
void PrintTo(const Case &c, std::ostream *os)
{
    *os << methodName(c.method) << ",dphi=" << c.dphi;
}

class BatchEngine : public ::testing::TestWithParam<Case>
{};

} // namespace

// 64 lanes with seeds 1..64: lane k is the Learner with seed k + 1, bit for bit.
TEST_P(BatchEngine, SixtyFourLanesMatchSingleLearners)
{
    const Case c = GetParam();
    constexpr std::int64_t iterations = 4000;
    auto batch = LearnerBatch::create(c.method, 64, Settings{}, c.dphi);
    batch->reset(seedsFrom(1, 64));
    batch->run(iterations);
    for (std::size_t lane = 0; lane < 64; ++lane) {
        Learner learner(c.method, Settings{}, c.dphi, lane + 1);
        learner.step(iterations);
        expectSameState(batch->instanceState(lane), learner.state(),
                        "lane " + std::to_string(lane));
    }
}

// 67 lanes: two lane blocks, the second ending in a scalar tail.
TEST_P(BatchEngine, BlocksAndTailsMatchSingleLearners)
{
    const Case c = GetParam();
    constexpr std::int64_t iterations = 1500;
    auto batch = LearnerBatch::create(c.method, 67, Settings{}, c.dphi);
    batch->reset(seedsFrom(11, 67));
    batch->run(iterations);
    for (std::size_t lane : {0u, 7u, 63u, 64u, 65u, 66u}) {
        Learner learner(c.method, Settings{}, c.dphi, 11 + lane);
        learner.step(iterations);
        expectSameState(batch->instanceState(lane), learner.state(),
                        "lane " + std::to_string(lane));
    }
}

// 512 lanes: the padded stride that keeps rows out of the same L1 set.
TEST_P(BatchEngine, PaddedStrideMatchesSingleLearners)
{
    const Case c = GetParam();
    constexpr std::int64_t iterations = 300;
    auto batch = LearnerBatch::create(c.method, 512, Settings{}, c.dphi);
    batch->reset(seedsFrom(100, 512));
    batch->run(iterations);
    for (std::size_t lane : {0u, 200u, 511u}) {
        Learner learner(c.method, Settings{}, c.dphi, 100 + lane);
        learner.step(iterations);
        expectSameState(batch->instanceState(lane), learner.state(),
                        "lane " + std::to_string(lane));
    }
}

// Threads only decide which core computes a block: 1, 2 and 3 threads give the same bits.
TEST_P(BatchEngine, ThreadsGiveTheNumbersOfOneThread)
{
    const Case c = GetParam();
    const std::vector<std::uint64_t> seeds = seedsFrom(5, 70);
    BatchRunner one(c.method, Settings{}, c.dphi, seeds, 1);
    one.run(2000);
    for (int threads : {2, 3}) {
        BatchRunner many(c.method, Settings{}, c.dphi, seeds, threads);
        EXPECT_EQ(many.threads(), threads);
        many.run(2000);
        for (std::size_t i = 0; i < seeds.size(); ++i)
            expectSameState(many.instanceState(i), one.instanceState(i),
                            std::to_string(threads) + " threads, instance " + std::to_string(i));
    }
}

INSTANTIATE_TEST_SUITE_P(Methods, BatchEngine,
                         ::testing::Values(Case{Method::Plm, kPi / 3.0},
                                           Case{Method::Plm, 2.0 * kPi / 3.0},
                                           Case{Method::Snm, kPi}, Case{Method::Snm, kPi / 3.0}),
                         [](const auto &info) {
                             return std::string(methodName(info.param.method)) + "_" +
                                    std::to_string(info.index);
                         });

TEST(BatchRunner, ParallelForVisitsEveryIndexOnce)
{
    std::vector<int> visits(1000, 0);
    BatchRunner::parallelFor(visits.size(), 4, [&](std::size_t i) { ++visits[i]; });
    for (int v : visits)
        EXPECT_EQ(v, 1);
}

TEST(BatchRunner, ParallelForRethrowsTheFirstFailure)
{
    EXPECT_THROW(BatchRunner::parallelFor(10, 2,
                                          [](std::size_t i) {
                                              if (i == 3)
                                                  throw std::runtime_error("task 3");
                                          }),
                 std::runtime_error);
}

TEST(BatchRunner, MoreThreadsThanInstancesStillRunsEveryInstance)
{
    BatchRunner runner(Method::Plm, Settings{}, kPi, {1, 2, 3}, 8);
    EXPECT_EQ(runner.size(), 3u);
    EXPECT_EQ(runner.threads(), 1);
    runner.run(100);
    Learner learner(Method::Plm, Settings{}, kPi, 3);
    learner.step(100);
    expectSameState(runner.instanceState(2), learner.state(), "instance 2");
}
