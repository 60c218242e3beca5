#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# The test command of README.md: installs what is missing, builds (dev preset), runs all of ctest.
set -euo pipefail
cd "$(dirname "$0")/.."

bash packaging/setup-deps.sh
cmake --preset dev
cmake --build --preset dev -j "$(nproc)"
ctest --preset dev "$@"
