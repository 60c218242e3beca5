#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# The run command of README.md: installs what is missing, builds Release, and starts the GUI in
# demo mode (simulated EPOC+ headset and exoskeleton, SQLite in the user's data folder, the
# bundled model). Without a display it says so in one line and runs the headless demo instead.
set -euo pipefail
cd "$(dirname "$0")/.."

bash packaging/setup-deps.sh
# The clinical programs need no libtorch: the trainer is left out of this build.
cmake --preset release -DNEUROHAND_WITH_TRAINER=OFF
cmake --build --preset release -j "$(nproc)"

bin=build/release/app
if [ -n "${DISPLAY:-}${WAYLAND_DISPLAY:-}" ] || [ -n "${QT_QPA_PLATFORM:-}" ]; then
    exec "$bin/neurohand" --demo "$@"
fi
echo "neurohand: no display found (DISPLAY and WAYLAND_DISPLAY are unset): running the headless demo 'neurohand-cli demo' instead"
if "$bin/neurohand-cli" help demo >/dev/null 2>&1; then
    exec "$bin/neurohand-cli" demo "$@"
fi
echo "neurohand-cli: the headless demo is not part of this build yet; see README.md" >&2
exit 1
