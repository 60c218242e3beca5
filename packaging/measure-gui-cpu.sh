#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# CPU use of the whole GUI process on the live therapy screen (issue #19), reproducibly:
#   bash packaging/measure-gui-cpu.sh [--bin PATH] [--runs N] [--sec S] [--warmup S]
#
#   --bin PATH   the neurohand program (default: build/release/app/neurohand, else build/dev/...)
#   --runs N     runs, each in a fresh X server and a fresh temporary HOME (default 3)
#   --sec S      seconds measured per run, once the therapy screen is up (default 30)
#   --warmup S   at most this long to wait for the therapy screen (default 40)
#
# Each run: `neurohand --demo --demo-therapy` under `xvfb-run` at 1024x600 (simulated EPOC+,
# decoder, simulated hand, active therapy without calibration). When the log says that the
# therapy started, plus 3 s, the CPU time of every thread is read from /proc/PID/task/*/stat,
# again S seconds later; the difference over the wall time is "% of one core". Threads are
# grouped by their name (/proc/PID/task/TID/comm: GUI = the program's name, session,
# acquisition, db-worker, exo-link, Qt's own). Prints each run and the median of the runs
# (total and per thread). CPU time, not wall time: other work on the machine slows a run but
# does not inflate its count much; say what else ran when you quote a number. Not part of ctest.
set -uo pipefail
cd "$(dirname "$0")/.."

bin=""
runs=3
sec=30
warmup=40
while [ $# -gt 0 ]; do
    case "$1" in
        --bin) bin="$2"; shift ;;
        --runs) runs="$2"; shift ;;
        --sec) sec="$2"; shift ;;
        --warmup) warmup="$2"; shift ;;
        -h|--help) sed -n '3,19p' "$0"; exit 0 ;;
        *) echo "measure-gui-cpu: unknown argument '$1' (see --help)" >&2; exit 2 ;;
    esac
    shift
done
. packaging/gui-script-common.sh
require_tools measure-gui-cpu xvfb-run timeout awk getconf
find_gui_binary measure-gui-cpu
hz=$(getconf CLK_TCK)
tmp=$(mktemp -d /tmp/neurohand-cpu.XXXXXX)
trap 'rm -rf "$tmp"' EXIT

# One run inside its X server: prints "thread-name ticks" lines for the measured span, then
# "wall SECONDS".
run_once() {
    local home="$1"
    mkdir -p "$home/run" && chmod 700 "$home/run"
    HOME="$home" XDG_CONFIG_HOME="$home/.config" XDG_DATA_HOME="$home/.local/share" \
    XDG_RUNTIME_DIR="$home/run" LC_ALL=C.UTF-8 \
    timeout -k 10 $((warmup + sec + 60)) \
        xvfb-run -a -s "-screen 0 1024x600x24 -nolisten tcp" \
        bash -c '
            bin="$1"; home="$2"; sec="$3"; warmup="$4"
            "$bin" --demo --demo-therapy --data-dir "$home/data" >"$home/app.log" 2>&1 &
            app=$!
            log="$home/data/logs/neurohand.log"
            waited=0
            until grep -q "Therapy:" "$log" 2>/dev/null; do
                sleep 0.5; waited=$((waited + 1))
                if ! kill -0 "$app" 2>/dev/null || [ "$waited" -gt $((warmup * 2)) ]; then
                    echo "error: the therapy screen did not start" >&2
                    tail -n 5 "$log" "$home/app.log" >&2
                    kill -KILL "$app" 2>/dev/null; exit 1
                fi
            done
            sleep 3
            snapshot() {
                for t in /proc/"$app"/task/*; do
                    [ -r "$t/stat" ] || continue
                    # comm may hold spaces: the fields after the closing parenthesis.
                    ticks=$(sed "s/.*) //" "$t/stat" | awk "{ print \$12 + \$13 }")
                    printf "%s\t%s\t%s\n" "${t##*/}" "$(cat "$t/comm")" "$ticks"
                done
            }
            start_ns=$(date +%s%N)
            snapshot >"$home/before"
            sleep "$sec"
            snapshot >"$home/after"
            end_ns=$(date +%s%N)
            kill -0 "$app" 2>/dev/null || { echo "error: neurohand exited" >&2; exit 1; }
            # Threads that ended in between count from 0 (their time is lost: say so).
            awk -F"\t" "NR == FNR { before[\$1] = \$3; next }
                        { printf \"%s\t%d\n\", \$2, \$3 - before[\$1] }" \
                "$home/before" "$home/after"
            echo "wall	$(( (end_ns - start_ns) / 1000000 ))"
            kill -TERM "$app"
            for _ in 1 2 3 4 5 6 7 8 9 10; do kill -0 "$app" 2>/dev/null || break; sleep 0.5; done
            kill -KILL "$app" 2>/dev/null
            wait "$app" 2>/dev/null
            exit 0
        ' measure "$bin" "$home" "$sec" "$warmup"
}

echo "measure-gui-cpu: $bin, $runs runs of ${sec} s, $(nproc) cores, load $(cut -d" " -f1-3 /proc/loadavg)"
results="$tmp/results"
: >"$results"
for r in $(seq 1 "$runs"); do
    out="$tmp/run$r"
    if ! run_once "$tmp/home$r" >"$out"; then
        echo "measure-gui-cpu: run $r failed" >&2
        exit 1
    fi
    # Per run: percent of one core per thread name, and the total.
    awk -F"\t" -v hz="$hz" -v run="$r" '
        $1 == "wall" { wall = $2 / 1000.0; next }
        { ticks[$1] += $2; total += $2 }
        END {
            for (name in ticks) printf "%d\t%s\t%.1f\n", run, name, 100.0 * ticks[name] / hz / wall
            printf "%d\t%s\t%.1f\n", run, "TOTAL", 100.0 * total / hz / wall
        }' "$out" >>"$results"
    printf "run %d: %s %% of one core (load %s)\n" "$r" \
        "$(awk -F"\t" '$2 == "TOTAL" { print $3 }' <(grep "^$r	" "$results"))" \
        "$(cut -d" " -f1 /proc/loadavg)"
done

echo "median of $runs runs, % of one core (CPU time / wall time), by thread:"
awk -F"\t" '
    { v[$2] = v[$2] " " $3; names[$2] = 1 }
    END {
        for (name in names) {
            n = split(v[name], xs, " ")
            # Missing in a run (a thread that did not exist) counts as 0.
            for (i = n + 1; i <= runs; i++) xs[i] = 0
            n = n < runs ? runs : n
            for (i = 1; i <= n; i++) for (j = i + 1; j <= n; j++)
                if (xs[j] + 0 < xs[i] + 0) { t = xs[i]; xs[i] = xs[j]; xs[j] = t }
            m = (n % 2) ? xs[(n + 1) / 2] : (xs[n / 2] + xs[n / 2 + 1]) / 2
            printf "  %-16s %6.1f\n", name, m
        }
    }' runs="$runs" "$results" | sort -k2 -n -r
