// The PLM lane loops for AVX-512. This file is compiled for x86-64-v4 as a whole
// (core/CMakeLists.txt): GCC 12 vectorises the comparisons of a LanePack only in code built
// for the instruction set; inside a target("...") function it takes them apart element by
// element. Only plmLanesAvx512 leaves this file (everything else is inline or internal), and
// the program runs what it returns only on a CPU with AVX-512 (kernelpath.h);
// tests/core/avx512_symbols.sh checks that nothing else is exported.

#include "plmlanes.h"

#if defined(GAITLAB_TARGET_PATHS)

namespace gaitlab {

namespace {

// Eight lanes per iteration, written out (LanePack), so that the exp chains are interleaved
// as deterministicExps orders them. The exponents of the next eight lanes (training signal and
// legs, plmlanes.h) are taken with the rest of the step of these eight: their chains then
// overlap its wide part instead of holding up the exps. Lanes past n in the last eight are the
// block's padding (LaneBuffer): stepped with the rest, their values unused, which costs one
// pack where one lane at a time costs eight (PLM step, N = 4: 134 -> 84 ns, N = 20: 46 -> 28).
template <int kPairs, bool kWholeBody>
void runLanes(const PlmStepInput &input, BlockRows rows, std::size_t n)
{
    const PlmStep<kPairs, kWholeBody> step(input);
    constexpr std::size_t kWidth = LanePack::kWidth;
    if (n == 1) { // a single learner (the window's): one lane's operations cost less than a pack
        stepPlmLanes<double>(step, rows, 0);
        return;
    }
    const std::size_t packed = (n + kWidth - 1) / kWidth * kWidth;
    if (packed == 0)
        return;
    constexpr int kLegs = 2 * kPairs;
    LanePack e[kLegs + 1];
    e[kLegs] = plmSignalPart<LanePack>(step, rows, 0);
    plmLegExponents<LanePack>(step, rows, 0, e);
    std::size_t i = 0;
    for (; i + kWidth < packed; i += kWidth) {
        LanePack next[kLegs + 1];
        next[kLegs] = plmSignalPart<LanePack>(step, rows, i + kWidth);
        plmLegExponents<LanePack>(step, rows, i + kWidth, next);
        plmLegPart<LanePack>(step, rows, i, e);
        unrolled<kLegs + 1>([&](auto l) GAITLAB_UNROLLED { e[l] = next[l]; });
    }
    plmLegPart<LanePack>(step, rows, i, e);
}

} // namespace

PlmBlockKernel plmLanesAvx512(int pairs, bool wholeBody)
{
    if (pairs == 2)
        return wholeBody ? &runLanes<2, true> : &runLanes<2, false>;
    if (pairs == 4)
        return wholeBody ? &runLanes<4, true> : &runLanes<4, false>;
    return wholeBody ? &runLanes<3, true> : &runLanes<3, false>;
}

} // namespace gaitlab

#endif
