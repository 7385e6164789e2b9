#pragma once

// PLM weights within the phase (Eq. 30-38, SPEC §12): along each side's chain a leg keeps a
// signed offset of +-dphi per rank from its neighbour towards the hub, and each leg is pushed
// away from its contralateral twin's phase + (theta - pi). For six legs and theta = pi this is
// exactly the thesis: front and hind keep +-dphi from the middle leg, twins are repelled
// towards pi. Per lane; the fused kernel (plmkernel.cpp) calls these for every leg.

#include "circular.h"
#include "lanekernel.h"

namespace gaitlab {

// wrapTwoPi without fmod, so the loop vectorises; the argument is within a few turns.
template <typename T> GAITLAB_LANE_INLINE T wrapPhase(T x)
{
    const T r = x - kTwoPi * floorOf(x * (1.0 / kTwoPi));
    return select(r >= kTwoPi, r - kTwoPi, select(r < 0.0, r + kTwoPi, r));
}

// d against the twin: g(m - m_twin - shift), shift = +-(theta - pi). The twin's d is the
// negated argument, so |d| and with it the repulsion gate are the same for both legs of a pair.
template <typename T> GAITLAB_LANE_INLINE T twinDifference(T m, T twin, double shift)
{
    return circularDifference(m - twin - shift);
}
// clip(|d / pi|, 0, 1) as one min: an absolute value is never below 0 (nor -0), so the lower
// clamp never acts, and a NaN passes the min (lanepack.h) as it passed the clip.
template <typename T> GAITLAB_LANE_INLINE T unitGate(T d)
{
    return minOf(T(1.0), absOf(d / kPi));
}
// 1 - clip(|d / pi|, 0, 1): the repulsion from the twin (the c_k of Eq. 30-38).
template <typename T> GAITLAB_LANE_INLINE T repulsionGate(T d)
{
    return 1.0 - unitGate(d);
}

// d along the chain: g(m - m_neighbour) - offset (d_fm, d_hm of Eq. 30-38).
template <typename T> GAITLAB_LANE_INLINE T chainDifference(T m, T neighbour, double offset)
{
    return circularDifference(m - neighbour) - offset;
}
// clip(|d / pi|, 0, 1): the offset term's gate (c_fm, c_hm).
template <typename T> GAITLAB_LANE_INLINE T offsetGate(T d)
{
    return unitGate(d);
}

// m' = lambda d_twin c_twin - d_chain c_chain, then one Euler step mod 2 pi. A leg without a
// twin term gets lambda = 0 and one without a chain term (the hub) its own m as neighbour with
// offset 0, so that term is a zero: the thesis's "change = -d c" or "change = lambda d c" then
// differ at most in the sign of a zero change, which m + rate * change and the wrap absorb.
template <typename T>
GAITLAB_LANE_INLINE T phaseWeightStep(T m, T twinTerm, T chainTerm, double rate)
{
    return wrapPhase(m + rate * (twinTerm - chainTerm));
}
// The hub's step, which has no chain term: phaseWeightStep with the +0 chain term a hub gets
// there (g(m - m) - 0, gated), bit for bit, since twinTerm - +0 is twinTerm, -0 included.
template <typename T> GAITLAB_LANE_INLINE T hubWeightStep(T m, T twinTerm, double rate)
{
    return wrapPhase(m + rate * twinTerm);
}

} // namespace gaitlab
