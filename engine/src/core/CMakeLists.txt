# SPDX-License-Identifier: GPL-3.0-or-later
configure_file(version_config.h.in "${CMAKE_CURRENT_BINARY_DIR}/generated/neurohand/engine/version_config.h" @ONLY)

add_library(neurohand_engine_core STATIC)
add_library(neurohand::engine_core ALIAS neurohand_engine_core)
target_sources(neurohand_engine_core PRIVATE
    eeg_source_registry.cpp
    error.cpp
    thread_priority.cpp
    version.cpp)
target_include_directories(neurohand_engine_core
    PUBLIC "${PROJECT_SOURCE_DIR}/engine/include" "${CMAKE_CURRENT_BINARY_DIR}/generated"
    PRIVATE "${PROJECT_SOURCE_DIR}/engine/src")
target_link_libraries(neurohand_engine_core PUBLIC Eigen3::Eigen PRIVATE neurohand::options neurohand::warnings)
target_compile_features(neurohand_engine_core PUBLIC cxx_std_23)
neurohand_engine_library(neurohand_engine_core)
