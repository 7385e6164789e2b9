// The PLM lane loops for AVX-512. This file is compiled for x86-64-v4 as a whole
// (core/CMakeLists.txt): GCC 12 vectorises the comparisons of a LanePack only in code built
// for the instruction set; inside a target("...") function it takes them apart element by
// element. Only the runPlmLanesAvx512 overloads leave this file (everything they inline is
// inline and internal), and the program calls them only on a CPU with AVX-512
// (kernelpath.h); tests/core/avx512_symbols.sh checks that nothing else is exported.

#include "plmlanes.h"

#if defined(GAITLAB_TARGET_PATHS)

namespace gaitlab {

namespace {

// Eight lanes per iteration, written out (LanePack), so that the exp chains are interleaved
// as deterministicExps orders them. The training signal of the next eight lanes is taken
// with the rest of the step of these eight: its chain then overlaps their wide part instead of
// holding up the exps. The lanes after the last full eight one at a time, with the same
// operations.
template <int kPairs> void runLanes(const PlmStep<kPairs> &step, BlockRows rows, std::size_t n)
{
    constexpr std::size_t kWidth = LanePack::kWidth;
    std::size_t i = 0;
    if (n >= kWidth) {
        LanePack sExponent = plmSignalPart<LanePack>(step, rows, 0);
        for (; i + 2 * kWidth <= n; i += kWidth) {
            const LanePack nextExponent = plmSignalPart<LanePack>(step, rows, i + kWidth);
            plmLegPart<LanePack>(step, rows, i, sExponent);
            sExponent = nextExponent;
        }
        plmLegPart<LanePack>(step, rows, i, sExponent);
        i += kWidth;
    }
    for (; i < n; ++i)
        stepPlmLanes<double>(step, rows, i);
}

} // namespace

void runPlmLanesAvx512(const PlmStep<2> &step, BlockRows rows, std::size_t n)
{
    runLanes(step, rows, n);
}
void runPlmLanesAvx512(const PlmStep<3> &step, BlockRows rows, std::size_t n)
{
    runLanes(step, rows, n);
}
void runPlmLanesAvx512(const PlmStep<4> &step, BlockRows rows, std::size_t n)
{
    runLanes(step, rows, n);
}

} // namespace gaitlab

#endif
