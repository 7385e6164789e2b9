#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <limits>
#include <numeric>
#include <vector>

#include "kernelpath.h"
#include "learnerbatch.h"

using namespace gaitlab;

// Every build of the fused kernels (AVX-512, AVX2, portable) must give the same bits: the same
// input through each path, every component of every lane compared, tail lanes included.

namespace {

struct Case
{
    Method method;
    int pairs;
    std::size_t lanes;
    GaitSpec gait;
    Settings settings;
    LegMask failed;
    bool poison; // some lanes start non-finite or huge, so they diverge and are held
};

std::vector<std::uint64_t> bitsOf(const LearnerBatch &batch)
{
    std::vector<std::uint64_t> bits;
    const auto add = [&bits](double x) {
        std::uint64_t b;
        std::memcpy(&b, &x, sizeof b);
        bits.push_back(b);
    };
    for (std::size_t lane = 0; lane < batch.size(); ++lane) {
        const LearnerState s = batch.instanceState(lane);
        for (double v : s.y)
            add(v);
        for (const Vec4 &w : s.w)
            for (double v : w)
                add(v);
        for (double v : s.m)
            add(v);
        for (double v : s.wSig)
            add(v);
        for (double v : s.eps)
            add(v);
        for (double v : {s.epsSig, s.p, s.a, s.s, s.sPrev, s.sPrev2, double(s.resets)})
            add(v);
        add(batch.divergence(lane) ? double(batch.divergence(lane)->iteration) : -1.0);
    }
    return bits;
}

std::vector<std::uint64_t> runOn(KernelPath path, const Case &c)
{
    setKernelPath(path);
    auto batch =
        LearnerBatch::create(c.method, c.lanes, c.settings, LegLayout::symmetric(c.pairs), c.gait);
    std::vector<std::uint64_t> seeds(c.lanes);
    std::iota(seeds.begin(), seeds.end(), 11);
    batch->reset(seeds);
    if (c.poison)
        for (std::size_t lane = 0; lane < c.lanes; lane += 3) {
            LearnerState s = batch->instanceState(lane);
            s.w[lane % (2 * c.pairs)][lane % 4] = lane % 2 ? 1e200 : -1e160;
            if (lane % 6 == 3)
                s.y[1] = std::numeric_limits<double>::infinity();
            if (lane % 9 == 6)
                s.eps[0] = std::nan("");
            batch->setInstanceState(lane, s);
        }
    std::vector<std::uint64_t> bits;
    for (int checkpoint = 0; checkpoint < 3; ++checkpoint) {
        if (checkpoint == 1)
            batch->setFailedLegs(c.failed);
        batch->run(700);
        const auto now = bitsOf(*batch);
        bits.insert(bits.end(), now.begin(), now.end());
    }
    return bits;
}

std::vector<Case> cases()
{
    std::vector<Case> all;
    for (Method method : {Method::Plm, Method::Snm})
        for (int pairs : {2, 3, 4})
            for (std::size_t lanes : {std::size_t{1}, std::size_t{7}, std::size_t{67}}) {
                const double wave = kTwoPi / (2 * pairs);
                all.push_back({method, pairs, lanes, {wave, kPi}, Settings{}, {}, false});
                LegMask failed;
                failed.set(1);
                failed.set(2 * pairs - 2);
                Settings weak;
                weak.contralateral = 0.5;
                all.push_back({method, pairs, lanes, {2.5, 2.0}, weak, failed, true});
                Settings diverging; // every lane diverges within the run
                diverging.dt = 0.37;
                all.push_back({method, pairs, lanes, {kPi, 0.0}, diverging, {}, false});
            }
    return all;
}

class KernelPaths : public ::testing::Test
{
protected:
    void TearDown() override { setKernelPath(bestKernelPath()); }
};

} // namespace

TEST_F(KernelPaths, PortableIsAlwaysThere)
{
    EXPECT_TRUE(kernelPathSupported(KernelPath::Portable));
    EXPECT_TRUE(kernelPathSupported(bestKernelPath()));
    setKernelPath(KernelPath::Portable);
    EXPECT_EQ(kernelPath(), KernelPath::Portable);
}

TEST_F(KernelPaths, EveryPathGivesTheSameBits)
{
    std::vector<KernelPath> paths;
    for (KernelPath path : {KernelPath::Avx2, KernelPath::Avx512})
        if (kernelPathSupported(path))
            paths.push_back(path);
    if (paths.empty())
        GTEST_SKIP() << "this CPU or build has only the portable kernels";
    for (const Case &c : cases()) {
        const auto portable = runOn(KernelPath::Portable, c);
        for (KernelPath path : paths) {
            const auto other = runOn(path, c);
            ASSERT_EQ(portable.size(), other.size());
            std::size_t first = 0;
            while (first < portable.size() && portable[first] == other[first])
                ++first;
            EXPECT_EQ(first, portable.size())
                << kernelPathName(path) << " differs from portable: method "
                << (c.method == Method::Plm ? "plm" : "snm") << ", " << 2 * c.pairs
                << " legs, N = " << c.lanes << ", value " << first;
        }
    }
}

// The batch at any N gives each lane the bits it gets alone (tail lanes of a vector, the
// second block), on the path the program uses.
TEST_F(KernelPaths, TailLanesMatchASingleInstance)
{
    for (Method method : {Method::Plm, Method::Snm}) {
        const Case wide{method, 3, 67, {2.0 * kPi / 3.0, kPi}, Settings{}, {}, false};
        const auto all = runOn(bestKernelPath(), wide);
        const std::size_t perLane = all.size() / 3 / 67;
        for (std::size_t lane :
             {std::size_t{0}, std::size_t{6}, std::size_t{63}, std::size_t{66}}) {
            auto single =
                LearnerBatch::create(method, 1, Settings{}, LegLayout::hexapod(), wide.gait);
            single->reset({11 + lane});
            single->run(2100);
            const auto one = bitsOf(*single);
            const std::size_t offset = 2 * all.size() / 3 + lane * perLane;
            for (std::size_t k = 0; k < perLane; ++k)
                ASSERT_EQ(one[k], all[offset + k]) << "lane " << lane << ", value " << k;
        }
    }
}
