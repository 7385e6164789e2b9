#include <gtest/gtest.h>

#include <algorithm>
#include <limits>
#include <vector>

#include "finitecheck.h"

using namespace gaitlab;

// allFinite is the fast filter of the divergence check: it must never call a block finite that
// holds a NaN or an infinity, wherever it is (any component, a lane in a full pack of eight or
// after the last one, the second block), and it must pass a finite block.

namespace {

constexpr int kComponents = 46; // the PLM's for six legs: five packs of rows and six more

struct Bad
{
    const char *name;
    double value;
};

const Bad kBadValues[] = {{"nan", std::numeric_limits<double>::quiet_NaN()},
                          {"inf", std::numeric_limits<double>::infinity()},
                          {"-inf", -std::numeric_limits<double>::infinity()}};

void fill(LaneBuffer &lanes)
{
    for (std::size_t lane = 0; lane < lanes.lanes(); ++lane)
        for (int c = 0; c < lanes.components(); ++c)
            *lanes.next(c, lane) = 1.0e300 * ((c + lane) % 3 == 0 ? -1.0 : 0.5) / (c + 1.0);
}

} // namespace

class FiniteCheck : public ::testing::TestWithParam<std::size_t>
{};

TEST_P(FiniteCheck, FindsEveryNonFiniteValueInItsBlockOnly)
{
    const std::size_t lanes = GetParam();
    LaneBuffer buffer(kComponents, lanes);
    fill(buffer);
    const std::size_t blocks = (lanes + LaneBuffer::kBlockLanes - 1) / LaneBuffer::kBlockLanes;
    const auto blockEnd = [&](std::size_t b) {
        return std::min(lanes, (b + 1) * LaneBuffer::kBlockLanes);
    };
    for (std::size_t b = 0; b < blocks; ++b)
        ASSERT_TRUE(allFinite(buffer, b * LaneBuffer::kBlockLanes, blockEnd(b)));

    for (const Bad &bad : kBadValues)
        for (std::size_t lane = 0; lane < lanes; ++lane)
            for (int c = 0; c < kComponents; ++c) {
                double &value = *buffer.next(c, lane);
                const double kept = value;
                value = bad.value;
                const std::size_t block = lane / LaneBuffer::kBlockLanes;
                for (std::size_t b = 0; b < blocks; ++b)
                    EXPECT_EQ(allFinite(buffer, b * LaneBuffer::kBlockLanes, blockEnd(b)),
                              b != block)
                        << bad.name << " in component " << c << " of lane " << lane << ", block "
                        << b;
                value = kept;
            }
}

// +inf in one lane and -inf in another add up to NaN, never to a finite value: both in the
// lanes after the last full pack (N = 7), or in the first and last pack of a full block.
TEST(FiniteCheckSum, OppositeInfinitiesInDifferentLanesDoNotCancel)
{
    for (std::size_t lanes : {std::size_t{7}, std::size_t{64}, std::size_t{75}}) {
        LaneBuffer buffer(kComponents, lanes);
        fill(buffer);
        const std::size_t end = std::min(lanes, LaneBuffer::kBlockLanes);
        *buffer.next(3, 0) = std::numeric_limits<double>::infinity();
        *buffer.next(40, end - 1) = -std::numeric_limits<double>::infinity();
        EXPECT_FALSE(allFinite(buffer, 0, end)) << "N = " << lanes;
    }
}

// N = 1, a pack less one, one pack, a block less one, one block, a block and a pack and three.
INSTANTIATE_TEST_SUITE_P(Lanes, FiniteCheck, ::testing::Values(1, 7, 8, 63, 64, 75));
