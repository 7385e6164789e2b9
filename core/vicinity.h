#pragma once

#include "circular.h"
#include "settings.h"

namespace gaitlab {

// The dynamic vicinity (Eq. 22-26, 39-42, SPEC §4): the rate of change of a weight's radius
// eps given the distance n from the weight to the CPG state. It grows while y stays outside
// half the radius and shrinks once y comes closer, so the weight stops following y.
inline double vicinityRate(double distance, double eps, const Settings &settings)
{
    const double x = clip(distance / eps, 0.0, 1.0) - 0.5;
    const double c = settings.psi * x * x * x;
    return c < 0.0 ? settings.sigma * c : settings.rho * eps * eps * c;
}

// eta(t) = eta0 / (1 + t / tau_eta) (erratum E3).
inline double learningRate(double time, const Settings &settings)
{
    return settings.eta0 / (1.0 + time / settings.tauEta);
}

} // namespace gaitlab
