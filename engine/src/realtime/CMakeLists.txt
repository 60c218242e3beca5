# SPDX-License-Identifier: GPL-3.0-or-later
# Real-time decoding: simulated headset, ring buffer, decision policy, latency statistics.
# Plain C++ (no Qt).
add_library(neurohand_realtime STATIC)
add_library(neurohand::realtime ALIAS neurohand_realtime)
target_sources(neurohand_realtime PRIVATE
    bundle_scorer.cpp
    cue_schedule.cpp
    decision_policy.cpp
    decoder_engine.cpp
    latency_stats.cpp
    replay_session.cpp
    replay_source.cpp
    simulated_headset.cpp
    trial_tracker.cpp)
target_include_directories(neurohand_realtime PRIVATE "${PROJECT_SOURCE_DIR}/engine/src")
target_link_libraries(neurohand_realtime
    PUBLIC neurohand::engine_core neurohand::dsp neurohand::data neurohand::model neurohand::exo Threads::Threads
    PRIVATE neurohand::options neurohand::warnings)
neurohand_engine_library(neurohand_realtime)
