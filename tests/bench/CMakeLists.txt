# Benchmarks: built, not run by CTest.
find_package(benchmark REQUIRED)
add_executable(bench_learnerstep bench_learnerstep.cpp)
target_link_libraries(bench_learnerstep PRIVATE gaitlab_core benchmark::benchmark)
add_executable(bench_kernels bench_kernels.cpp)
target_link_libraries(bench_kernels PRIVATE gaitlab_core benchmark::benchmark)
