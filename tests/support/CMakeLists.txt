# SPDX-License-Identifier: GPL-3.0-or-later
add_library(neurohand_test_support INTERFACE)
add_library(neurohand::test_support ALIAS neurohand_test_support)
target_include_directories(neurohand_test_support INTERFACE "${CMAKE_CURRENT_SOURCE_DIR}")
target_compile_definitions(neurohand_test_support INTERFACE
    NEUROHAND_DEFAULT_SHARED_DATA_DIR="${NEUROHAND_SHARED_DATA_DIR}")
