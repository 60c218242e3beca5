# SPDX-License-Identifier: GPL-3.0-or-later
# Google Benchmark programs (not part of ctest: they print medians, they do not pass or fail).
# Run: cmake --build <dir> --target benchmarks && <dir>/tests/bench/<program>
add_custom_target(benchmarks)
