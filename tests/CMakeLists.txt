find_package(GTest REQUIRED)
include(GoogleTest)

# gaitlab_core_test(NAME source...) adds a GoogleTest executable linked to the core and
# registers each of its tests with CTest.
function(gaitlab_core_test name)
    add_executable(${name} ${ARGN})
    target_link_libraries(${name} PRIVATE gaitlab_core GTest::gtest GTest::gtest_main)
    target_compile_options(${name} PRIVATE -ffp-contract=off)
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
