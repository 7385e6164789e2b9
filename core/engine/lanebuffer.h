#pragma once

#include <cstddef>
#include <cstdint>
#include <vector>

#include "lanekernel.h"

namespace gaitlab {

// The state of N learner instances as structure of arrays, block-major: lanes are grouped in
// blocks of kBlockLanes, and a block holds one row of kBlockLanes values per component, so
// component c of lane i lives at (i / kBlockLanes) * blockSize() + c * kBlockLanes +
// i % kBlockLanes. A loop over the lanes of a block reads contiguous memory and vectorises,
// its rows are a compile-time stride apart (one base register, constant offsets), and the
// block's state is one contiguous piece of memory whatever N is: no two rows of a block
// compete for the same L1 sets, which rows N doubles apart did for N = 256, 1024.
//
// Double buffered: a step reads only cur() and writes every component of next(), which is how
// "every update of one step uses the values from the start of that step" is kept; commit()
// swaps. Lanes past lanes() in the last block are padding, not state: nothing reads them, and
// the AVX-512 kernels step them with the last lanes' pack (one pack costs less than the
// lanes one at a time), so they hold whatever that gives.
class LaneBuffer
{
public:
    static constexpr std::size_t kBlockLanes = 64;
    static constexpr std::size_t kAlignDoubles = 8; // 64 bytes

    LaneBuffer() = default;
    LaneBuffer(int components, std::size_t lanes)
        : m_components(components), m_lanes(lanes),
          m_blockSize(static_cast<std::size_t>(components) * kBlockLanes),
          m_curStorage(blocks(lanes) * m_blockSize + kAlignDoubles, 0.0),
          m_nextStorage(blocks(lanes) * m_blockSize + kAlignDoubles, 0.0),
          m_cur(aligned(m_curStorage)), m_next(aligned(m_nextStorage))
    {}
    // The row pointers point into the storage; copies would share them.
    LaneBuffer(const LaneBuffer &) = delete;
    LaneBuffer &operator=(const LaneBuffer &) = delete;
    LaneBuffer(LaneBuffer &&) = default;
    LaneBuffer &operator=(LaneBuffer &&) = default;

    int components() const { return m_components; }
    std::size_t lanes() const { return m_lanes; }
    // Doubles from one component's row to the next within a block.
    static constexpr std::size_t stride() { return kBlockLanes; }
    std::size_t blockSize() const { return m_blockSize; }

    // Component c of `lane`; the lanes after it up to the end of its block follow it.
    const double *cur(int c, std::size_t lane) const { return m_cur + offset(c, lane); }
    double *cur(int c, std::size_t lane) { return m_cur + offset(c, lane); }
    double *next(int c, std::size_t lane) { return m_next + offset(c, lane); }
    const double *next(int c, std::size_t lane) const { return m_next + offset(c, lane); }

    double &at(int c, std::size_t lane) { return *cur(c, lane); }
    double at(int c, std::size_t lane) const { return *cur(c, lane); }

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
            *next(c, lane) = *cur(c, lane);
    }

private:
    static std::size_t blocks(std::size_t lanes) { return (lanes + kBlockLanes - 1) / kBlockLanes; }
    std::size_t offset(int c, std::size_t lane) const
    {
        return lane / kBlockLanes * m_blockSize + static_cast<std::size_t>(c) * kBlockLanes +
               lane % kBlockLanes;
    }
    static double *aligned(std::vector<double> &storage)
    {
        const auto address = reinterpret_cast<std::uintptr_t>(storage.data());
        const std::size_t skip = (64 - address % 64) % 64 / sizeof(double);
        return storage.data() + skip;
    }

    int m_components = 0;
    std::size_t m_lanes = 0;
    std::size_t m_blockSize = 0;
    std::vector<double> m_curStorage;
    std::vector<double> m_nextStorage;
    double *m_cur = nullptr;
    double *m_next = nullptr;
};

} // namespace gaitlab
