#pragma once

#include <array>

#include "learnerstate.h"
#include "settings.h"

namespace gaitlab {

constexpr double kGaitTolerance = 0.35; // rad, SPEC §7

// The gait a set of weights produces (SPEC §7): the CPG runs one period with the weights
// frozen; each leg's phase is the time of its pulse maximum relative to leg 4.
struct GaitMeasurement
{
    bool valid = false; // false when the CPG did not oscillate
    double period = 0.0;
    std::array<double, kLegCount> phase{};     // relative to leg 4, [0, 2pi)
    std::array<double, kLegCount> target{};    // phi_i - phi_4, [0, 2pi)
    std::array<double, kLegCount> amplitude{}; // pulse maximum
    std::array<double, kLegCount> error{};     // g(phase - target)
    double gaitError = kPi;
    double mirroredError = kPi;
    bool correct = false;
    bool mirrored = false; // only the reversed order matches
    double minimumAmplitude() const;
};

GaitMeasurement measureGait(const Vec4 &y, const std::array<Vec4, kLegCount> &w,
                            const Settings &settings, double dphi);

// The forward and mirrored errors of measured phases against the targets of dphi.
void scoreGait(GaitMeasurement &gait, double dphi);

// The CPG period from its current state: two upward crossings of u1 - u2, or 0 if it does
// not oscillate within a generous horizon.
double measureCpgPeriod(const Vec4 &y, const Settings &settings, Vec4 *stateAtCrossing = nullptr);

} // namespace gaitlab
