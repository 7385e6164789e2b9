# The learners and the hexapod: Eigen and Box2D only, no Qt.
add_library(gaitlab_core STATIC
    circular.h
    cycleweights.cpp
    fastexp.h
    gaitdriver.cpp gaitdriver.h
    gaitreadout.cpp gaitreadout.h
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
    statecsv.cpp statecsv.h
    supportpolygon.cpp supportpolygon.h
    specialnorm.cpp specialnorm.h
    specialnormlearnerbatch.cpp specialnormlearnerbatch.h
    trainingsignal.cpp
    vicinity.h
)
target_include_directories(gaitlab_core PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(gaitlab_core PUBLIC Eigen3::Eigen box2d::box2d)
# The same bits everywhere: no fused multiply-add contraction, no fast-math.
target_compile_options(gaitlab_core PRIVATE -Wall -Wextra -ffp-contract=off)
set_target_properties(gaitlab_core PROPERTIES POSITION_INDEPENDENT_CODE ON)
