#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# Builds (and with --upload PORT, flashes) the exoskeleton firmware with arduino-cli. The sketch
# compiles the portable core straight from engine/src/exo, so the include paths point into the repo.
#   packaging/firmware/build.sh                     # compile for an ESP32 DevKit
#   packaging/firmware/build.sh --upload /dev/ttyUSB0
set -euo pipefail
here="$(cd "$(dirname "$0")" && pwd)"
repo="$(cd "$here/../.." && pwd)"
fqbn="${NEUROHAND_FQBN:-esp32:esp32:esp32}"
flags="-I$repo -I$repo/engine/include -std=gnu++17"
arduino-cli compile --fqbn "$fqbn" \
    --build-property "compiler.cpp.extra_flags=$flags" \
    --output-dir "$here/build" "$here/neurohand_exo"
if [[ "${1:-}" == "--upload" ]]; then
    arduino-cli upload --fqbn "$fqbn" --port "${2:?port}" --input-dir "$here/build" "$here/neurohand_exo"
fi
