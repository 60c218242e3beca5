# SPDX-License-Identifier: GPL-3.0-or-later
# EEG recordings (no Qt): BioSig and XDF readers, the WAY-EEG-GAL CSV parser, the GDF 2 writer,
# label rules and labelled windows.
add_library(neurohand_data STATIC)
add_library(neurohand::data ALIAS neurohand_data)
target_sources(neurohand_data PRIVATE
    header_check.cpp
    header_check.h
    label_rule.cpp
    reader.cpp
    stdio_capture.cpp
    stdio_capture.h
    way_eeg_gal.cpp
    windows.cpp
    writer.cpp)
target_include_directories(neurohand_data
    PUBLIC "${PROJECT_SOURCE_DIR}/engine/include"
    PRIVATE "${PROJECT_SOURCE_DIR}/engine/src")
target_include_directories(neurohand_data SYSTEM PRIVATE "${NEUROHAND_BIOSIG_INCLUDE_DIR}")
target_link_libraries(neurohand_data
    PUBLIC neurohand::dsp neurohand::engine_core
    PRIVATE pugixml::pugixml "${NEUROHAND_BIOSIG_LIBRARY}" neurohand::options neurohand::warnings)
target_compile_features(neurohand_data PUBLIC cxx_std_23)
neurohand_engine_library(neurohand_data)
