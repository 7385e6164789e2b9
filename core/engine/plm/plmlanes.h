#pragma once

// One PLM step of one lane or of eight (lanepack.h), after the CPG: the weights on the limit
// cycle, the weights within the phase, the training signal and the phase learner, in one pass
// so that a lane's state is loaded once and the chains of different parts overlap. The
// equations are in cycleweights.h, phaseweights.h, trainingsignal.h and phaseestimator.h;
// this file only orders them. Every lane sees exactly the operations of the one-instance
// formulas, in their order, so the bits do not depend on N, on the block, or on the
// instruction set.
//
// Why it is fast: a lane needs 2k + 1 exps (one per leg, Eq. 49, and s, Eq. 44), each a
// chain of ~14 dependent operations. They are taken together (deterministicExps), one step of
// every chain before the next, so the core works on 2k + 1 chains at once instead of waiting
// on one: that interleaving is the single largest saving. The parts that need no exp go
// between the chains' steps (plmLegPart). The body of `pairs` pairs is a template argument,
// so the loops over legs unroll, the exps stay in registers and every row offset is a
// constant.
//
// Included by plmkernel.cpp (portable, AVX2) and plmkernelavx512.cpp (AVX-512): everything
// here is always inlined (GAITLAB_LANE_INLINE, the constructors too), so the AVX-512 build of it
// never leaves that file. A plain inline function is not enough: at -O2 GCC emitted the step's
// constructor out of line, a weak symbol the linker may pick for the portable kernels as well.

#include <cstddef>

#include "blockrows.h"
#include "cycleweights.h"
#include "fastexp.h"
#include "lanepack.h"
#include "phaseestimator.h"
#include "phaselearnerbatch.h"
#include "phaseweights.h"
#include "plmkernel.h"
#include "trainingsignal.h"
#include "vicinity.h"

