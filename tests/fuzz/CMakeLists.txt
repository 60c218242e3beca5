# SPDX-License-Identifier: GPL-3.0-or-later
# libFuzzer targets; they build only with clang (-fsanitize=fuzzer). See tests/fuzz/README.md.
