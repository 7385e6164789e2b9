// PLM weights within the phase (Eq. 30-38, SPEC §12): along each side's chain a leg keeps a
// signed offset of +-dphi per rank from its neighbour towards the hub, and each leg is pushed
// away from its contralateral twin's phase + (theta - pi). For six legs and theta = pi this is
// exactly the thesis: front and hind keep +-dphi from the middle leg, twins are repelled
// towards pi.

#include <cmath>

#include "circular.h"
#include "phaselearnerbatch.h"

namespace gaitlab {

namespace {

// wrapTwoPi without fmod, so the loop vectorises; the argument is within a few turns.
inline double wrapPhase(double x)
{
    double r = x - kTwoPi * std::floor(x * (1.0 / kTwoPi));
    return r >= kTwoPi ? r - kTwoPi : (r < 0.0 ? r + kTwoPi : r);
}

inline double repulsionGate(double d)
{
    return 1.0 - clip(std::fabs(d / kPi), 0.0, 1.0);
}
inline double offsetGate(double d)
{
    return clip(std::fabs(d / kPi), 0.0, 1.0);
}

// One leg's m_i over the lanes of a block. The terms it has are compile-time choices, so each
// variant is one straight loop with the thesis's operations in the thesis's order.
template <bool kHasTwin, bool kHasNeighbour>
GAITLAB_LANE_INLINE void stepLeg(const double *__restrict m, const double *__restrict twin,
                                 const double *__restrict neighbour, double *__restrict next,
                                 std::size_t n, double rate, double lambda, double shift,
                                 double offset)
{
    GAITLAB_LANE_LOOP
    for (std::size_t i = 0; i < n; ++i) {
        double change = 0.0;
        if constexpr (kHasTwin) {
            const double d = circularDifference(m[i] - twin[i] - shift);
            change = lambda * d * repulsionGate(d);
        }
        if constexpr (kHasNeighbour) {
            const double d = circularDifference(m[i] - neighbour[i]) - offset;
            if constexpr (kHasTwin)
                change = change - d * offsetGate(d);
            else
                change = -(d * offsetGate(d));
        }
        next[i] = wrapPhase(m[i] + rate * change);
    }
}

} // namespace

GAITLAB_LANE_KERNEL
void stepPhaseWeights(LaneBuffer &lanes, const PlmComponents &c, const PhaseCouplings &couplings,
                      int legCount, const Settings &settings, std::size_t begin, std::size_t end)
{
    const std::size_t n = end - begin;
    const double rate = settings.dt * settings.mu;
    const double lambda = settings.contralateral;
    for (int leg = 0; leg < legCount; ++leg) {
        const PhaseCoupling &coupling = couplings[leg];
        const double *m = lanes.cur(c.m + leg, begin);
        double *next = lanes.next(c.m + leg, begin);
        if (coupling.frozen || (coupling.twin < 0 && coupling.neighbour < 0)) {
            for (std::size_t i = 0; i < n; ++i)
                next[i] = m[i];
            continue;
        }
        const double *twin = coupling.twin >= 0 ? lanes.cur(c.m + coupling.twin, begin) : m;
        const double *neighbour =
            coupling.neighbour >= 0 ? lanes.cur(c.m + coupling.neighbour, begin) : m;
        if (coupling.twin >= 0 && coupling.neighbour >= 0)
            stepLeg<true, true>(m, twin, neighbour, next, n, rate, lambda, coupling.shift,
                                coupling.offset);
        else if (coupling.twin >= 0)
            stepLeg<true, false>(m, twin, neighbour, next, n, rate, lambda, coupling.shift,
                                 coupling.offset);
        else
            stepLeg<false, true>(m, twin, neighbour, next, n, rate, lambda, coupling.shift,
                                 coupling.offset);
    }
}

} // namespace gaitlab
