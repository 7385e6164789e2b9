#pragma once

// The phase learner of the PLM (Eq. 46-48 with erratum E2), one step of one instance. It is
// its own function so that it can be driven by any pulse train, not only by w_sig's RBF.
// Lane-generic (lanepack.h): T is double or LanePack.

#include "lanepack.h"

namespace gaitlab {

struct PhaseEstimatorParameters
{
    double dt;
    double kappa;
    double a0;
    double sigThreshold;
    double sigGain;
};

// s-hat = clip((s - threshold) * gain, 0, 1) (Eq. 45).
template <typename T> GAITLAB_LANE_INLINE T signalGate(T s, double threshold, double gain)
{
    const T x = (s - threshold) * gain;
    return maxOf(T(0.0), minOf(T(1.0), x));
}

// p falls at rate a (Eq. 46). Once per pulse, at the step after s peaked with s-hat > 0.5,
// p is reset to 1 and a learns from p just before the reset (Eq. 47): a := a - kappa p(t-),
// so a settles at -1/T. The first reset only starts the learner with a := a0.
// sPrev2, sPrev, s are the training signal two steps ago, one step ago and now.
template <typename T>
GAITLAB_LANE_INLINE void phaseEstimatorStep(T &p, T &a, T &started, T &resets, T sPrev2, T sPrev,
                                            T s, const PhaseEstimatorParameters &parameters)
{
    // s-hat > 0.5 taken before the clip of Eq. 45, which does not move 0.5 (NaN fails both):
    // GCC cannot vectorise the select it would otherwise build from the clip's first branch.
    const auto gateOpen = (sPrev - parameters.sigThreshold) * parameters.sigGain > 0.5;
    const auto peak = both(both(sPrev2 <= sPrev, sPrev > s), gateOpen);
    const auto wasStarted = started != 0.0;
    const T pBefore = p + parameters.dt * a; // p(t-)
    a = select(peak, select(wasStarted, a - parameters.kappa * pBefore, T(parameters.a0)), a);
    p = select(peak, T(1.0), pBefore);
    started = select(either(wasStarted, peak), T(1.0), T(0.0));
    resets = resets + select(peak, T(1.0), T(0.0));
}

} // namespace gaitlab
