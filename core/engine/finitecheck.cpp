#include "finitecheck.h"

#include "lanekernel.h"

namespace gaitlab {

// The sum of every value of the block is finite only when every value is: a NaN stays NaN, an
// infinity stays infinite or meets the opposite one and becomes NaN. (The other way round only
// fails when the sum overflows; the caller's exact test per lane then finds nothing.) x - x is
// 0 for a finite x and NaN otherwise. The block's rows are added pack by pack into eight
// accumulators kept in registers, so that the adds do not wait on each other, and reduced once
// for the whole block: one add per value.
GAITLAB_LANE_KERNEL
bool allFinite(const LaneBuffer &lanes, std::size_t begin, std::size_t end)
{
    const int components = lanes.components();
    const std::size_t n = end - begin;
    double total = 0.0;
    std::size_t tail = 0; // the lanes after the last full pack, summed one by one
#if defined(GAITLAB_HAS_LANE_VECTOR)
    constexpr std::size_t kWidth = sizeof(LaneVector) / sizeof(double);
    constexpr std::size_t kPacks = LaneBuffer::kBlockLanes / kWidth;
    static_assert(kPacks == 8, "one accumulator per pack of a block's row");
    const std::size_t packs = n / kWidth;
    if (packs > 0) {
        LaneVector sum[kPacks] = {};
        for (int c = 0; c < components; ++c) {
            const double *row = lanes.next(c, begin);
            for (std::size_t k = 0; k < kPacks; ++k)
                if (k < packs)
                    sum[k] += *reinterpret_cast<const LaneVector *>(row + k * kWidth);
        }
        const LaneVector all =
            ((sum[0] + sum[1]) + (sum[2] + sum[3])) + ((sum[4] + sum[5]) + (sum[6] + sum[7]));
        for (std::size_t k = 0; k < kWidth; ++k)
            total += all[k];
    }
    tail = packs * kWidth;
#endif
    // Only a block with a tail: the pass over every row with nothing to add took a third of
    // the check's time in the PLM step (perf), though little in the kernel benchmark. Four
    // rows at a time into four sums, so that a single learner's check (N = 1, the window's)
    // is not one chain of an add per row.
    if (tail < n) {
        double partial[4] = {0.0, 0.0, 0.0, 0.0};
        int c = 0;
        for (; c + 4 <= components; c += 4)
            for (std::size_t i = tail; i < n; ++i)
                for (int r = 0; r < 4; ++r)
                    partial[r] += lanes.next(c + r, begin)[i];
        for (; c < components; ++c)
            for (std::size_t i = tail; i < n; ++i)
                partial[0] += lanes.next(c, begin)[i];
        total += (partial[0] + partial[1]) + (partial[2] + partial[3]);
    }
    return total - total == 0.0;
}

} // namespace gaitlab
