# SPDX-License-Identifier: GPL-3.0-or-later
# Composition roots: the GUI, the command-line tool, and what both share (paths, logging).

add_library(neurohand_app_common STATIC)
add_library(neurohand::app_common ALIAS neurohand_app_common)
target_sources(neurohand_app_common PRIVATE
    common/app_paths.cpp
    common/app_paths.h
    common/file_logging.cpp
    common/file_logging.h
    common/source_registry.cpp
    common/source_registry.h
    common/station_selftest.cpp
    common/station_selftest.h)
target_include_directories(neurohand_app_common PUBLIC common)
target_compile_definitions(neurohand_app_common PRIVATE
    NEUROHAND_SOURCE_BUNDLE_DIR="${PROJECT_SOURCE_DIR}/resources/models/default"
    NEUROHAND_SOURCE_GUIDE="${PROJECT_SOURCE_DIR}/docs/user-guide.md")
target_link_libraries(neurohand_app_common
    PUBLIC Qt6::Core neurohand::engine neurohand::db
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
    cli/cmd_calibrate.cpp
    cli/cmd_demo.cpp
    cli/cmd_replay.cpp
    cli/cmd_selftest.cpp
    cli/cmd_simprofile.cpp
    cli/commands.cpp
    cli/commands.h)
target_link_libraries(neurohand-cli PRIVATE
    neurohand::app_common neurohand::engine neurohand::db neurohand::report
    neurohand::options neurohand::warnings)
install(TARGETS neurohand-cli RUNTIME DESTINATION bin COMPONENT cli)

if(NEUROHAND_BUILD_GUI)
    # Headsets and serial ports present, as ui::SourceChoice for the settings and setup pages
    # (apart from app_common so that neurohand-cli does not link the widgets library).
    add_library(neurohand_app_devices STATIC)
    add_library(neurohand::app_devices ALIAS neurohand_app_devices)
    target_sources(neurohand_app_devices PRIVATE
        common/device_discovery.cpp
        common/device_discovery.h)
    target_include_directories(neurohand_app_devices PUBLIC common)
    target_link_libraries(neurohand_app_devices
        PUBLIC Qt6::Core neurohand::ui
        PRIVATE neurohand::emotiv Qt6::SerialPort neurohand::options neurohand::warnings)

    # The GUI's composition (workstation, session controller) is a library so that the
    # end-to-end UI test drives exactly what the program runs.
    add_library(neurohand_gui_app STATIC)
    add_library(neurohand::gui_app ALIAS neurohand_gui_app)
    target_sources(neurohand_gui_app PRIVATE
        gui/hand_test.cpp
        gui/hand_test.h
        gui/session_controller.cpp
        gui/session_controller.h
        gui/workstation.cpp
        gui/workstation.h)
    target_include_directories(neurohand_gui_app PUBLIC gui)
    set_target_properties(neurohand_gui_app PROPERTIES AUTOMOC ON)
    target_link_libraries(neurohand_gui_app
        PUBLIC neurohand::app_common neurohand::app_devices neurohand::ui neurohand::engine
               neurohand::db
        PRIVATE neurohand::options neurohand::warnings)

    add_executable(neurohand)
    target_sources(neurohand PRIVATE gui/gui_main.cpp)
    target_link_libraries(neurohand PRIVATE
        neurohand::gui_app neurohand::options neurohand::warnings)
    install(TARGETS neurohand RUNTIME DESTINATION bin COMPONENT gui)
endif()
