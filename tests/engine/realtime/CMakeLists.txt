# SPDX-License-Identifier: GPL-3.0-or-later
neurohand_add_gtest(neurohand_realtime_test
    LABELS unit
    SOURCES
        cue_schedule_test.cpp
        decision_policy_test.cpp
        decoder_engine_test.cpp
        latency_stats_test.cpp
        replay_trials_test.cpp
        simulated_headset_test.cpp
        spsc_ring_test.cpp
        trial_tracker_test.cpp
    LIBRARIES neurohand::realtime)

neurohand_add_gtest(neurohand_realtime_data_test
    LABELS "data;integration"
    SOURCES parity_test.cpp replay_test.cpp
    LIBRARIES neurohand::realtime neurohand::data neurohand::model)
target_compile_definitions(neurohand_realtime_data_test PRIVATE
    NEUROHAND_DEFAULT_BUNDLE_DIR="${PROJECT_SOURCE_DIR}/resources/models/default")
