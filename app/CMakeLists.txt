# The command-line parser is a library of its own so that tests and the fuzzer reach it.
add_library(gaitlab_cliparse STATIC
    cliarguments.cpp cliarguments.h
)
target_include_directories(gaitlab_cliparse PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(gaitlab_cliparse PUBLIC gaitlab_core Qt6::Core)

qt_add_executable(gaitlab-cli
    clicommands.cpp clicommands.h
    climain.cpp
    clisweep.cpp
    cliwalk.cpp
)
target_link_libraries(gaitlab-cli PRIVATE gaitlab_cliparse gaitlab_core Qt6::Core)
set_target_properties(gaitlab-cli PROPERTIES MACOSX_BUNDLE OFF WIN32_EXECUTABLE OFF)
