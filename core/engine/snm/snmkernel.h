#pragma once

#include <array>
#include <cstddef>

#include "blockrows.h"
#include "kernelpath.h"
#include "learnerbatch.h"
#include "leglayout.h"
#include "vicinity.h"

namespace gaitlab {

// The row of leg's eps_i in a body of legCount legs: one per leg after the shared components.
constexpr int snmEpsComponent(int legCount, int leg)
{
    return LearnerBatch::sharedComponents(legCount) + leg;
}

// What one SNM weight step of a block needs besides the lanes: shared by every lane.
struct SnmStepInput
{
    static constexpr int kMaxPairs = kMaxLegs * (kMaxLegs - 1) / 2;

    double g[4][4]; // the special norm's metric G
    double share;   // 1 / the number of working legs
    double rate;    // dt eta(t)
    double dt;
    VicinityParameters vicinity;
    int workingLegs;
    std::array<int, kMaxLegs> wRow;   // first component of the j-th working leg's w_i
    std::array<int, kMaxLegs> epsRow; // and its eps_i
    // No leg failed: the j-th working leg is leg j, its rows wComponent(j, 0) and
    // snmEpsComponent(workingLegs, j), constants once the kernel is built for the body.
    bool allLegs = false;
    // D_ij of the working pairs in the order (0,1), (0,2), ..., (1,2), ... of working legs.
    std::array<double, kMaxPairs> target;
};

// The SNM weights and vicinities of the working legs after the CPG (Eq. 19-28), one pass over
// the lanes of a block (snmkernel.cpp). Reads the block's cur(), writes the working legs'
// w_i and eps_i of next(); the caller copies the failed legs'.
using SnmBlockKernel = void (*)(const SnmStepInput &input, BlockRows rows, std::size_t n);

// The kernel for `workingLegs` (1 to kMaxLegs) working legs built for `path`; with allLegs
// (SnmStepInput), one that may take the rows as compile-time constants.
SnmBlockKernel snmBlockKernel(int workingLegs, bool allLegs, KernelPath path);

} // namespace gaitlab
