# The command-line parser is a library of its own so that tests and the fuzzer reach it; the
# window parses its body options (bodyoptions) with it too.
add_library(gaitlab_cliparse STATIC
    bodyoptions.cpp bodyoptions.h
    cliarguments.cpp cliarguments.h
    clihelp.cpp clihelp.h
)
target_include_directories(gaitlab_cliparse PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(gaitlab_cliparse PUBLIC gaitlab_core Qt6::Core)
target_compile_definitions(gaitlab_cliparse PRIVATE GAITLAB_VERSION="${PROJECT_VERSION}")

qt_add_executable(gaitlab-cli
    clicommands.cpp clicommands.h
    climain.cpp
    cliprogress.cpp cliprogress.h
    clisweep.cpp
    csvtrace.cpp csvtrace.h
    cliwalk.cpp
)
target_link_libraries(gaitlab-cli PRIVATE gaitlab_cliparse gaitlab_core gaitlab_fileio Qt6::Core)
set_target_properties(gaitlab-cli PROPERTIES MACOSX_BUNDLE OFF WIN32_EXECUTABLE OFF)
install(TARGETS gaitlab-cli RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})

# The window (issue 4): the main window is a library so that the widget tests drive it too.
if(GAITLAB_BUILD_GUI)
    add_subdirectory(figures)
    add_library(gaitlab_window STATIC
        mainwindow.cpp mainwindow.h
    )
    target_include_directories(gaitlab_window PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
    target_link_libraries(gaitlab_window PUBLIC gaitlab_widgets gaitlab_figures Qt6::Widgets)
    target_compile_options(gaitlab_window PRIVATE -Wall -Wextra)
    target_compile_definitions(gaitlab_window PRIVATE GAITLAB_WINDOW_VERSION="${PROJECT_VERSION}")
    if(GAITLAB_PCH)
        target_precompile_headers(gaitlab_window REUSE_FROM gaitlab_widgets)
    endif()

    qt_add_executable(gaitlab
        main.cpp
        ../resources/gaitlab.qrc
    )
    set_target_properties(gaitlab PROPERTIES AUTORCC ON WIN32_EXECUTABLE ON MACOSX_BUNDLE OFF)
    target_compile_definitions(gaitlab PRIVATE PROJECT_VERSION="${PROJECT_VERSION}"
                                               GAITLAB_APP_ID="${GAITLAB_APP_ID}")
    target_link_libraries(gaitlab PRIVATE gaitlab_window gaitlab_widgets gaitlab_cliparse gaitlab_core
                                          Qt6::Widgets)
    if(GAITLAB_PCH)
        target_precompile_headers(gaitlab REUSE_FROM gaitlab_widgets)
    endif()
    install(TARGETS gaitlab RUNTIME DESTINATION ${CMAKE_INSTALL_BINDIR})
endif()
