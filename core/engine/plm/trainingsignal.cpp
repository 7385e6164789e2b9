// PLM training signal and phase learner (Eq. 39-48). w_sig settles on the limit cycle by the
// dynamic vicinity; its RBF s(t) pulses once per cycle; p(t) falls at rate a between pulses
// and is reset to 1 once per pulse (erratum E2), a learning -1/T from p just before a reset.

#include <cmath>

#include "circular.h"
#include "fastexp.h"
#include "phaseestimator.h"
#include "phaselearnerbatch.h"
#include "vicinity.h"

namespace gaitlab {

GAITLAB_LANE_KERNEL
void stepTrainingSignal(LaneBuffer &lanes, const PlmComponents &c, const Settings &settings,
                        double time, std::size_t begin, std::size_t end)
{
    using B = PhaseLearnerBatch;
    const std::size_t n = end - begin;
    const double dt = settings.dt;
    const double eta = learningRate(time, settings);
    const VicinityParameters vicinity = VicinityParameters::from(settings);
    const PhaseEstimatorParameters clock{dt, settings.kappa, settings.a0, settings.sigThreshold,
                                         settings.sigGain};
    const double *__restrict y0 = lanes.cur(B::kY + 0, begin);
    const double *__restrict y1 = lanes.cur(B::kY + 1, begin);
    const double *__restrict y2 = lanes.cur(B::kY + 2, begin);
    const double *__restrict y3 = lanes.cur(B::kY + 3, begin);
    const double *__restrict yn0 = lanes.next(B::kY + 0, begin);
    const double *__restrict yn1 = lanes.next(B::kY + 1, begin);
    const double *__restrict yn2 = lanes.next(B::kY + 2, begin);
    const double *__restrict yn3 = lanes.next(B::kY + 3, begin);
    const double *__restrict w0 = lanes.cur(c.wSig + 0, begin);
    const double *__restrict w1 = lanes.cur(c.wSig + 1, begin);
    const double *__restrict w2 = lanes.cur(c.wSig + 2, begin);
    const double *__restrict w3 = lanes.cur(c.wSig + 3, begin);
    double *__restrict wn0 = lanes.next(c.wSig + 0, begin);
    double *__restrict wn1 = lanes.next(c.wSig + 1, begin);
    double *__restrict wn2 = lanes.next(c.wSig + 2, begin);
    double *__restrict wn3 = lanes.next(c.wSig + 3, begin);
    const double *__restrict eps = lanes.cur(c.epsSig, begin);
    double *__restrict epsNext = lanes.next(c.epsSig, begin);
    const double *__restrict p = lanes.cur(c.p, begin);
    double *__restrict pNext = lanes.next(c.p, begin);
    const double *__restrict a = lanes.cur(c.a, begin);
    double *__restrict aNext = lanes.next(c.a, begin);
    const double *__restrict started = lanes.cur(c.started, begin);
    double *__restrict startedNext = lanes.next(c.started, begin);
    const double *__restrict resets = lanes.cur(c.resets, begin);
    double *__restrict resetsNext = lanes.next(c.resets, begin);
    const double *__restrict s = lanes.cur(c.s, begin);
    double *__restrict sNext = lanes.next(c.s, begin);
    const double *__restrict sPrev = lanes.cur(c.sPrev, begin);
    double *__restrict sPrevNext = lanes.next(c.sPrev, begin);
    const double *__restrict sPrev2 = lanes.cur(c.sPrev2, begin);
    double *__restrict sPrev2Next = lanes.next(c.sPrev2, begin);

    GAITLAB_LANE_LOOP
    for (std::size_t i = 0; i < n; ++i) {
        // w_sig and its vicinity (Eq. 39-43).
        const double d0 = y0[i] - w0[i], d1 = y1[i] - w1[i], d2 = y2[i] - w2[i], d3 = y3[i] - w3[i];
        const double distance = std::sqrt(d0 * d0 + d1 * d1 + d2 * d2 + d3 * d3);
        const double pull = dt * eta * bump(distance / eps[i]);
        const double v0 = w0[i] + pull * d0, v1 = w1[i] + pull * d1, v2 = w2[i] + pull * d2,
                     v3 = w3[i] + pull * d3;
        wn0[i] = v0;
        wn1[i] = v1;
        wn2[i] = v2;
        wn3[i] = v3;
        epsNext[i] = nextRadius(eps[i], vicinityRate(distance, eps[i], vicinity), dt);

        double pi = p[i], ai = a[i], startedi = started[i], resetsi = resets[i];
        phaseEstimatorStep(pi, ai, startedi, resetsi, sPrev2[i], sPrev[i], s[i], clock);
        pNext[i] = pi;
        aNext[i] = ai;
        startedNext[i] = startedi;
        resetsNext[i] = resetsi;

        // s of the new state, for the next step's peak test (Eq. 44).
        const double e0 = yn0[i] - v0, e1 = yn1[i] - v1, e2 = yn2[i] - v2, e3 = yn3[i] - v3;
        sNext[i] = deterministicExp(-settings.epsSig * (e0 * e0 + e1 * e1 + e2 * e2 + e3 * e3));
        sPrevNext[i] = s[i];
        sPrev2Next[i] = sPrev[i];
    }
}

} // namespace gaitlab
