# SPDX-License-Identifier: GPL-3.0-or-later
# Offscreen Qt Widgets tests (QtTest). Each main() sets QT_QPA_PLATFORM=offscreen when unset.
function(neurohand_add_qtest name)
    add_executable(${name})
    target_sources(${name} PRIVATE ${ARGN})
    set_target_properties(${name} PROPERTIES AUTOMOC ON)
    target_link_libraries(${name} PRIVATE neurohand::ui Qt6::Test
                          neurohand::options neurohand::warnings)
    add_test(NAME ${name} COMMAND ${name})
    set_tests_properties(${name} PROPERTIES LABELS ui TIMEOUT 300
                         ENVIRONMENT "QT_QPA_PLATFORM=offscreen")
endfunction()

neurohand_add_qtest(neurohand_ui_test main_window_test.cpp)
neurohand_add_qtest(neurohand_ui_widgets_test widgets_test.cpp)
