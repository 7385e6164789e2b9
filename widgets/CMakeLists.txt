# Qt views and panels (issue 4): each view its own class, reading a Simulation.
add_library(gaitlab_widgets STATIC
    animationrecorder.cpp animationrecorder.h
    autosave.cpp autosave.h
    chartstyle.h
    chartview.cpp chartview.h
    decimatedhistory.h
    gaitdiagram.cpp gaitdiagram.h
    gaitplanepicker.cpp gaitplanepicker.h
    bodypanel.cpp bodypanel.h
    sweepheatmap.cpp sweepheatmap.h
    gifwriter.cpp gifwriter.h
    hexapodview.cpp hexapodview.h
    legpalette.h
    limitcycleview.cpp limitcycleview.h
    messagebanner.cpp messagebanner.h
    metricspanel.cpp metricspanel.h
    parameterpanel.cpp parameterpanel.h
    phasecircleview.cpp phasecircleview.h
    phasespeedchart.cpp phasespeedchart.h
    pulsechart.cpp pulsechart.h
    pulsepeakchart.cpp pulsepeakchart.h
    ringbuffer.h
    sessionfile.cpp sessionfile.h
    simulation.cpp simulation.h
    sweeppanel.cpp sweeppanel.h
    tracecsv.cpp tracecsv.h
    viewexporter.cpp viewexporter.h
)
target_include_directories(gaitlab_widgets PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
find_package(GIF 5 REQUIRED)
target_link_libraries(gaitlab_widgets PUBLIC gaitlab_core gaitlab_fileio Qt6::Widgets Qt6::Charts Qt6::Svg
                      PRIVATE GIF::GIF)
target_compile_options(gaitlab_widgets PRIVATE -Wall -Wextra)
if(GAITLAB_PCH)
    # The headers from outside the project that several of the views, the window and the
    # figures include (not whole modules: a bigger header costs more to load than it saves).
    # Reused by gaitlab_window, gaitlab_figures and gaitlab (app/), built with the same flags.
    target_precompile_headers(gaitlab_widgets PRIVATE
        <QApplication> <QChart> <QChartView> <QCheckBox> <QComboBox> <QDir> <QDoubleSpinBox>
        <QElapsedTimer> <QFile> <QFileDialog> <QFileInfo> <QFormLayout> <QGridLayout> <QGroupBox>
        <QHBoxLayout> <QImage> <QLabel> <QLegendMarker> <QLineEdit> <QLineSeries> <QMessageBox>
        <QMouseEvent> <QPainter> <QPainterPath> <QPointer> <QProgressBar> <QPushButton>
        <QRegularExpression> <QScatterSeries> <QStandardPaths> <QTimer> <QToolButton> <QValueAxis>
        <QVBoxLayout> <QWidget>
        <Eigen/Dense> <algorithm> <array> <cmath> <functional> <memory> <optional> <string>
        <vector>)
endif()
