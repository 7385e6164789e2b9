#include "hexapodwalk.h"

#include "learner.h"

namespace gaitlab {

HexapodWalk::HexapodWalk(const HexapodConfig &config, bool idealPhases)
    : m_world(config), m_driver(m_world.legs()), m_ideal(idealPhases)
{}

void HexapodWalk::step(const std::array<double, kMaxLegs> &pulses, double period,
                       const GaitSpec &gait, double dt)
{
    LegMask disabled;
    for (int leg = 0; leg < m_world.legCount(); ++leg)
        disabled[leg] = !m_world.legEnabled(leg);
    m_lastCommand = m_ideal ? m_driver.stepIdeal(period, gait, dt, disabled)
                            : m_driver.step(pulses, period, gait.dphi, dt);
    m_world.step(dt, m_lastCommand);
}

bool HexapodWalk::step(Learner &learner)
{
    if (learner.divergence() || learner.step(1) != 1)
        return false;
    step(learner.state().pulses, learner.learnedPeriod(), learner.gait(), learner.settings().dt);
    return true;
}

void HexapodWalk::reset()
{
    m_world.reset();
    m_driver.reset();
    m_lastCommand = GaitCommand{};
}

std::optional<std::string> HexapodWalk::reset(const HexapodConfig &config)
{
    if (auto error = m_world.reset(config))
        return error;
    m_driver.reset(m_world.legs());
    m_lastCommand = GaitCommand{};
    return std::nullopt;
}

} // namespace gaitlab
