#include "leglayout.h"

namespace gaitlab {

LegLayout::LegLayout(int pairs) : m_pairs(pairs)
{
    // Ranks of the pairs in leg order: front, hind, then the middle ones from front to hind.
    std::array<int, kMaxPairs> pairRank{};
    pairRank[0] = pairs - 1;
    pairRank[1] = 0;
    for (int p = 2; p < pairs; ++p)
        pairRank[p] = pairs - p;
    for (int p = 0; p < pairs; ++p)
        for (int s = 0; s < 2; ++s) {
            const int leg = 2 * p + s;
            m_legs[leg] = Leg{s == 0 ? Side::Left : Side::Right, pairRank[p]};
            m_index[s][pairRank[p]] = leg;
        }
}

LegLayout LegLayout::symmetric(int pairs)
{
    return LegLayout(pairs >= kMinPairs && pairs <= kMaxPairs ? pairs : 3);
}

std::string LegLayout::legCountRange()
{
    return "legs must be 4, 6 or 8";
}

int LegLayout::posterior(int leg) const
{
    const Leg &l = m_legs[leg];
    return l.rank > 0 ? legAt(l.side, l.rank - 1) : -1;
}

int LegLayout::anterior(int leg) const
{
    const Leg &l = m_legs[leg];
    return l.rank + 1 < m_pairs ? legAt(l.side, l.rank + 1) : -1;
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
