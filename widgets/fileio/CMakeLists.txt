# The one save path of the CLI and the window (issue 10): Qt Core only, so gaitlab-cli links it.
add_library(gaitlab_fileio STATIC
    atomicfile.cpp atomicfile.h
)
target_include_directories(gaitlab_fileio PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(gaitlab_fileio PUBLIC Qt6::Core)
target_compile_options(gaitlab_fileio PRIVATE -Wall -Wextra)
