#pragma once

// exp() written out in plain IEEE arithmetic. Two reasons: the same expression gives the
// same bits in a scalar and in a vectorised loop (libm's exp and its vector variants do not
// agree to the last bit), and it does not depend on the C library's version, so a seed gives
// the same numbers on every machine. Accurate to a few ulp on the range the learners use.

#include <cstdint>
#include <cstring>

namespace gaitlab {

inline double deterministicExp(double x)
{
    // exp underflows to subnormals below -708; the learners only need "essentially zero".
    x = x < -700.0 ? -700.0 : (x > 700.0 ? 700.0 : x);
    constexpr double log2e = 1.4426950408889634074;
    constexpr double ln2Hi = 6.93147180369123816490e-01;
    constexpr double ln2Lo = 1.90821492927058770002e-10;
    // Round x*log2(e) to the nearest integer with the 1.5*2^52 trick; k sits in the low bits.
    constexpr double shifter = 6755399441055744.0;
    const double kShifted = x * log2e + shifter;
    const double k = kShifted - shifter;
    const double r = (x - k * ln2Hi) - k * ln2Lo;
    // Taylor series to degree 12 on |r| <= ln2/2: truncation below 1e-16.
    double p = 1.0 / 479001600.0;
    p = p * r + 1.0 / 39916800.0;
    p = p * r + 1.0 / 3628800.0;
    p = p * r + 1.0 / 362880.0;
    p = p * r + 1.0 / 40320.0;
    p = p * r + 1.0 / 5040.0;
    p = p * r + 1.0 / 720.0;
    p = p * r + 1.0 / 120.0;
    p = p * r + 1.0 / 24.0;
    p = p * r + 1.0 / 6.0;
    p = p * r + 0.5;
    p = p * r + 1.0;
    p = p * r + 1.0;
    std::uint64_t bits;
    std::memcpy(&bits, &kShifted, sizeof bits);
    const std::uint64_t scaleBits = (bits + 1023u) << 52;
    double scale;
    std::memcpy(&scale, &scaleBits, sizeof scale);
    return p * scale;
}

} // namespace gaitlab
