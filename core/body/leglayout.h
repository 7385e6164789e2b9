#pragma once

#include <array>
#include <bitset>
#include <string>

#include "constants.h"

namespace gaitlab {

// The most legs a body has (an octopod); plain-data state keeps arrays of this capacity and
// a count, so that a state stays allocation-free for the window's trace.
constexpr int kMaxLegs = 8;
using LegMask = std::bitset<kMaxLegs>; // bit i: leg i (0-based), e.g. the failed legs

enum class Side
{
    Left = 0,
    Right = 1
};

struct Leg
{
    Side side = Side::Left;
    int rank = 0; // position along the body: 0 = hind, pairs() - 1 = front
};

// Which legs a body has and how they are related (SPEC §1, §12): the one place that knows
// the topology. A body has 2k legs in k pairs (k = 2, 3, 4). Leg i (0-based) is leg i + 1 of
// the thesis: 1-2 the front pair, 3-4 the hind pair, then the middle pairs from front to
// hind; odd (thesis numbering) = left. Six legs is exactly the thesis's Table 1, in its
// order L1 R1 L3 R3 L2 R2: the random draws and the SNM pair order follow it.
class LegLayout
{
public:
    static constexpr int kMinPairs = 2;
    static constexpr int kMaxPairs = kMaxLegs / 2;

    // The symmetric body of `pairs` pairs; pairs outside [2, 4] give the hexapod (callers
    // validate with validLegCount first).
    static constexpr LegLayout symmetric(int pairs)
    {
        return LegLayout(pairs >= kMinPairs && pairs <= kMaxPairs ? pairs : 3);
    }
    static constexpr LegLayout hexapod() { return symmetric(3); }
    static constexpr bool validLegCount(int legs)
    {
        return legs % 2 == 0 && legs / 2 >= kMinPairs && legs / 2 <= kMaxPairs;
    }
    // "legs must be 4, 6 or 8" when not.
    static std::string legCountRange();

    constexpr int count() const { return 2 * m_pairs; }
    constexpr int pairs() const { return m_pairs; }
    constexpr const Leg &operator[](int leg) const { return m_legs[leg]; }
    constexpr Side side(int leg) const { return m_legs[leg].side; }
    constexpr int rank(int leg) const { return m_legs[leg].rank; }
    constexpr bool isLeft(int leg) const { return m_legs[leg].side == Side::Left; }

    // The leg at a side and rank.
    constexpr int legAt(Side side, int rank) const { return m_index[static_cast<int>(side)][rank]; }
    // The leg of the same rank on the other side (1 <-> 2, 3 <-> 4, ...).
    constexpr int contralateral(int leg) const { return leg ^ 1; }
    // The neighbours along one side, or -1 at the end of the chain.
    constexpr int posterior(int leg) const
    {
        return rank(leg) > 0 ? legAt(side(leg), rank(leg) - 1) : -1;
    }
    constexpr int anterior(int leg) const
    {
        return rank(leg) + 1 < m_pairs ? legAt(side(leg), rank(leg) + 1) : -1;
    }
    // The rank of the hub of a side's PLM chain (SPEC §12): floor(k / 2).
    constexpr int hubRank() const { return m_pairs / 2; }
    // The next leg along the side towards the hub, -1 for the hub: a leg's PLM neighbour when
    // every leg works (phaseCouplings finds it across failed ones).
    constexpr int towardsHub(int leg) const
    {
        return rank(leg) < hubRank() ? anterior(leg) : rank(leg) > hubRank() ? posterior(leg) : -1;
    }

    // The leg phases are measured against: the hind right (leg 4) unless it failed, then the
    // first working leg from the hind pair forwards, right before left; -1 if all failed.
    int reference(LegMask failed = {}) const;
    // Every leg of the body.
    LegMask all() const;

    // "hind right" / "R3": thesis-style names, legs counted from the front (R1 = front right).
    std::string name(int leg) const;
    std::string shortName(int leg) const;
    // "quadruped", "hexapod", "octopod".
    std::string bodyName() const;

    bool operator==(const LegLayout &other) const { return m_pairs == other.m_pairs; }
    bool operator!=(const LegLayout &other) const { return m_pairs != other.m_pairs; }

private:
    explicit constexpr LegLayout(int pairs) : m_pairs(pairs)
    {
        // Ranks of the pairs in leg order: front, hind, then the middle ones from front to hind.
        for (int p = 0; p < pairs; ++p) {
            const int pairRank = p == 0 ? pairs - 1 : p == 1 ? 0 : pairs - p;
            for (int s = 0; s < 2; ++s) {
                const int leg = 2 * p + s;
                m_legs[leg] = Leg{s == 0 ? Side::Left : Side::Right, pairRank};
                m_index[s][pairRank] = leg;
            }
        }
    }

    int m_pairs = 3;
    std::array<Leg, kMaxLegs> m_legs{};
    std::array<std::array<int, kMaxPairs>, 2> m_index{};
};

} // namespace gaitlab
