#pragma once

// Lane-generic arithmetic: the learners' equations are written once, as templates on the
// value type T, and compiled for one lane (T = double) or for eight lanes at once
// (T = LanePack). A LanePack is a GCC vector of eight doubles: its operators are element-wise
// IEEE operations, floor and sqrt are taken element by element (GCC turns each into one
// vector instruction where the instruction set has one), and a select is the ternary of each
// element. So every lane of a pack gets exactly the bits of the double version.
//
// The double overloads are the plain scalar operations; the equations call these names
// (select, both, either, floorOf, absOf, sqrtOf) instead of std:: and ?: so that both types fit.

#include <cmath>
#include <cstdint>
#include <cstring>

#include "lanekernel.h"

#if defined(__AVX512F__)
#include <immintrin.h>
#endif

namespace gaitlab {

GAITLAB_LANE_INLINE double select(bool condition, double a, double b)
{
    return condition ? a : b;
}
// a && b, a || b of two comparisons; for packs, of each element. Both sides are evaluated,
// as they are for a pack.
GAITLAB_LANE_INLINE bool both(bool a, bool b)
{
    return a & b;
}
GAITLAB_LANE_INLINE bool either(bool a, bool b)
{
    return a | b;
}
// a < b ? a : b and a > b ? a : b. On a NaN, and on equal values such as +0 and -0, both give
// the second operand, which is what the x86 min and max instructions return: a pack takes each
// in one instruction (a select is a compare and a blend, one after the other).
GAITLAB_LANE_INLINE double minOf(double a, double b)
{
    return a < b ? a : b;
}
GAITLAB_LANE_INLINE double maxOf(double a, double b)
{
    return a > b ? a : b;
}
GAITLAB_LANE_INLINE double floorOf(double x)
{
    return std::floor(x);
}
GAITLAB_LANE_INLINE double absOf(double x)
{
    return std::fabs(x);
}
GAITLAB_LANE_INLINE double sqrtOf(double x)
{
    return std::sqrt(x);
}
// 2^k for the k held in the low bits of kShifted = k + 1.5 * 2^52 (deterministicExp).
GAITLAB_LANE_INLINE double powerOfTwo(double kShifted)
{
    std::uint64_t bits;
    std::memcpy(&bits, &kShifted, sizeof bits);
    const std::uint64_t scaleBits = (bits + 1023u) << 52;
    double scale;
    std::memcpy(&scale, &scaleBits, sizeof scale);
    return scale;
}
// Lane i of a row (T = double) or lanes i to i + 7 (T = LanePack) from where lane i is.
template <typename T> T loadLanes(const double *p);
template <> GAITLAB_LANE_INLINE double loadLanes<double>(const double *p)
{
    return *p;
}
GAITLAB_LANE_INLINE void storeLanes(double *p, double x)
{
    *p = x;
}
// Keeps the scheduling of a hand-interleaved kernel; nothing to keep for one lane.
GAITLAB_LANE_INLINE void orderPoint(double &) {}
#if defined(GAITLAB_HAS_LANE_VECTOR)

typedef long LaneBitsVector __attribute__((vector_size(64), aligned(8)));

// The result of comparing two packs: all ones in each element where it holds.
struct LaneMask
{
    LaneBitsVector bits;
};

// Eight consecutive lanes of a row.
struct LanePack
{
    static constexpr int kWidth = 8;

    LanePack() = default;
    // Implicit: the equations write their constants as doubles.
    GAITLAB_LANE_INLINE LanePack(double x) : v{x, x, x, x, x, x, x, x} {}
    GAITLAB_LANE_INLINE explicit LanePack(LaneVector x) : v(x) {}

