# SPDX-License-Identifier: GPL-3.0-or-later
# neurohand_report: progress reports as PDF (QPdfWriter/QPainter, needs QtGui) and CSV. Kept apart
# from neurohand_db so that the database library and the engine never link QtGui.
add_library(neurohand_report STATIC)
add_library(neurohand::report ALIAS neurohand_report)
target_sources(neurohand_report PRIVATE
    src/report_writer.cpp
    include/neurohand/report/report_writer.h)
target_include_directories(neurohand_report PUBLIC include)
target_link_libraries(neurohand_report
    PUBLIC Qt6::Gui neurohand::db
    PRIVATE neurohand::options neurohand::warnings)
