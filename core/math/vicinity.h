#pragma once

#include "circular.h"
#include "settings.h"

namespace gaitlab {

// The constants of the dynamic vicinity, copied out of Settings so that a kernel keeps them in
// registers (a Settings reference could alias the lanes it writes).
struct VicinityParameters
{
    double psi;
    double sigma;
    double rho;

    static VicinityParameters from(const Settings &settings)
    {
        return {settings.psi, settings.sigma, settings.rho};
    }
};

// The smallest radius a vicinity keeps. One Euler step of shrinking can be larger than the
// radius itself (dt sigma psi / 8 at the ends of the ranges); below zero, n/eps would clip to
// 0 and the radius would run off to minus infinity while f(n/eps) turned attraction into
// repulsion.
constexpr double kMinimumRadius = 1e-6;

// The dynamic vicinity (Eq. 22-26, 39-42, SPEC §4): the rate of change of a weight's radius
// eps given the distance n from the weight to the CPG state. It grows while y stays outside
// half the radius and shrinks once y comes closer, so the weight stops following y.
template <typename T>
GAITLAB_LANE_INLINE T vicinityRate(T distance, T eps, const VicinityParameters &vicinity)
{
    const T x = clip(distance / eps, 0.0, 1.0) - 0.5;
    const T c = vicinity.psi * x * x * x;
    return select(c < 0.0, vicinity.sigma * c, vicinity.rho * eps * eps * c);
}

inline double vicinityRate(double distance, double eps, const Settings &settings)
{
    return vicinityRate(distance, eps, VicinityParameters::from(settings));
}

// One Euler step of the radius, kept positive.
template <typename T> GAITLAB_LANE_INLINE T nextRadius(T eps, T rate, double dt)
{
    const T next = eps + dt * rate;
    return maxOf(next, T(kMinimumRadius)); // next > min ? next : min; NaN becomes min
}

// eta(t) = eta0 / (1 + t / tau_eta) (erratum E3).
inline double learningRate(double time, const Settings &settings)
{
    return settings.eta0 / (1.0 + time / settings.tauEta);
}

} // namespace gaitlab
