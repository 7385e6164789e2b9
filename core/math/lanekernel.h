#pragma once

#include <type_traits>
#include <utility>

// Put before a loop over lanes: its iterations are independent (each reads lanes of cur()
// or block-local arrays and writes the same lane of next()). GCC does not trust __restrict on
// local pointers and gives up on loops with more streams than its alias-check limit.
#if defined(__clang__)
#define GAITLAB_LANE_LOOP _Pragma("clang loop vectorize(assume_safety)")
#elif defined(__GNUC__)
#define GAITLAB_LANE_LOOP _Pragma("GCC ivdep")
#else
#define GAITLAB_LANE_LOOP
#endif

// Put before a function that runs a kernel over lanes: GCC builds it for x86-64-v4 (AVX-512),
// x86-64-v3 (AVX2) and the baseline and picks the best variant the CPU has at load time.
// Every variant computes the same IEEE operations (no contraction), so the bits match.
#if defined(GAITLAB_MULTIVERSION) && defined(__GNUC__) && !defined(__clang__) && defined(__x86_64__)
#define GAITLAB_LANE_KERNEL                                                                        \
    __attribute__((target_clones("arch=x86-64-v4", "arch=x86-64-v3", "default")))
#else
#define GAITLAB_LANE_KERNEL
#endif

// GAITLAB_TARGET_PATHS: this build has the AVX2 and AVX-512 kernels, and the caller picks
// one at run time (core/engine/kernelpath.h), so the program still runs on a CPU without
// them. Put GAITLAB_TARGET_AVX2 before the x86-64-v3 (AVX2) build of a fused kernel; the
// AVX-512 ones are whole files built for x86-64-v4 (core/CMakeLists.txt).
// GAITLAB_NO_AVX2_KERNELS leaves the AVX2 build out (the sanitizer stage of CI: it is the
// portable kernels' source again, checked there, and was a third of the kernels' compile).
#if defined(GAITLAB_MULTIVERSION) && defined(__GNUC__) && !defined(__clang__) && defined(__x86_64__)
#define GAITLAB_TARGET_PATHS 1
#if !defined(GAITLAB_NO_AVX2_KERNELS)
#define GAITLAB_AVX2_KERNELS 1
#define GAITLAB_TARGET_AVX2 __attribute__((target("arch=x86-64-v3")))
#endif
#endif

// Put before a helper that a GAITLAB_LANE_KERNEL calls per lane block: inlined into each
// clone, it is compiled for that clone's instruction set.
#if defined(__GNUC__)
#define GAITLAB_LANE_INLINE inline __attribute__((always_inline))
#else
#define GAITLAB_LANE_INLINE inline
#endif

// Eight lanes in one value (GCC/Clang vector extension): one AVX-512 register, or four SSE2
// registers in the baseline build. Its arithmetic is element-wise IEEE, so the bits do not
// depend on the instruction set.
#if defined(__GNUC__)
typedef double LaneVector __attribute__((vector_size(64), aligned(8)));
#define GAITLAB_HAS_LANE_VECTOR 1
#endif

// unrolled<K>(f) calls f(0), f(1), ..., f(K - 1), each index a compile-time constant: the loops
// over legs and vector components inside a loop over lanes, written out before the optimiser
// runs, so the lane loop is one straight body the vectoriser takes (GCC gives up on a lane loop
// with inner loops, and unrolls them only after it tried). Give the lambda GAITLAB_UNROLLED.
#if defined(__GNUC__)
#define GAITLAB_UNROLLED __attribute__((always_inline))
#else
#define GAITLAB_UNROLLED
#endif

namespace gaitlab {
namespace detail {
template <typename F, int... I>
GAITLAB_LANE_INLINE void unrolledCalls(F &f, std::integer_sequence<int, I...>)
{
    (f(std::integral_constant<int, I>{}), ...);
}
} // namespace detail

template <int K, typename F> GAITLAB_LANE_INLINE void unrolled(F &&f)
{
    detail::unrolledCalls(f, std::make_integer_sequence<int, K>{});
}
} // namespace gaitlab
