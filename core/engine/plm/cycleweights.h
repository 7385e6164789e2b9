#pragma once

// PLM weights on the limit cycle (Eq. 49-50): w_i is pulled towards y while the estimated
// phase passes m_i, so each w_i settles at the point of the cycle with phase m_i. Gated off
// until phase learning has started (E6): before that phi_hat means nothing. Per lane; the
// fused kernel (plmkernel.cpp) takes the exp of every leg at once.

#include <cmath>

#include "circular.h"
#include "lanekernel.h"

namespace gaitlab {

// phi_hat = 2 pi (1 - p) (Eq. 48), the same for every leg. p in [-1, 1] keeps it within
// (-2pi, 4pi): one fold.
GAITLAB_LANE_INLINE double foldedPhase(double p)
{
    const double x = kTwoPi * (1.0 - p);
    return x - kTwoPi * std::floor(x * (1.0 / kTwoPi));
}

// The exponent of p_i^m = exp(-eps_phase g(m_i - phi_hat)^2) (Eq. 49).
GAITLAB_LANE_INLINE double cycleExponent(double m, double phiHat, double minusEpsPhase)
{
    const double offset = circularDifference(m - phiHat);
    return minusEpsPhase * offset * offset;
}

// One Euler step of w_i' = (y - w_i) p_i^m (Eq. 50); k = dt started p_i^m.
GAITLAB_LANE_INLINE double cycleWeightStep(double w, double y, double k)
{
    return w + k * (y - w);
}

} // namespace gaitlab
