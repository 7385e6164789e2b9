#include "matsuoka.h"

#include "lanekernel.h"

namespace gaitlab {

namespace {

template <bool kByInverse>
GAITLAB_LANE_INLINE void stepLanes(const double *const cur[kCpgDim], double *const next[kCpgDim],
                                   std::size_t n, const MatsuokaParameters &cpg, double dt)
{
    const double *__restrict u1c = cur[0];
    const double *__restrict u2c = cur[1];
    const double *__restrict v1c = cur[2];
    const double *__restrict v2c = cur[3];
    double *__restrict u1n = next[0];
    double *__restrict u2n = next[1];
    double *__restrict v1n = next[2];
    double *__restrict v2n = next[3];
    const Quotient<kByInverse> overGamma{cpg.gamma, 1.0 / cpg.gamma};
    const Quotient<kByInverse> overTau{cpg.tau, 1.0 / cpg.tau};
    GAITLAB_LANE_LOOP
    for (std::size_t i = 0; i < n; ++i) {
        double u1 = u1c[i], u2 = u2c[i], v1 = v1c[i], v2 = v2c[i];
        matsuokaStepBy(u1, u2, v1, v2, cpg, dt, overGamma, overTau);
        u1n[i] = u1;
        u2n[i] = u2;
        v1n[i] = v1;
        v2n[i] = v2;
    }
}

} // namespace

// The four divisions per lane were the pass's bound (32 per block of 64 lanes, 4 cycles each).
GAITLAB_LANE_KERNEL
void matsuokaStepLanes(const double *const cur[kCpgDim], double *const next[kCpgDim], std::size_t n,
                       const MatsuokaParameters &cpg, double dt)
{
    if (hasExactInverse(cpg.gamma) && hasExactInverse(cpg.tau))
        stepLanes<true>(cur, next, n, cpg, dt);
    else
        stepLanes<false>(cur, next, n, cpg, dt);
}

} // namespace gaitlab
