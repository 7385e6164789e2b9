#include "signalphaseestimator.h"

#include <cmath>

#include "constants.h"

namespace gaitlab {

SignalPhaseEstimator::SignalPhaseEstimator(const PhaseEstimatorParameters &parameters)
    : m_parameters(parameters)
{}

PhaseEstimatorParameters SignalPhaseEstimator::sineParameters(double a0)
{
    return PhaseEstimatorParameters{0.01, 0.02, a0, 0.98, 50.0};
}

double SignalPhaseEstimator::sineSignal(std::int64_t iteration, double dt)
{
    return std::sin(static_cast<double>(iteration) * dt);
}

bool SignalPhaseEstimator::push(double s)
{
    // The first two samples only fill the history: a peak needs a sample on either side.
    if (m_samples < 2) {
        m_sPrev = m_s;
        m_s = s;
        ++m_samples;
        return false;
    }
    const double resetsBefore = m_resets;
    const bool wasStarted = m_started != 0.0;
    const double pBefore = m_p + m_parameters.dt * m_a;
    phaseEstimatorStep(m_p, m_a, m_started, m_resets, m_sPrev, m_s, s, m_parameters);
    m_sPrev = m_s;
    m_s = s;
    ++m_samples;
    const bool reset = m_resets != resetsBefore;
    if (reset && wasStarted)
        m_pBeforeReset = pBefore;
    return reset;
}

double SignalPhaseEstimator::gatedSignal() const
{
    return signalGate(m_s, m_parameters.sigThreshold, m_parameters.sigGain);
}

double SignalPhaseEstimator::phase() const
{
    const double phi = std::fmod(kTwoPi * (1.0 - m_p), kTwoPi);
    return phi < 0.0 ? phi + kTwoPi : phi;
}

} // namespace gaitlab
