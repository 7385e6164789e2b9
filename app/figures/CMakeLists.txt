# The thesis figures (issue 12): every results figure and Table 6, built from the window's
# views; used by `gaitlab --figures` and File > Export thesis figures.
add_library(gaitlab_figures STATIC
    figurechart.cpp figurechart.h
    figurepage.cpp figurepage.h
    framesnapshot.cpp framesnapshot.h
    planeprojection.h
    thesisfigures.cpp thesisfigures.h
    thesistable.cpp thesistable.h
)
target_include_directories(gaitlab_figures PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(gaitlab_figures PUBLIC gaitlab_widgets gaitlab_core gaitlab_fileio
                      Qt6::Widgets Qt6::Charts Qt6::Svg)
target_compile_options(gaitlab_figures PRIVATE -Wall -Wextra)
if(GAITLAB_PCH)
    target_precompile_headers(gaitlab_figures REUSE_FROM gaitlab_widgets)
endif()
