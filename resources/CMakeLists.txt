# SPDX-License-Identifier: GPL-3.0-or-later
# Icons, hand artwork and the bundled default model are added here as they are produced.
install(FILES neurohand.svg DESTINATION share/icons/hicolor/scalable/apps)
