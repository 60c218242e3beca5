#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# Checks NeuroHand bundles (packaging/make-bundle.sh) on an older system than the one they were
# built on, with no Qt installed:
#   bash packaging/test-bundle.sh [--suite NAME] BUNDLE-DIR...
#
# For each bundle a chroot of the Debian release NAME (default bullseye, the oldest one
# deb.debian.org still serves; override with NEUROHAND_BUNDLE_SUITE / --suite) for the bundle's
# architecture is made with mmdebstrap (minbase; kept in build/bundle-check/<suite>-<arch> for the
# next run; logs and screenshots are build/bundle-check/<suite>-<bundle>.*), the bundle is copied
# into its /opt and, inside the chroot (own mount namespace, /proc and /dev mounted, nothing else of
# the host):
#   - the chroot's glibc version and the absence of any Qt library are printed and checked,
#   - neurohand-cli --version and neurohand --version (offscreen),
#   - the headless demo with records: neurohand-cli demo --trials 4 --db /tmp/records.sqlite; the
#     file is then read on the host (sqlite3) and must hold the session and its trials,
#   - the GUI (neurohand --demo) on the X server of the host (Xvfb, its socket bound into the
#     chroot) for NEUROHAND_BUNDLE_GUI_SECONDS (default 10; three times that under qemu), ended
#     with SIGINT: it must log in the demo therapist and exit with 0; a screenshot lands in
#     build/bundle-check/. Not without binfmt_misc (see below). Without a sound server in the
#     chroot it must say once that the cue sounds are silent;
#   - sound: the GUI (neurohand --demo --demo-therapy, spoken cues on) with a PulseAudio server of
#     the host (null sink, its socket inside the chroot): the cue tones and the bundled flite
#     voice must be recorded from the sink's monitor (parec) within NEUROHAND_BUNDLE_SOUND_SECONDS
#     (default 24; three times that under qemu),
#   - an arm64 bundle runs under qemu-user: through binfmt_misc (qemu-aarch64-static registered
#     with the F flag) when the kernel has it, so the launcher script itself runs; otherwise the
#     chroot is only unpacked (mmdebstrap --variant=extract, no maintainer scripts) and the
#     bundle's loader is started by qemu-aarch64-static with the launcher's command line.
# NEUROHAND_BUNDLE_VARIANT=extract makes the chroots with mmdebstrap --variant=extract (only
# unpacked: minutes faster for arm64, whose minbase runs every maintainer script under qemu).
# Ubuntu releases (amd64 from archive.ubuntu.com; Debian 12 has no Ubuntu keyring, so the archive's
# signatures are not checked, acceptable for a throw-away test root only):
#   NEUROHAND_BUNDLE_MIRROR="deb [trusted=yes] http://archive.ubuntu.com/ubuntu bionic main" \
#       bash packaging/test-bundle.sh --suite bionic BUNDLE-DIR      (Ubuntu 18.04, glibc 2.27)
# Then the bundle's install-station.sh is run twice into a scratch root and uninstalled
# (packaging/test-install-station.sh).
# Prints one line per check and "test-bundle: N passed, M failed"; exits 1 on a failure.
set -uo pipefail
cd "$(dirname "$0")/.."

suite=${NEUROHAND_BUNDLE_SUITE:-bullseye}
mirror=${NEUROHAND_BUNDLE_MIRROR:-http://deb.debian.org/debian}
bundles=()
while [ $# -gt 0 ]; do
    case "$1" in
        --suite) suite="$2"; shift ;;
        -h|--help) sed -n '3,/^set /{/^set /d;s/^# \{0,1\}//;p}' "$0"; exit 0 ;;
        -*) echo "test-bundle: unknown option '$1'" >&2; exit 2 ;;
        *) bundles+=("$1") ;;
    esac
    shift
