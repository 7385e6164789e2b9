#pragma once

// Which build of the fused learner kernels runs. Every path is the same C++ compiled for a
// different instruction set; without floating-point contraction each computes the same IEEE
// operations, so they give the same bits (tests/core/test_kernelpaths.cpp compares them).
// The best one the CPU has is chosen at start-up; a CPU without AVX-512 runs the others.

namespace gaitlab {

enum class KernelPath
{
    Portable, // the baseline instruction set of the build
    Avx2,     // x86-64-v3
    Avx512,   // x86-64-v4
};

// Whether this build has the path and this CPU can run it.
bool kernelPathSupported(KernelPath path);
// The best supported path.
KernelPath bestKernelPath();
// The path the learners use; bestKernelPath() unless a test chose another.
KernelPath kernelPath();
// For tests and benchmarks: an unsupported path falls back to Portable.
void setKernelPath(KernelPath path);
const char *kernelPathName(KernelPath path);

} // namespace gaitlab
