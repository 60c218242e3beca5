# SPDX-License-Identifier: GPL-3.0-or-later
# cmake -DSOURCE=... -DBINARY=... -DNEUROHAND_CMAKE_DIR=... -P check_headless.cmake
# Passes when configuring an engine that links Qt6::Widgets fails with the headless message.
file(REMOVE_RECURSE "${BINARY}")
execute_process(
    COMMAND "${CMAKE_COMMAND}" -S "${SOURCE}" -B "${BINARY}" -G Ninja
            "-DNEUROHAND_CMAKE_DIR=${NEUROHAND_CMAKE_DIR}"
    RESULT_VARIABLE result OUTPUT_VARIABLE out ERROR_VARIABLE err)
if(result EQUAL 0)
    message(FATAL_ERROR "configuring an engine that links Qt6::Widgets succeeded:\n${out}")
endif()
if(NOT err MATCHES "bad_engine links Qt6::(Gui|Widgets): the engine must not depend on QtGui")
    message(FATAL_ERROR "configure failed, but not with the headless-engine message:\n${err}")
endif()
message(STATUS "the headless-engine check refused bad_engine as it should")
