# Installing GaitLab (issue 13): from the existing build into a temporary prefix, and as a .deb.
# Both read the build folder only, so they never rebuild the project.
add_test(NAME install_layout
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/install_check.sh ${PROJECT_BINARY_DIR}
                 ${PROJECT_SOURCE_DIR} ${GAITLAB_APP_ID} ${PROJECT_VERSION} $<IF:$<BOOL:${GAITLAB_BUILD_GUI}>,ON,OFF>)
set_tests_properties(install_layout PROPERTIES LABELS install TIMEOUT 120 COST 10)

add_test(NAME install_deb
         COMMAND bash ${CMAKE_CURRENT_SOURCE_DIR}/deb_check.sh ${PROJECT_BINARY_DIR}
                 ${GAITLAB_APP_ID} $<IF:$<BOOL:${GAITLAB_BUILD_GUI}>,ON,OFF>)
set_tests_properties(install_deb PROPERTIES LABELS install TIMEOUT 300 SKIP_RETURN_CODE 77
                                             COST 15)
