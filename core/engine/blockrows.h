#pragma once

#include <cstddef>

#include "lanebuffer.h"
#include "lanekernel.h"
#include "lanepack.h"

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

    // T = double reads or writes lane i, T = LanePack lanes i to i + 7 (lanepack.h).
    template <typename T = double> GAITLAB_LANE_INLINE T in(int c, std::size_t i) const
    {
        return loadLanes<T>(m_cur + c * kStride + i);
    }
    template <typename T = double> GAITLAB_LANE_INLINE T next(int c, std::size_t i) const
    {
        return loadLanes<T>(m_next + c * kStride + i);
    }
    template <typename T> GAITLAB_LANE_INLINE void put(int c, std::size_t i, T value) const
    {
        storeLanes(m_next + c * kStride + i, value);
    }
    // Components c, c + 1, c + 2, c + 3 (a 4-vector such as y or a w_i).
    template <typename T> GAITLAB_LANE_INLINE void in4(int c, std::size_t i, T (&v)[4]) const
    {
        unrolled<4>([&](auto k) GAITLAB_UNROLLED { v[k] = in<T>(c + k, i); });
    }
    template <typename T> GAITLAB_LANE_INLINE void next4(int c, std::size_t i, T (&v)[4]) const
    {
        unrolled<4>([&](auto k) GAITLAB_UNROLLED { v[k] = next<T>(c + k, i); });
    }
    template <typename T> GAITLAB_LANE_INLINE void put4(int c, std::size_t i, const T (&v)[4]) const
    {
        unrolled<4>([&](auto k) GAITLAB_UNROLLED { put(c + k, i, v[k]); });
    }

    // Keeps component c of lanes [0, n) through the step.
    void copy(int c, std::size_t n) const
    {
        for (std::size_t i = 0; i < n; ++i)
            m_next[c * kStride + i] = m_cur[c * kStride + i];
    }

private:
    const double *m_cur;
    double *m_next;
};

} // namespace gaitlab
