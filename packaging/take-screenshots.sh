#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# Screenshots of the real application for docs/user-guide.md, taken under Xvfb at the
# touchscreen's size (1024x600):
#   bash packaging/take-screenshots.sh [--bin PATH] [--out DIR] [--wait SEC] [--pages "a b ..."]
#
#   --bin PATH   the neurohand program (default: build/release/app/neurohand, else build/dev/...)
#   --out DIR    where the PNGs go (default docs/images)
#   --wait SEC   seconds between start and capture (default 8: the demo session fills its traces)
#   --pages      pages to capture (default: every NAME that `neurohand --help` lists for --page)
#
# Each page: `neurohand --demo --page NAME` in a fresh X server (xvfb-run -a), captured with
# `import -window root` into DIR/NAME.png. Settings and data go to a temporary HOME, so the
# pictures never show this machine's records. Every run is bounded by `timeout`; a page that
# fails is reported and the others still run. Extra arguments for neurohand:
# NEUROHAND_SCREENSHOT_ARGS="--kiosk". Exits 1 when any page failed.
set -uo pipefail
cd "$(dirname "$0")/.."

bin=""
out=docs/images
wait_sec=8
pages=""
while [ $# -gt 0 ]; do
    case "$1" in
        --bin) bin="$2"; shift ;;
        --out) out="$2"; shift ;;
        --wait) wait_sec="$2"; shift ;;
        --pages) pages="$2"; shift ;;
        -h|--help) sed -n '3,17p' "$0"; exit 0 ;;
        *) echo "take-screenshots: unknown argument '$1' (see --help)" >&2; exit 2 ;;
    esac
    shift
done
. packaging/gui-script-common.sh
require_tools take-screenshots xvfb-run import identify timeout
find_gui_binary take-screenshots

# The pages the program offers: "--page NAME  Open on a page: a, b, c." (may wrap).
if [ -z "$pages" ]; then
    pages=$(timeout 20 "$bin" --help 2>/dev/null | tr '\n' ' ' |
            sed -n 's/.*--page[^:]*: *\([a-z0-9, -]*\)\..*/\1/p' | tr -d ',')
fi
if [ -z "$pages" ]; then
    pages="patients session records reports settings"
    echo "take-screenshots: could not read the page list from --help; using: $pages"
fi

mkdir -p "$out"
tmp=$(mktemp -d /tmp/neurohand-screenshots.XXXXXX)
trap 'rm -rf "$tmp"' EXIT
extra=()
if [ -n "${NEUROHAND_SCREENSHOT_ARGS:-}" ]; then read -r -a extra <<<"$NEUROHAND_SCREENSHOT_ARGS"; fi

# One X server per page; inside it: start the app, wait, capture, then stop the app (TERM, then
# KILL after 5 s). The whole page is bounded by `timeout`.
capture_page() {
    local page="$1" png="$2"
    local home="$tmp/home-$page"
    mkdir -p "$home"
    HOME="$home" XDG_CONFIG_HOME="$home/.config" XDG_DATA_HOME="$home/.local/share" \
    XDG_RUNTIME_DIR="$home/run" LC_ALL=C.UTF-8 \
    timeout -k 10 $((wait_sec + 60)) \
        xvfb-run -a -s "-screen 0 1024x600x24 -nolisten tcp" \
        bash -c '
            bin="$1"; page="$2"; png="$3"; wait_sec="$4"; shift 4
            mkdir -p "$XDG_RUNTIME_DIR" && chmod 700 "$XDG_RUNTIME_DIR"
            "$bin" --demo --page "$page" "$@" >"$png.log" 2>&1 &
            app=$!
            sleep "$wait_sec"
            if ! kill -0 "$app" 2>/dev/null; then
                echo "neurohand exited before the capture:"; tail -n 5 "$png.log"; exit 1
            fi
            import -window root "$png"
            status=$?
            kill -TERM "$app" 2>/dev/null
            for _ in 1 2 3 4 5 6 7 8 9 10; do kill -0 "$app" 2>/dev/null || break; sleep 0.5; done
            kill -KILL "$app" 2>/dev/null
            wait "$app" 2>/dev/null
            exit $status
        ' capture "$bin" "$page" "$png" "$wait_sec" "${extra[@]}"
}

failed=()
declare -A seen=()
for page in $pages; do
    png="$out/$page.png"
    rm -f "$png"
    if capture_page "$page" "$png" && [ -s "$png" ]; then
        # A blank capture (the window never appeared) has no variation at all.
        sd=$(identify -format '%[fx:standard_deviation]' "$png" 2>/dev/null || echo 0)
        sum=$(md5sum <"$png" | cut -d' ' -f1)
        same=""
        for earlier in "${!seen[@]}"; do
            if [ "${seen[$earlier]}" = "$sum" ]; then same="$earlier"; fi
        done
        seen[$page]="$sum"
        if [ -n "$same" ]; then
            # The program did not switch to the page (e.g. a login or first-run screen, or
            # --page not honoured in this mode): the picture would mislead, so it is dropped.
            echo "take-screenshots: $page looks exactly like $same ('--page $page' had no effect); dropped" >&2
            rm -f "$png"
            failed+=("$page")
        elif awk -v s="$sd" 'BEGIN { exit !(s > 0.01) }'; then
            echo "take-screenshots: $png ($(identify -format '%wx%h' "$png"))"
        else
            echo "take-screenshots: $png is blank (standard deviation $sd)" >&2
            failed+=("$page")
        fi
    else
        echo "take-screenshots: page '$page' failed (log: see above)" >&2
        failed+=("$page")
    fi
    rm -f "$png.log"
done
if [ ${#failed[@]} -gt 0 ]; then
    echo "take-screenshots: failed: ${failed[*]}" >&2
    exit 1
fi
