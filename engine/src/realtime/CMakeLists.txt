# SPDX-License-Identifier: GPL-3.0-or-later
# Real-time decoding: simulated headset, ring buffer, decoder engine, latency statistics (the
# decision policy is compiled into neurohand::model, so that calibration replays the same code).
# Plain C++ (no Qt).
add_library(neurohand_realtime STATIC)
add_library(neurohand::realtime ALIAS neurohand_realtime)
target_sources(neurohand_realtime PRIVATE
    bundle_scorer.cpp
    cue_schedule.cpp
    decoder_engine.cpp
    eeg_profile.cpp
    latency_stats.cpp
    replay_session.cpp
    replay_source.cpp
    simulated_headset.cpp
    trial_tracker.cpp)
# The simulated headset's measured background profile, compiled in (see
# docs/realtime-simulator.md; regenerate with `neurohand-cli sim-profile`).
set(NEUROHAND_SIM_PROFILE_NAME eegmmidb-s001-epoc.json)
set(_neurohand_sim_profile "${PROJECT_SOURCE_DIR}/resources/simulator/${NEUROHAND_SIM_PROFILE_NAME}")
file(READ "${_neurohand_sim_profile}" NEUROHAND_SIM_PROFILE_JSON)
set_property(DIRECTORY APPEND PROPERTY CMAKE_CONFIGURE_DEPENDS "${_neurohand_sim_profile}")
configure_file(default_eeg_profile.cpp.in "${CMAKE_CURRENT_BINARY_DIR}/default_eeg_profile.cpp" @ONLY)
target_sources(neurohand_realtime PRIVATE "${CMAKE_CURRENT_BINARY_DIR}/default_eeg_profile.cpp")
target_include_directories(neurohand_realtime PRIVATE "${PROJECT_SOURCE_DIR}/engine/src")
target_link_libraries(neurohand_realtime
    PUBLIC neurohand::engine_core neurohand::dsp neurohand::data neurohand::model Threads::Threads
    PRIVATE nlohmann_json::nlohmann_json
    PRIVATE neurohand::options neurohand::warnings)
neurohand_engine_library(neurohand_realtime)