done
[ ${#bundles[@]} -gt 0 ] || { echo "test-bundle: usage: test-bundle.sh [--suite NAME] BUNDLE-DIR..." >&2; exit 2; }
[ "$(id -u)" -eq 0 ] || { echo "test-bundle: needs root (mmdebstrap, chroot, mount)" >&2; exit 2; }

need=(mmdebstrap sqlite3 xvfb x11-apps imagemagick pulseaudio pulseaudio-utils)
for b in "${bundles[@]}"; do
    case "$(readelf -h "$b/bin/neurohand-cli" | sed -n 's/^ *Machine: *//p')" in
        AArch64) need+=(qemu-user-static binfmt-support arch-test) ;;
    esac
done
missing=()
for p in "${need[@]}"; do
    dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q 'install ok installed' || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
    echo "test-bundle: installing ${#missing[@]} package(s): ${missing[*]}"
    apt-get update -qq
    DEBIAN_FRONTEND=noninteractive apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi

passed=0
failed=0
ok() { passed=$((passed + 1)); echo "test-bundle: ok   $*"; }
bad() { failed=$((failed + 1)); echo "test-bundle: FAIL $*"; }
cache=$PWD/build/bundle-check
mkdir -p "$cache"

# binfmt_misc: qemu-aarch64 with the F flag (the interpreter opened at registration, so it works
# inside a chroot that has no qemu). Registered only if the kernel offers binfmt_misc.
have_binfmt() {
    [ -d /proc/sys/fs/binfmt_misc ] || return 1
    [ -e /proc/sys/fs/binfmt_misc/register ] ||
        mount -t binfmt_misc binfmt_misc /proc/sys/fs/binfmt_misc 2>/dev/null || return 1
    if [ ! -e /proc/sys/fs/binfmt_misc/qemu-aarch64 ]; then
        update-binfmts --enable qemu-aarch64 >/dev/null 2>&1 || return 1
    fi
    grep -q '^flags: .*F' /proc/sys/fs/binfmt_misc/qemu-aarch64 2>/dev/null
}

make_chroot() { # make_chroot ARCH VARIANT -> prints the chroot directory
    local arch="$1" variant="$2" dir="$cache/$suite-$1-$2"
    if [ ! -f "$dir/.complete" ]; then
        rm -rf "$dir"
        echo "test-bundle: mmdebstrap --variant=$variant --architectures=$arch $suite ($mirror)" >&2
        mmdebstrap --quiet --variant="$variant" --architectures="$arch" "$suite" "$dir" "$mirror" >&2 ||
            return 1
        touch "$dir/.complete"
    fi
    echo "$dir"
}

in_chroot() { # in_chroot DIR COMMAND...: private mounts, /proc and /dev, X socket if any
    local dir="$1"; shift
    unshare --mount --fork -- bash -c '
        dir=$1; shift
        mount --make-rprivate / 2>/dev/null
        mount -t proc proc "$dir/proc" && mount --rbind /dev "$dir/dev" || exit 97
        mkdir -p "$dir/tmp/.X11-unix"
        [ -d /tmp/.X11-unix ] && mount --bind /tmp/.X11-unix "$dir/tmp/.X11-unix"
        exec chroot "$dir" /usr/bin/env -i PATH=/usr/bin:/bin HOME=/root LANG=C.UTF-8 \
            TERM=dumb "$@"' _ "$dir" "$@"
}

# sound_check DIR NAME ARCH ENV... -- GUI...: the bundled GUI plays its cue sounds (and, with
# spoken cues on, the bundled flite voice, with the station installed in the chroot by the
# bundle's install-station.sh) into a PulseAudio server of the host whose socket lies inside the
# chroot (packaging/pulse-capture.sh: a null sink, no sound card needed); the sink's monitor is
# recorded and must hold the cue tones (at most 0.5 s each) and speech (longer sounds).
sound_check() {
    local dir="$1" name="$2" arch="$3"
    shift 3
    local envs=()
    while [ "$1" != -- ]; do envs+=("$1"); shift; done
    shift
    local pulse="$dir/tmp/nh/pulse" seconds=${NEUROHAND_BUNDLE_SOUND_SECONDS:-24}
    if [ "$arch" != "$(dpkg --print-architecture)" ]; then seconds=$((seconds * 3)); fi # qemu
    rm -rf "$pulse" "$dir/tmp/nh/gui-sound"
    mkdir -p "$dir/root/.config/NeuroHand"
    local pa
    if ! pa=$(bash packaging/pulse-capture.sh start "$pulse"); then
        bad "$name: pulseaudio did not start (log: $pulse/pulse.log)"
        return
    fi
    # Spoken cues on for this run only (the settings file of the chroot's root user), the station
    # installed in the chroot as on a Jetson (its links make the bundled flite voices findable).
    printf '[audio]\nspoken=true\n' >"$dir/root/.config/NeuroHand/neurohand.conf"
    in_chroot "$dir" /opt/"$name"/install-station.sh >>"$cache/$suite-$name.log" 2>&1 ||
        bad "$name: install-station.sh in the chroot (log: $cache/$suite-$name.log)"
    local raw="$cache/$suite-$name.sound.raw" sound_log="$cache/$suite-$name.sound.log" rc=0
    bash packaging/pulse-capture.sh record "$pulse" $((seconds + 2)) "$raw" &
    local rec=$!
    in_chroot "$dir" "${envs[@]}" QT_QPA_PLATFORM=offscreen PULSE_SERVER=unix:/tmp/nh/pulse/native \
        timeout -s INT "$seconds" "$@" --demo --demo-therapy --data-dir /tmp/nh/gui-sound \
        >"$sound_log" 2>&1 || rc=$?
    wait "$rec" 2>/dev/null
    kill "$pa" 2>/dev/null; wait "$pa" 2>/dev/null
    rm -f "$dir/root/.config/NeuroHand/neurohand.conf"
    in_chroot "$dir" /opt/"$name"/install-station.sh --uninstall >>"$cache/$suite-$name.log" 2>&1 ||
        bad "$name: install-station.sh --uninstall in the chroot (log: $cache/$suite-$name.log)"
    local tones speech recorded longest
    read -r tones speech recorded longest < <(bash packaging/pulse-capture.sh analyse "$raw")
    if grep -q 'no audio output found' "$sound_log"; then
        bad "$name: the GUI found no audio output on the PulseAudio server (log: $sound_log)"
    elif [ "${tones:-0}" -ge 2 ]; then
        ok "$name: cue sounds played into PulseAudio (null sink, $recorded s recorded): $tones tones"
    else
        bad "$name: ${tones:-0} cue tones recorded from PulseAudio in $seconds s (exit $rc, log: $sound_log)"
    fi
    if grep -q 'no speech engine\|no voice for' "$sound_log"; then
        bad "$name: spoken cues: $(grep -m1 'no speech engine\|no voice for' "$sound_log" | sed 's/.*neurohand.sounds: //')"
    elif [ "${speech:-0}" -ge 1 ]; then
        ok "$name: spoken cues with the bundled flite voice: $speech utterances, the longest $longest s"
    else
        bad "$name: spoken cues on, but no speech recorded (log: $sound_log)"
    fi
}

for b in "${bundles[@]}"; do
    b=$(cd "$b" && pwd)
    name=$(basename "$b")
    case "$(readelf -h "$b/bin/neurohand-cli" | sed -n 's/^ *Machine: *//p')" in
        AArch64) arch=arm64; loader=ld-linux-aarch64.so.1 ;;
        *X86-64) arch=amd64; loader=ld-linux-x86-64.so.2 ;;
        *) bad "$name: unknown architecture"; continue ;;
    esac
    variant=${NEUROHAND_BUNDLE_VARIANT:-minbase}
    direct=0 # 1: arm64 without binfmt, the loader started by qemu explicitly
    if [ "$arch" != "$(dpkg --print-architecture)" ]; then
        if have_binfmt; then
            ok "$name: binfmt_misc runs arm64 programs ($(sed -n 's/^interpreter //p' /proc/sys/fs/binfmt_misc/qemu-aarch64))"
        else
            variant=extract
            direct=1
            echo "test-bundle: no binfmt_misc here: unpacked $arch chroot, programs started by qemu-aarch64-static"
        fi
    fi
    if ! dir=$(make_chroot "$arch" "$variant"); then
        bad "$name: mmdebstrap $suite $arch failed"
        continue
    fi
    glibc=$(ls "$dir"/usr/lib/*-linux-gnu/libc-*.so "$dir"/lib/*-linux-gnu/libc-*.so 2>/dev/null |
            sed -n 's/.*libc-\([0-9.]*\)\.so$/\1/p' | head -n 1)
    [ -n "$glibc" ] || glibc=$(chroot "$dir" dpkg-query -W -f='${Version}' libc6 2>/dev/null)
    ok "$name: $suite $arch chroot ($variant), glibc $glibc, $(du -sh --exclude="$dir/opt" "$dir" | cut -f1) without /opt"
    qt=$(find "$dir" -xdev \( -name 'libQt*.so*' -o -name 'libqxcb*' \) -not -path "$dir/opt/*" | head -n 3)
    if [ -z "$qt" ]; then ok "$name: no Qt in the chroot"; else bad "$name: Qt in the chroot: $qt"; fi

    rm -rf "${dir:?}/opt/$name" "$dir/tmp/nh"
    mkdir -p "$dir/opt" "$dir/tmp/nh"
    cp -a "$b" "$dir/opt/$name"
    if [ "$direct" = 1 ]; then cp /usr/bin/qemu-aarch64-static "$dir/tmp/nh/qemu"; fi
    log="$cache/$suite-$name.log"
    : >"$log"
    # Without binfmt_misc the launcher (an arm64 bash script there) cannot run: its command line
    # (packaging/bundle/launcher.in) is given to qemu instead.
    if [ "$direct" = 1 ]; then
        exe=(/tmp/nh/qemu /opt/$name/lib/$loader --library-path /opt/$name/lib --inhibit-cache)
        envs=(QT_PLUGIN_PATH=/opt/$name/lib/qt6/plugins
              QT_QPA_PLATFORM_PLUGIN_PATH=/opt/$name/lib/qt6/plugins/platforms
              FONTCONFIG_FILE=/opt/$name/etc/fonts/fonts.conf XKB_CONFIG_ROOT=/opt/$name/share/X11/xkb
              LOCPATH=/opt/$name/lib/locale QT_XCB_GL_INTEGRATION=none)
        cli=("${exe[@]}" --argv0 /opt/$name/neurohand-cli /opt/$name/bin/neurohand-cli)
        gui=("${exe[@]}" --argv0 /opt/$name/neurohand /opt/$name/bin/neurohand)
    else
        envs=()
        cli=(/opt/$name/neurohand-cli)
        gui=(/opt/$name/neurohand)
    fi
    if out=$(in_chroot "$dir" "${envs[@]}" "${cli[@]}" --version 2>>"$log"); then
        ok "$name: neurohand-cli --version: $out"
    else
        bad "$name: neurohand-cli --version (log: $log)"
    fi
    if [ ! -x "$b/bin/neurohand" ]; then
        echo "test-bundle: $name has no GUI (make-bundle.sh --cli-only): GUI and station checks skipped"
    elif out=$(in_chroot "$dir" "${envs[@]}" QT_QPA_PLATFORM=offscreen "${gui[@]}" --version 2>>"$log"); then
        ok "$name: neurohand --version (offscreen): $out"
    else
        bad "$name: neurohand --version (log: $log)"
    fi
    demo_log="$cache/$suite-$name.demo.log"
    start=$(date +%s)
    if in_chroot "$dir" "${envs[@]}" "${cli[@]}" demo --trials 4 --rest 2 --move 2 --seed 7 \
            --db /tmp/nh/records.sqlite >"$demo_log" 2>&1; then
        trials=$(sqlite3 "$dir/tmp/nh/records.sqlite" 'SELECT count(*) FROM trials' 2>/dev/null || echo 0)
        sessions=$(sqlite3 "$dir/tmp/nh/records.sqlite" 'SELECT count(*) FROM sessions' 2>/dev/null || echo 0)
        if [ "$trials" -ge 4 ] && [ "$sessions" -ge 1 ]; then
            ok "$name: headless demo, $((  $(date +%s) - start )) s: $sessions session(s), $trials trials recorded ($(tail -n 1 "$demo_log"))"
        else
            bad "$name: headless demo recorded $sessions session(s), $trials trials (log: $demo_log)"
        fi
    else
        bad "$name: headless demo failed (log: $demo_log)"
    fi
    if [ "$direct" = 0 ] && [ -x "$b/bin/neurohand" ]; then
        display=:$((90 + RANDOM % 9))
        Xvfb "$display" -screen 0 1024x600x24 -nolisten tcp >/dev/null 2>&1 &
        xvfb=$!
        sleep 2
        gui_log="$cache/$suite-$name.gui.log"
        seconds=${NEUROHAND_BUNDLE_GUI_SECONDS:-10}
        if [ "$arch" != "$(dpkg --print-architecture)" ]; then seconds=$((seconds * 3)); fi # qemu
        (sleep $((seconds - 2)); DISPLAY=$display import -window root "$cache/$suite-$name.gui.png" 2>/dev/null) &
        shot=$!
        in_chroot "$dir" DISPLAY="$display" timeout -s INT "$seconds" "${gui[@]}" --demo \
            --data-dir /tmp/nh/gui --page session >"$gui_log" 2>&1
        rc=$?
        wait "$shot"
        kill "$xvfb" 2>/dev/null
        wait "$xvfb" 2>/dev/null
        if grep -q 'logged in: "demo"' "$gui_log" && grep -q 'exiting with code 0' "$gui_log" &&
           [ -s "$dir/tmp/nh/gui/demo.sqlite" ]; then
            ok "$name: GUI --demo on X11 (Xvfb $display) for $seconds s, ended by SIGINT with 0 (timeout: $rc), screenshot $cache/$suite-$name.gui.png"
        else
            bad "$name: GUI --demo on X11 (exit $rc, log: $gui_log)"
        fi
        # The chroot has no sound server (and no speech-dispatcher): the GUI above must have run
        # all the same, silent, with one clear log line.
        if line=$(grep -m1 'no audio output found' "$gui_log"); then
            ok "$name: no sound server: the GUI ran silent and logged '${line#*neurohand.sounds: }'"
        else
            bad "$name: no 'no audio output found' line without a sound server (log: $gui_log)"
        fi
        sound_check "$dir" "$name" "$arch" "${envs[@]}" -- "${gui[@]}"
    fi
    if [ ! -x "$b/bin/neurohand" ]; then
        :
    elif bash packaging/test-install-station.sh "$b" >>"$log" 2>&1; then
        ok "$name: install-station.sh twice into a scratch root, then --uninstall"
    else
        bad "$name: install-station.sh (log: $log)"
    fi
done
echo "test-bundle: $passed passed, $failed failed"
[ "$failed" -eq 0 ]
