#include "gaitreadout.h"

#include <algorithm>
#include <cmath>

#include "circular.h"
#include "fastexp.h"
#include "matsuoka.h"
#include "perioddetector.h"

namespace gaitlab {

double GaitMeasurement::minimumAmplitude() const
{
    double smallest = 1.0;
    for (int leg = 0; leg < legCount; ++leg)
        if (!failed[leg])
            smallest = std::min(smallest, amplitude[leg]);
    return smallest;
}

double measureCpgPeriod(const Vec4 &start, const Settings &settings, Vec4 *stateAtCrossing)
{
    const MatsuokaParameters cpg = MatsuokaParameters::from(settings);
    const double horizon = 200.0; // time units: ~90 periods at the defaults
    const auto steps = static_cast<std::int64_t>(horizon / settings.dt);
    PeriodDetector detector;
    Vec4 y = start;
    for (std::int64_t i = 0; i < steps; ++i) {
        if (!std::isfinite(y[0]))
            return 0.0;
        detector.feed(y[0] - y[1], static_cast<double>(i) * settings.dt);
        if (detector.crossings() == 1 && stateAtCrossing)
            *stateAtCrossing = y;
        if (detector.hasPeriod())
            return detector.period();
        y = matsuokaStep(y, cpg, settings.dt);
    }
    return 0.0;
}

void scoreGait(GaitMeasurement &gait, const LegLayout &legs, const GaitSpec &spec)
{
    const std::array<double, kMaxLegs> phi = targetPhases(legs, spec);
    gait.gaitError = 0.0;
    gait.mirroredError = 0.0;
    for (int leg = 0; leg < gait.legCount; ++leg) {
        if (gait.failed[leg] || gait.reference < 0)
            continue;
        gait.target[leg] = wrapTwoPi(phi[leg] - phi[gait.reference]);
        gait.error[leg] = circularDifference(gait.phase[leg] - gait.target[leg]);
        const double mirrored = circularDifference(wrapTwoPi(-gait.phase[leg]) - gait.target[leg]);
        gait.gaitError = std::max(gait.gaitError, std::fabs(gait.error[leg]));
        gait.mirroredError = std::max(gait.mirroredError, std::fabs(mirrored));
    }
    gait.valid = gait.valid && gait.reference >= 0;
    gait.correct = gait.valid && gait.gaitError < kGaitTolerance;
    gait.mirrored = gait.valid && !gait.correct && gait.mirroredError < kGaitTolerance;
}

GaitMeasurement measureGait(const Vec4 &y, const std::array<Vec4, kMaxLegs> &w,
                            const Settings &settings, const LegLayout &legs, const GaitSpec &spec,
                            const LegMask &failed)
{
    GaitMeasurement gait;
    gait.legCount = legs.count();
    gait.failed = failed & legs.all();
    gait.reference = legs.reference(gait.failed);
    gait.period = measureCpgPeriod(y, settings);
    gait.valid = gait.period > 0.0;
    if (gait.valid) {
        const MatsuokaParameters cpg = MatsuokaParameters::from(settings);
        const auto steps = static_cast<std::int64_t>(std::lround(gait.period / settings.dt));
        std::array<std::int64_t, kMaxLegs> peakStep{};
        Vec4 state = y;
        for (std::int64_t i = 0; i < steps; ++i) {
            for (int leg = 0; leg < gait.legCount; ++leg) {
                if (gait.failed[leg])
                    continue;
                double distance2 = 0.0;
                for (int k = 0; k < kCpgDim; ++k) {
                    const double d = state[k] - w[leg][k];
                    distance2 += d * d;
                }
                const double pulse = deterministicExp(-settings.epsOut * distance2);
                if (pulse > gait.amplitude[leg]) {
                    gait.amplitude[leg] = pulse;
                    peakStep[leg] = i;
                }
            }
            state = matsuokaStep(state, cpg, settings.dt);
        }
        for (int leg = 0; leg < gait.legCount && gait.reference >= 0; ++leg) {
            if (gait.failed[leg])
                continue;
            const double delay =
                static_cast<double>(peakStep[leg] - peakStep[gait.reference]) * settings.dt;
            gait.phase[leg] = wrapTwoPi(kTwoPi * delay / gait.period);
        }
    }
    scoreGait(gait, legs, spec);
    return gait;
}

} // namespace gaitlab
