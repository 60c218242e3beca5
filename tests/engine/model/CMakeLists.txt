# SPDX-License-Identifier: GPL-3.0-or-later
neurohand_add_gtest(neurohand_model_test
    LABELS unit
    SOURCES metrics_test.cpp splits_test.cpp classifier_test.cpp projection_test.cpp
            recentre_filter_bank_test.cpp synthetic.h
    LIBRARIES neurohand::model)

# Reads ../shared/data and the bundled default model.
neurohand_add_gtest(neurohand_model_data_test
    LABELS data
    SOURCES bundle_test.cpp window_decoder_test.cpp
    LIBRARIES neurohand::model)
target_compile_definitions(neurohand_model_data_test PRIVATE
    NEUROHAND_DEFAULT_MODEL_DIR="${PROJECT_SOURCE_DIR}/resources/models/default"
    NEUROHAND_CAE_MODEL_DIR="${PROJECT_SOURCE_DIR}/resources/models/cae")
