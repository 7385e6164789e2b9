cmake_minimum_required(VERSION 3.21)
project(GaitLab VERSION 0.1.0 LANGUAGES CXX
        DESCRIPTION "Desktop lab for self-organizing hexapod gait learners")
include(GNUInstallDirs)

set(CMAKE_CXX_STANDARD 17)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
    set(CMAKE_BUILD_TYPE Release CACHE STRING "Build type" FORCE)
endif()

option(GAITLAB_BUILD_GUI "Build the Qt window and the widget tests" ON)
option(GAITLAB_SANITIZE "Build with AddressSanitizer and UndefinedBehaviorSanitizer" OFF)
option(GAITLAB_FUZZ "Build the libFuzzer targets (needs clang)" OFF)
option(GAITLAB_BUILD_BENCH "Build the benchmarks (tests/bench)" ON)
# Qt, GoogleTest and Eigen parsed once per kind of target instead of once per source file: the
# widget library (reused by the window, the figures and gaitlab), the widget tests and the
# GoogleTest tests of the core. Only headers from outside the project are precompiled.
option(GAITLAB_PCH "Precompile the Qt, GoogleTest and Eigen headers" ON)
# The reverse-DNS id of the desktop entry, the icon and the AppStream metainfo.
set(GAITLAB_APP_ID "io.github.gaitlab.gaitlab" CACHE STRING "Desktop application id")

if(GAITLAB_SANITIZE)
    add_compile_options(-fsanitize=address,undefined -fno-omit-frame-pointer
                        -fno-sanitize-recover=undefined)
    add_link_options(-fsanitize=address,undefined)
endif()

find_package(Eigen3 3.4 REQUIRED NO_MODULE)
find_package(box2d REQUIRED)
find_package(Qt6 REQUIRED COMPONENTS Core)
if(GAITLAB_BUILD_GUI)
    find_package(Qt6 REQUIRED COMPONENTS Widgets Charts Svg Test)
endif()
qt_standard_project_setup()

enable_testing()

add_subdirectory(core)
add_subdirectory(widgets/fileio) # Qt Core only: the CLI links it without the GUI
if(GAITLAB_BUILD_GUI)
    add_subdirectory(widgets)
endif()
add_subdirectory(app)
add_subdirectory(resources/packaging)
add_subdirectory(tests)
