#pragma once

#include <array>

#include "gaitspec.h"
#include "learnerstate.h"
#include "leglayout.h"
#include "settings.h"

namespace gaitlab {

constexpr double kGaitTolerance = 0.35; // rad, SPEC §7

// The gait a set of weights produces (SPEC §7): the CPG runs one period with the weights
// frozen; each leg's phase is the time of its pulse maximum relative to the reference leg
// (leg 4, or the next working one when it failed, SPEC §12). Failed legs are not scored.
struct GaitMeasurement
{
    bool valid = false; // false when the CPG did not oscillate
    double period = 0.0;
    int legCount = 6;
    LegMask failed;
    int reference = 3;                        // the leg phases are measured against
    std::array<double, kMaxLegs> phase{};     // relative to the reference, [0, 2pi)
    std::array<double, kMaxLegs> target{};    // phi_i - phi_ref, [0, 2pi)
    std::array<double, kMaxLegs> amplitude{}; // pulse maximum
    std::array<double, kMaxLegs> error{};     // g(phase - target)
    double gaitError = kPi;
    double mirroredError = kPi;
    bool correct = false;
    bool mirrored = false;           // only the reversed order matches
    double minimumAmplitude() const; // over the working legs
};

GaitMeasurement measureGait(const Vec4 &y, const std::array<Vec4, kMaxLegs> &w,
                            const Settings &settings, const LegLayout &legs, const GaitSpec &gait,
                            const LegMask &failed = {});

// The forward and mirrored errors of measured phases (gait.phase, relative to
// gait.reference) against the targets of spec, over the working legs.
void scoreGait(GaitMeasurement &gait, const LegLayout &legs, const GaitSpec &spec);

// The CPG period from its current state: two upward crossings of u1 - u2, or 0 if it does
// not oscillate within a generous horizon.
double measureCpgPeriod(const Vec4 &y, const Settings &settings, Vec4 *stateAtCrossing = nullptr);

} // namespace gaitlab
