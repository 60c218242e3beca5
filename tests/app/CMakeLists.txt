# SPDX-License-Identifier: GPL-3.0-or-later
# The shipped executables, run as processes: exit codes, one-line errors, no-display behaviour.
neurohand_add_gtest(neurohand_app_test
    LABELS integration
    SOURCES cli_test.cpp file_logging_test.cpp process_helpers.h
    LIBRARIES neurohand::app_common Qt6::Core Qt6::Sql)
target_compile_definitions(neurohand_app_test PRIVATE
    NEUROHAND_CLI_PATH="$<TARGET_FILE:neurohand-cli>"
    NEUROHAND_SOURCE_DIR="${PROJECT_SOURCE_DIR}"
    $<$<TARGET_EXISTS:neurohand>:NEUROHAND_GUI_PATH="$<TARGET_FILE:neurohand>">)
add_dependencies(neurohand_app_test neurohand-cli)
if(TARGET neurohand)
    add_dependencies(neurohand_app_test neurohand)
endif()
