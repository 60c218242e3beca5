# SPDX-License-Identifier: GPL-3.0-or-later
neurohand_add_gtest(neurohand_data_test
    LABELS unit
    SOURCES
        reader_bad_input_test.cpp
        way_eeg_gal_test.cpp
        windows_test.cpp
        writer_test.cpp
    LIBRARIES neurohand::data)

# Reads ../shared/data (skips visibly when it is absent).
neurohand_add_gtest(neurohand_data_files_test
    LABELS data
    SOURCES
        ica_real_data_test.cpp
        reader_data_test.cpp
        windows_data_test.cpp
    LIBRARIES neurohand::data)

# `neurohand-cli info` as a process (the CLI links the whole app).
if(TARGET neurohand-cli)
    neurohand_add_gtest(neurohand_cli_info_test
        LABELS integration
        SOURCES cli_info_test.cpp
        LIBRARIES nlohmann_json::nlohmann_json)
    target_compile_definitions(neurohand_cli_info_test PRIVATE
        NEUROHAND_CLI_PATH="$<TARGET_FILE:neurohand-cli>")
    add_dependencies(neurohand_cli_info_test neurohand-cli)
endif()
