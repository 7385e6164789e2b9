#pragma once

// One SNM weight step of one lane or of eight (lanepack.h), after the CPG: every pairwise
// force and every weight's update in one pass over the lanes. Each leg's force sums its terms
// in the order of the one-instance loop, partner 0, 1, ..., so every lane gets the bits a
// single learner would, on every instruction set. Two schedules give that order: summing pair
// by pair (pairs (0,1), (0,2), ... each added to both of its legs) keeps 4 x legs forces live;
// computing every pair's force first and then summing leg by leg keeps four, at the cost of
// storing the pairs' forces. Measured (bench_kernels, AVX-512): for six legs the second is 7%
// faster (the forces and weights together do not fit the 32 vector registers), for eight legs
// 10% slower (28 pairs), for four the same. The number of working legs is a template
// argument: the loops over pairs and legs unroll.
//
// Included by snmkernel.cpp (portable, AVX2) and snmkernelavx512.cpp (AVX-512): everything
// here is always inlined (GAITLAB_LANE_INLINE, the constructors too), so the AVX-512 build of it
// never leaves that file. A plain inline function is not enough: at -O2 GCC emitted the step's
// constructor out of line, a weak symbol the linker may pick for the portable kernels as well.

#include <cstddef>

#include "blockrows.h"
#include "circular.h"
#include "lanepack.h"
#include "snmkernel.h"
#include "vicinity.h"

