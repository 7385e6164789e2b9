#include "leglayout.h"

namespace gaitlab {

std::string LegLayout::legCountRange()
{
    return "legs must be 4, 6 or 8";
}

int LegLayout::reference(LegMask failed) const
{
    for (int rank = 0; rank < m_pairs; ++rank)
        for (Side side : {Side::Right, Side::Left}) {
            const int leg = legAt(side, rank);
            if (!failed[leg])
                return leg;
        }
    return -1;
}

LegMask LegLayout::all() const
{
    LegMask mask;
    for (int leg = 0; leg < count(); ++leg)
        mask.set(leg);
    return mask;
}

std::string LegLayout::name(int leg) const
{
    const Leg &l = m_legs[leg];
    std::string position;
    if (l.rank == m_pairs - 1)
        position = "front";
    else if (l.rank == 0)
        position = "hind";
    else if (m_pairs == 3)
        position = "middle";
    else
        position = l.rank == 2 ? "front middle" : "hind middle";
    return position + (l.side == Side::Left ? " left" : " right");
}

std::string LegLayout::shortName(int leg) const
{
    const Leg &l = m_legs[leg];
    return std::string(l.side == Side::Left ? "L" : "R") + std::to_string(m_pairs - l.rank);
}

std::string LegLayout::bodyName() const
{
    return m_pairs == 2 ? "quadruped" : m_pairs == 3 ? "hexapod" : "octopod";
}

} // namespace gaitlab
