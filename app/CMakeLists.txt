# SPDX-License-Identifier: GPL-3.0-or-later
# Composition roots: the GUI, the command-line tool, and what both share (paths, logging).

add_library(neurohand_app_common STATIC)
add_library(neurohand::app_common ALIAS neurohand_app_common)
target_sources(neurohand_app_common PRIVATE
    common/app_paths.cpp
    common/app_paths.h
    common/file_logging.cpp
    common/file_logging.h)
target_include_directories(neurohand_app_common PUBLIC common)
target_compile_definitions(neurohand_app_common PRIVATE
    NEUROHAND_SOURCE_BUNDLE_DIR="${PROJECT_SOURCE_DIR}/resources/models/default")
target_link_libraries(neurohand_app_common
    PUBLIC Qt6::Core neurohand::engine
    PRIVATE neurohand::options neurohand::warnings)

add_executable(neurohand-cli)
target_sources(neurohand-cli PRIVATE
    cli/cli_main.cpp
    cli/cmd_compare.cpp
    cli/cmd_evaluate.cpp
    cli/cmd_train.cpp
    cli/trainer_process.h
    cli/cmd_exo.cpp
    cli/cmd_info.cpp
    cli/cmd_backup.cpp
    cli/cmd_report.cpp
    cli/cmd_demo.cpp
    cli/cmd_replay.cpp
    cli/commands.cpp
    cli/commands.h)
target_link_libraries(neurohand-cli PRIVATE
    neurohand::app_common neurohand::engine neurohand::db neurohand::report
    neurohand::options neurohand::warnings)
install(TARGETS neurohand-cli RUNTIME DESTINATION bin)

if(NEUROHAND_BUILD_GUI)
    add_executable(neurohand)
    target_sources(neurohand PRIVATE gui/gui_main.cpp gui/demo_controller.cpp gui/demo_controller.h)
    set_target_properties(neurohand PROPERTIES AUTOMOC ON)
    target_link_libraries(neurohand PRIVATE
        neurohand::app_common neurohand::ui neurohand::engine neurohand::db
        neurohand::options neurohand::warnings)
    install(TARGETS neurohand RUNTIME DESTINATION bin)
endif()
