#include "perioddetector.h"

namespace gaitlab {

void PeriodDetector::reset()
{
    *this = PeriodDetector();
}

bool PeriodDetector::feed(double signal, double time)
{
    bool measured = false;
    if (m_havePrevious && m_previousSignal < 0.0 && signal >= 0.0) {
        const double fraction = -m_previousSignal / (signal - m_previousSignal);
        const double crossing = m_previousTime + fraction * (time - m_previousTime);
        if (m_crossings > 0) {
            m_period = crossing - m_lastCrossing;
            measured = true;
        }
        m_lastCrossing = crossing;
        ++m_crossings;
    }
    m_previousSignal = signal;
    m_previousTime = time;
    m_havePrevious = true;
    return measured;
}

} // namespace gaitlab
