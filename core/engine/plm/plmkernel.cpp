// The PLM's block kernels for each instruction set, and the choice between them. The step
// itself is in plmlanes.h.

#include "plmkernel.h"

#include "plmlanes.h"

namespace gaitlab {

namespace {

// A failed leg's w_i and m_i stay where they were; so does the m_i of a leg left with no
// coupling at all.
template <int kPairs> void keepFrozenLegs(const PlmStepInput &input, BlockRows rows, std::size_t n)
{
    if (input.failed.none())
        return; // every leg has a coupling (phaseCouplings)
    for (int l = 0; l < 2 * kPairs; ++l) {
        const PhaseCoupling &coupling = (*input.couplings)[l];
        if (input.failed[l])
            for (int d = 0; d < 4; ++d)
                rows.copy(PhaseLearnerBatch::wComponent(l, d), n);
        if (coupling.frozen || (coupling.twin < 0 && coupling.neighbour < 0))
            rows.copy(PlmComponents(2 * kPairs).m + l, n);
    }
}

// The portable and AVX2 builds: one lane per iteration, vectorised by GCC.
template <int kPairs>
GAITLAB_LANE_INLINE void stepPlmByLane(const PlmStepInput &input, BlockRows rows, std::size_t n)
{
    const PlmStep<kPairs> step(input);
    GAITLAB_LANE_LOOP
    for (std::size_t i = 0; i < n; ++i)
        stepPlmLanes<double>(step, rows, i);
    keepFrozenLegs<kPairs>(input, rows, n);
}

template <int kPairs> void stepPlmPortable(const PlmStepInput &input, BlockRows rows, std::size_t n)
{
    stepPlmByLane<kPairs>(input, rows, n);
}
#if defined(GAITLAB_AVX2_KERNELS)
template <int kPairs>
GAITLAB_TARGET_AVX2 void stepPlmAvx2(const PlmStepInput &input, BlockRows rows, std::size_t n)
{
    stepPlmByLane<kPairs>(input, rows, n);
}
#endif
#if defined(GAITLAB_TARGET_PATHS)
// The AVX-512 build: the lane loop is in its own file, built for x86-64-v4 as a whole.
template <int kPairs> void stepPlmAvx512(const PlmStepInput &input, BlockRows rows, std::size_t n)
{
    plmLanesAvx512(kPairs, input.failed.none())(input, rows, n);
    keepFrozenLegs<kPairs>(input, rows, n);
}
#endif

template <int kPairs> PlmBlockKernel forPath(KernelPath path)
{
#if defined(GAITLAB_TARGET_PATHS)
    if (path == KernelPath::Avx512)
        return &stepPlmAvx512<kPairs>;
#endif
#if defined(GAITLAB_AVX2_KERNELS)
    if (path == KernelPath::Avx2)
        return &stepPlmAvx2<kPairs>;
#endif
    (void)path;
    return &stepPlmPortable<kPairs>;
}

} // namespace

PlmBlockKernel plmBlockKernel(int pairs, KernelPath path)
{
    if (pairs == 2)
        return forPath<2>(path);
    if (pairs == 4)
        return forPath<4>(path);
    return forPath<3>(path);
}

} // namespace gaitlab
