# SPDX-License-Identifier: GPL-3.0-or-later
# Translations of the UI (English source). lupdate refreshes the .ts files from the sources of
# the widgets (neurohand_ui) and of the GUI's composition (neurohand_gui_app):
#   cmake --build <dir> --target update_translations
# lrelease compiles them into the UI library as resources under :/i18n. neurohand_en.ts holds
# only the English plural forms ("1 session", "2 sessions"); its other messages stay empty, and
# lrelease leaves empty messages out, so English falls back to the source text.
set(_neurohand_tr_sources)
foreach(_target IN ITEMS neurohand_ui neurohand_gui_app neurohand_app_devices)
    get_target_property(_dir ${_target} SOURCE_DIR)
    get_target_property(_sources ${_target} SOURCES)
    foreach(_source IN LISTS _sources)
        cmake_path(ABSOLUTE_PATH _source BASE_DIRECTORY "${_dir}")
        list(APPEND _neurohand_tr_sources "${_source}")
    endforeach()
endforeach()
qt_add_translations(neurohand_ui
    TS_FILES neurohand_ar.ts neurohand_de.ts neurohand_en.ts
    SOURCES ${_neurohand_tr_sources}
    INCLUDE_DIRECTORIES "${PROJECT_SOURCE_DIR}/ui/include" "${PROJECT_SOURCE_DIR}/app/gui"
    RESOURCE_PREFIX /i18n
    LUPDATE_OPTIONS -no-obsolete -locations none)

# The same sources and options for the check that the German and Arabic catalogues are up to
# date and finished (tests/ui/check_translations.cmake): a text added to the program without
# update_translations would be shown in English there.
string(REPLACE ";" "\n" _nh_tr_list "${_neurohand_tr_sources}")
file(WRITE "${CMAKE_CURRENT_BINARY_DIR}/tr_sources.lst" "${_nh_tr_list}\n")
set_property(GLOBAL PROPERTY NEUROHAND_TR_SOURCES_LIST
             "${CMAKE_CURRENT_BINARY_DIR}/tr_sources.lst")
