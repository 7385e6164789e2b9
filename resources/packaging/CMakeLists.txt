# GaitLab installed like a Linux desktop program (issue 13): the desktop entry, the AppStream
# metainfo, the hicolor icon, the man pages and bash completion made from --help, and the .deb.
# The programs themselves are installed by app/CMakeLists.txt; the presets and the icon they
# use are built into the executables, so nothing is looked up at run time.

set(GAITLAB_HOMEPAGE "https://github.com/gaitlab/gaitlab" CACHE STRING
    "Home page in the AppStream metainfo and the .deb")
set(GAITLAB_SCREENSHOT_URL
    "${GAITLAB_HOMEPAGE}/raw/main/resources/screenshots/gaitlab-transition.png" CACHE STRING
    "The README screenshot as the AppStream metainfo shows it (must be https)")
set(GAITLAB_MAINTAINER "GaitLab maintainers <gaitlab@users.noreply.github.com>" CACHE STRING
    "Maintainer field of the .deb")
set(GAITLAB_RELEASE_DATE "2026-12-13") # of PROJECT_VERSION, for the metainfo's release entry

find_program(GZIP_EXECUTABLE gzip REQUIRED)
set(icons ${PROJECT_SOURCE_DIR}/resources/icons)
set(icon_sizes 16 22 24 32 48 64 128 256) # as resources/icons/render.sh renders them
set(man ${CMAKE_CURRENT_BINARY_DIR}/man)
set(generated "")

# gaitlab_man_page(TARGET NAME SUMMARY [SUBCOMMANDS] SEE_ALSO...): NAME.1.gz from TARGET --help.
function(gaitlab_man_page target name summary)
    cmake_parse_arguments(PARSE_ARGV 3 page "SUBCOMMANDS" "" "SEE_ALSO")
    add_custom_command(
        OUTPUT ${man}/${name}.1.gz
        COMMAND ${CMAKE_COMMAND} -E make_directory ${man}
        COMMAND ${CMAKE_COMMAND} -DPROGRAM=$<TARGET_FILE:${target}> -DNAME=${name}
                "-DSUMMARY=${summary}" -DVERSION=${PROJECT_VERSION}
                -DSUBCOMMANDS=${page_SUBCOMMANDS} "-DSEE_ALSO=${page_SEE_ALSO}"
                -DOUTPUT=${man}/${name}.1 -P ${CMAKE_CURRENT_SOURCE_DIR}/manpage.cmake
        COMMAND ${GZIP_EXECUTABLE} -9 -n -k -f ${man}/${name}.1
        DEPENDS ${target} manpage.cmake helptext.cmake
        COMMENT "Man page ${name}(1) from ${name} --help"
        VERBATIM)
    install(FILES ${man}/${name}.1.gz DESTINATION ${CMAKE_INSTALL_MANDIR}/man1)
endfunction()

if(GAITLAB_BUILD_GUI)
    set(cli_see_also "gaitlab(1)")
endif()
gaitlab_man_page(gaitlab-cli gaitlab-cli "run the GaitLab gait learners headless"
                 SUBCOMMANDS SEE_ALSO ${cli_see_also})
list(APPEND generated ${man}/gaitlab-cli.1.gz)

add_custom_command(
    OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/gaitlab-cli.bash
    COMMAND ${CMAKE_COMMAND} -DPROGRAM=$<TARGET_FILE:gaitlab-cli>
            -DOUTPUT=${CMAKE_CURRENT_BINARY_DIR}/gaitlab-cli.bash
            -P ${CMAKE_CURRENT_SOURCE_DIR}/bashcompletion.cmake
    DEPENDS gaitlab-cli bashcompletion.cmake helptext.cmake
    COMMENT "Bash completion of gaitlab-cli from its --help"
    VERBATIM)
