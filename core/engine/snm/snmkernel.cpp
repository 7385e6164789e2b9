// The fused SNM kernel: one pass over the lanes of a block computes every pairwise force and
// every weight's update, so the forces of a lane are summed in registers instead of in a
// block-sized array per leg and dimension. Pairs are visited in the order (0,1), (0,2), ...,
// so each leg's force sums its terms in the order of the one-instance loop, and every lane
// gets the bits a single learner would, on every instruction set. The number of working legs
// is a template argument: the loops over pairs and legs unroll and the forces stay in
// registers.

#include "snmkernel.h"

#include <cmath>

#include "circular.h"

namespace gaitlab {

namespace {

template <int kLegs>
GAITLAB_LANE_INLINE void stepSnmBlock(const SnmStepInput &input, BlockRows rows, std::size_t n)
{
    constexpr int kY = 0;
    double g[4][4], target[SnmStepInput::kMaxPairs];
    int wRow[kLegs], epsRow[kLegs];
    unrolled<4>([&](auto r) GAITLAB_UNROLLED {
        unrolled<4>([&](auto k) GAITLAB_UNROLLED { g[r][k] = input.g[r][k]; });
    });
    unrolled<kLegs *(kLegs - 1) / 2>([&](auto p) GAITLAB_UNROLLED { target[p] = input.target[p]; });
    unrolled<kLegs>([&](auto j) GAITLAB_UNROLLED {
        wRow[j] = input.wRow[j];
        epsRow[j] = input.epsRow[j];
    });
    const double share = input.share, rate = input.rate, dt = input.dt;
    const VicinityParameters vicinity = input.vicinity;

    GAITLAB_LANE_LOOP
    for (std::size_t i = 0; i < n; ++i) {
        double w[kLegs][4], force[kLegs][4];
        unrolled<kLegs>([&](auto j) GAITLAB_UNROLLED {
            rows.in4(wRow[j], i, w[j]);
            unrolled<4>([&](auto k) GAITLAB_UNROLLED { force[j][k] = 0.0; });
        });

        // Pairwise forces (Eq. 19-20): r_i^j pulls w_i towards w_j when they are further
        // apart than D_ij in the special norm, pushes it away when closer; r_j^i = -r_i^j.
        unrolled<kLegs>([&](auto a) GAITLAB_UNROLLED {
            unrolled<kLegs>([&](auto b) GAITLAB_UNROLLED {
                if constexpr (b > a) {
                    constexpr int pair = a * kLegs - a * (a + 1) / 2 + (b - a - 1);
                    double d[4], row[4];
                    unrolled<4>([&](auto k) GAITLAB_UNROLLED { d[k] = w[b][k] - w[a][k]; });
                    // (G d)_r summed over c in order. A row sum could only differ from the
                    // formula's 0 + ... in the sign of a zero, which the +0 start of the
                    // quadratic form absorbs.
                    unrolled<4>([&](auto r) GAITLAB_UNROLLED {
                        row[r] = g[r][0] * d[0] + g[r][1] * d[1] + g[r][2] * d[2] + g[r][3] * d[3];
                    });
                    const double quadratic =
                        0.0 + d[0] * row[0] + d[1] * row[1] + d[2] * row[2] + d[3] * row[3];
                    const double strength =
                        clip(std::sqrt(quadratic) - target[pair], -2.0, 2.0) * share;
                    unrolled<4>([&](auto k) GAITLAB_UNROLLED {
                        const double r = strength * d[k];
                        force[a][k] += r;
                        force[b][k] -= r;
                    });
                }
            });
        });

        // Attraction to y inside the vicinity, blended with the pair forces (Eq. 27-28).
        double y[4];
        rows.in4(kY, i, y);
        unrolled<kLegs>([&](auto j) GAITLAB_UNROLLED {
            double t[4];
            unrolled<4>([&](auto k) GAITLAB_UNROLLED { t[k] = y[k] - w[j][k]; });
            // Squares are never -0, so starting the sum at the first one is exact.
            const double distance =
                std::sqrt(t[0] * t[0] + t[1] * t[1] + t[2] * t[2] + t[3] * t[3]);
            const double e = rows.in(epsRow[j], i);
            const double c = bump(distance / e);
            const double keep = 1.0 - c;
            unrolled<4>([&](auto k) GAITLAB_UNROLLED {
                rows.out(wRow[j] + k, i) = w[j][k] + rate * (c * t[k] + keep * force[j][k]);
            });
            rows.out(epsRow[j], i) = nextRadius(e, vicinityRate(distance, e, vicinity), dt);
        });
    }
}

template <int kLegs> void stepSnmPortable(const SnmStepInput &input, BlockRows rows, std::size_t n)
{
    stepSnmBlock<kLegs>(input, rows, n);
}
#if defined(GAITLAB_TARGET_PATHS)
template <int kLegs>
GAITLAB_TARGET_AVX2 void stepSnmAvx2(const SnmStepInput &input, BlockRows rows, std::size_t n)
{
    stepSnmBlock<kLegs>(input, rows, n);
}
template <int kLegs>
GAITLAB_TARGET_AVX512 void stepSnmAvx512(const SnmStepInput &input, BlockRows rows, std::size_t n)
{
    stepSnmBlock<kLegs>(input, rows, n);
}
#endif

template <int kLegs> SnmBlockKernel forPath(KernelPath path)
{
#if defined(GAITLAB_TARGET_PATHS)
    if (path == KernelPath::Avx512)
        return &stepSnmAvx512<kLegs>;
    if (path == KernelPath::Avx2)
        return &stepSnmAvx2<kLegs>;
#endif
    (void)path;
    return &stepSnmPortable<kLegs>;
}

template <int... kLegs>
SnmBlockKernel forLegs(int legs, KernelPath path, std::integer_sequence<int, kLegs...>)
{
    SnmBlockKernel kernel = nullptr;
    ((kernel = legs == kLegs + 1 ? forPath<kLegs + 1>(path) : kernel), ...);
    return kernel;
}

} // namespace

SnmBlockKernel snmBlockKernel(int workingLegs, KernelPath path)
{
    return forLegs(workingLegs, path, std::make_integer_sequence<int, kMaxLegs>{});
}

} // namespace gaitlab
