# SPDX-License-Identifier: GPL-3.0-or-later
install(FILES neurohand.desktop DESTINATION share/applications)
