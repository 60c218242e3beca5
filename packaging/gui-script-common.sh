# SPDX-License-Identifier: GPL-3.0-or-later
# Shared by the scripts that run the GUI under Xvfb (measure-gui-cpu.sh, take-screenshots.sh);
# sourced from the repository root. Not a program of its own.

# require_tools SCRIPT TOOL...: exit 2 naming the first missing tool.
require_tools() {
    local script="$1"
    shift
    local tool
    for tool in "$@"; do
        command -v "$tool" >/dev/null ||
            { echo "$script: '$tool' is missing (bash packaging/setup-deps.sh)" >&2; exit 2; }
    done
}

# find_gui_binary SCRIPT: sets `bin` to the absolute path of the neurohand program: the one
# given (bin already set), else the first built tree's; exit 2 when there is none.
find_gui_binary() {
    local script="$1"
    local candidate
    if [ -z "$bin" ]; then
        for candidate in build/release/app/neurohand build/dev/app/neurohand build/ci/app/neurohand; do
            if [ -x "$candidate" ]; then bin="$candidate"; break; fi
        done
    fi
    if [ -z "$bin" ] || [ ! -x "$bin" ]; then
        echo "$script: no neurohand program found (build it, or give --bin PATH)" >&2
        exit 2
    fi
    bin=$(realpath "$bin")
}
