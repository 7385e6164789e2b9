// PLM weights within the phase (Eq. 30-38): on each side q, front and hind keep a signed
// offset of +-dphi from the middle leg, and each leg is pushed towards pi from its
// contralateral twin.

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

} // namespace

GAITLAB_LANE_KERNEL
void stepPhaseWeights(LaneBuffer &lanes, const Settings &settings, double dphi, std::size_t begin,
                      std::size_t end)
{
    constexpr int kM = PhaseLearnerBatch::kM;
    const std::size_t n = end - begin;
    const double rate = settings.dt * settings.mu;
    const double lambda = settings.contralateral;
    for (int q = 0; q < 2; ++q) {
        // m_1..m_6 = front^0, front^1, hind^0, hind^1, middle^0, middle^1.
        const double *__restrict front = lanes.cur(kM + q) + begin;
        const double *__restrict frontTwin = lanes.cur(kM + 1 - q) + begin;
        const double *__restrict hind = lanes.cur(kM + 2 + q) + begin;
        const double *__restrict hindTwin = lanes.cur(kM + 3 - q) + begin;
        const double *__restrict middle = lanes.cur(kM + 4 + q) + begin;
        const double *__restrict middleTwin = lanes.cur(kM + 5 - q) + begin;
        double *__restrict frontNext = lanes.next(kM + q) + begin;
        double *__restrict hindNext = lanes.next(kM + 2 + q) + begin;
        double *__restrict middleNext = lanes.next(kM + 4 + q) + begin;
        GAITLAB_LANE_LOOP
        for (std::size_t i = 0; i < n; ++i) {
            const double dFrontMiddle = circularDifference(front[i] - middle[i]) - dphi;
            const double dHindMiddle = circularDifference(hind[i] - middle[i]) + dphi;
            const double dFront = circularDifference(front[i] - frontTwin[i]);
            const double dHind = circularDifference(hind[i] - hindTwin[i]);
            const double dMiddle = circularDifference(middle[i] - middleTwin[i]);
            const double frontRate =
                lambda * dFront * repulsionGate(dFront) - dFrontMiddle * offsetGate(dFrontMiddle);
            const double hindRate =
                lambda * dHind * repulsionGate(dHind) - dHindMiddle * offsetGate(dHindMiddle);
            const double middleRate = lambda * dMiddle * repulsionGate(dMiddle);
            frontNext[i] = wrapPhase(front[i] + rate * frontRate);
            hindNext[i] = wrapPhase(hind[i] + rate * hindRate);
            middleNext[i] = wrapPhase(middle[i] + rate * middleRate);
        }
    }
}

} // namespace gaitlab
