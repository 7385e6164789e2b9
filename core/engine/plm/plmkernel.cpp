// The fused PLM kernel. One pass over the lanes of a block does all of the PLM's step, so a
// lane's state is loaded once and the chains of different parts overlap. The equations are in
// cycleweights.h, phaseweights.h, trainingsignal.h and phaseestimator.h; this file only orders
// them. Every lane sees exactly the operations of the one-instance formulas, in their order,
// so the bits do not depend on N, on the block, or on the instruction set.
//
// Why it is fast: a lane needs 2k + 1 exps (one per leg, Eq. 49, and s, Eq. 44), each a
// chain of ~14 dependent operations. They are taken together (deterministicExps), one step of
// every chain before the next, so the core works on 2k + 1 chains at once instead of waiting
// on one: that interleaving is the single largest saving. The body of `pairs` pairs is a
// template argument, so the loops over legs unroll, the exps stay in registers and every row
// offset is a constant.

#include "plmkernel.h"

#include "cycleweights.h"
#include "fastexp.h"
#include "phaseestimator.h"
#include "phaselearnerbatch.h"
#include "phaseweights.h"
#include "trainingsignal.h"
#include "vicinity.h"

namespace gaitlab {

namespace {

template <int kPairs>
GAITLAB_LANE_INLINE void stepPlmBlock(const PlmStepInput &input, BlockRows rows, std::size_t n)
{
    constexpr int kLegs = 2 * kPairs;
    static constexpr PlmComponents c(kLegs);
    using B = PhaseLearnerBatch;
    const Settings &settings = *input.settings;
    const double dt = settings.dt;
    const double minusEpsPhase = -settings.epsPhase;
    const double minusEpsSig = -settings.epsSig;
    const double phaseRate = settings.dt * settings.mu;
    const double lambda = settings.contralateral;
    const double pullRate = dt * learningRate(input.time, settings);
    const VicinityParameters vicinity = VicinityParameters::from(settings);
    const PhaseEstimatorParameters clock{dt, settings.kappa, settings.a0, settings.sigThreshold,
                                         settings.sigGain};
    // The couplings as lane-invariant values (SPEC §12). The twin of leg l is l ^ 1
    // (LegLayout::contralateral), so a pair is legs 2q, 2q + 1. A missing term becomes an
    // exact zero (see phaseWeightStep), not a select: GCC does not vectorise a select on a
    // loop-invariant condition here. Frozen legs are copied after the pass.
    int neighbourRow[kLegs];
    double twinStrength[kLegs], shift[kLegs], offset[kLegs];
    unrolled<kLegs>([&](auto l) GAITLAB_UNROLLED {
        const PhaseCoupling &coupling = (*input.couplings)[l];
        const bool hasNeighbour = coupling.neighbour >= 0;
        neighbourRow[l] = c.m + (hasNeighbour ? coupling.neighbour : l);
        offset[l] = hasNeighbour ? coupling.offset : 0.0;
        twinStrength[l] = coupling.twin >= 0 ? lambda : 0.0;
        shift[l] = coupling.shift;
    });

    GAITLAB_LANE_LOOP
    for (std::size_t i = 0; i < n; ++i) {
        double y[4], yNext[4], m[kLegs];
        rows.in4(B::kY, i, y);
        rows.next4(B::kY, i, yNext);
        unrolled<kLegs>([&](auto l) GAITLAB_UNROLLED { m[l] = rows.in(c.m + l, i); });

        // Training signal w_sig, eps_sig (Eq. 39-43) and the exponent of the new s (Eq. 44).
        double wSig[4], wSigNext[4], epsSigNext;
        rows.in4(c.wSig, i, wSig);
        signalWeightStep(y, wSig, rows.in(c.epsSig, i), pullRate, vicinity, dt, wSigNext,
                         epsSigNext);
        rows.out4(c.wSig, i, wSigNext);
        rows.out(c.epsSig, i) = epsSigNext;

        // The exponents of every leg's p_i^m (Eq. 49) and of s, then all the exps at once.
        const double phiHat = foldedPhase(rows.in(c.p, i));
        double e[kLegs + 1];
        unrolled<kLegs>(
            [&](auto l) GAITLAB_UNROLLED { e[l] = cycleExponent(m[l], phiHat, minusEpsPhase); });
        e[kLegs] = signalExponent(yNext, wSigNext, minusEpsSig);
        deterministicExps(e);

        // Weights on the limit cycle (Eq. 50), gated by "started" (E6); failed legs stay.
        const double started = rows.in(c.started, i);
        unrolled<kLegs>([&](auto l) GAITLAB_UNROLLED {
            const double k = dt * (started * e[l]);
            unrolled<4>([&](auto d) GAITLAB_UNROLLED {
                const double w = rows.in(B::wComponent(l, d), i);
                rows.out(B::wComponent(l, d), i) = cycleWeightStep(w, y[d], k);
            });
        });

        // Weights within the phase (Eq. 30-38). A pair's repulsion gate is computed once:
        // the twins' differences are each other's negation, so |d| and the gate are equal.
        unrolled<kPairs>([&](auto q) GAITLAB_UNROLLED {
            const int left = 2 * q, right = 2 * q + 1;
            const double dLeft = twinDifference(m[left], m[right], shift[left]);
            const double dRight = twinDifference(m[right], m[left], shift[right]);
            const double gate = repulsionGate(dLeft);
            const double twinTerm[2] = {twinStrength[left] * dLeft * gate,
                                        twinStrength[right] * dRight * gate};
            unrolled<2>([&](auto side) GAITLAB_UNROLLED {
                const int l = 2 * q + side;
                const double d = chainDifference(m[l], rows.in(neighbourRow[l], i), offset[l]);
                const double chainTerm = d * offsetGate(d);
                rows.out(c.m + l, i) = phaseWeightStep(m[l], twinTerm[side], chainTerm, phaseRate);
            });
        });

        // The phase learner p, a (Eq. 46-48, E2) and the s history for its peak test.
        double p = rows.in(c.p, i), a = rows.in(c.a, i), startedNext = started,
               resets = rows.in(c.resets, i);
        const double s = rows.in(c.s, i), sPrev = rows.in(c.sPrev, i);
        phaseEstimatorStep(p, a, startedNext, resets, rows.in(c.sPrev2, i), sPrev, s, clock);
        rows.out(c.p, i) = p;
        rows.out(c.a, i) = a;
        rows.out(c.started, i) = startedNext;
        rows.out(c.resets, i) = resets;
        rows.out(c.s, i) = e[kLegs];
        rows.out(c.sPrev, i) = s;
        rows.out(c.sPrev2, i) = sPrev;
    }

    // A failed leg's w_i and m_i stay where they were; so does the m_i of a leg left with no
    // coupling at all.
    for (int l = 0; l < kLegs; ++l) {
        const PhaseCoupling &coupling = (*input.couplings)[l];
        if (input.failed[l])
            for (int d = 0; d < 4; ++d)
                rows.copy(B::wComponent(l, d), n);
        if (coupling.frozen || (coupling.twin < 0 && coupling.neighbour < 0))
            rows.copy(c.m + l, n);
    }
}

template <int kPairs> void stepPlmPortable(const PlmStepInput &input, BlockRows rows, std::size_t n)
{
    stepPlmBlock<kPairs>(input, rows, n);
}
#if defined(GAITLAB_TARGET_PATHS)
template <int kPairs>
GAITLAB_TARGET_AVX2 void stepPlmAvx2(const PlmStepInput &input, BlockRows rows, std::size_t n)
{
    stepPlmBlock<kPairs>(input, rows, n);
}
template <int kPairs>
GAITLAB_TARGET_AVX512 void stepPlmAvx512(const PlmStepInput &input, BlockRows rows, std::size_t n)
{
    stepPlmBlock<kPairs>(input, rows, n);
}
#endif

template <int kPairs> PlmBlockKernel forPath(KernelPath path)
{
#if defined(GAITLAB_TARGET_PATHS)
    if (path == KernelPath::Avx512)
        return &stepPlmAvx512<kPairs>;
    if (path == KernelPath::Avx2)
        return &stepPlmAvx2<kPairs>;
#endif
    (void)path;
    return &stepPlmPortable<kPairs>;
}

} // namespace

PlmBlockKernel plmBlockKernel(int pairs, KernelPath path)
{
    if (pairs == 2)
        return forPath<2>(path);
    if (pairs == 4)
        return forPath<4>(path);
    return forPath<3>(path);
}

} // namespace gaitlab