list(APPEND generated ${CMAKE_CURRENT_BINARY_DIR}/gaitlab-cli.bash)
install(FILES ${CMAKE_CURRENT_BINARY_DIR}/gaitlab-cli.bash
        DESTINATION ${CMAKE_INSTALL_DATADIR}/bash-completion/completions RENAME gaitlab-cli)

if(GAITLAB_BUILD_GUI)
    gaitlab_man_page(gaitlab gaitlab "self-organizing gait generation for hexapods"
                     SEE_ALSO "gaitlab-cli(1)")
    list(APPEND generated ${man}/gaitlab.1.gz)

    configure_file(gaitlab.desktop.in ${GAITLAB_APP_ID}.desktop @ONLY)
    configure_file(gaitlab.metainfo.xml.in ${GAITLAB_APP_ID}.metainfo.xml @ONLY)
    install(FILES ${CMAKE_CURRENT_BINARY_DIR}/${GAITLAB_APP_ID}.desktop
            DESTINATION ${CMAKE_INSTALL_DATADIR}/applications)
    install(FILES ${CMAKE_CURRENT_BINARY_DIR}/${GAITLAB_APP_ID}.metainfo.xml
            DESTINATION ${CMAKE_INSTALL_DATADIR}/metainfo)
    install(FILES ${icons}/gaitlab.svg
            DESTINATION ${CMAKE_INSTALL_DATADIR}/icons/hicolor/scalable/apps
            RENAME ${GAITLAB_APP_ID}.svg)
    foreach(size IN LISTS icon_sizes)
        install(FILES ${icons}/gaitlab-${size}.png
                DESTINATION ${CMAKE_INSTALL_DATADIR}/icons/hicolor/${size}x${size}/apps
                RENAME ${GAITLAB_APP_ID}.png)
    endforeach()
    # The presets are built into gaitlab (File > Presets); these copies are for File > Open.
    install(DIRECTORY ${PROJECT_SOURCE_DIR}/resources/presets/
            DESTINATION ${CMAKE_INSTALL_DATADIR}/gaitlab/presets FILES_MATCHING PATTERN "*.gaitlab")
endif()
install(FILES ${PROJECT_SOURCE_DIR}/README.md DESTINATION ${CMAKE_INSTALL_DATADIR}/doc/gaitlab)

add_custom_target(gaitlab_docs ALL DEPENDS ${generated})

# cpack -G DEB (from the build folder): the runtime libraries found by dpkg-shlibdeps, plus the
# Qt platform plugins the window needs but does not link (Debian only recommends them).
set(CPACK_PACKAGE_NAME gaitlab)
set(CPACK_PACKAGE_VENDOR GaitLab)
set(CPACK_PACKAGE_CONTACT "${GAITLAB_MAINTAINER}")
set(CPACK_PACKAGE_DESCRIPTION_SUMMARY "desktop lab for self-organizing hexapod gait learners")
# The long description in lines of Debian's width.
string(JOIN "\n" CPACK_PACKAGE_DESCRIPTION
    "GaitLab embeds a Matsuoka oscillator (a central pattern generator) and two"
    "learners, the special-norm method and the phase-learning method, that teach"
    "six leg neurons of a hexapod to fire in the order of a gait. The window shows"
    "them learning and a simulated hexapod walking with the learned gait, and"
    "exports figures and data; gaitlab-cli runs the same learners headless.")
set(CPACK_PACKAGE_HOMEPAGE_URL "${GAITLAB_HOMEPAGE}")
set(CPACK_GENERATOR DEB)
set(CPACK_PACKAGING_INSTALL_PREFIX /usr)
set(CPACK_STRIP_FILES ON)
set(CPACK_DEBIAN_FILE_NAME DEB-DEFAULT)
set(CPACK_DEBIAN_PACKAGE_SECTION science)
set(CPACK_DEBIAN_PACKAGE_SHLIBDEPS ON)
if(GAITLAB_BUILD_GUI)
    set(CPACK_DEBIAN_PACKAGE_DEPENDS qt6-qpa-plugins)
endif()
include(CPack)
