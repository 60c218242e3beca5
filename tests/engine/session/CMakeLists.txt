# SPDX-License-Identifier: GPL-3.0-or-later
# Needs a QCoreApplication, so it has its own main() instead of gtest_main.
add_executable(neurohand_session_test)
target_sources(neurohand_session_test PRIVATE session_runner_test.cpp)
target_link_libraries(neurohand_session_test PRIVATE neurohand::session Qt6::Test
                      GTest::gtest neurohand::options neurohand::warnings)
gtest_discover_tests(neurohand_session_test
    DISCOVERY_MODE PRE_TEST
    PROPERTIES LABELS integration TIMEOUT 120 ENVIRONMENT "QT_QPA_PLATFORM=offscreen")
