#pragma once

#include <cstddef>
#include <vector>

namespace gaitlab {

// The state of N learner instances as structure of arrays: component c of lane i lives at
// c * N + i, so a loop over lanes reads contiguous memory and vectorises. Double buffered:
// a step reads only cur() and writes every component of next(), which is how "every update of
// one step uses the values from the start of that step" is kept; commit() swaps the two.
class LaneBuffer
{
public:
    LaneBuffer() = default;
    LaneBuffer(int components, std::size_t lanes)
        : m_components(components), m_lanes(lanes),
          m_cur(static_cast<std::size_t>(components) * lanes, 0.0),
          m_next(static_cast<std::size_t>(components) * lanes, 0.0)
    {
    }

    int components() const { return m_components; }
    std::size_t lanes() const { return m_lanes; }

    const double *cur(int c) const { return m_cur.data() + static_cast<std::size_t>(c) * m_lanes; }
    double *cur(int c) { return m_cur.data() + static_cast<std::size_t>(c) * m_lanes; }
    double *next(int c) { return m_next.data() + static_cast<std::size_t>(c) * m_lanes; }
    const double *next(int c) const
    {
        return m_next.data() + static_cast<std::size_t>(c) * m_lanes;
    }

    double &at(int c, std::size_t lane) { return cur(c)[lane]; }
    double at(int c, std::size_t lane) const { return cur(c)[lane]; }

    void commit() { m_cur.swap(m_next); }

    // Keeps lane's current values through the next commit (a frozen, diverged instance).
    void holdLane(std::size_t lane)
    {
        for (int c = 0; c < m_components; ++c)
            next(c)[lane] = cur(c)[lane];
    }

private:
    int m_components = 0;
    std::size_t m_lanes = 0;
    std::vector<double> m_cur;
    std::vector<double> m_next;
};

} // namespace gaitlab
