# SPDX-License-Identifier: GPL-3.0-or-later
neurohand_add_gtest(neurohand_calibration_test
    LABELS "unit;data"
    SOURCES calibration_test.cpp
    LIBRARIES neurohand::calibration neurohand::realtime neurohand::data neurohand::model)
target_compile_definitions(neurohand_calibration_test PRIVATE
    NEUROHAND_CAE_BUNDLE_DIR="${PROJECT_SOURCE_DIR}/resources/models/cae")

neurohand_add_gtest(neurohand_erd_test
    LABELS "unit;data"
    SOURCES erd_test.cpp
    LIBRARIES neurohand::calibration neurohand::data)
