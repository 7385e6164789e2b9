# libFuzzer targets (GAITLAB_FUZZ=ON with clang) for the two parsers of outside input: session
# and preset files, and the command line. Each target checks properties beyond "no crash"
# (see its source). Without GAITLAB_FUZZ the same targets get a main() that replays the seed
# corpus, where every input that once crashed is kept, so ctest and the sanitizer build
# re-check them.
if(GAITLAB_FUZZ AND NOT CMAKE_CXX_COMPILER_ID MATCHES "Clang")
    message(FATAL_ERROR "GAITLAB_FUZZ needs clang: configure with CC=clang CXX=clang++")
endif()

set(GAITLAB_FUZZ_RUNS 20000 CACHE STRING "Executions of each fuzz target in ctest")

if(GAITLAB_FUZZ)
    # Coverage feedback from the libraries the parsers live in (parseDphi, validate, the CLI).
    target_compile_options(gaitlab_core PRIVATE -fsanitize=fuzzer-no-link)
    target_compile_options(gaitlab_cliparse PRIVATE -fsanitize=fuzzer-no-link)
endif()

function(gaitlab_fuzz_target name)
    add_executable(${name} ${ARGN})
    target_compile_options(${name} PRIVATE -Wall -Wextra)
    if(GAITLAB_FUZZ)
        target_compile_options(${name} PRIVATE -fsanitize=fuzzer)
        target_link_options(${name} PRIVATE -fsanitize=fuzzer)
        # A short fixed run for CI; new inputs go to the build folder, never the source tree.
        file(MAKE_DIRECTORY ${CMAKE_CURRENT_BINARY_DIR}/corpus/${name}
                            ${CMAKE_CURRENT_BINARY_DIR}/artifacts)
        add_test(NAME ${name}_run
                 COMMAND ${name} -runs=${GAITLAB_FUZZ_RUNS} -max_len=8192
                         -dict=${CMAKE_CURRENT_SOURCE_DIR}/${name}.dict
                         -artifact_prefix=${CMAKE_CURRENT_BINARY_DIR}/artifacts/${name}-
                         ${CMAKE_CURRENT_BINARY_DIR}/corpus/${name}
                         ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${name})
        set_tests_properties(${name}_run PROPERTIES LABELS fuzz)
    else()
        target_sources(${name} PRIVATE fuzzreplay.cpp)
        add_test(NAME ${name}_corpus
                 COMMAND ${name} ${CMAKE_CURRENT_SOURCE_DIR}/corpus/${name})
        set_tests_properties(${name}_corpus PROPERTIES LABELS fuzz)
    endif()
endfunction()

# The session parser is built from its source here so that it needs neither the GUI
# libraries nor GAITLAB_BUILD_GUI.
gaitlab_fuzz_target(fuzz_sessionfile
    fuzz_sessionfile.cpp
    ${PROJECT_SOURCE_DIR}/widgets/sessionfile.cpp ${PROJECT_SOURCE_DIR}/widgets/sessionfile.h
)
target_include_directories(fuzz_sessionfile PRIVATE ${PROJECT_SOURCE_DIR}/widgets)
target_link_libraries(fuzz_sessionfile PRIVATE gaitlab_core gaitlab_fileio Qt6::Core)

gaitlab_fuzz_target(fuzz_cliarguments fuzz_cliarguments.cpp)
target_link_libraries(fuzz_cliarguments PRIVATE gaitlab_cliparse gaitlab_core Qt6::Core)
