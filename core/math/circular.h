#pragma once

// The scalar functions shared by both learners (SPEC §3). Branch-free where it matters so
// that the batch loops over instances vectorise.

#include <cmath>

#include "constants.h"
#include "lanepack.h"

namespace gaitlab {

// x < lo ? lo : (x > hi ? hi : x) as a min then a max (lanepack.h): hi < x ? hi : x, then
// t < lo ? lo : t, with NaN (the second operand) and signed zeros passed through as before.
// T is double or LanePack (lanepack.h), as in every lane-generic equation.
template <typename T> GAITLAB_LANE_INLINE T clip(T x, double lo, double hi)
{
    return maxOf(T(lo), minOf(T(hi), x));
}
// Eq. 24.
template <typename T> GAITLAB_LANE_INLINE T bump(T x)
{
    return select(x <= 1.0, 1.0 - x * x, T(0.0));
}

// Eq. 29 with erratum E1: the signed circular difference in (-pi, pi] of two values in
// [0, 2pi). The thesis's sign(x)(2pi - |x|) maps 1.5pi to +0.5pi; the difference is -0.5pi.
template <typename T> GAITLAB_LANE_INLINE T circularDifference(T x)
{
    return select(x > kPi, x - kTwoPi, select(x <= -kPi, x + kTwoPi, x));
}

// Maps any finite x into [0, 2pi).
inline double wrapTwoPi(double x)
{
    double r = std::fmod(x, kTwoPi);
    if (r < 0.0)
        r += kTwoPi;
    if (r >= kTwoPi)
        r -= kTwoPi;
    return r;
}

// Eq. 17: chord length of two points on the unit circle separated by angle b in [0, 2pi].
inline double chordDistance(double b)
{
    const double a = b < kTwoPi - b ? b : kTwoPi - b;
    return 2.0 * std::sin(0.5 * a);
}

} // namespace gaitlab
