# SPDX-License-Identifier: GPL-3.0-or-later
# Needs a QCoreApplication, so it has its own main() instead of gtest_main.
add_executable(neurohand_session_test)
target_sources(neurohand_session_test PRIVATE session_runner_test.cpp)
target_link_libraries(neurohand_session_test PRIVATE neurohand::session Qt6::Test
                      GTest::gtest neurohand::options neurohand::warnings)
gtest_discover_tests(neurohand_session_test
    DISCOVERY_MODE PRE_TEST
    PROPERTIES LABELS integration TIMEOUT 120 ENVIRONMENT "QT_QPA_PLATFORM=offscreen")

# The therapy session core: the firmware core on a real pseudo-terminal, the simulated headset,
# the bundled model and a real SQLite file. Real time against the device's 250 ms watchdog, so
# serial (a second real-time test beside it on 2 cores could starve the heartbeat).
add_executable(neurohand_therapy_session_test)
target_sources(neurohand_therapy_session_test PRIVATE therapy_session_test.cpp)
target_compile_definitions(neurohand_therapy_session_test PRIVATE
    NEUROHAND_DEFAULT_BUNDLE_DIR="${PROJECT_SOURCE_DIR}/resources/models/default"
    NEUROHAND_CLI_PATH="$<TARGET_FILE:neurohand-cli>")
add_dependencies(neurohand_therapy_session_test neurohand-cli)
target_link_libraries(neurohand_therapy_session_test PRIVATE
    neurohand::therapy neurohand::db neurohand::exo_pty_device Qt6::Test Qt6::Sql
    GTest::gtest neurohand::test_support neurohand::options neurohand::warnings)
gtest_discover_tests(neurohand_therapy_session_test
    DISCOVERY_MODE PRE_TEST
    PROPERTIES LABELS integration TIMEOUT 180 RUN_SERIAL TRUE
               ENVIRONMENT "QT_QPA_PLATFORM=offscreen")
