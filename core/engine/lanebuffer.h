#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "lanekernel.h"

namespace gaitlab {

// The state of N learner instances as structure of arrays: component c of lane i lives at
// c * stride() + i, so a loop over lanes reads contiguous memory and vectorises. Double
// buffered: a step reads only cur() and writes every component of next(), which is how "every
// update of one step uses the values from the start of that step" is kept; commit() swaps.
//
// Every component row starts on a 64-byte boundary (whole cache lines, aligned vector loads),
// and the stride is padded so that rows are not 4 KiB apart: otherwise, for N = 512, 1024, ...
// every row of a block of lanes would fall into the same L1 set and evict the others.
class LaneBuffer
{
public:
    static constexpr std::size_t kAlignDoubles = 8; // 64 bytes

    LaneBuffer() = default;
    LaneBuffer(int components, std::size_t lanes)
        : m_components(components), m_lanes(lanes), m_stride(paddedStride(lanes)),
          m_curStorage(static_cast<std::size_t>(components) * m_stride + kAlignDoubles, 0.0),
          m_nextStorage(static_cast<std::size_t>(components) * m_stride + kAlignDoubles, 0.0),
          m_cur(aligned(m_curStorage)), m_next(aligned(m_nextStorage))
    {}
    // The row pointers point into the storage; copies would share them.
    LaneBuffer(const LaneBuffer &) = delete;
    LaneBuffer &operator=(const LaneBuffer &) = delete;
    LaneBuffer(LaneBuffer &&) = default;
    LaneBuffer &operator=(LaneBuffer &&) = default;

    int components() const { return m_components; }
    std::size_t lanes() const { return m_lanes; }
    std::size_t stride() const { return m_stride; }

    const double *cur(int c) const { return m_cur + static_cast<std::size_t>(c) * m_stride; }
    double *cur(int c) { return m_cur + static_cast<std::size_t>(c) * m_stride; }
    double *next(int c) { return m_next + static_cast<std::size_t>(c) * m_stride; }
    const double *next(int c) const { return m_next + static_cast<std::size_t>(c) * m_stride; }

    double &at(int c, std::size_t lane) { return cur(c)[lane]; }
    double at(int c, std::size_t lane) const { return cur(c)[lane]; }

    void commit()
    {
        double *t = m_cur;
        m_cur = m_next;
        m_next = t;
    }

    // Keeps lane's current values through the next commit (a frozen, diverged instance).
    void holdLane(std::size_t lane)
    {
        for (int c = 0; c < m_components; ++c)
            next(c)[lane] = cur(c)[lane];
    }

private:
    static std::size_t paddedStride(std::size_t lanes)
    {
        std::size_t stride = (lanes + kAlignDoubles - 1) / kAlignDoubles * kAlignDoubles;
        if (stride >= 512 && stride % 512 == 0)
            stride += 2 * kAlignDoubles; // rows two cache lines apart in the L1 sets
        return stride;
    }
    static double *aligned(std::vector<double> &storage)
    {
        const auto address = reinterpret_cast<std::uintptr_t>(storage.data());
        const std::size_t skip = (64 - address % 64) % 64 / sizeof(double);
        return storage.data() + skip;
    }

    int m_components = 0;
    std::size_t m_lanes = 0;
    std::size_t m_stride = 0;
    std::vector<double> m_curStorage;
    std::vector<double> m_nextStorage;
    double *m_cur = nullptr;
    double *m_next = nullptr;
};

} // namespace gaitlab
