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
// and rows are an odd number of cache lines apart (see paddedStride()). Lanes past lanes()
// up to the stride are padding: always 0, never stepped.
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
        std::size_t lines = (lanes + kAlignDoubles - 1) / kAlignDoubles;
        // An odd number of cache lines between rows spreads a block's rows over every L1 set;
        // an even one (N = 128, 256, 1024) piles them into a few and they evict each other.
        if (lines > 8 && lines % 2 == 0)
            ++lines;
        return lines * kAlignDoubles;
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
