# SPDX-License-Identifier: GPL-3.0-or-later
# neurohand_add_gtest(<target> LABELS <label>... SOURCES <file>... LIBRARIES <lib>...)
# One GoogleTest executable per library, discovered before each run so that ctest lists every
# test case. Tests that print "[  SKIPPED ]" (data tests without ../shared/data) show as skipped.
function(neurohand_add_gtest target)
    cmake_parse_arguments(ARG "" "TIMEOUT" "LABELS;SOURCES;LIBRARIES" ${ARGN})
    if(NOT ARG_TIMEOUT)
        set(ARG_TIMEOUT 300)
    endif()
    add_executable(${target})
    target_sources(${target} PRIVATE ${ARG_SOURCES})
    target_link_libraries(${target} PRIVATE ${ARG_LIBRARIES} neurohand::test_support
                          GTest::gtest GTest::gmock GTest::gtest_main
                          neurohand::options neurohand::warnings)
    gtest_discover_tests(${target}
        DISCOVERY_MODE PRE_TEST
        DISCOVERY_TIMEOUT 60
        PROPERTIES
            LABELS "${ARG_LABELS}"
            TIMEOUT ${ARG_TIMEOUT}
            SKIP_REGULAR_EXPRESSION "\\[  SKIPPED \\]"
            ENVIRONMENT "QT_QPA_PLATFORM=offscreen;NEUROHAND_SHARED_DATA_DIR=${NEUROHAND_SHARED_DATA_DIR}")
endfunction()
