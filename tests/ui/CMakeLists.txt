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
target_compile_definitions(neurohand_ui_test PRIVATE NEUROHAND_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
neurohand_add_qtest(neurohand_ui_widgets_test widgets_test.cpp)
neurohand_add_qtest(neurohand_ui_session_pages_test session_pages_test.cpp)
neurohand_add_qtest(neurohand_ui_retranslate_test retranslate_test.cpp)
neurohand_add_qtest(neurohand_ui_start_pages_test start_pages_test.cpp)
# STOP and Pause stay distinct words in every catalogue (.ts in the tree, .qm in neurohand_ui).
neurohand_add_qtest(neurohand_ui_catalogue_test catalogue_words_test.cpp)
target_compile_definitions(neurohand_ui_catalogue_test PRIVATE
    NEUROHAND_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
set_tests_properties(neurohand_ui_catalogue_test PROPERTIES LABELS "ui;unit")
neurohand_add_qtest(neurohand_ui_signal_test signal_insight_test.cpp)
neurohand_add_qtest(neurohand_ui_records_test records_reports_test.cpp)
target_link_libraries(neurohand_ui_records_test PRIVATE
    neurohand::db neurohand::report neurohand::app_devices)
neurohand_add_qtest(neurohand_ui_clinical_test clinical_pages_test.cpp)
target_link_libraries(neurohand_ui_clinical_test PRIVATE neurohand::db)

# The whole workflow through the program's composition root (app/gui), real time: ~1-2 minutes.
neurohand_add_qtest(neurohand_ui_workflow_test workflow_test.cpp)
target_link_libraries(neurohand_ui_workflow_test PRIVATE neurohand::gui_app neurohand::db)
target_compile_definitions(neurohand_ui_workflow_test PRIVATE
    NEUROHAND_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
set_tests_properties(neurohand_ui_workflow_test PROPERTIES LABELS "ui;integration")

# The patient view, its STOP through the session presenter, cue sounds and their volume setting.
neurohand_add_qtest(neurohand_ui_patient_view_test patient_view_test.cpp)
target_link_libraries(neurohand_ui_patient_view_test PRIVATE neurohand::gui_app neurohand::db)
target_compile_definitions(neurohand_ui_patient_view_test PRIVATE
    NEUROHAND_SOURCE_DIR="${PROJECT_SOURCE_DIR}")
# Once more with a second (offscreen) display attached: the view goes there by itself.
add_test(NAME neurohand_ui_patient_view_two_screens_test
         COMMAND neurohand_ui_patient_view_test opensOnTheSecondDisplayByItselfWhenOneIsAttached)
set_tests_properties(neurohand_ui_patient_view_two_screens_test PROPERTIES LABELS ui TIMEOUT 120
    ENVIRONMENT "QT_QPA_PLATFORM=offscreen:configfile=${CMAKE_CURRENT_SOURCE_DIR}/two_screens.json"
    SKIP_REGULAR_EXPRESSION "SKIP  ")

# Every text of the program is in the German and Arabic catalogues, translated (lupdate on
# copies of them; see check_translations.cmake).
get_property(_nh_tr_list GLOBAL PROPERTY NEUROHAND_TR_SOURCES_LIST)
if(_nh_tr_list AND TARGET Qt6::lupdate)
    add_test(NAME neurohand_ui_translations_complete
             COMMAND ${CMAKE_COMMAND} "-DLUPDATE=$<TARGET_FILE:Qt6::lupdate>"
                     "-DSOURCES=${_nh_tr_list}" "-DTS_DIR=${PROJECT_SOURCE_DIR}/translations"
                     "-DINCLUDES=${PROJECT_SOURCE_DIR}/ui/include|${PROJECT_SOURCE_DIR}/app/gui"
                     "-DWORK=${CMAKE_CURRENT_BINARY_DIR}/translations_check"
                     -P "${CMAKE_CURRENT_SOURCE_DIR}/check_translations.cmake")
    set_tests_properties(neurohand_ui_translations_complete PROPERTIES LABELS "ui;unit"
                         TIMEOUT 300)
endif()
