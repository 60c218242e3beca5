# SPDX-License-Identifier: GPL-3.0-or-later
# Host side of the exoskeleton: ExoController on QtSerialPort and the in-process simulated hand.
# QtCore + QtSerialPort only (never QtGui).
add_library(neurohand_exo_host STATIC)
add_library(neurohand::exo_host ALIAS neurohand_exo_host)
target_sources(neurohand_exo_host PRIVATE
    exo_controller.cpp
    serial_exo_link.cpp
    simulated_exo.cpp
    "${PROJECT_SOURCE_DIR}/engine/include/neurohand/engine/devices/exo_link.h"
    "${PROJECT_SOURCE_DIR}/engine/include/neurohand/engine/devices/exo_controller.h"
    "${PROJECT_SOURCE_DIR}/engine/include/neurohand/engine/devices/serial_exo_link.h"
    "${PROJECT_SOURCE_DIR}/engine/include/neurohand/engine/devices/simulated_exo.h")
target_include_directories(neurohand_exo_host PUBLIC "${PROJECT_SOURCE_DIR}/engine/include")
target_link_libraries(neurohand_exo_host
    PUBLIC neurohand::exo neurohand::engine_core Qt6::Core Qt6::SerialPort
    PRIVATE neurohand::options neurohand::warnings)
set_target_properties(neurohand_exo_host PROPERTIES AUTOMOC ON)
neurohand_engine_library(neurohand_exo_host)
