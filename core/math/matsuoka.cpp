#include "matsuoka.h"

#include "lanekernel.h"

namespace gaitlab {

GAITLAB_LANE_KERNEL
void matsuokaStepLanes(const double *const cur[kCpgDim], double *const next[kCpgDim], std::size_t n,
                       const MatsuokaParameters &cpg, double dt)
{
    const double *__restrict u1c = cur[0];
    const double *__restrict u2c = cur[1];
    const double *__restrict v1c = cur[2];
    const double *__restrict v2c = cur[3];
    double *__restrict u1n = next[0];
    double *__restrict u2n = next[1];
    double *__restrict v1n = next[2];
    double *__restrict v2n = next[3];
    GAITLAB_LANE_LOOP
    for (std::size_t i = 0; i < n; ++i) {
        double u1 = u1c[i], u2 = u2c[i], v1 = v1c[i], v2 = v2c[i];
        matsuokaStep(u1, u2, v1, v2, cpg, dt);
        u1n[i] = u1;
        u2n[i] = u2;
        v1n[i] = v1;
        v2n[i] = v2;
    }
}

} // namespace gaitlab
