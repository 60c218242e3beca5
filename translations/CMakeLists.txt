# SPDX-License-Identifier: GPL-3.0-or-later
# Translations of the UI (English source). lupdate refreshes the .ts files from the sources:
#   cmake --build <dir> --target update_translations
qt_add_translations(neurohand_ui
    TS_FILES neurohand_ar.ts neurohand_de.ts
    RESOURCE_PREFIX /i18n
    LUPDATE_OPTIONS -no-obsolete)
