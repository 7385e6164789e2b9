find_package(GTest REQUIRED)
include(GoogleTest)

# With GAITLAB_PCH the GoogleTest tests of the core share one precompiled header of
# GoogleTest and Eigen. An object library of one empty source builds it, with the usage
# requirements of the tests (a precompiled header is only used with the flags it was made with)
# and without waiting for the libraries to be linked, as a test would.
if(GAITLAB_PCH)
    file(CONFIGURE OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/pch.cpp CONTENT "// precompiled headers\n")
    add_library(gaitlab_core_test_pch OBJECT ${CMAKE_CURRENT_BINARY_DIR}/pch.cpp)
    target_link_libraries(gaitlab_core_test_pch PRIVATE gaitlab_core GTest::gtest GTest::gtest_main)
    target_compile_options(gaitlab_core_test_pch PRIVATE -ffp-contract=off)
    target_precompile_headers(gaitlab_core_test_pch PRIVATE <gtest/gtest.h> <Eigen/Dense>)
    set_target_properties(gaitlab_core_test_pch PROPERTIES AUTOMOC OFF)
endif()

# gaitlab_core_test(NAME source...) adds a GoogleTest executable linked to the core and
# registers each of its tests with CTest.
function(gaitlab_core_test name)
    add_executable(${name} ${ARGN})
    target_link_libraries(${name} PRIVATE gaitlab_core GTest::gtest GTest::gtest_main)
    target_compile_options(${name} PRIVATE -ffp-contract=off)
    if(GAITLAB_PCH)
        target_precompile_headers(${name} REUSE_FROM gaitlab_core_test_pch)
    endif()
    gtest_discover_tests(${name} DISCOVERY_TIMEOUT 60 PROPERTIES LABELS core)
endfunction()

add_subdirectory(core)
add_subdirectory(widgets/fileio)
add_subdirectory(app)
if(GAITLAB_BUILD_GUI)
    add_subdirectory(widgets)
endif()
if(GAITLAB_BUILD_BENCH)
    add_subdirectory(bench)
endif()
add_subdirectory(fuzz)
add_subdirectory(install)

add_test(NAME format_check COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/check_format.sh ${PROJECT_SOURCE_DIR})
set_tests_properties(format_check PROPERTIES LABELS style)
