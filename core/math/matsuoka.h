#pragma once

#include <cmath>
#include <cstddef>
#include <cstdint>
#include <cstring>

#include "constants.h"
#include "settings.h"

namespace gaitlab {

// The Matsuoka oscillator (Eq. 1-6, SPEC §2): y = (u1, u2, v1, v2).
struct MatsuokaParameters
{
    double tau = 0.5;
    double gamma = 0.25;
    double alpha = 2.5;
    double beta = 2.5;

    static MatsuokaParameters from(const Settings &settings)
    {
        return {settings.tau, settings.gamma, settings.alpha, settings.beta};
    }
};

constexpr Vec4 kMatsuokaInitialState{0.1, 0.0, 0.0, 0.0};

// x / d, computed as x * (1 / d) when 1 / d is a double exactly (d a power of two, as the
// thesis's tau = 0.5 and gamma = 0.25 are): both are the one correctly rounded value of x / d,
// so the bits are the same, and a multiply takes a fraction of a division's time.
template <bool kByInverse> struct Quotient
{
    double d;
    double inverse;
    double operator()(double x) const { return kByInverse ? x * inverse : x / d; }
};

// Whether 1 / d is exact: d a normal power of two whose inverse is normal too. Inline: the CPG
// pass asks at every step.
inline bool hasExactInverse(double d)
{
    std::uint64_t bits;
    std::memcpy(&bits, &d, sizeof bits);
    const std::uint64_t fraction = bits & ((std::uint64_t{1} << 52) - 1);
    return fraction == 0 && std::isnormal(d) && std::isnormal(1.0 / d);
}

// One explicit Euler step of one oscillator, dividing by gamma and tau with overGamma, overTau.
template <bool kByInverse>
inline void matsuokaStepBy(double &u1, double &u2, double &v1, double &v2,
                           const MatsuokaParameters &cpg, double dt, Quotient<kByInverse> overGamma,
                           Quotient<kByInverse> overTau)
{
    const double h1 = u1 > 0.0 ? u1 : 0.0;
    const double h2 = u2 > 0.0 ? u2 : 0.0;
    const double du1 = overGamma(-u1 - cpg.alpha * h2 - cpg.beta * v1 + 1.0);
    const double du2 = overGamma(-u2 - cpg.alpha * h1 - cpg.beta * v2 + 1.0);
    const double dv1 = overTau(h1 - v1);
    const double dv2 = overTau(h2 - v2);
    u1 += dt * du1;
    u2 += dt * du2;
    v1 += dt * dv1;
    v2 += dt * dv2;
}

// One explicit Euler step of one oscillator.
inline void matsuokaStep(double &u1, double &u2, double &v1, double &v2,
                         const MatsuokaParameters &cpg, double dt)
{
    matsuokaStepBy(u1, u2, v1, v2, cpg, dt, Quotient<false>{cpg.gamma, 0.0},
                   Quotient<false>{cpg.tau, 0.0});
}

inline Vec4 matsuokaStep(Vec4 y, const MatsuokaParameters &cpg, double dt)
{
    matsuokaStep(y[0], y[1], y[2], y[3], cpg, dt);
    return y;
}

// Steps lanes [0, n) of a structure-of-arrays CPG state from cur to next.
void matsuokaStepLanes(const double *const cur[kCpgDim], double *const next[kCpgDim], std::size_t n,
                       const MatsuokaParameters &cpg, double dt);

} // namespace gaitlab
