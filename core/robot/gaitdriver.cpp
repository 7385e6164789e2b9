#include "gaitdriver.h"

#include <algorithm>
#include <cmath>

#include "circular.h"

namespace gaitlab {

namespace {

// Touchdown not before the next iteration, and not absurdly late.
double wholeIterations(double iterations, double dt)
{
    return std::clamp(iterations, 1.0, 1e9) * dt;
}

} // namespace

void GaitDriver::reset()
{
    *this = GaitDriver(m_legs);
}

void GaitDriver::reset(const LegLayout &legs)
{
    *this = GaitDriver(legs);
}

bool GaitDriver::usablePeriod(double period)
{
    return std::isfinite(period) && period > 0.0;
}

double GaitDriver::swingDuration(double period, double dphi)
{
    if (!usablePeriod(period) || !std::isfinite(dphi) || dphi <= 0.0)
        return 0.0;
    return std::min(dphi, kPi) / kTwoPi * period;
}

GaitCommand GaitDriver::command(double period, double dphi) const
{
    GaitCommand command;
    command.swingDuration = swingDuration(period, dphi);
    if (command.swingDuration > 0.0)
        command.stanceDuration = period - command.swingDuration;
    return command;
}

GaitCommand GaitDriver::step(const std::array<double, kMaxLegs> &pulses, double period, double dphi,
                             double dt)
{
    ++m_iteration;
    m_time += dt;
    GaitCommand result = command(period, dphi);
    const bool usable = result.swingDuration > 0.0 && std::isfinite(dt) && dt > 0.0;
    if (usable)
        m_observed += dt / period;
    const bool warm = m_observed >= 1.0;
    if (!warm)
        result.stanceDuration = 0.0; // stand still until one period of pulses was seen
    for (int leg = 0; leg < m_legs.count(); ++leg) {
        const double p0 = std::isfinite(pulses[leg]) ? pulses[leg] : 0.0;
        const double p1 = m_previous[leg];
        const double p2 = m_previous2[leg];
        m_previous2[leg] = p1;
        m_previous[leg] = p0;
        if (usable)
            m_envelope[leg] = std::max(p0, m_envelope[leg] * std::exp(-0.25 * dt / period));
        if (!usable || m_iteration < 3 || !(p1 > p2 && p1 >= p0 && p1 > kPeakThreshold))
            continue;
        if (!warm || p1 < kDominance * m_envelope[leg])
            continue; // a side maximum of a pulse that peaks higher elsewhere in its cycle
        // Vertex of the parabola through the three samples, in iterations from p1.
        const double curvature = p2 - 2.0 * p1 + p0;
        const double offset =
            curvature < 0.0 ? std::clamp(0.5 * (p2 - p0) / curvature, -0.5, 0.5) : 0.0;
        const double peak = m_time - dt + offset * dt;
        if (m_hasPeak[leg] && peak - m_lastPeak[leg] < 0.5 * period)
            continue; // once per cycle
        m_hasPeak[leg] = true;
        m_lastPeak[leg] = peak;
        ++m_triggers[leg];
        result.swing[leg] = true;
        // Touch down on the iteration a peak at (peak + swing duration) would be seen.
        result.swingTime[leg] = wholeIterations(std::round(offset + result.swingDuration / dt), dt);
    }
    return result;
}

GaitCommand GaitDriver::stepIdeal(double period, const GaitSpec &gait, double dt,
                                  const LegMask &failed)
{
    const double dphi = gait.dphi;
    ++m_iteration;
    m_time += dt;
    GaitCommand result = command(period, dphi);
    if (result.swingDuration <= 0.0 || !std::isfinite(dt) || dt <= 0.0)
        return result;
    const double before = m_cycles;
    m_cycles += dt / period;
    const std::array<double, kMaxLegs> phases = targetPhases(m_legs, gait);
    for (int leg = 0; leg < m_legs.count(); ++leg) {
        if (failed[leg])
            continue;
        const double offset = phases[leg] / kTwoPi;
        const double after = m_cycles - offset;
        if (std::floor(after) <= std::floor(before - offset))
            continue;
        ++m_triggers[leg];
        result.swing[leg] = true;
        result.swingTime[leg] = idealSwingTime(leg, phases, period, dphi, dt);
    }
    return result;
}

double GaitDriver::idealSwingTime(int leg, const std::array<double, kMaxLegs> &phases,
                                  double period, double dphi, double dt) const
{
    const double swing = swingDuration(period, dphi);
    const double iterations = swing / dt;
    // Where the clock lands this leg: at the phase of the leg that follows it by dphi, if
    // there is one (bit for bit the value that triggers that leg), else at phi + dphi.
    double land = wrapTwoPi(phases[leg] + dphi);
    for (int other = 0; other < m_legs.count(); ++other)
        if (std::abs(std::remainder(phases[other] - land, kTwoPi)) < 1e-9)
            land = phases[other];
    const double offset = land / kTwoPi;
    if (iterations >= 1.5 && iterations <= 1e5) {
        // Replay the clock as stepIdeal will advance it, to the iteration that crosses it.
        double cycles = m_cycles;
        const double start = std::floor(cycles - offset);
        for (int j = 1; j <= static_cast<int>(iterations) + 2; ++j) {
            cycles += dt / period;
            if (std::floor(cycles - offset) > start)
                return wholeIterations(j, dt);
        }
    }
    // Short or huge swings: from the time since this leg's own crossing.
    const double own = m_cycles - phases[leg] / kTwoPi;
    const double ago = (own - std::floor(own)) * period / dt;
    return wholeIterations(std::ceil(iterations - ago - 1e-9), dt);
}

} // namespace gaitlab
