# SPDX-License-Identifier: GPL-3.0-or-later
install(FILES neurohand.desktop DESTINATION share/applications)
install(FILES udev/60-neurohand-epoc.rules udev/60-neurohand-exo.rules
        DESTINATION lib/udev/rules.d)
