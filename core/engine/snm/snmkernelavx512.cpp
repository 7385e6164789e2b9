// The SNM lane loops for AVX-512, compiled for x86-64-v4 as a whole like
// plmkernelavx512.cpp (which says why). Only snmBlockKernelAvx512 leaves this file.

#include "snmlanes.h"

#include <utility>

#if defined(GAITLAB_TARGET_PATHS)

namespace gaitlab {

namespace {

// Eight lanes per iteration (LanePack); the lanes after the last full eight one at a time,
// with the same operations.
template <int kLegs> void runLanes(const SnmStepInput &input, BlockRows rows, std::size_t n)
{
    const SnmStep<kLegs> step(input);
    std::size_t i = 0;
    for (; i + LanePack::kWidth <= n; i += LanePack::kWidth)
        stepSnmLanes<LanePack>(step, rows, i);
    for (; i < n; ++i)
        stepSnmLanes<double>(step, rows, i);
}

template <int... kLegs> SnmBlockKernel forLegs(int legs, std::integer_sequence<int, kLegs...>)
{
    SnmBlockKernel kernel = nullptr;
    ((kernel = legs == kLegs + 1 ? &runLanes<kLegs + 1> : kernel), ...);
    return kernel;
}

} // namespace

SnmBlockKernel snmBlockKernelAvx512(int workingLegs)
{
    return forLegs(workingLegs, std::make_integer_sequence<int, kMaxLegs>{});
}

} // namespace gaitlab

#endif
