#pragma once

// PLM weights on the limit cycle (Eq. 49-50): w_i is pulled towards y while the estimated
// phase passes m_i, so each w_i settles at the point of the cycle with phase m_i. Gated off
// until phase learning has started (E6): before that phi_hat means nothing. Per lane; the
// fused kernel (plmkernel.cpp) takes the exp of every leg at once.

#include "circular.h"
#include "lanekernel.h"

namespace gaitlab {

// phi_hat = 2 pi (1 - p) (Eq. 48), the same for every leg. p in [-1, 1] keeps it within
// (-2pi, 4pi): one fold.
template <typename T> GAITLAB_LANE_INLINE T foldedPhase(T p)
{
    const T x = kTwoPi * (1.0 - p);
    return x - kTwoPi * floorOf(x * (1.0 / kTwoPi));
}

// The exponent of p_i^m = exp(-eps_phase g(m_i - phi_hat)^2) (Eq. 49).
template <typename T> GAITLAB_LANE_INLINE T cycleExponent(T m, T phiHat, double minusEpsPhase)
{
    // Only g's square is needed, so its sign is not: with y = |m - phi_hat|, |g| is
    // y > pi ? 2pi - y : y, one test instead of two (the vector units do one a cycle). Each
    // branch is g's own value or its negation (a - b = -(b - a) in IEEE arithmetic, and
    // -pi + 2pi is pi exactly), which the square does not see. Only a NaN may come out with
    // another sign, in a lane that diverges at this step anyway.
    const T y = absOf(m - phiHat);
    const T offset = select(y > kPi, kTwoPi - y, y);
    return minusEpsPhase * offset * offset;
}

// One Euler step of w_i' = (y - w_i) p_i^m (Eq. 50); k = dt started p_i^m.
template <typename T> GAITLAB_LANE_INLINE T cycleWeightStep(T w, T y, T k)
{
    return w + k * (y - w);
}

} // namespace gaitlab
