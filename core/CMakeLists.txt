# The learners and the hexapod: Eigen and Box2D only, no Qt.
add_library(gaitlab_core STATIC
    batchrunner.cpp batchrunner.h
    circular.h
    cycleweights.cpp
    fastexp.h
    gaitdriver.cpp gaitdriver.h
    gaitprobe.cpp gaitprobe.h
    gaitreadout.cpp gaitreadout.h
    gaitsweep.cpp gaitsweep.h
    hexapoddraw.h
    hexapodwalk.cpp hexapodwalk.h
    hexapodworld.cpp hexapodworld.h
    lanebuffer.h
    learner.cpp learner.h
    learnerbatch.cpp learnerbatch.h
    learnerstate.h
    legs.cpp legs.h
    matsuoka.cpp matsuoka.h
    perioddetector.cpp perioddetector.h
    phaseestimator.h
    phaselearnerbatch.cpp phaselearnerbatch.h
    phaseweights.cpp
    seededrandom.h
    settings.cpp settings.h
    specialnorm.cpp specialnorm.h
    specialnormlearnerbatch.cpp specialnormlearnerbatch.h
    statecsv.cpp statecsv.h
    supportpolygon.cpp supportpolygon.h
    trainingsignal.cpp
    vicinity.h
)
target_include_directories(gaitlab_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(gaitlab_core PUBLIC Eigen3::Eigen box2d::box2d)
find_package(Threads REQUIRED)
target_link_libraries(gaitlab_core PUBLIC Threads::Threads)
# The same bits everywhere: no fused multiply-add contraction, no fast-math.
target_compile_options(gaitlab_core PRIVATE -Wall -Wextra -ffp-contract=off)
# The lane kernels are built for x86-64-v4 (AVX-512), x86-64-v3 (AVX2) and the baseline, and
# the loader picks the best the CPU has (GCC target_clones, see GAITLAB_LANE_KERNEL). Without
# contraction every variant computes the same IEEE operations, so this changes speed only,
# never a bit. No -march for the whole library: Eigen's fixed-size types would then be aligned
# differently here than in the code that includes them.
# -fno-math-errno lets sqrt vectorise and -fno-trapping-math lets the branches of clip() and
# g() become vector selects; both concern errno and FP exception flags, never a result.
target_compile_options(gaitlab_core PRIVATE -fno-math-errno -fno-trapping-math)
option(GAITLAB_MULTIVERSION "Build x86-64-v3/v4 clones of the lane kernels (GCC, x86-64)" ON)
if(GAITLAB_MULTIVERSION)
    target_compile_definitions(gaitlab_core PRIVATE GAITLAB_MULTIVERSION)
endif()
set_target_properties(gaitlab_core PROPERTIES POSITION_INDEPENDENT_CODE ON)
