# SPDX-License-Identifier: GPL-3.0-or-later
add_library(neurohand_ui STATIC)
add_library(neurohand::ui ALIAS neurohand_ui)
target_sources(neurohand_ui PRIVATE
    include/neurohand/ui/about_dialog.h
    include/neurohand/ui/band_power_widget.h
    include/neurohand/ui/signal_check_widget.h
    include/neurohand/ui/calibration_page.h
    include/neurohand/ui/clinical_page.h
    include/neurohand/ui/cue_sounds.h
    include/neurohand/ui/eeg_trace_widget.h
    include/neurohand/ui/electrode_check_page.h
    include/neurohand/ui/hand_widget.h
    include/neurohand/ui/first_run_page.h
    include/neurohand/ui/head_map_widget.h
    include/neurohand/ui/hand_safety_bar.h
    include/neurohand/ui/live_session_page.h
    include/neurohand/ui/login_page.h
    include/neurohand/ui/main_window.h
    include/neurohand/ui/patient_view.h
    include/neurohand/ui/patients_page.h
    include/neurohand/ui/records_page.h
    include/neurohand/ui/reports_page.h
    include/neurohand/ui/session_setup_page.h
    include/neurohand/ui/session_summary_page.h
    include/neurohand/ui/session_types.h
    include/neurohand/ui/settings_page.h
    include/neurohand/ui/therapy_screen_probe.h
    src/about_dialog.cpp
    src/band_power_widget.cpp
    src/signal_check_widget.cpp
    src/calibration_page.cpp
    src/clinical_format.cpp
    src/clinical_format.h
    src/clinical_page.cpp
    src/cue_sounds.cpp
    src/eeg_trace_widget.cpp
    src/electrode_check_page.cpp
    src/hand_widget.cpp
    src/first_run_page.cpp
    src/head_map_widget.cpp
    src/fitting_label.cpp
    src/fitting_label.h
    src/hand_safety_bar.cpp
    src/live_session_page.cpp
    src/login_page.cpp
    src/main_window.cpp
    src/patient_view.cpp
    src/patients_page.cpp
    src/record_format.cpp
    src/record_format.h
    src/records_page.cpp
    src/reports_page.cpp
    src/session_setup_page.cpp
    src/session_summary_page.cpp
    src/session_types.cpp
    src/settings_page.cpp
    src/therapy_screen_probe.cpp
    src/touch_style.cpp
    src/touch_style.h)
target_include_directories(neurohand_ui PUBLIC include PRIVATE src)
set_target_properties(neurohand_ui PROPERTIES AUTOMOC ON)
target_link_libraries(neurohand_ui
    PUBLIC Qt6::Widgets Qt6::PrintSupport Qt6::Multimedia QCustomPlotQt6::QCustomPlotQt6 neurohand::engine_core
           neurohand::dsp neurohand::calibration
           neurohand::db
    PRIVATE neurohand::report neurohand::options neurohand::warnings)
if(TARGET Qt6::TextToSpeech)
    target_link_libraries(neurohand_ui PRIVATE Qt6::TextToSpeech)
    target_compile_definitions(neurohand_ui PRIVATE NEUROHAND_WITH_SPEECH=1)
else()
    target_compile_definitions(neurohand_ui PRIVATE NEUROHAND_WITH_SPEECH=0)
endif()
