# SPDX-License-Identifier: GPL-3.0-or-later
# Fuzz targets: see neurohand_add_fuzzer() in cmake/NeurohandTesting.cmake and README.md there.
add_custom_target(fuzzers)
