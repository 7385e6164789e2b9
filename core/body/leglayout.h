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
    static LegLayout symmetric(int pairs);
    static LegLayout hexapod() { return symmetric(3); }
    static constexpr bool validLegCount(int legs)
    {
        return legs % 2 == 0 && legs / 2 >= kMinPairs && legs / 2 <= kMaxPairs;
    }
    // "legs must be 4, 6 or 8" when not.
    static std::string legCountRange();

    int count() const { return 2 * m_pairs; }
    int pairs() const { return m_pairs; }
    const Leg &operator[](int leg) const { return m_legs[leg]; }
    Side side(int leg) const { return m_legs[leg].side; }
    int rank(int leg) const { return m_legs[leg].rank; }
    bool isLeft(int leg) const { return m_legs[leg].side == Side::Left; }

    // The leg at a side and rank.
    int legAt(Side side, int rank) const { return m_index[static_cast<int>(side)][rank]; }
    // The leg of the same rank on the other side (1 <-> 2, 3 <-> 4, ...).
    int contralateral(int leg) const { return leg ^ 1; }
    // The neighbours along one side, or -1 at the end of the chain.
    int posterior(int leg) const;
    int anterior(int leg) const;
    // The rank of the hub of a side's PLM chain (SPEC §12): floor(k / 2).
    int hubRank() const { return m_pairs / 2; }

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
    explicit LegLayout(int pairs);

    int m_pairs = 3;
    std::array<Leg, kMaxLegs> m_legs{};
    std::array<std::array<int, kMaxPairs>, 2> m_index{};
};

} // namespace gaitlab
