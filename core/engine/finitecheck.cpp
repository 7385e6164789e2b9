#include "finitecheck.h"

#include "lanekernel.h"

namespace gaitlab {

// The sum of a lane's components is finite when every component is (the other way round
// only fails on an overflow of the sum, which the exact test then clears), and x - x is 0 for
// a finite x and NaN otherwise: one add per component. Eight lanes at a time, the components
// spread over eight accumulators kept in registers so that the adds do not wait on each other.
GAITLAB_LANE_KERNEL
bool allFinite(const LaneBuffer &lanes, std::size_t begin, std::size_t end)
{
    const int components = lanes.components();
    std::size_t lane = begin;
#if defined(GAITLAB_HAS_LANE_VECTOR)
    constexpr std::size_t kWidth = sizeof(LaneVector) / sizeof(double);
    for (; lane + kWidth <= end; lane += kWidth) {
        LaneVector sum[8] = {};
        int c = 0;
        for (; c + 8 <= components; c += 8)
            for (int k = 0; k < 8; ++k)
                sum[k] += *reinterpret_cast<const LaneVector *>(lanes.next(c + k, lane));
        for (; c < components; ++c)
            sum[0] += *reinterpret_cast<const LaneVector *>(lanes.next(c, lane));
        const LaneVector total =
            ((sum[0] + sum[1]) + (sum[2] + sum[3])) + ((sum[4] + sum[5]) + (sum[6] + sum[7]));
        const auto finite = total - total == 0.0; // -1 in every finite element
        long all = -1;
        for (std::size_t i = 0; i < kWidth; ++i)
            all &= finite[i];
        if (all == 0)
            return false;
    }
#endif
    for (; lane < end; ++lane) {
        double sum = 0.0;
        for (int c = 0; c < components; ++c)
            sum += *lanes.next(c, lane);
        if (sum - sum != 0.0)
            return false;
    }
    return true;
}

} // namespace gaitlab
