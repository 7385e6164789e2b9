# Qt Test widget tests, run offscreen: one executable per view or panel.
# With GAITLAB_PCH they share one precompiled header of the Qt Test headers they include and
# those of the widget library (widgets/CMakeLists.txt), built as tests/CMakeLists.txt builds
# the GoogleTest one.
if(GAITLAB_PCH)
    file(CONFIGURE OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/pch.cpp CONTENT "// precompiled headers\n")
    add_library(gaitlab_widget_test_pch OBJECT ${CMAKE_CURRENT_BINARY_DIR}/pch.cpp)
    target_link_libraries(gaitlab_widget_test_pch PRIVATE
        gaitlab_widgets Qt6::Test Qt6::Widgets Qt6::Charts Qt6::Svg)
    get_target_property(widget_headers gaitlab_widgets PRECOMPILE_HEADERS)
    target_precompile_headers(gaitlab_widget_test_pch PRIVATE
        <QTest> <QSignalSpy> <QImageReader> <QSettings> <QSlider> <QTemporaryDir>
        <QXmlStreamReader>
        ${widget_headers})
    set_target_properties(gaitlab_widget_test_pch PROPERTIES AUTOMOC OFF)
endif()
function(gaitlab_widget_pch name)
    if(GAITLAB_PCH)
        target_precompile_headers(${name} REUSE_FROM gaitlab_widget_test_pch)
    endif()
endfunction()

function(gaitlab_widget_test name)
    add_executable(${name} ${ARGN} widgettesting.h)
    target_link_libraries(${name} PRIVATE gaitlab_widgets Qt6::Test Qt6::Widgets Qt6::Charts Qt6::Svg)
    gaitlab_widget_pch(${name})
    add_test(NAME ${name} COMMAND ${name})
    set_tests_properties(${name} PROPERTIES
        ENVIRONMENT QT_QPA_PLATFORM=offscreen
        LABELS widgets TIMEOUT 120)
endfunction()

gaitlab_widget_test(tst_histories tst_histories.cpp)
gaitlab_widget_test(tst_sweeppanel tst_sweeppanel.cpp)
gaitlab_widget_test(tst_simulation tst_simulation.cpp)
gaitlab_widget_test(tst_phasecircleview tst_phasecircleview.cpp)
gaitlab_widget_test(tst_limitcycleview tst_limitcycleview.cpp)
gaitlab_widget_test(tst_pulsechart tst_pulsechart.cpp)
gaitlab_widget_test(tst_hexapodview tst_hexapodview.cpp)
gaitlab_widget_test(tst_gaitdiagram tst_gaitdiagram.cpp)
gaitlab_widget_test(tst_parameterpanel tst_parameterpanel.cpp)
gaitlab_widget_test(tst_viewexporter tst_viewexporter.cpp)
gaitlab_widget_test(tst_bodies tst_bodies.cpp)

# The main window: sessions, the timer path, divergence.
gaitlab_widget_test(tst_mainwindow tst_mainwindow.cpp ${PROJECT_SOURCE_DIR}/resources/gaitlab.qrc)
target_link_libraries(tst_mainwindow PRIVATE gaitlab_window)
set_target_properties(tst_mainwindow PROPERTIES AUTORCC ON)

# Session files, presets and autosave (issues 4 and 6).
foreach(test tst_sessionfile tst_autosave)
    add_executable(${test} ${test}.cpp)
    target_link_libraries(${test} PRIVATE gaitlab_widgets Qt6::Test)
    gaitlab_widget_pch(${test})
    add_test(NAME ${test} COMMAND ${test})
    set_tests_properties(${test} PROPERTIES ENVIRONMENT QT_QPA_PLATFORM=offscreen LABELS widgets)
endforeach()
target_compile_definitions(tst_sessionfile PRIVATE
    GAITLAB_RESOURCES_DIR="${PROJECT_SOURCE_DIR}/resources")

# The thesis figures (issue 12): series of each figure, and a whole --figures run's files.
gaitlab_widget_test(tst_thesisfigures tst_thesisfigures.cpp ${PROJECT_SOURCE_DIR}/resources/gaitlab.qrc)
target_link_libraries(tst_thesisfigures PRIVATE gaitlab_figures gaitlab_window)
set_target_properties(tst_thesisfigures PROPERTIES AUTORCC ON)
set_tests_properties(tst_thesisfigures PROPERTIES TIMEOUT 300 COST 120)

# Issue 11: the window at any size, honest metrics, quiet CPU, the missing features.
gaitlab_widget_test(tst_window tst_window.cpp ${PROJECT_SOURCE_DIR}/resources/gaitlab.qrc)
target_link_libraries(tst_window PRIVATE gaitlab_window)
set_target_properties(tst_window PROPERTIES AUTORCC ON)

# The longest widget tests first under ctest -j (see COST in tests/app/CMakeLists.txt).
set_tests_properties(tst_window PROPERTIES COST 60)
set_tests_properties(tst_bodies tst_viewexporter tst_parameterpanel PROPERTIES COST 40)
set_tests_properties(tst_mainwindow PROPERTIES COST 60)