    LaneVector v;
};

static_assert(sizeof(LanePack) == LanePack::kWidth * sizeof(double), "a pack is eight doubles");

// Typed accesses, not memcpy: a vector of doubles may alias doubles, LaneVector asks only
// 8-byte alignment, and a sanitizer build checks these inline instead of calling memcpy.
template <> GAITLAB_LANE_INLINE LanePack loadLanes<LanePack>(const double *p)
{
    return LanePack(*reinterpret_cast<const LaneVector *>(p));
}
GAITLAB_LANE_INLINE void storeLanes(double *p, LanePack x)
{
    *reinterpret_cast<LaneVector *>(p) = x.v;
}

GAITLAB_LANE_INLINE LanePack operator+(LanePack a, LanePack b)
{
    return LanePack(a.v + b.v);
}
GAITLAB_LANE_INLINE LanePack operator-(LanePack a, LanePack b)
{
    return LanePack(a.v - b.v);
}
GAITLAB_LANE_INLINE LanePack operator*(LanePack a, LanePack b)
{
    return LanePack(a.v * b.v);
}
GAITLAB_LANE_INLINE LanePack operator/(LanePack a, LanePack b)
{
    return LanePack(a.v / b.v);
}
GAITLAB_LANE_INLINE LanePack operator-(LanePack a)
{
    return LanePack(-a.v);
}
GAITLAB_LANE_INLINE LanePack &operator+=(LanePack &a, LanePack b)
{
    a.v += b.v;
    return a;
}
GAITLAB_LANE_INLINE LanePack &operator-=(LanePack &a, LanePack b)
{
    a.v -= b.v;
    return a;
}

GAITLAB_LANE_INLINE LaneMask operator<(LanePack a, LanePack b)
{
    return {a.v < b.v};
}
GAITLAB_LANE_INLINE LaneMask operator<=(LanePack a, LanePack b)
{
    return {a.v <= b.v};
}
GAITLAB_LANE_INLINE LaneMask operator>(LanePack a, LanePack b)
{
    return {a.v > b.v};
}
GAITLAB_LANE_INLINE LaneMask operator>=(LanePack a, LanePack b)
{
    return {a.v >= b.v};
}
GAITLAB_LANE_INLINE LaneMask operator!=(LanePack a, LanePack b)
{
    return {a.v != b.v};
}
GAITLAB_LANE_INLINE LaneMask both(LaneMask a, LaneMask b)
{
    return {a.bits & b.bits};
}
GAITLAB_LANE_INLINE LaneMask either(LaneMask a, LaneMask b)
{
    return {a.bits | b.bits};
}

GAITLAB_LANE_INLINE LanePack select(LaneMask condition, LanePack a, LanePack b)
{
    // A comparison as the condition: GCC then selects with a mask register (AVX-512) or a
    // blend; a bare integer vector it would take apart element by element.
    return LanePack(condition.bits != 0 ? a.v : b.v);
}

GAITLAB_LANE_INLINE LanePack minOf(LanePack a, LanePack b)
{
#if defined(__AVX512F__)
    return LanePack(_mm512_maskz_min_pd(0xff, a.v, b.v));
#else
    return select(a < b, a, b);
#endif
}
GAITLAB_LANE_INLINE LanePack maxOf(LanePack a, LanePack b)
{
#if defined(__AVX512F__)
    return LanePack(_mm512_maskz_max_pd(0xff, a.v, b.v));
#else
    return select(a > b, a, b);
#endif
}

// f of each element; GCC makes one vector instruction of the loop where there is one.
template <typename F> GAITLAB_LANE_INLINE LanePack eachElement(LanePack x, F f)
{
    LaneVector r;
    for (int k = 0; k < LanePack::kWidth; ++k)
        r[k] = f(x.v[k]);
    return LanePack(r);
}
GAITLAB_LANE_INLINE LanePack floorOf(LanePack x)
{
    return eachElement(x, [](double e) GAITLAB_UNROLLED { return std::floor(e); });
}
GAITLAB_LANE_INLINE LanePack absOf(LanePack x)
{
    const LaneBitsVector magnitude = (LaneBitsVector)x.v & 0x7fffffffffffffffL;
    return LanePack((LaneVector)magnitude);
}
GAITLAB_LANE_INLINE LanePack sqrtOf(LanePack x)
{
#if defined(__AVX512F__)
    // The same correctly rounded sqrt. In the SNM's AVX-512 loop GCC made the element loop two
    // 256-bit square roots with their halves stored and the pack reloaded: 155 of its 1600
    // instructions per eight lanes. The zero-masked form with every lane set is the one
    // instruction; the plain intrinsic reads an undefined vector GCC 12 warns about.
    return LanePack(_mm512_maskz_sqrt_pd(0xff, x.v));
#else
    return eachElement(x, [](double e) GAITLAB_UNROLLED { return std::sqrt(e); });
#endif
}
GAITLAB_LANE_INLINE LanePack powerOfTwo(LanePack kShifted)
{
    return LanePack((LaneVector)(((LaneBitsVector)kShifted.v + 1023L) << 52));
}

// GCC schedules a straight run of independent chains one chain after the other, which leaves
// the core waiting on each chain's latency; an empty asm on every chain after each step of a
// hand-interleaved loop keeps the steps of all chains side by side. It changes no value. Only
// in the AVX-512 kernels, where a pack is one register.
GAITLAB_LANE_INLINE void orderPoint(LanePack &x)
{
#if defined(__AVX512F__)
    asm volatile("" : "+v"(x.v));
#else
    (void)x; // a pack is several registers (and Clang refuses the constraint)
#endif
}

#endif

} // namespace gaitlab
