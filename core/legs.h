#pragma once

#include <array>

namespace gaitlab {

constexpr int kLegCount = 6;
constexpr int kCpgDim = 4;
constexpr double kPi = 3.14159265358979323846;
constexpr double kTwoPi = 2.0 * kPi;

// Leg i (1-based in the thesis) is index i-1 here. SPEC §1.
enum class Side
{
    Left = 0,
    Right = 1
};
enum class Position
{
    Front,
    Middle,
    Hind
};

struct LegInfo
{
    const char *name;
    const char *shortName;
    Side side;
    Position position;
};

const std::array<LegInfo, kLegCount> &legTable();

// The leg on the same position of the other side (1 <-> 2, 3 <-> 4, 5 <-> 6).
constexpr int contralateral(int leg)
{
    return leg ^ 1;
}

// The leg whose phase the readout measures others against (leg 4, hind right).
constexpr int kReferenceLeg = 3;

// Table 5: right side hind 0, middle dphi, front 2 dphi; left legs are the right twin + pi.
std::array<double, kLegCount> targetPhases(double dphi);

} // namespace gaitlab
