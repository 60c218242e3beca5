# SPDX-License-Identifier: GPL-3.0-or-later
# ExoController integration: a real pseudo-terminal pair (openpty) with the firmware core on the
# far end, and the in-process simulated hand. Own main() for the QCoreApplication, so this does
# not use neurohand_add_gtest (which links gtest_main); same discovery and labels.

# The pty far end (firmware core on a thread), shared with tests/bench/exo_bench.cpp.
add_library(neurohand_exo_pty_device STATIC pty_device.cpp pty_device.h)
add_library(neurohand::exo_pty_device ALIAS neurohand_exo_pty_device)
target_include_directories(neurohand_exo_pty_device PUBLIC "${CMAKE_CURRENT_SOURCE_DIR}")
target_link_libraries(neurohand_exo_pty_device PUBLIC neurohand::exo util Threads::Threads
                      PRIVATE neurohand::options neurohand::warnings)

add_executable(neurohand_exo_host_test)
target_sources(neurohand_exo_host_test PRIVATE
    exo_controller_pty_test.cpp
    simulated_exo_test.cpp
    cli_exo_test.cpp)
target_link_libraries(neurohand_exo_host_test PRIVATE
    neurohand::exo_host neurohand::exo_pty_device Qt6::Test neurohand::test_support
    GTest::gtest GTest::gmock neurohand::options neurohand::warnings)
# cli_exo_test.cpp runs `neurohand-cli exo` against the pty.
target_compile_definitions(neurohand_exo_host_test PRIVATE
    NEUROHAND_CLI_PATH="$<TARGET_FILE:neurohand-cli>")
add_dependencies(neurohand_exo_host_test neurohand-cli)
gtest_discover_tests(neurohand_exo_host_test
    DISCOVERY_MODE PRE_TEST
    DISCOVERY_TIMEOUT 60
    PROPERTIES
        LABELS integration
        TIMEOUT 120
        # Real-time tests against a 250 ms device watchdog: two of them side by side on a loaded
        # 2-core machine starve each other's heartbeat threads (seen: a watchdog trip mid-move).
        RUN_SERIAL TRUE
        ENVIRONMENT "QT_QPA_PLATFORM=offscreen")
