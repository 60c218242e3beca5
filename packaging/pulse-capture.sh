#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# A PulseAudio server with a null sink (no sound card needed) and a recorder of what is played
# into it, for the sound checks of packaging/test-bundle.sh and packaging/test-oci.sh:
#
#   pulse-capture.sh start DIR            starts the server (socket DIR/native, anonymous access,
#                                         log DIR/pulse.log) and prints its pid; stop it with kill
#   pulse-capture.sh record DIR SECONDS FILE   records the sink's monitor for SECONDS
#                                         (16 kHz mono s16le) into FILE
#   pulse-capture.sh analyse FILE         prints "TONES UTTERANCES SECONDS LONGEST": the sounds
#                                         heard (loud 50 ms blocks, gaps under 100 ms bridged) of
#                                         at most 0.5 s (NeuroHand's cue tones are 90-360 ms) and
#                                         longer ones (speech), the recording's length and the
#                                         longest sound, in seconds
# Needs pulseaudio and pulseaudio-utils (parec).
set -euo pipefail

usage() { echo "pulse-capture: usage: pulse-capture.sh start DIR | record DIR SECONDS FILE | analyse FILE" >&2; exit 2; }
[ $# -ge 2 ] || usage
case "$1" in
    start)
        dir="$2"
        mkdir -p "$dir"
        printf '%s\n' 'load-module module-null-sink sink_name=nhnull' 'set-default-sink nhnull' \
            "load-module module-native-protocol-unix socket=$dir/native auth-anonymous=1" \
            >"$dir/default.pa"
        HOME=$dir XDG_RUNTIME_DIR=$dir pulseaudio -n -F "$dir/default.pa" --daemonize=no \
            --exit-idle-time=-1 --disallow-exit >"$dir/pulse.log" 2>&1 &
        pid=$!
        for _ in $(seq 50); do [ -S "$dir/native" ] && break; sleep 0.1; done
        if [ ! -S "$dir/native" ]; then
            kill "$pid" 2>/dev/null || true
            echo "pulse-capture: pulseaudio did not start (log: $dir/pulse.log)" >&2
            exit 1
        fi
        chmod 666 "$dir/native" # a container's user other than root connects too
        echo "$pid"
        ;;
    record)
        [ $# -eq 4 ] || usage
        PULSE_SERVER="unix:$2/native" timeout "$3" parec -d nhnull.monitor --format=s16le \
            --channels=1 --rate=16000 >"$4" 2>/dev/null || [ $? -eq 124 ]
        ;;
    analyse)
        python3 -c '
import array, sys
a = array.array("h", open(sys.argv[1], "rb").read())
rate, block = 16000, 800  # 50 ms blocks
loud = [max(map(abs, a[i:i + block]), default=0) > 300 for i in range(0, len(a), block)]
runs, n, gap = [], 0, 0
for b in loud + [False] * 3:
    if b:
        n, gap = n + 1 + gap, 0
    elif n:
        gap += 1
        if gap > 2:
            runs.append(n * 0.05)
            n, gap = 0, 0
print(sum(r <= 0.5 for r in runs), sum(r > 0.5 for r in runs), f"{len(a) / rate:.1f}",
      f"{max(runs, default=0):.2f}")' "$2"
        ;;
    *) usage ;;
esac
