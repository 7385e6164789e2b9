#pragma once

#include <array>

#include "gaitdriver.h"
#include "hexapodworld.h"

namespace gaitlab {

class Learner;

// A gait driver and a hexapod world stepped together, one call per CPG iteration (one
// iteration is dt = Settings::dt seconds of robot time, SPEC §8). With idealPhases the
// pulses are ignored and the swings come from the target phases of the gait at the given
// period: the reference a learned gait is compared with. The driver follows the world's body.
class HexapodWalk
{
public:
    explicit HexapodWalk(const HexapodConfig &config = {}, bool idealPhases = false);

    // One iteration: pulses after the learner's step, its period estimate T and gait.
    void step(const std::array<double, kMaxLegs> &pulses, double period, const GaitSpec &gait,
              double dt = 0.01);
    // Steps the learner once (the CPG keeps running and the weights keep learning) and then
    // the walk with its pulses, learnedPeriod(), gait and dt. Returns false when the learner
    // has diverged (nothing is stepped then).
    bool step(Learner &learner);

    void setIdealPhases(bool ideal) { m_ideal = ideal; }
    bool idealPhases() const { return m_ideal; }

    // Clears the world (to the origin, totals zero) and the driver.
    void reset();
    std::optional<std::string> reset(const HexapodConfig &config);

    HexapodWorld &world() { return m_world; }
    const HexapodWorld &world() const { return m_world; }
    const GaitDriver &driver() const { return m_driver; }
    const GaitCommand &lastCommand() const { return m_lastCommand; }
    const HexapodReport &report() const { return m_world.report(); }

private:
    HexapodWorld m_world;
    GaitDriver m_driver;
    GaitCommand m_lastCommand;
    bool m_ideal = false;
};

} // namespace gaitlab
