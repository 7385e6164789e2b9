#include "cliprogress.h"

void CliProgress::update(std::int64_t done)
{
    if (m_total < 1'000'000)
        return;
    // done <= 1e10, so done * 10 cannot overflow.
    const std::int64_t tenth = done * 10 / m_total;
    if (tenth > m_lastTenth) {
        m_lastTenth = tenth;
        m_err << "progress: " << tenth * 10 << "% (" << done << "/" << m_total << ")\n";
        m_err.flush();
    }
}
