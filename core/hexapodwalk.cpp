#include "hexapodwalk.h"

#include "learner.h"

namespace gaitlab {

HexapodWalk::HexapodWalk(const HexapodConfig &config, bool idealPhases)
    : m_world(config), m_ideal(idealPhases)
{}

void HexapodWalk::step(const std::array<double, kLegCount> &pulses, double period, double dphi,
                       double dt)
{
    m_lastCommand =
        m_ideal ? m_driver.stepIdeal(period, dphi, dt) : m_driver.step(pulses, period, dphi, dt);
    m_world.step(dt, m_lastCommand);
}

bool HexapodWalk::step(Learner &learner)
{
    if (learner.divergence() || learner.step(1) != 1)
        return false;
    step(learner.state().pulses, learner.learnedPeriod(), learner.dphi(), learner.settings().dt);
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
    m_driver.reset();
    m_lastCommand = GaitCommand{};
    return std::nullopt;
}

} // namespace gaitlab
