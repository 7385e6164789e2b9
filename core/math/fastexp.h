#pragma once

// The learners' exp (deterministicExp, and deterministicExps for many values at once).

#include "lanekernel.h"
#include "lanepack.h"

namespace gaitlab {

// The Horner steps of deterministicExps (its Taylor series is of degree 12).
constexpr int kExpHornerSteps = 12;

namespace detail {
// One Horner step of every chain, p = p r + c, before the next step of any.
template <typename T, int K>
GAITLAB_LANE_INLINE void hornerSteps(T (&p)[K], const T (&r)[K], double c)
{
    unrolled<K>([&](auto j) GAITLAB_UNROLLED { p[j] = p[j] * r[j] + c; });
    unrolled<K>([&](auto j) GAITLAB_UNROLLED { orderPoint(p[j]); });
}
} // namespace detail

// deterministicExp of K values, each step taken for all of them before the next: one exp is a
// chain of ~14 dependent operations of ~4-6 cycles each, and K independent chains side by side
// keep the floating-point units busy where one chain would leave them waiting. T is double or
// LanePack (lanepack.h); every value goes through the same operations, so the bits are the
// same however many are taken together.
//
// deterministicExps(x, between) calls between(step) after Horner step 0, 1, ..., 11 of every
// chain (step a compile-time constant). Work that does not need the exps, placed there, runs
// in the cycles in which the chains wait on their latency, instead of waiting behind them.
template <typename T, int K, typename Between>
GAITLAB_LANE_INLINE void deterministicExps(T (&x)[K], Between &&between)
{
    constexpr double log2e = 1.4426950408889634074;
    constexpr double ln2Hi = 6.93147180369123816490e-01;
    constexpr double ln2Lo = 1.90821492927058770002e-10;
    // Round x*log2(e) to the nearest integer with the 1.5*2^52 trick; k sits in the low bits.
    constexpr double shifter = 6755399441055744.0;
    T kShifted[K], r[K], p[K];
    unrolled<K>([&](auto j) GAITLAB_UNROLLED {
        // exp underflows to subnormals below -708; the learners only need "essentially zero".
        // clip(x, -700, 700); NaN passes through.
        const T v = maxOf(T(-700.0), minOf(T(700.0), x[j]));
        kShifted[j] = v * log2e + shifter;
        const T k = kShifted[j] - shifter;
        r[j] = (v - k * ln2Hi) - k * ln2Lo;
        p[j] = T(1.0 / 479001600.0);
    });
    // Taylor series to degree 12 on |r| <= ln2/2: truncation below 1e-16.
    constexpr double kCoefficients[kExpHornerSteps] = {
        1.0 / 39916800.0, 1.0 / 3628800.0, 1.0 / 362880.0, 1.0 / 40320.0, 1.0 / 5040.0, 1.0 / 720.0,
        1.0 / 120.0,      1.0 / 24.0,      1.0 / 6.0,      0.5,           1.0,          1.0};
    unrolled<kExpHornerSteps>([&](auto step) GAITLAB_UNROLLED {
        detail::hornerSteps(p, r, kCoefficients[step]);
        between(step);
    });
    unrolled<K>([&](auto j) GAITLAB_UNROLLED { x[j] = p[j] * powerOfTwo(kShifted[j]); });
}
template <typename T, int K> GAITLAB_LANE_INLINE void deterministicExps(T (&x)[K])
{
    deterministicExps(x, [](auto) GAITLAB_UNROLLED {});
}

// exp() written out in plain IEEE arithmetic. Two reasons: the same expression gives the
// same bits in a scalar and in a vectorised loop (libm's exp and its vector variants do not
// agree to the last bit), and it does not depend on the C library's version, so a seed gives
// the same numbers on every machine. Accurate to a few ulp on the range the learners use.
inline double deterministicExp(double x)
{
    double v[1] = {x};
    deterministicExps(v);
    return v[0];
}

} // namespace gaitlab
