# SPDX-License-Identifier: GPL-3.0-or-later
# The configure-time rule that the engine never links QtGui or QtWidgets, checked for real.
add_test(NAME cmake.engine_must_not_link_widgets
         COMMAND "${CMAKE_COMMAND}"
                 "-DSOURCE=${CMAKE_CURRENT_SOURCE_DIR}/engine_links_widgets"
                 "-DBINARY=${CMAKE_CURRENT_BINARY_DIR}/engine_links_widgets"
                 "-DNEUROHAND_CMAKE_DIR=${PROJECT_SOURCE_DIR}/cmake"
                 -P "${CMAKE_CURRENT_SOURCE_DIR}/check_headless.cmake")
set_tests_properties(cmake.engine_must_not_link_widgets PROPERTIES LABELS unit TIMEOUT 120)
