# SPDX-License-Identifier: GPL-3.0-or-later
find_package(OpenSSL REQUIRED COMPONENTS Crypto)
find_package(Qt6 6.4 REQUIRED COMPONENTS Core Network WebSockets)
neurohand_add_gtest(neurohand_emotiv_test
    LABELS unit
    TIMEOUT 120
    SOURCES epoc_protocol_test.cpp cortex_source_test.cpp test_certificates.cpp test_certificates.h
    LIBRARIES neurohand::emotiv OpenSSL::Crypto Qt6::Core Qt6::Network Qt6::WebSockets)
# The udev rule test reads packaging/udev from the source tree.
target_compile_definitions(neurohand_emotiv_test PRIVATE
    NEUROHAND_SOURCE_DIR="${PROJECT_SOURCE_DIR}")

# Reads ../shared/data (real EEG) to check the signal-derived contact estimate.
neurohand_add_gtest(neurohand_emotiv_data_test
    LABELS data
    SOURCES epoc_signal_contact_data_test.cpp
    LIBRARIES neurohand::emotiv neurohand::data neurohand::dsp)
