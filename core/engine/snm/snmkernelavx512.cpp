// The SNM lane loops for AVX-512, compiled for x86-64-v4 as a whole like
// plmkernelavx512.cpp (which says why). Only the runSnmLanesAvx512 overloads leave this file.

#include "snmlanes.h"

#if defined(GAITLAB_TARGET_PATHS)

namespace gaitlab {

namespace {

// Eight lanes per iteration (LanePack); the lanes after the last full eight one at a time,
// with the same operations.
template <int kLegs> void runLanes(const SnmStep<kLegs> &step, BlockRows rows, std::size_t n)
{
    std::size_t i = 0;
    for (; i + LanePack::kWidth <= n; i += LanePack::kWidth)
        stepSnmLanes<LanePack>(step, rows, i);
    for (; i < n; ++i)
        stepSnmLanes<double>(step, rows, i);
}

} // namespace

void runSnmLanesAvx512(const SnmStep<1> &step, BlockRows rows, std::size_t n)
{
    runLanes(step, rows, n);
}
void runSnmLanesAvx512(const SnmStep<2> &step, BlockRows rows, std::size_t n)
{
    runLanes(step, rows, n);
}
void runSnmLanesAvx512(const SnmStep<3> &step, BlockRows rows, std::size_t n)
{
    runLanes(step, rows, n);
}
void runSnmLanesAvx512(const SnmStep<4> &step, BlockRows rows, std::size_t n)
{
    runLanes(step, rows, n);
}
void runSnmLanesAvx512(const SnmStep<5> &step, BlockRows rows, std::size_t n)
{
    runLanes(step, rows, n);
}
void runSnmLanesAvx512(const SnmStep<6> &step, BlockRows rows, std::size_t n)
{
    runLanes(step, rows, n);
}
void runSnmLanesAvx512(const SnmStep<7> &step, BlockRows rows, std::size_t n)
{
    runLanes(step, rows, n);
}
void runSnmLanesAvx512(const SnmStep<8> &step, BlockRows rows, std::size_t n)
{
    runLanes(step, rows, n);
}

} // namespace gaitlab

#endif
