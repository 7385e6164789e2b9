#pragma once

#include <array>

namespace gaitlab {

constexpr double kPi = 3.14159265358979323846;
constexpr double kTwoPi = 2.0 * kPi;

// The Matsuoka CPG's state y = (u1, u2, v1, v2) (SPEC §2).
constexpr int kCpgDim = 4;
using Vec4 = std::array<double, kCpgDim>;

} // namespace gaitlab
