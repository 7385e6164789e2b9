#include "legs.h"

#include "circular.h"

namespace gaitlab {

const std::array<LegInfo, kLegCount> &legTable()
{
    static const std::array<LegInfo, kLegCount> table{{
        {"front left", "L1", Side::Left, Position::Front},
        {"front right", "R1", Side::Right, Position::Front},
        {"hind left", "L3", Side::Left, Position::Hind},
        {"hind right", "R3", Side::Right, Position::Hind},
        {"middle left", "L2", Side::Left, Position::Middle},
        {"middle right", "R2", Side::Right, Position::Middle},
    }};
    return table;
}

std::array<double, kLegCount> targetPhases(double dphi)
{
    std::array<double, kLegCount> phase{};
    for (int leg = 0; leg < kLegCount; ++leg) {
        const LegInfo &info = legTable()[leg];
        const double steps = info.position == Position::Hind     ? 0.0
                             : info.position == Position::Middle ? 1.0
                                                                 : 2.0;
        const double sideShift = info.side == Side::Left ? kPi : 0.0;
        phase[leg] = wrapTwoPi(steps * dphi + sideShift);
    }
    return phase;
}

} // namespace gaitlab
