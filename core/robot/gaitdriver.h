#pragma once

#include <array>
#include <cstdint>

#include "gaitspec.h"
#include "leglayout.h"

namespace gaitlab {

// What the gait driver asks of the hexapod for one iteration.
struct GaitCommand
{
    std::array<bool, kMaxLegs> swing{};       // start this leg's swing now
    std::array<double, kMaxLegs> swingTime{}; // seconds until its touchdown (when swing)
    double stanceDuration = 0.0;              // T - swing duration, seconds; 0: no gait yet
    double swingDuration = 0.0;               // dphi / 2pi * T, seconds
};

// Turns the legs' output pulses into swing triggers (SPEC §7, §8): a leg's swing starts at
// the peak of its pulse (a local maximum above 0.5, at most once per period T) and lasts
// dphi/2pi * T; stance is the rest of the cycle. T is the learner's period estimate.
//
// A pulse may have a second, lower local maximum above 0.5 in its cycle (the CPG orbit
// passes near w_i twice); only a dominant peak counts: at least kDominance of the pulse's
// envelope, its running maximum decaying by e^-1/4 per period. The driver first watches the
// pulses for one period (the robot stands still meanwhile), so that the envelope knows
// each pulse's main peak before the first swing.
//
// A peak is seen one iteration late (it needs the sample after it); its time is refined
// by a parabola through the three samples, and the touchdown is placed where a peak at
// (peak time + swing duration) would be seen, so that a leg whose pulse peaks exactly one
// swing duration after another lifts on the iteration the other touches down.
//
// The reference gait (stepIdeal) triggers each leg from a clock instead: leg i at times
// (phi_i / 2pi + n) T of the target phases phi_i (SPEC §12), with the same swing duration.
class GaitDriver
{
public:
    static constexpr double kPeakThreshold = 0.5;
    static constexpr double kDominance = 0.8;

    explicit GaitDriver(const LegLayout &legs = LegLayout::hexapod()) : m_legs(legs) {}

    const LegLayout &legs() const { return m_legs; }
    void reset(); // keeps the body
    void reset(const LegLayout &legs);

    // One iteration of dt seconds with the pulses after it (legs [0, legs().count())).
    GaitCommand step(const std::array<double, kMaxLegs> &pulses, double period, double dphi,
                     double dt);
    // One iteration of the reference gait from the target phases of gait; failed legs stay
    // lifted.
    GaitCommand stepIdeal(double period, const GaitSpec &gait, double dt,
                          const LegMask &failed = {});

    // Swing duration dphi / 2pi * T, or 0 when T or dphi is unusable.
    static double swingDuration(double period, double dphi);
    static bool usablePeriod(double period);

    double time() const { return m_time; }
    std::int64_t iteration() const { return m_iteration; }
    std::int64_t triggers(int leg) const { return m_triggers[leg]; }

private:
    GaitCommand command(double period, double dphi) const;
    double idealSwingTime(int leg, const std::array<double, kMaxLegs> &phases, double period,
                          double dphi, double dt) const;

    LegLayout m_legs;
    std::int64_t m_iteration = 0;
    double m_time = 0.0;
    std::array<double, kMaxLegs> m_previous{};  // pulse one iteration ago
    std::array<double, kMaxLegs> m_previous2{}; // two iterations ago
    std::array<double, kMaxLegs> m_lastPeak{};  // time of the last triggering peak
    std::array<double, kMaxLegs> m_envelope{};  // decaying running maximum of the pulse
    std::array<bool, kMaxLegs> m_hasPeak{};
    std::array<std::int64_t, kMaxLegs> m_triggers{};
    double m_observed = 0.0; // periods of pulses seen so far
    double m_cycles = 0.0;   // reference clock in periods
};

} // namespace gaitlab
