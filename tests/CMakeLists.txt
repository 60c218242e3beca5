# SPDX-License-Identifier: GPL-3.0-or-later
# ctest labels: unit, ui, integration, data (reads ../shared/data; skips visibly when absent).
add_subdirectory(support)
add_subdirectory(engine/core)
add_subdirectory(database)
add_subdirectory(app)
if(NEUROHAND_BUILD_GUI)
    add_subdirectory(ui)
endif()
if(NEUROHAND_BUILD_BENCHMARKS)
    add_subdirectory(bench)
endif()
add_subdirectory(fuzz)
