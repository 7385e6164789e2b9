# The shared save path (issue 10): devices refused, full disks and failed commits reported.
add_executable(test_atomicfile test_atomicfile.cpp)
target_link_libraries(test_atomicfile PRIVATE gaitlab_fileio GTest::gtest GTest::gtest_main)
gtest_discover_tests(test_atomicfile DISCOVERY_TIMEOUT 60 PROPERTIES LABELS fileio)
