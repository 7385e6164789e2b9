#pragma once

// exp() written out in plain IEEE arithmetic. Two reasons: the same expression gives the
// same bits in a scalar and in a vectorised loop (libm's exp and its vector variants do not
// agree to the last bit), and it does not depend on the C library's version, so a seed gives
// the same numbers on every machine. Accurate to a few ulp on the range the learners use.

#include <cstdint>
#include <cstring>

#include "lanekernel.h"

namespace gaitlab {

inline double deterministicExp(double x)
{
    // exp underflows to subnormals below -708; the learners only need "essentially zero".
    x = 700.0 < x ? 700.0 : x; // clip(x, -700, 700) as single min and max (see clip())
    x = x < -700.0 ? -700.0 : x;
    constexpr double log2e = 1.4426950408889634074;
    constexpr double ln2Hi = 6.93147180369123816490e-01;
    constexpr double ln2Lo = 1.90821492927058770002e-10;
    // Round x*log2(e) to the nearest integer with the 1.5*2^52 trick; k sits in the low bits.
    constexpr double shifter = 6755399441055744.0;
    const double kShifted = x * log2e + shifter;
    const double k = kShifted - shifter;
    const double r = (x - k * ln2Hi) - k * ln2Lo;
    // Taylor series to degree 12 on |r| <= ln2/2: truncation below 1e-16.
    double p = 1.0 / 479001600.0;
    p = p * r + 1.0 / 39916800.0;
    p = p * r + 1.0 / 3628800.0;
    p = p * r + 1.0 / 362880.0;
    p = p * r + 1.0 / 40320.0;
    p = p * r + 1.0 / 5040.0;
    p = p * r + 1.0 / 720.0;
    p = p * r + 1.0 / 120.0;
    p = p * r + 1.0 / 24.0;
    p = p * r + 1.0 / 6.0;
    p = p * r + 0.5;
    p = p * r + 1.0;
    p = p * r + 1.0;
    std::uint64_t bits;
    std::memcpy(&bits, &kShifted, sizeof bits);
    const std::uint64_t scaleBits = (bits + 1023u) << 52;
    double scale;
    std::memcpy(&scale, &scaleBits, sizeof scale);
    return p * scale;
}

// deterministicExp of K values, each step taken for all of them before the next: one exp is a
// chain of ~14 dependent operations of ~4-6 cycles each, and K independent chains side by side
// keep the floating-point units busy where one chain would leave them waiting. Each value goes
// through exactly the operations of deterministicExp, so the bits are the same.
namespace detail {
// One Horner step of every chain: p = p r + c.
template <int K>
GAITLAB_LANE_INLINE void hornerSteps(double (&p)[K], const double (&r)[K], double c)
{
    unrolled<K>([&](auto j) GAITLAB_UNROLLED { p[j] = p[j] * r[j] + c; });
}
} // namespace detail

template <int K> GAITLAB_LANE_INLINE void deterministicExps(double (&x)[K])
{
    constexpr double log2e = 1.4426950408889634074;
    constexpr double ln2Hi = 6.93147180369123816490e-01;
    constexpr double ln2Lo = 1.90821492927058770002e-10;
    constexpr double shifter = 6755399441055744.0;
    double kShifted[K], r[K], p[K];
    unrolled<K>([&](auto j) GAITLAB_UNROLLED {
        double v = 700.0 < x[j] ? 700.0 : x[j];
        v = v < -700.0 ? -700.0 : v;
        kShifted[j] = v * log2e + shifter;
        const double k = kShifted[j] - shifter;
        r[j] = (v - k * ln2Hi) - k * ln2Lo;
        p[j] = 1.0 / 479001600.0;
    });
    detail::hornerSteps(p, r, 1.0 / 39916800.0);
    detail::hornerSteps(p, r, 1.0 / 3628800.0);
    detail::hornerSteps(p, r, 1.0 / 362880.0);
    detail::hornerSteps(p, r, 1.0 / 40320.0);
    detail::hornerSteps(p, r, 1.0 / 5040.0);
    detail::hornerSteps(p, r, 1.0 / 720.0);
    detail::hornerSteps(p, r, 1.0 / 120.0);
    detail::hornerSteps(p, r, 1.0 / 24.0);
    detail::hornerSteps(p, r, 1.0 / 6.0);
    detail::hornerSteps(p, r, 0.5);
    detail::hornerSteps(p, r, 1.0);
    detail::hornerSteps(p, r, 1.0);
    unrolled<K>([&](auto j) GAITLAB_UNROLLED {
        std::uint64_t bits;
        std::memcpy(&bits, &kShifted[j], sizeof bits);
        const std::uint64_t scaleBits = (bits + 1023u) << 52;
        double scale;
        std::memcpy(&scale, &scaleBits, sizeof scale);
        x[j] = p[j] * scale;
    });
}

} // namespace gaitlab
