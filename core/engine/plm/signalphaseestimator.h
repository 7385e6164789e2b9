#pragma once

#include <cstdint>

#include "phaseestimator.h"

namespace gaitlab {

// The PLM's phase learner (Eq. 45-48, erratum E2) driven by any sampled signal, one sample per
// iteration: the CPG's training signal s = exp(-eps_sig |y - w_sig|^2) as in the learner, or a
// sine (thesis Fig. 12). It keeps the two previous samples phaseEstimatorStep() needs and
// reports each reset with p just before it, the quantity a learns from (the orange line of
// thesis Figs. 11-12); a settles at -1/T of the signal's period T.
class SignalPhaseEstimator
{
public:
    explicit SignalPhaseEstimator(const PhaseEstimatorParameters &parameters);

    // The parameters of the thesis's sine experiment (Fig. 12): s-hat = clip((s - 0.98) 50, 0, 1),
    // dt = 0.01, kappa = 0.02, and the given a0.
    static PhaseEstimatorParameters sineParameters(double a0);
    // The sine of Fig. 12 at an iteration: sin(iteration * dt).
    static double sineSignal(std::int64_t iteration, double dt);

    // Feeds the signal at the next iteration; returns true when p was reset at this sample.
    bool push(double s);

    double p() const { return m_p; }
    double a() const { return m_a; }
    bool started() const { return m_started != 0.0; }
    std::int64_t resets() const { return static_cast<std::int64_t>(m_resets); }
    std::int64_t samples() const { return m_samples; }
    // s-hat of the latest sample.
    double gatedSignal() const;
    // p(t-) at the latest reset after the first (0 before there was one).
    double pBeforeLastReset() const { return m_pBeforeReset; }
    // The phase estimate phi-hat = 2 pi (1 - p) mod 2 pi (Eq. 48).
    double phase() const;

private:
    PhaseEstimatorParameters m_parameters;
    double m_p = 0.0;
    double m_a = 0.0;
    double m_started = 0.0;
    double m_resets = 0.0;
    double m_s = 0.0;
    double m_sPrev = 0.0;
    double m_pBeforeReset = 0.0;
    std::int64_t m_samples = 0;
};

} // namespace gaitlab
