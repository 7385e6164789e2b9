#include "gaitprobe.h"

#include <cmath>
#include <cstring>
#include <limits>

#include "circular.h"
#include "fastexp.h"
#include "lanebuffer.h"
#include "matsuoka.h"

namespace gaitlab {

namespace {

// The pulse exponent -eps_out |y - w|^2 of measureGait() at one step, for n weight sets at
// once, and its running maximum per set.
GAITLAB_LANE_KERNEL
void pulseExponents(const double *__restrict w0, const double *__restrict w1,
                    const double *__restrict w2, const double *__restrict w3, std::size_t n,
                    double y0, double y1, double y2, double y3, double minusEpsOut,
                    double *__restrict exponent, double *__restrict largest)
{
    GAITLAB_LANE_LOOP
    for (std::size_t i = 0; i < n; ++i) {
        const double d0 = y0 - w0[i], d1 = y1 - w1[i], d2 = y2 - w2[i], d3 = y3 - w3[i];
        const double distance2 = 0.0 + d0 * d0 + d1 * d1 + d2 * d2 + d3 * d3;
        const double x = minusEpsOut * distance2;
        exponent[i] = x;
        largest[i] = x > largest[i] ? x : largest[i];
    }
}

// Whether any lane's exponent reaches its threshold (a vectorised pre-test of the scan).
GAITLAB_LANE_KERNEL
bool anyReaches(const double *__restrict x, const double *__restrict threshold, std::size_t n)
{
    int any = 0;
    GAITLAB_LANE_LOOP
    for (std::size_t i = 0; i < n; ++i)
        any |= !(x[i] < threshold[i]);
    return any != 0;
}

// Exponents more than this below the largest give a pulse strictly below the largest pulse:
// deterministicExp is accurate to a few ulp (1e-15 relative), exp(-1e-12) is 1e-12 lower.
constexpr double kExponentMargin = 1e-12;
// Below this the clamp in deterministicExp makes pulses tie; then every step is evaluated.
constexpr double kLowestSafeExponent = -690.0;

} // namespace

GaitProbe::GaitProbe(const Vec4 &y, const Settings &settings)
    : m_y(y), m_dt(settings.dt), m_epsOut(settings.epsOut)
{
    m_period = measureCpgPeriod(y, settings);
    if (m_period <= 0.0)
        return;
    const MatsuokaParameters cpg = MatsuokaParameters::from(settings);
    const auto steps = static_cast<std::size_t>(std::lround(m_period / settings.dt));
    for (auto &component : m_trajectory)
        component.resize(steps);
    Vec4 state = y;
    for (std::size_t i = 0; i < steps; ++i) {
        for (int k = 0; k < kCpgDim; ++k)
            m_trajectory[k][i] = state[k];
        state = matsuokaStep(state, cpg, settings.dt);
    }
}

bool GaitProbe::isFor(const Vec4 &y) const
{
    return std::memcmp(&y, &m_y, sizeof y) == 0;
}

GaitMeasurement GaitProbe::measure(const std::array<Vec4, kMaxLegs> &w, const LegLayout &legs,
                                   const GaitSpec &gait, const LegMask &failed) const
{
    const double *columns[kMaxLegs][kCpgDim] = {};
    for (int leg = 0; leg < legs.count(); ++leg)
        for (int k = 0; k < kCpgDim; ++k)
            columns[leg][k] = &w[leg][k];
    GaitMeasurement result;
    measure(columns, 1, legs, gait, failed, &result);
    return result;
}

void GaitProbe::measure(const double *const w[kMaxLegs][kCpgDim], std::size_t n,
                        const LegLayout &legs, const GaitSpec &gait, const LegMask &failed,
                        GaitMeasurement *gaits) const
{
    const LegMask dropped = failed & legs.all();
    const int reference = legs.reference(dropped);
    for (std::size_t i = 0; i < n; ++i) {
        gaits[i] = GaitMeasurement{};
        gaits[i].period = m_period;
        gaits[i].valid = m_period > 0.0;
        gaits[i].legCount = legs.count();
        gaits[i].failed = dropped;
        gaits[i].reference = reference;
    }
    if (m_period > 0.0) {
        // measureGait keeps the first step of the largest pulse exp(x). Only steps whose
        // exponent x is within kExponentMargin of the largest can hold it, so exp() is
        // evaluated for those few, in step order, with measureGait's running maximum.
        const std::size_t steps = m_trajectory[0].size();
        std::vector<double> exponent(steps * n);
        std::vector<double> largest(n), threshold(n), amplitude(n);
        std::array<std::vector<std::int64_t>, kMaxLegs> peaks;
        for (int leg = 0; leg < legs.count(); ++leg) {
            peaks[leg].assign(n, 0);
            if (dropped[leg])
                continue;
            std::fill(largest.begin(), largest.end(), -std::numeric_limits<double>::infinity());
            for (std::size_t step = 0; step < steps; ++step)
                pulseExponents(w[leg][0], w[leg][1], w[leg][2], w[leg][3], n, m_trajectory[0][step],
                               m_trajectory[1][step], m_trajectory[2][step], m_trajectory[3][step],
                               -m_epsOut, exponent.data() + step * n, largest.data());
            for (std::size_t i = 0; i < n; ++i) {
                threshold[i] = largest[i] >= kLowestSafeExponent
                                   ? largest[i] - kExponentMargin
                                   : -std::numeric_limits<double>::infinity();
                amplitude[i] = 0.0;
            }
            // Steps in order, lanes inner (contiguous); each lane sees its steps in order.
            for (std::size_t step = 0; step < steps; ++step) {
                const double *x = exponent.data() + step * n;
                if (!anyReaches(x, threshold.data(), n))
                    continue;
                for (std::size_t i = 0; i < n; ++i) {
                    // With threshold -inf (unsafe) only NaN is skipped, which never peaks.
                    if (!(x[i] >= threshold[i]))
                        continue;
                    const double pulse = deterministicExp(x[i]);
                    if (pulse > amplitude[i]) {
                        amplitude[i] = pulse;
                        peaks[leg][i] = static_cast<std::int64_t>(step);
                    }
                }
            }
            for (std::size_t i = 0; i < n; ++i)
                gaits[i].amplitude[leg] = amplitude[i];
        }
        for (std::size_t i = 0; i < n && reference >= 0; ++i)
            for (int leg = 0; leg < legs.count(); ++leg) {
                if (dropped[leg])
                    continue;
                const double delay =
                    static_cast<double>(peaks[leg][i] - peaks[reference][i]) * m_dt;
                gaits[i].phase[leg] = wrapTwoPi(kTwoPi * delay / m_period);
            }
    }
    for (std::size_t i = 0; i < n; ++i)
        scoreGait(gaits[i], legs, gait);
}

} // namespace gaitlab
