# Tests of gaitlab-cli and its argument parser.
add_executable(test_cliarguments test_cliarguments.cpp)
target_link_libraries(test_cliarguments PRIVATE gaitlab_cliparse GTest::gtest GTest::gtest_main)
gtest_discover_tests(test_cliarguments DISCOVERY_TIMEOUT 60 PROPERTIES LABELS cli)

add_test(NAME cli_contract
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli_exit_codes.sh $<TARGET_FILE:gaitlab-cli>)
# COST: ctest -j starts the tests of higher cost first. A clean build folder has no timings of
# an earlier run, so the longest tests carry theirs (about their seconds under the sanitizers):
# started first, none of them runs alone at the end while the other core idles.
set_tests_properties(cli_contract PROPERTIES LABELS cli COST 40)

add_test(NAME cli_walk
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli_walk.sh $<TARGET_FILE:gaitlab-cli>)
set_tests_properties(cli_walk PROPERTIES LABELS cli COST 15)

# gaitlab-cli --help, COMMAND --help and --version (issue 13).
add_executable(test_clihelp test_clihelp.cpp)
target_link_libraries(test_clihelp PRIVATE gaitlab_cliparse GTest::gtest GTest::gtest_main)
target_compile_definitions(test_clihelp PRIVATE GAITLAB_VERSION="${PROJECT_VERSION}")
gtest_discover_tests(test_clihelp DISCOVERY_TIMEOUT 60 PROPERTIES LABELS cli)

add_test(NAME cli_hardening
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/cli_hardening.sh $<TARGET_FILE:gaitlab-cli>)
set_tests_properties(cli_hardening PROPERTIES LABELS cli COST 20)

if(GAITLAB_BUILD_GUI)
    add_test(NAME gui_commandline
             COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/gui_commandline.sh $<TARGET_FILE:gaitlab>)
    set_tests_properties(gui_commandline PROPERTIES LABELS widgets TIMEOUT 120 COST 60)
endif()

if(GAITLAB_BUILD_GUI)
    # gaitlab --figures (issue 12): a subset into a temporary folder; tst_thesisfigures runs all.
    add_test(NAME gui_figures
             COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/gui_figures.sh $<TARGET_FILE:gaitlab>)
    set_tests_properties(gui_figures PROPERTIES LABELS widgets TIMEOUT 180 COST 60)
endif()