namespace gaitlab {

// The lane-invariant values of one step, with the couplings resolved (SPEC §12). The twin of
// leg l is l ^ 1 (LegLayout::contralateral), so a pair is legs 2q, 2q + 1. A missing term
// becomes an exact zero (see phaseWeightStep), not a select: GCC does not vectorise a select
// on a loop-invariant condition here. Frozen legs are copied after the pass. kWholeBody: every
// leg works, so each leg's neighbour is a constant (LegLayout::towardsHub) and the hubs have
// no chain term at all, where the general step reads the neighbour's row at a run-time offset
// and computes the hubs' zero (AVX-512 kernel 4-7 % faster, measured for 4, 6, 8 legs).
template <int kPairs, bool kWholeBody = false> struct PlmStep
{
    static constexpr int kLegs = 2 * kPairs;
    static constexpr LegLayout kBody = LegLayout::symmetric(kPairs);
    // The leg whose twin strength and shift leg l uses, and the one whose chain offset: in a
    // whole body every strength is lambda, a side's shifts are equal (+-(theta - pi)) and so
    // are the offsets on one side of the hub (+-dphi), so five values stay in registers where
    // one per leg and term did not (AVX-512 kernel 2-3 % faster for six and eight legs).
    static constexpr int twinSource(int l) { return kWholeBody ? l % 2 : l; }
    static constexpr int offsetSource(int l)
    {
        return !kWholeBody                       ? l
               : kBody.rank(l) < kBody.hubRank() ? kBody.legAt(Side::Left, 0)
                                                 : kBody.legAt(Side::Left, kPairs - 1);
    }

    GAITLAB_LANE_INLINE explicit PlmStep(const PlmStepInput &input)
        : dt(input.settings->dt), minusEpsPhase(-input.settings->epsPhase),
          minusEpsSig(-input.settings->epsSig), phaseRate(input.settings->dt * input.settings->mu),
          pullRate(input.settings->dt * learningRate(input.time, *input.settings)),
          vicinity(VicinityParameters::from(*input.settings)), clock{input.settings->dt,
                                                                     input.settings->kappa,
                                                                     input.settings->a0,
                                                                     input.settings->sigThreshold,
                                                                     input.settings->sigGain}
    {
        const double lambda = input.settings->contralateral;
        static constexpr PlmComponents c(kLegs);
        unrolled<kLegs>([&](auto l) GAITLAB_UNROLLED {
            const PhaseCoupling &coupling = (*input.couplings)[l];
            const bool hasNeighbour = coupling.neighbour >= 0;
            neighbourRow[l] = c.m + (hasNeighbour ? coupling.neighbour : l);
            offset[l] = hasNeighbour ? coupling.offset : 0.0;
            twinStrength[l] = coupling.twin >= 0 ? lambda : 0.0;
            shift[l] = coupling.shift;
        });
    }

    double dt, minusEpsPhase, minusEpsSig, phaseRate, pullRate;
    VicinityParameters vicinity;
    PhaseEstimatorParameters clock;
    int neighbourRow[kLegs];
    double twinStrength[kLegs], shift[kLegs], offset[kLegs];
};

// The step in three parts, each a function of lane i (T = double) or of lanes i to i + 7
// (T = LanePack). plmSignalPart() (the training signal: a sqrt, two divisions; it writes w_sig
// and eps_sig) and plmLegExponents() (phi_hat and every leg's exponent; it only reads) give
// the exponents whose exps plmLegPart() takes, then the weights and the phase learner. No part
// reads what another writes, so the AVX-512 loop can run the first two one pack ahead: the
// exps start as soon as a pack does instead of after two chains of their own.

// Training signal w_sig, eps_sig (Eq. 39-43); returns the exponent of the new s (Eq. 44).
template <typename T, int kPairs, bool kWholeBody>
GAITLAB_LANE_INLINE T plmSignalPart(const PlmStep<kPairs, kWholeBody> &step, BlockRows rows,
                                    std::size_t i)
{
    static constexpr PlmComponents c(PlmStep<kPairs, kWholeBody>::kLegs);
    using B = PhaseLearnerBatch;
    T y[4], yNext[4], wSig[4], wSigNext[4], epsSigNext;
    rows.in4(B::kY, i, y);
    rows.next4(B::kY, i, yNext);
    rows.in4(c.wSig, i, wSig);
    signalWeightStep(y, wSig, rows.in<T>(c.epsSig, i), step.pullRate, step.vicinity, step.dt,
                     wSigNext, epsSigNext);
    rows.put4(c.wSig, i, wSigNext);
    rows.put(c.epsSig, i, epsSigNext);
    return signalExponent(yNext, wSigNext, step.minusEpsSig);
}

// The exponents of every leg's p_i^m = exp(-eps_phase g(m_i - phi_hat)^2) (Eq. 49).
template <typename T, int kPairs, bool kWholeBody>
GAITLAB_LANE_INLINE void plmLegExponents(const PlmStep<kPairs, kWholeBody> &step, BlockRows rows,
                                         std::size_t i, T (&e)[2 * kPairs + 1])
{
    constexpr int kLegs = PlmStep<kPairs, kWholeBody>::kLegs;
    static constexpr PlmComponents c(kLegs);
    const T phiHat = foldedPhase(rows.in<T>(c.p, i));
    unrolled<kLegs>([&](auto l) GAITLAB_UNROLLED {
        e[l] = cycleExponent(rows.in<T>(c.m + l, i), phiHat, step.minusEpsPhase);
    });
}

// The rest of the step: the exps of e (the legs' and s), the weights on the limit cycle, the
// weights within the phase and the phase learner. Only the weights on the limit cycle need the
// exps; the weights within the phase and the phase learner read only the lane's state. For six
// legs they are placed between the exps' Horner steps (deterministicExps' `between`), where
// their operations fill the cycles in which the exp chains wait: gaitlab-cli bench, N = 64,
// 11.7 -> 11.0 ns per instance-step (AVX-512 kernel per block 659 -> 610 ns; which steps the
// parts go to moved it by no more than the noise). For four and eight legs the kernel alone got
// faster that way too (522 -> 456, 835 -> 791 ns) but the whole step 2-3 % slower, so they
// keep them after the exps.
template <typename T, int kPairs, bool kWholeBody>
GAITLAB_LANE_INLINE void plmLegPart(const PlmStep<kPairs, kWholeBody> &step, BlockRows rows,
                                    std::size_t i, T (&e)[2 * kPairs + 1])
{
    using Step = PlmStep<kPairs, kWholeBody>;
    constexpr int kLegs = Step::kLegs;
    static constexpr PlmComponents c(kLegs);
    using B = PhaseLearnerBatch;
    T y[4], m[kLegs];
    rows.in4(B::kY, i, y);
    unrolled<kLegs>([&](auto l) GAITLAB_UNROLLED { m[l] = rows.in<T>(c.m + l, i); });
    const T started = rows.in<T>(c.started, i);

    // Weights within the phase (Eq. 30-38) of pair q. Its repulsion gate is computed once: the
    // twins' differences are each other's negation, so |d| and the gate are equal.
    const auto phaseWeightsOfPair = [&](auto q) GAITLAB_UNROLLED {
        constexpr int left = 2 * q, right = 2 * q + 1;
        constexpr int leftSource = Step::twinSource(left), rightSource = Step::twinSource(right);
        const T dLeft = twinDifference(m[left], m[right], step.shift[leftSource]);
        const T dRight = twinDifference(m[right], m[left], step.shift[rightSource]);
        const T gate = repulsionGate(dLeft);
        const T twinTerm[2] = {step.twinStrength[leftSource] * dLeft * gate,
                               step.twinStrength[rightSource] * dRight * gate};
        unrolled<2>([&](auto side) GAITLAB_UNROLLED {
            constexpr int l = 2 * q + side;
            constexpr int neighbour = Step::kBody.towardsHub(l);
            if constexpr (kWholeBody && neighbour < 0) {
                rows.put(c.m + l, i, hubWeightStep(m[l], twinTerm[side], step.phaseRate));
            } else {
                const T other = [&]() GAITLAB_UNROLLED {
                    if constexpr (kWholeBody)
                        return m[neighbour];
                    else
                        return rows.in<T>(step.neighbourRow[l], i);
                }();
                const T d = chainDifference(m[l], other, step.offset[Step::offsetSource(l)]);
                const T chainTerm = d * offsetGate(d);
                rows.put(c.m + l, i,
                         phaseWeightStep(m[l], twinTerm[side], chainTerm, step.phaseRate));
            }
        });
    };

    // The phase learner p, a (Eq. 46-48, E2) and the s history for its peak test. It reads
    // the s of the step before; this step's s is the last exp of e.
    const auto phaseLearner = [&]() GAITLAB_UNROLLED {
        T p = rows.in<T>(c.p, i), a = rows.in<T>(c.a, i), startedNext = started,
          resets = rows.in<T>(c.resets, i);
        const T s = rows.in<T>(c.s, i), sPrev = rows.in<T>(c.sPrev, i);
        phaseEstimatorStep(p, a, startedNext, resets, rows.in<T>(c.sPrev2, i), sPrev, s,
                           step.clock);
        rows.put(c.p, i, p);
        rows.put(c.a, i, a);
        rows.put(c.started, i, startedNext);
        rows.put(c.resets, i, resets);
        rows.put(c.sPrev, i, s);
        rows.put(c.sPrev2, i, sPrev);
    };

    // Six legs: pair q after Horner step 3q, the phase learner after step 2.
    constexpr bool kBetweenExps = kPairs == 3;
    static_assert(3 * (kPairs - 1) < kExpHornerSteps, "each pair needs a Horner step");
    deterministicExps(e, [&](auto hornerStep) GAITLAB_UNROLLED {
        if constexpr (kBetweenExps) {
            unrolled<kPairs>([&](auto q) GAITLAB_UNROLLED {
                if constexpr (3 * q == hornerStep)
                    phaseWeightsOfPair(q);
            });
            if constexpr (hornerStep == 2)
                phaseLearner();
        }
    });

    // Weights on the limit cycle (Eq. 50), gated by "started" (E6); failed legs stay.
    unrolled<kLegs>([&](auto l) GAITLAB_UNROLLED {
        const T k = step.dt * (started * e[l]);
        unrolled<4>([&](auto d) GAITLAB_UNROLLED {
            const T w = rows.in<T>(B::wComponent(l, d), i);
            rows.put(B::wComponent(l, d), i, cycleWeightStep(w, y[d], k));
        });
    });
    if constexpr (!kBetweenExps) {
        unrolled<kPairs>([&](auto q) GAITLAB_UNROLLED { phaseWeightsOfPair(q); });
        phaseLearner();
    }
    rows.put(c.s, i, e[kLegs]);
}

// One whole PLM step of lane i (T = double) or of lanes i to i + 7 (T = LanePack).
template <typename T, int kPairs, bool kWholeBody>
GAITLAB_LANE_INLINE void stepPlmLanes(const PlmStep<kPairs, kWholeBody> &step, BlockRows rows,
                                      std::size_t i)
{
    T e[2 * kPairs + 1];
    e[2 * kPairs] = plmSignalPart<T>(step, rows, i);
    plmLegExponents<T>(step, rows, i, e);
    plmLegPart<T>(step, rows, i, e);
}

// The AVX-512 lane loop for a body of `pairs` pairs (plmkernelavx512.cpp): the step of
// lanes [0, n) of a block, eight at a time, without keeping the frozen legs; wholeBody when no
// leg has failed (PlmStep).
PlmBlockKernel plmLanesAvx512(int pairs, bool wholeBody);

} // namespace gaitlab
