// The SNM's block kernels for each instruction set, and the choice between them. The step
// itself is in snmlanes.h.

#include "snmkernel.h"

#include "snmlanes.h"

namespace gaitlab {

namespace {

// The portable and AVX2 builds: one lane per iteration, vectorised by GCC.
template <int kLegs>
GAITLAB_LANE_INLINE void stepSnmByLane(const SnmStepInput &input, BlockRows rows, std::size_t n)
{
    const SnmStep<kLegs> step(input);
    GAITLAB_LANE_LOOP
    for (std::size_t i = 0; i < n; ++i)
        stepSnmLanes<double>(step, rows, i);
}

template <int kLegs> void stepSnmPortable(const SnmStepInput &input, BlockRows rows, std::size_t n)
{
    stepSnmByLane<kLegs>(input, rows, n);
}
#if defined(GAITLAB_AVX2_KERNELS)
template <int kLegs>
GAITLAB_TARGET_AVX2 void stepSnmAvx2(const SnmStepInput &input, BlockRows rows, std::size_t n)
{
    stepSnmByLane<kLegs>(input, rows, n);
}
#endif

template <int kLegs> SnmBlockKernel forPath(bool allLegs, KernelPath path)
{
#if defined(GAITLAB_TARGET_PATHS)
    if (path == KernelPath::Avx512) // its own file, built for x86-64-v4 as a whole
        return snmBlockKernelAvx512(kLegs, allLegs);
#endif
#if defined(GAITLAB_AVX2_KERNELS)
    if (path == KernelPath::Avx2)
        return &stepSnmAvx2<kLegs>;
#endif
    (void)allLegs;
    (void)path;
    return &stepSnmPortable<kLegs>;
}

template <int... kLegs>
SnmBlockKernel forLegs(int legs, bool allLegs, KernelPath path,
                       std::integer_sequence<int, kLegs...>)
{
    SnmBlockKernel kernel = nullptr;
    ((kernel = legs == kLegs + 1 ? forPath<kLegs + 1>(allLegs, path) : kernel), ...);
    return kernel;
}

} // namespace

SnmBlockKernel snmBlockKernel(int workingLegs, bool allLegs, KernelPath path)
{
    return forLegs(workingLegs, allLegs, path, std::make_integer_sequence<int, kMaxLegs>{});
}

} // namespace gaitlab