namespace gaitlab {

// The lane-invariant values of one step, copied out of the input so that they stay in
// registers (the input could alias the lanes the kernel writes). kAllLegs: the working legs
// are the body's kLegs legs in order (SnmStepInput::allLegs), so their rows are constants.
template <int kLegs, bool kAllLegs = false> struct SnmStep
{
    static constexpr int kPairs = kLegs * (kLegs - 1) / 2;

    GAITLAB_LANE_INLINE explicit SnmStep(const SnmStepInput &input)
        : share(input.share), rate(input.rate), dt(input.dt), vicinity(input.vicinity)
    {
        unrolled<4>([&](auto r) GAITLAB_UNROLLED {
            unrolled<4>([&](auto k) GAITLAB_UNROLLED { g[r][k] = input.g[r][k]; });
        });
        unrolled<kPairs>([&](auto p) GAITLAB_UNROLLED { target[p] = input.target[p]; });
        unrolled<kLegs>([&](auto j) GAITLAB_UNROLLED {
            wRow[j] = kAllLegs ? LearnerBatch::wComponent(j, 0) : input.wRow[j];
            epsRow[j] = kAllLegs ? snmEpsComponent(kLegs, j) : input.epsRow[j];
        });
    }

    double g[4][4];
    double target[kPairs > 0 ? kPairs : 1];
    int wRow[kLegs], epsRow[kLegs];
    double share, rate, dt;
    VicinityParameters vicinity;
};

// The index of pair (a, b), a < b, in the order (0, 1), (0, 2), ..., (1, 2), ...
constexpr int pairIndex(int legs, int a, int b)
{
    return a * legs - a * (a + 1) / 2 + (b - a - 1);
}

// One SNM weight step of lane i (T = double) or of lanes i to i + 7 (T = LanePack).
template <typename T, int kLegs, bool kAllLegs>
GAITLAB_LANE_INLINE void stepSnmLanes(const SnmStep<kLegs, kAllLegs> &step, BlockRows rows,
                                      std::size_t i)
{
    constexpr int kY = 0;
    constexpr int kPairs = SnmStep<kLegs, kAllLegs>::kPairs;
    // See the top of the file; up to 15 pairs (six legs) summing per leg is the faster way,
    // for 28 (eight legs) storing all their forces costs more than the spills of summing per
    // pair. The bits are the same either way.
    constexpr bool kSumPerLeg = kPairs <= 15;
    T w[kLegs][4];
    unrolled<kLegs>([&](auto j) GAITLAB_UNROLLED { rows.in4(step.wRow[j], i, w[j]); });

    // Attraction to y inside the vicinity, blended with the pair forces (Eq. 27-28). Each
    // leg's distance needs a sqrt and then a division, for the sqrt and divide unit. Two
    // places for them, chosen by the whole step (gaitlab-cli bench, N = 64, ns per
    // instance-step), since the kernel alone favoured the first for six legs as well:
    // - leg a's right after its pairs (a, b), while the adders go on with the next pairs: four
    //   legs 9.0 -> 8.3, eight 36.3 -> 32.0 against the second; every count but six takes it;
    // - every leg's sqrt after all pairs, then every division, back to back: six legs 17.2,
    //   against 18.9 with the first. y is loaded where the distances start, as before, so this
    //   is instruction for instruction the six-leg kernel that was measured.
    constexpr bool kDistanceAfterItsPairs = kLegs != 6;
    T y[4], distance[kLegs], eps[kLegs], ratio[kLegs];
    if constexpr (kDistanceAfterItsPairs)
        rows.in4(kY, i, y);
    const auto distanceOf = [&](auto j) GAITLAB_UNROLLED {
        T t[4];
        unrolled<4>([&](auto k) GAITLAB_UNROLLED { t[k] = y[k] - w[j][k]; });
        // Squares are never -0, so starting the sum at the first one is exact.
        distance[j] = sqrtOf(t[0] * t[0] + t[1] * t[1] + t[2] * t[2] + t[3] * t[3]);
    };
    const auto ratioOf = [&](auto j) GAITLAB_UNROLLED {
        eps[j] = rows.in<T>(step.epsRow[j], i);
        ratio[j] = distance[j] / eps[j];
    };

    // Pairwise forces (Eq. 19-20): r_a^b pulls w_a towards w_b when they are further apart
    // than D_ab in the special norm, pushes it away when closer; r_b^a = -r_a^b.
    const auto pairForce = [&](auto a, auto b, T(&r)[4]) GAITLAB_UNROLLED {
        constexpr int pair = pairIndex(kLegs, a, b);
        T d[4], row[4];
        unrolled<4>([&](auto k) GAITLAB_UNROLLED { d[k] = w[b][k] - w[a][k]; });
        // (G d)_r summed over c in order. A row sum could only differ from the formula's
        // 0 + ... in the sign of a zero, which the +0 start of the quadratic form absorbs.
        unrolled<4>([&](auto r) GAITLAB_UNROLLED {
            row[r] = step.g[r][0] * d[0] + step.g[r][1] * d[1] + step.g[r][2] * d[2] +
                     step.g[r][3] * d[3];
        });
        const T quadratic = 0.0 + d[0] * row[0] + d[1] * row[1] + d[2] * row[2] + d[3] * row[3];
        const T strength = clip(sqrtOf(quadratic) - step.target[pair], -2.0, 2.0) * step.share;
        unrolled<4>([&](auto k) GAITLAB_UNROLLED { r[k] = strength * d[k]; });
    };
    // Per pair: force_a += r, force_b -= r, pairs in order; per leg: r_a^b for all pairs
    // first, then each leg's sum over b = 0, 1, ... The order of each leg's terms is the same.
    T pull[kSumPerLeg ? kPairs : 1][4];
    T force[kSumPerLeg ? 1 : kLegs][4];
    if constexpr (!kSumPerLeg)
        unrolled<kLegs>([&](auto j) GAITLAB_UNROLLED {
            unrolled<4>([&](auto k) GAITLAB_UNROLLED { force[j][k] = T(0.0); });
        });
    unrolled<kLegs>([&](auto a) GAITLAB_UNROLLED {
        unrolled<kLegs>([&](auto b) GAITLAB_UNROLLED {
            if constexpr (b > a) {
                if constexpr (kSumPerLeg) {
                    pairForce(a, b, pull[pairIndex(kLegs, a, b)]);
                } else {
                    T r[4];
                    pairForce(a, b, r);
                    unrolled<4>([&](auto k) GAITLAB_UNROLLED {
                        force[a][k] += r[k];
                        force[b][k] -= r[k];
                    });
                }
            }
        });
        if constexpr (kDistanceAfterItsPairs) {
            distanceOf(a);
            ratioOf(a);
        }
    });
    // The force on leg j.
    const auto forceOn = [&](auto j, T(&f)[4]) GAITLAB_UNROLLED {
        if constexpr (kSumPerLeg) {
            unrolled<4>([&](auto k) GAITLAB_UNROLLED { f[k] = T(0.0); });
            unrolled<kLegs>([&](auto b) GAITLAB_UNROLLED {
                unrolled<4>([&](auto k) GAITLAB_UNROLLED {
                    if constexpr (b < j)
                        f[k] -= pull[pairIndex(kLegs, b, j)][k];
                    else if constexpr (b > j)
                        f[k] += pull[pairIndex(kLegs, j, b)][k];
                });
            });
        } else {
            unrolled<4>([&](auto k) GAITLAB_UNROLLED { f[k] = force[j][k]; });
        }
    };

    if constexpr (!kDistanceAfterItsPairs) {
        rows.in4(kY, i, y);
        unrolled<kLegs>([&](auto j) GAITLAB_UNROLLED { distanceOf(j); });
        unrolled<kLegs>([&](auto j) GAITLAB_UNROLLED { ratioOf(j); });
    }
    // t = y - w_i again, the same operations: cheaper than keeping 4 x legs values live.
    unrolled<kLegs>([&](auto j) GAITLAB_UNROLLED {
        T t[4];
        unrolled<4>([&](auto k) GAITLAB_UNROLLED { t[k] = y[k] - w[j][k]; });
        const T c = bump(ratio[j]);
        const T keep = 1.0 - c;
        T f[4];
        forceOn(j, f);
        unrolled<4>([&](auto k) GAITLAB_UNROLLED {
            rows.put(step.wRow[j] + k, i, w[j][k] + step.rate * (c * t[k] + keep * f[k]));
        });
        rows.put(step.epsRow[j], i,
                 nextRadius(eps[j], vicinityRate(distance[j], eps[j], step.vicinity), step.dt));
    });
}

// The AVX-512 kernel for `workingLegs` (1 to kMaxLegs) working legs (snmkernelavx512.cpp),
// with constant rows when allLegs (SnmStepInput).
SnmBlockKernel snmBlockKernelAvx512(int workingLegs, bool allLegs);

} // namespace gaitlab
