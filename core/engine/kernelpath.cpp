#include "kernelpath.h"

#include <atomic>
#include <initializer_list>

#include "lanekernel.h"

namespace gaitlab {

namespace {

#if defined(GAITLAB_TARGET_PATHS)
bool cpuHasAvx2()
{
    __builtin_cpu_init();
    return __builtin_cpu_supports("avx2") && __builtin_cpu_supports("bmi2") &&
           __builtin_cpu_supports("fma");
}
#endif

std::atomic<KernelPath> &chosenPath()
{
    static std::atomic<KernelPath> path{bestKernelPath()};
    return path;
}

} // namespace

bool kernelPathSupported(KernelPath path)
{
    switch (path) {
    case KernelPath::Portable:
        return true;
#if defined(GAITLAB_TARGET_PATHS)
    case KernelPath::Avx2:
#if defined(GAITLAB_AVX2_KERNELS)
        return cpuHasAvx2();
#else
        return false;
#endif
    case KernelPath::Avx512:
        __builtin_cpu_init();
        return cpuHasAvx2() && __builtin_cpu_supports("avx512f") &&
               __builtin_cpu_supports("avx512bw") && __builtin_cpu_supports("avx512cd") &&
               __builtin_cpu_supports("avx512dq") && __builtin_cpu_supports("avx512vl");
#endif
    default:
        return false;
    }
}

KernelPath bestKernelPath()
{
    for (KernelPath path : {KernelPath::Avx512, KernelPath::Avx2})
        if (kernelPathSupported(path))
            return path;
    return KernelPath::Portable;
}

KernelPath kernelPath()
{
    return chosenPath().load(std::memory_order_relaxed);
}

void setKernelPath(KernelPath path)
{
    chosenPath().store(kernelPathSupported(path) ? path : KernelPath::Portable,
                       std::memory_order_relaxed);
}

const char *kernelPathName(KernelPath path)
{
    switch (path) {
    case KernelPath::Avx2:
        return "avx2";
    case KernelPath::Avx512:
        return "avx512";
    default:
        return "portable";
    }
}

} // namespace gaitlab
