# SPDX-License-Identifier: GPL-3.0-or-later
neurohand_add_gtest(neurohand_db_test
    LABELS unit
    SOURCES connection_test.cpp
    LIBRARIES neurohand::db Qt6::Core)
