#pragma once

// PLM training signal (Eq. 39-45). w_sig settles on the limit cycle by the dynamic vicinity;
// its RBF s(t) pulses once per cycle and drives the phase learner (phaseestimator.h). Per
// lane; the fused kernel (plmkernel.cpp) takes the exp of s with the legs' exps.

#include "circular.h"
#include "lanekernel.h"
#include "vicinity.h"

namespace gaitlab {

// w_sig and its vicinity radius one Euler step on (Eq. 39-43): w_sig' = eta f(n / eps) d.
// pullRate = dt eta.
template <typename T>
GAITLAB_LANE_INLINE void signalWeightStep(const T (&y)[4], const T (&w)[4], T eps, double pullRate,
                                          const VicinityParameters &vicinity, double dt,
                                          T (&wNext)[4], T &epsNext)
{
    const T d0 = y[0] - w[0], d1 = y[1] - w[1], d2 = y[2] - w[2], d3 = y[3] - w[3];
    const T distance = sqrtOf(d0 * d0 + d1 * d1 + d2 * d2 + d3 * d3);
    const T pull = pullRate * bump(distance / eps);
    wNext[0] = w[0] + pull * d0;
    wNext[1] = w[1] + pull * d1;
    wNext[2] = w[2] + pull * d2;
    wNext[3] = w[3] + pull * d3;
    epsNext = nextRadius(eps, vicinityRate(distance, eps, vicinity), dt);
}

// The exponent of s = exp(-eps_sig |y - w_sig|^2) (Eq. 44).
template <typename T>
GAITLAB_LANE_INLINE T signalExponent(const T (&y)[4], const T (&w)[4], double minusEpsSig)
{
    const T e0 = y[0] - w[0], e1 = y[1] - w[1], e2 = y[2] - w[2], e3 = y[3] - w[3];
    return minusEpsSig * (e0 * e0 + e1 * e1 + e2 * e2 + e3 * e3);
}

} // namespace gaitlab
