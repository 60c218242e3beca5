# SPDX-License-Identifier: GPL-3.0-or-later
# Offscreen Qt Widgets tests (QtTest). main() sets QT_QPA_PLATFORM=offscreen when unset.
add_executable(neurohand_ui_test)
target_sources(neurohand_ui_test PRIVATE main_window_test.cpp)
set_target_properties(neurohand_ui_test PROPERTIES AUTOMOC ON)
target_link_libraries(neurohand_ui_test PRIVATE neurohand::ui Qt6::Test
                      neurohand::options neurohand::warnings)
add_test(NAME neurohand_ui_test COMMAND neurohand_ui_test)
set_tests_properties(neurohand_ui_test PROPERTIES LABELS ui TIMEOUT 300
                     ENVIRONMENT "QT_QPA_PLATFORM=offscreen")
