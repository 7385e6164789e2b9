// PLM weights on the limit cycle (Eq. 49-50): w_i is pulled towards y while the estimated
// phase passes m_i, so each w_i settles at the point of the cycle with phase m_i. Gated off
// until phase learning has started (E6): before that phi_hat means nothing.

#include <cmath>

#include "circular.h"
#include "fastexp.h"
#include "phaselearnerbatch.h"

namespace gaitlab {

GAITLAB_LANE_KERNEL
void stepCycleWeights(LaneBuffer &lanes, const PlmComponents &c, const LegMask &frozen,
                      int legCount, const Settings &settings, std::size_t begin, std::size_t end)
{
    using B = PhaseLearnerBatch;
    const std::size_t n = end - begin;
    const double dt = settings.dt;
    const double minusEpsPhase = -settings.epsPhase;
    const double *__restrict p = lanes.cur(c.p, begin);
    const double *__restrict started = lanes.cur(c.started, begin);
    // phi_hat = 2 pi (1 - p) is the same for every leg: once per lane, not once per leg.
    // p in [-1, 1] keeps it within (-2pi, 4pi): one fold.
    double phiHat[LearnerBatch::kBlockLanes];
    GAITLAB_LANE_LOOP
    for (std::size_t i = 0; i < n; ++i) {
        const double x = kTwoPi * (1.0 - p[i]);
        phiHat[i] = x - kTwoPi * std::floor(x * (1.0 / kTwoPi));
    }
    const double *__restrict y0 = lanes.cur(B::kY + 0, begin);
    const double *__restrict y1 = lanes.cur(B::kY + 1, begin);
    const double *__restrict y2 = lanes.cur(B::kY + 2, begin);
    const double *__restrict y3 = lanes.cur(B::kY + 3, begin);
    for (int leg = 0; leg < legCount; ++leg) {
        if (frozen[leg]) { // a failed leg's weight stays where it was
            for (int k = 0; k < kCpgDim; ++k)
                for (std::size_t i = 0; i < n; ++i)
                    *lanes.next(B::wComponent(leg, k), begin + i) =
                        *lanes.cur(B::wComponent(leg, k), begin + i);
            continue;
        }
        const double *__restrict m = lanes.cur(c.m + leg, begin);
        const double *__restrict w0 = lanes.cur(B::wComponent(leg, 0), begin);
        const double *__restrict w1 = lanes.cur(B::wComponent(leg, 1), begin);
        const double *__restrict w2 = lanes.cur(B::wComponent(leg, 2), begin);
        const double *__restrict w3 = lanes.cur(B::wComponent(leg, 3), begin);
        double *__restrict wn0 = lanes.next(B::wComponent(leg, 0), begin);
        double *__restrict wn1 = lanes.next(B::wComponent(leg, 1), begin);
        double *__restrict wn2 = lanes.next(B::wComponent(leg, 2), begin);
        double *__restrict wn3 = lanes.next(B::wComponent(leg, 3), begin);
        GAITLAB_LANE_LOOP
        for (std::size_t i = 0; i < n; ++i) {
            const double offset = circularDifference(m[i] - phiHat[i]);
            const double gate = started[i] * deterministicExp(minusEpsPhase * offset * offset);
            const double k = dt * gate;
            wn0[i] = w0[i] + k * (y0[i] - w0[i]);
            wn1[i] = w1[i] + k * (y1[i] - w1[i]);
            wn2[i] = w2[i] + k * (y2[i] - w2[i]);
            wn3[i] = w3[i] + k * (y3[i] - w3[i]);
        }
    }
}

} // namespace gaitlab
