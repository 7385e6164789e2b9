#pragma once

#include <array>
#include <cstddef>

#include "blockrows.h"
#include "kernelpath.h"
#include "leglayout.h"
#include "settings.h"

namespace gaitlab {

struct PhaseCoupling;
using PhaseCouplings = std::array<PhaseCoupling, kMaxLegs>;

// What one PLM step of a block needs besides the lanes: shared by every lane.
struct PlmStepInput
{
    const Settings *settings;
    const PhaseCouplings *couplings;
    LegMask failed;
    double time;
};

// The PLM after the CPG, all of it in one pass over the lanes of a block (plmkernel.cpp):
// the weights on the limit cycle, the weights within the phase, the training signal and the
// phase learner. Reads the block's cur() and the new y in next(), writes every other
// component of next().
using PlmBlockKernel = void (*)(const PlmStepInput &input, BlockRows rows, std::size_t n);

// The kernel for a body of `pairs` pairs (2, 3 or 4) built for `path`.
PlmBlockKernel plmBlockKernel(int pairs, KernelPath path);

} // namespace gaitlab
