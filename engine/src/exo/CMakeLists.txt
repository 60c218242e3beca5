# SPDX-License-Identifier: GPL-3.0-or-later
# Exoskeleton protocol, portable firmware core and therapy modes: plain C++, no Qt.
# crc16/frame/protocol/firmware_core are also compiled by the Arduino sketch in
# packaging/firmware/ (C++17, no heap); keep them free of C++20 library features.
add_library(neurohand_exo STATIC)
add_library(neurohand::exo ALIAS neurohand_exo)
target_sources(neurohand_exo PRIVATE
    crc16.cpp
    frame.cpp
    protocol.cpp
    firmware_core.cpp
    modes.cpp)
target_include_directories(neurohand_exo PUBLIC "${PROJECT_SOURCE_DIR}/engine/include")
target_link_libraries(neurohand_exo PRIVATE neurohand::options neurohand::warnings)
target_compile_features(neurohand_exo PUBLIC cxx_std_23)
neurohand_engine_library(neurohand_exo)
