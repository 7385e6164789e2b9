#pragma once

#include <cstddef>

#include "lanebuffer.h"
#include "lanekernel.h"

namespace gaitlab {

// One block of a LaneBuffer as a fused kernel sees it: component c of the block's lane i is
// in(c, i) in cur() and out(c, i) in next(). Rows are LaneBuffer::stride() apart, a
// compile-time constant, so with c known at compile time every access is one base register
// plus a constant offset. Reads of next() are of components an earlier kernel of the same
// step wrote (the new y).
class BlockRows
{
public:
    static constexpr std::size_t kStride = LaneBuffer::stride();

    BlockRows(LaneBuffer &lanes, std::size_t begin)
        : m_cur(lanes.cur(0, begin)), m_next(lanes.next(0, begin))
    {}

    GAITLAB_LANE_INLINE double in(int c, std::size_t i) const { return m_cur[c * kStride + i]; }
    GAITLAB_LANE_INLINE double &out(int c, std::size_t i) const { return m_next[c * kStride + i]; }
    // Components c, c + 1, c + 2, c + 3 (a 4-vector such as y or a w_i).
    GAITLAB_LANE_INLINE void in4(int c, std::size_t i, double (&v)[4]) const
    {
        unrolled<4>([&](auto k) GAITLAB_UNROLLED { v[k] = in(c + k, i); });
    }
    GAITLAB_LANE_INLINE void out4(int c, std::size_t i, const double (&v)[4]) const
    {
        unrolled<4>([&](auto k) GAITLAB_UNROLLED { out(c + k, i) = v[k]; });
    }
    GAITLAB_LANE_INLINE void next4(int c, std::size_t i, double (&v)[4]) const
    {
        unrolled<4>([&](auto k) GAITLAB_UNROLLED { v[k] = out(c + k, i); });
    }

    // Keeps component c of lanes [0, n) through the step.
    void copy(int c, std::size_t n) const
    {
        for (std::size_t i = 0; i < n; ++i)
            out(c, i) = in(c, i);
    }

private:
    const double *m_cur;
    double *m_next;
};

} // namespace gaitlab
