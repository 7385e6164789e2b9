#pragma once

#include <cstdint>

namespace gaitlab {

// Measures the period of the CPG from upward crossings of u1 - u2 through zero, with linear
// interpolation between iterations so the estimate is finer than one step.
class PeriodDetector
{
public:
    void reset();
    // Feed the signal at each iteration; returns true when a new period was measured.
    bool feed(double signal, double time);
    bool hasPeriod() const { return m_period > 0.0; }
    double period() const { return m_period; }
    double lastCrossing() const { return m_lastCrossing; }
    std::int64_t crossings() const { return m_crossings; }

private:
    double m_previousSignal = 0.0;
    double m_previousTime = 0.0;
    bool m_havePrevious = false;
    double m_lastCrossing = -1.0;
    double m_period = 0.0;
    std::int64_t m_crossings = 0;
};

} // namespace gaitlab
