# SPDX-License-Identifier: GPL-3.0-or-later
neurohand_add_gtest(neurohand_engine_core_test
    LABELS unit
    SOURCES error_test.cpp eeg_source_registry_test.cpp thread_priority_test.cpp
    LIBRARIES neurohand::engine_core)
