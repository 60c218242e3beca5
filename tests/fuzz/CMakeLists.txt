# SPDX-License-Identifier: GPL-3.0-or-later
# Fuzz targets: see neurohand_add_fuzzer() in cmake/NeurohandTesting.cmake and README.md there.
add_custom_target(fuzzers)
neurohand_add_fuzzer(exo_frame SOURCES exo_frame_fuzz.cpp LIBRARIES neurohand::exo)
# The safety invariants are shared with the randomised test in tests/engine/exo.
target_include_directories(fuzz_exo_frame PRIVATE "${PROJECT_SOURCE_DIR}/tests/engine/exo")
neurohand_add_fuzzer(epoc_report SOURCES epoc_report_fuzz.cpp LIBRARIES neurohand::emotiv)
neurohand_add_fuzzer(csv SOURCES csv_fuzz.cpp LIBRARIES neurohand::data)
# Each input is written to a file and opened (about 5 ms): a quarter of the inputs keeps CI short.
neurohand_add_fuzzer(file_open SOURCES file_open_fuzz.cpp LIBRARIES neurohand::data
                     RUNS_PERCENT 25)
