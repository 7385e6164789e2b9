#pragma once

// The phase learner of the PLM (Eq. 46-48 with erratum E2), one step of one instance. It is
// its own function so that it can be driven by any pulse train, not only by w_sig's RBF.

namespace gaitlab {

struct PhaseEstimatorParameters
{
    double dt;
    double kappa;
    double a0;
    double sigThreshold;
    double sigGain;
};

// s-hat = clip((s - threshold) * gain, 0, 1) (Eq. 45).
inline double signalGate(double s, double threshold, double gain)
{
    const double x = (s - threshold) * gain;
    return x < 0.0 ? 0.0 : (x > 1.0 ? 1.0 : x);
}

// p falls at rate a (Eq. 46). Once per pulse, at the step after s peaked with s-hat > 0.5,
// p is reset to 1 and a learns from p just before the reset (Eq. 47): a := a - kappa p(t-),
// so a settles at -1/T. The first reset only starts the learner with a := a0.
// sPrev2, sPrev, s are the training signal two steps ago, one step ago and now.
inline void phaseEstimatorStep(double &p, double &a, double &started, double &resets, double sPrev2,
                               double sPrev, double s, const PhaseEstimatorParameters &parameters)
{
    const bool peak = sPrev2 <= sPrev && sPrev > s &&
                      signalGate(sPrev, parameters.sigThreshold, parameters.sigGain) > 0.5;
    const bool wasStarted = started != 0.0;
    const double pBefore = p + parameters.dt * a; // p(t-)
    a = peak ? (wasStarted ? a - parameters.kappa * pBefore : parameters.a0) : a;
    p = peak ? 1.0 : pBefore;
    started = (wasStarted || peak) ? 1.0 : 0.0;
    resets += peak ? 1.0 : 0.0;
}

} // namespace gaitlab
