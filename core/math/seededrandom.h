#pragma once

#include <cstdint>
#include <random>

namespace gaitlab {

// The one source of random numbers. std::mt19937_64's output is fixed by the standard; the
// mapping to doubles is ours, so a seed gives the same numbers with every standard library.
class SeededRandom
{
public:
    explicit SeededRandom(std::uint64_t seed) : m_engine(seed) {}

    // Uniform in [0, 1) with 53 random bits.
    double uniform01() { return static_cast<double>(m_engine() >> 11) * 0x1.0p-53; }
    double uniform(double lo, double hi) { return lo + (hi - lo) * uniform01(); }

private:
    std::mt19937_64 m_engine;
};

} // namespace gaitlab
