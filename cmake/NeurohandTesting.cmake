# SPDX-License-Identifier: GPL-3.0-or-later
# neurohand_add_gtest(<target> LABELS <label>... SOURCES <file>... LIBRARIES <lib>...)
# One GoogleTest executable per library, discovered before each run so that ctest lists every
# test case. Tests that print "[  SKIPPED ]" (data tests without ../shared/data) show as skipped.
function(neurohand_add_gtest target)
    cmake_parse_arguments(ARG "" "TIMEOUT" "LABELS;SOURCES;LIBRARIES" ${ARGN})
    if(NOT ARG_TIMEOUT)
        set(ARG_TIMEOUT 300)
    endif()
    # gtest_discover_tests() passes PROPERTIES through one more list expansion.
    string(REPLACE ";" "\\;" labels "${ARG_LABELS}")
    add_executable(${target})
    target_sources(${target} PRIVATE ${ARG_SOURCES})
    target_link_libraries(${target} PRIVATE ${ARG_LIBRARIES} neurohand::test_support
                          GTest::gtest GTest::gmock GTest::gtest_main
                          neurohand::options neurohand::warnings)
    gtest_discover_tests(${target}
        DISCOVERY_MODE PRE_TEST
        DISCOVERY_TIMEOUT 60
        PROPERTIES
            LABELS "${labels}"
            TIMEOUT ${ARG_TIMEOUT}
            SKIP_REGULAR_EXPRESSION "\\[  SKIPPED \\]"
            ENVIRONMENT "QT_QPA_PLATFORM=offscreen\\;NEUROHAND_SHARED_DATA_DIR=${NEUROHAND_SHARED_DATA_DIR}")
endfunction()

# neurohand_add_fuzzer(<name> SOURCES <file>... LIBRARIES <lib>... [CORPUS <dir>] [RUNS_PERCENT <p>])
# <file>s define `extern "C" int LLVMFuzzerTestOneInput(const uint8_t*, size_t)`.
# - NEUROHAND_FUZZ=ON (clang): a libFuzzer binary `fuzz_<name>`; ctest runs it from the seed
#   corpus for NEUROHAND_FUZZ_RUNS inputs (RUNS_PERCENT of them for a target whose every input
#   is slow, e.g. one that writes a file) with the fixed NEUROHAND_FUZZ_SEED (so a CI run is
#   repeatable), bounded by NEUROHAND_FUZZ_SECONDS (label fuzz). Longer, randomly seeded runs:
#   build/fuzz/tests/fuzz/fuzz_<name> -max_total_time=600 CORPUS_DIR.
# - otherwise: the same entry point linked with tests/fuzz/standalone_driver.cpp, which feeds it
#   every seed file and a fixed number of deterministic mutations of them (label fuzz, in the
#   normal suite), so every build re-checks the parser on hostile input.
function(neurohand_add_fuzzer name)
    cmake_parse_arguments(ARG "" "CORPUS;RUNS_PERCENT" "SOURCES;LIBRARIES" ${ARGN})
    set(target fuzz_${name})
    add_executable(${target})
    target_sources(${target} PRIVATE ${ARG_SOURCES})
    target_link_libraries(${target} PRIVATE ${ARG_LIBRARIES} neurohand::options neurohand::warnings)
    if(NOT ARG_CORPUS)
        set(ARG_CORPUS "${CMAKE_CURRENT_SOURCE_DIR}/corpus/${name}")
    endif()
    if(NOT ARG_RUNS_PERCENT)
        set(ARG_RUNS_PERCENT 100)
    endif()
    math(EXPR runs "${NEUROHAND_FUZZ_RUNS} * ${ARG_RUNS_PERCENT} / 100")
    if(NEUROHAND_FUZZ)
        target_link_options(${target} PRIVATE -fsanitize=fuzzer)
        set(work "${CMAKE_CURRENT_BINARY_DIR}/corpus_${name}")
        add_test(NAME fuzz.${name}
                 COMMAND ${CMAKE_COMMAND} -E env ASAN_OPTIONS=detect_leaks=1
                         $<TARGET_FILE:${target}> -seed=${NEUROHAND_FUZZ_SEED}
                         -runs=${runs} -max_total_time=${NEUROHAND_FUZZ_SECONDS}
                         -rss_limit_mb=2048 -print_final_stats=1 "${work}" "${ARG_CORPUS}")
        set_tests_properties(fuzz.${name} PROPERTIES LABELS fuzz
                             TIMEOUT 600 FIXTURES_REQUIRED fuzz_corpus_${name})
        add_test(NAME fuzz.${name}.corpus COMMAND ${CMAKE_COMMAND} -E make_directory "${work}")
        set_tests_properties(fuzz.${name}.corpus PROPERTIES FIXTURES_SETUP fuzz_corpus_${name}
                             LABELS fuzz)
        add_dependencies(fuzzers ${target})
    else()
        target_sources(${target} PRIVATE "${PROJECT_SOURCE_DIR}/tests/fuzz/standalone_driver.cpp")
        add_test(NAME fuzz.${name} COMMAND ${target} "${ARG_CORPUS}")
        set_tests_properties(fuzz.${name} PROPERTIES LABELS "fuzz;unit" TIMEOUT 300)
    endif()
endfunction()
