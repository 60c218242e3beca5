# SPDX-License-Identifier: GPL-3.0-or-later
# Only when the trainer is built (libtorch). Reads ../shared/data.
neurohand_add_gtest(neurohand_trainer_test
    LABELS data
    SOURCES trainer_test.cpp
    LIBRARIES neurohand::trainer onnx_proto)
