# The learners and the robot: Eigen and Box2D only, no Qt. One folder per part:
#   math/     the CPG and the shared functions; nothing here knows about legs
#   body/     the leg layout and the gait family: the only place that knows the topology
#   engine/   the batch engine (lanes, blocks, threads) and the two learners' kernels
#   readout/  gait measurement, sweeps, traces
#   robot/    the Box2D robot, its gait driver and the stable-gait search (the Box2D user)
# and at the top the facade the views and the CLI use: Learner, LearnerState, Settings.
add_library(gaitlab_core STATIC
    learner.cpp learner.h
    learnerstate.h
    settings.cpp settings.h
    math/circular.h
    math/constants.h
    math/fastexp.h
    math/lanekernel.h
    math/lanepack.h
    math/matsuoka.cpp math/matsuoka.h
    math/seededrandom.h
    math/specialnorm.cpp math/specialnorm.h
    math/vicinity.h
    body/gaitspec.cpp body/gaitspec.h
    body/leglayout.cpp body/leglayout.h
    engine/batchrunner.cpp engine/batchrunner.h
    engine/blockrows.h
    engine/finitecheck.cpp engine/finitecheck.h
    engine/kernelpath.cpp engine/kernelpath.h
    engine/lanebuffer.h
    engine/learnerbatch.cpp engine/learnerbatch.h
    engine/plm/cycleweights.h
    engine/plm/phaseestimator.h
    engine/plm/phaselearnerbatch.cpp engine/plm/phaselearnerbatch.h
    engine/plm/phaseweights.h
    engine/plm/plmkernel.cpp engine/plm/plmkernel.h
    engine/plm/plmkernelavx512.cpp
    engine/plm/plmlanes.h
    engine/plm/signalphaseestimator.cpp engine/plm/signalphaseestimator.h
    engine/plm/trainingsignal.h
    engine/snm/snmkernel.cpp engine/snm/snmkernel.h
    engine/snm/snmkernelavx512.cpp
    engine/snm/snmlanes.h
    engine/snm/specialnormlearnerbatch.cpp engine/snm/specialnormlearnerbatch.h
    readout/gaitprobe.cpp readout/gaitprobe.h
    readout/gaitreadout.cpp readout/gaitreadout.h
    readout/gaitsweep.cpp readout/gaitsweep.h
    readout/perioddetector.cpp readout/perioddetector.h
    readout/principalplane.cpp readout/principalplane.h
    readout/statecsv.cpp readout/statecsv.h
    robot/gaitadaptation.cpp robot/gaitadaptation.h
    robot/gaitdriver.cpp robot/gaitdriver.h
    robot/hexapoddraw.h
    robot/hexapodwalk.cpp robot/hexapodwalk.h
    robot/hexapodworld.cpp robot/hexapodworld.h
    robot/supportpolygon.cpp robot/supportpolygon.h
)
target_include_directories(gaitlab_core PUBLIC
    ${CMAKE_CURRENT_SOURCE_DIR}
    ${CMAKE_CURRENT_SOURCE_DIR}/math
    ${CMAKE_CURRENT_SOURCE_DIR}/body
    ${CMAKE_CURRENT_SOURCE_DIR}/engine
    ${CMAKE_CURRENT_SOURCE_DIR}/engine/plm
    ${CMAKE_CURRENT_SOURCE_DIR}/engine/snm
    ${CMAKE_CURRENT_SOURCE_DIR}/readout
    ${CMAKE_CURRENT_SOURCE_DIR}/robot
)
target_link_libraries(gaitlab_core PUBLIC Eigen3::Eigen)
# Box2D stays inside robot/: its headers name only forward-declared b2 types.
target_link_libraries(gaitlab_core PRIVATE box2d::box2d)
find_package(Threads REQUIRED)
target_link_libraries(gaitlab_core PUBLIC Threads::Threads)
# The same bits everywhere: no fused multiply-add contraction, no fast-math. PUBLIC: the
# inline kernels (clip, the circular difference, deterministicExp) are compiled by every
# target that includes them.
target_compile_options(gaitlab_core PUBLIC -ffp-contract=off)
target_compile_options(gaitlab_core PRIVATE -Wall -Wextra)
# The lane kernels are built for x86-64-v4 (AVX-512), x86-64-v3 (AVX2) and the baseline, and
# the loader picks the best the CPU has (GCC target_clones, see GAITLAB_LANE_KERNEL). Without
# contraction every variant computes the same IEEE operations, so this changes speed only,
# never a bit. No -march for the whole library: Eigen's fixed-size types would then be aligned
# differently here than in the code that includes them.
# -fno-math-errno lets sqrt vectorise and -fno-trapping-math lets the branches of clip() and
# g() become vector selects; both concern errno and FP exception flags, never a result.
target_compile_options(gaitlab_core PRIVATE -fno-math-errno -fno-trapping-math)
option(GAITLAB_MULTIVERSION "Build x86-64-v3/v4 clones of the lane kernels (GCC, x86-64)" ON)
# Off only in the sanitizer stage of CI (setup.sh): see GAITLAB_NO_AVX2_KERNELS.
option(GAITLAB_AVX2_KERNELS "Build the AVX2 path of the fused kernels (with GAITLAB_MULTIVERSION)" ON)
if(GAITLAB_MULTIVERSION)
    target_compile_definitions(gaitlab_core PRIVATE GAITLAB_MULTIVERSION)
    if(NOT GAITLAB_AVX2_KERNELS)
        target_compile_definitions(gaitlab_core PRIVATE GAITLAB_NO_AVX2_KERNELS)
    endif()
    # The AVX-512 lane loops are built for x86-64-v4 as whole files: GCC 12 vectorises the
    # comparisons of eight-lane packs only there, not in a target("...") function. They export
    # nothing but their entry points, which run only on a CPU with AVX-512 (kernelpath.h);
    # tests/core/avx512_symbols.sh keeps it so.
    if(CMAKE_CXX_COMPILER_ID STREQUAL "GNU" AND CMAKE_SYSTEM_PROCESSOR MATCHES "x86_64|AMD64")
        set(avx512Options -march=x86-64-v4)
        # Not instrumented in a sanitizer build. AddressSanitizer checks each 64-byte pack
        # access with a library call (__asan_loadN/__asan_storeN), a hundred per eight lanes:
        # these loops then ran 150x slower and the figure tests timed out. UBSan checks only
        # their scalar tail lanes and array indices, and took the SNM file's compile from 15 s
        # to two minutes of a 20-minute CI. The same equations and rows are checked by both
        # sanitizers in the portable kernels, and test_kernelpaths compares the two paths bit
        # for bit in that build too.
        if(GAITLAB_SANITIZE)
            list(APPEND avx512Options -fno-sanitize=all)
        endif()
        set_source_files_properties(engine/plm/plmkernelavx512.cpp engine/snm/snmkernelavx512.cpp
            PROPERTIES COMPILE_OPTIONS "${avx512Options}")
        set(GAITLAB_AVX512_KERNELS ON PARENT_SCOPE)
    endif()
endif()
set_target_properties(gaitlab_core PROPERTIES POSITION_INDEPENDENT_CODE ON)
