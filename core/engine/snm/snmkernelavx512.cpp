// The SNM lane loops for AVX-512, compiled for x86-64-v4 as a whole like
// plmkernelavx512.cpp (which says why). Only snmBlockKernelAvx512 leaves this file.

#include "snmlanes.h"

#include <utility>

#if defined(GAITLAB_TARGET_PATHS)

namespace gaitlab {

namespace {

// Eight lanes per iteration (LanePack); lanes past n in the last eight are the block's padding
// (LaneBuffer), stepped with the rest and their values unused, as in plmkernelavx512.cpp.
// kAllLegs: the rows are constants (SnmStepInput::allLegs), so every access is the block's
// base plus an offset, where run-time rows each want a pointer of their own, more than the
// core has registers for.
template <int kLegs, bool kAllLegs>
void runLanes(const SnmStepInput &input, BlockRows rows, std::size_t n)
{
    const SnmStep<kLegs, kAllLegs> step(input);
    if (n == 1) { // a single learner (the window's): one lane's operations cost less than a pack
        stepSnmLanes<double>(step, rows, 0);
        return;
    }
    for (std::size_t i = 0; i < n; i += LanePack::kWidth)
        stepSnmLanes<LanePack>(step, rows, i);
}

// With constant rows only for whole bodies: a working-leg count that is not one has lost
// legs, and its rows are the run-time ones.
template <int kLegs> SnmBlockKernel kernelFor(bool allLegs)
{
    if constexpr (LegLayout::validLegCount(kLegs))
        if (allLegs)
            return &runLanes<kLegs, true>;
    return &runLanes<kLegs, false>;
}

template <int... kLegs>
SnmBlockKernel forLegs(int legs, bool allLegs, std::integer_sequence<int, kLegs...>)
{
    SnmBlockKernel kernel = nullptr;
    ((kernel = legs == kLegs + 1 ? kernelFor<kLegs + 1>(allLegs) : kernel), ...);
    return kernel;
}

} // namespace

SnmBlockKernel snmBlockKernelAvx512(int workingLegs, bool allLegs)
{
    return forLegs(workingLegs, allLegs, std::make_integer_sequence<int, kMaxLegs>{});
}

} // namespace gaitlab

#endif
