#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# Checks the container image of packaging/build-oci.sh without a container daemon:
#   bash packaging/test-oci.sh LAYOUT-DIR TAG [DOCKER-ARCHIVE]
# skopeo inspect of the image (architecture, entrypoint, user, volume, environment), its layout
# (umoci stat), then `umoci unpack` and, in a chroot of the unpacked root (own mount namespace,
# /proc and /dev, the image's environment, as its user), `neurohand-cli --version`, `neurohand
# --version` (offscreen) and a headless demo whose session must be recorded in /data. An arm64 image runs through
# qemu-user in binfmt_misc (there must be an F-flag qemu-aarch64 entry). With DOCKER-ARCHIVE, also
# skopeo inspect of that file.
# Then, with a real OCI runtime (runc from Debian, installed when missing; NEUROHAND_OCI_RUNTIME=0
# leaves this out), the container itself: the `docker run` lines of docs/deployment.md and the
# kiosk unit packaging/kiosk/neurohand-kiosk-container.service are turned into the container's
# OCI configuration by packaging/docker-run-runc.py (no Docker engine runs here) and started by
# `runc run` from the `umoci unpack`ed image (own mount, PID, IPC, UTS and network namespaces;
# an arm64 image through qemu-user in binfmt_misc): --version of both programs, the headless
# demo recording into a bind-mounted /data, the GUI (--demo) on an Xvfb display through the
# bind-mounted X11 socket and Xauthority (a screenshot, build/oci-check/<arch>-gui.png), its cue
# sounds into a host PulseAudio server whose socket is bound in (packaging/pulse-capture.sh), the
# kiosk unit's ExecStart (`systemd-analyze verify` of the unit first). Needs root. Exits 1 on a
# failure.
set -euo pipefail

[ $# -ge 2 ] || { echo "test-oci: usage: test-oci.sh LAYOUT-DIR TAG [DOCKER-ARCHIVE]" >&2; exit 2; }
layout=$(cd "$1" && pwd)
tag="$2"
archive="${3:-}"
[ "$(id -u)" -eq 0 ] || { echo "test-oci: needs root" >&2; exit 2; }
fail() { echo "test-oci: FAIL $*" >&2; exit 1; }

config=$(skopeo inspect --config "oci:$layout:$tag")
echo "$config" | python3 -c '
import json, sys
c = json.load(sys.stdin)
cfg = c["config"]
print("test-oci: architecture", c["architecture"], "os", c["os"])
print("test-oci: entrypoint", cfg.get("Entrypoint"), "user", cfg.get("User"),
      "volumes", list(cfg.get("Volumes", {})), "env", cfg.get("Env"))
'
arch=$(echo "$config" | python3 -c 'import json,sys; print(json.load(sys.stdin)["architecture"])')
umoci stat --image "$layout:$tag" | sed 's/^/test-oci: /' | head -n 5
if [ -n "$archive" ]; then
    # The name `docker load` gives the image is in the archive's manifest.json.
    tags=$(tar -xOf "$archive" manifest.json | python3 -c 'import json,sys; print(" ".join(json.load(sys.stdin)[0]["RepoTags"]))')
    skopeo inspect "docker-archive:$archive" | python3 -c '
import json, sys
i = json.load(sys.stdin)
print("test-oci: docker-archive", sys.argv[1], i["Architecture"], len(i["Layers"]), "layer(s)")' "$tags"
fi

work=$(mktemp -d /tmp/neurohand-test-oci.XXXXXX)
trap 'rm -rf "$work"' EXIT
umoci unpack --image "$layout:$tag" "$work/bundle" >/dev/null
root="$work/bundle/rootfs"
[ -x "$root/usr/bin/neurohand-cli" ] || fail "no /usr/bin/neurohand-cli in the image"
echo "test-oci: unpacked root $(du -sh "$root" | cut -f1); Debian $(cat "$root/etc/debian_version"), neurohand $(chroot "$root" dpkg-query -W -f='${Version}' neurohand 2>/dev/null || echo '?')"
if [ "$arch" != "$(dpkg --print-architecture)" ]; then
    grep -q '^flags: .*F' /proc/sys/fs/binfmt_misc/qemu-aarch64 2>/dev/null ||
        fail "an $arch image needs qemu-aarch64 in binfmt_misc (F flag)"
fi
env_args=()
while read -r e; do env_args+=("$e"); done < <(echo "$config" | python3 -c '
import json, sys
for e in json.load(sys.stdin)["config"].get("Env", []): print(e)')
user=$(echo "$config" | python3 -c 'import json,sys; print(json.load(sys.stdin)["config"].get("User","root"))')
ids=$(awk -F: -v u="$user" '$1 == u { print $3 ":" $4 }' "$root/etc/passwd")
[ -n "$ids" ] || fail "the image's user $user is not in its /etc/passwd"
in_image() {
    unshare --mount --fork -- bash -c '
        root=$1; user=$2; ids=$3; shift 3
        mount --make-rprivate / 2>/dev/null
        mount -t proc proc "$root/proc" && mount --rbind /dev "$root/dev" || exit 97
        exec chroot --userspec="$ids" "$root" /usr/bin/env -i HOME=/home/$user "$@"' _ "$root" "$user" "$ids" "$@"
}
out=$(in_image "${env_args[@]}" /usr/bin/neurohand-cli --version) || fail "neurohand-cli --version"
echo "test-oci: in the image as $user: $out"
out=$(in_image "${env_args[@]}" QT_QPA_PLATFORM=offscreen /usr/bin/neurohand --version 2>/dev/null) ||
    fail "neurohand --version"
echo "test-oci: in the image as $user: $out (offscreen)"
# The demo's session must run and be recorded in /data. On a loaded machine the simulated hand's
# watchdog can fire (the host stalls longer than the heartbeat allows) and end the session as
# interrupted (exit 1): that is reported, and counts as run, as long as the session was stored.
rc=0
in_image "${env_args[@]}" /usr/bin/neurohand-cli demo --trials 2 --rest 2 --move 2 --seed 3 \
    --db /data/records.sqlite >"$work/demo.log" 2>&1 || rc=$?
grep -q 'records: .* stored' "$work/demo.log" || { cat "$work/demo.log" >&2; fail "demo (exit $rc)"; }
sessions=$(sqlite3 "$root/data/records.sqlite" 'SELECT count(*) FROM sessions') || fail "no records in /data"
trials=$(sqlite3 "$root/data/records.sqlite" 'SELECT count(*) FROM trials')
[ "$sessions" -ge 1 ] || fail "no session recorded in /data"
echo "test-oci: headless demo in the image, exit $rc: $sessions session(s), $trials trial(s) in /data/records.sqlite; $(grep 'session ended' "$work/demo.log" | sed 's/^ *//' | cut -c1-120)"
grep -m1 'host stalled\|watchdog' "$work/demo.log" | sed 's/^ */test-oci: note: /' || true

[ "${NEUROHAND_OCI_RUNTIME:-1}" = 1 ] || { echo "test-oci: ok (the runtime checks left out)"; exit 0; }

# 4. The container with runc.
src=$(cd "$(dirname "$0")/.." && pwd)
bash "$src/packaging/install-missing.sh" test-oci runc xvfb x11-apps xauth imagemagick pulseaudio \
    pulseaudio-utils
shots="$src/build/oci-check"
mkdir -p "$shots"
runc_bundle="$work/runc"
umoci unpack --image "$layout:$tag" "$runc_bundle" >/dev/null
image="neurohand:$tag"
slow=1
if [ "$arch" != "$(dpkg --print-architecture)" ]; then slow=3; fi # qemu
docker_run=(python3 "$src/packaging/docker-run-runc.py" "$runc_bundle" -- run)
data="$work/NeuroHand-data"
mkdir -p "$data"
chown "$ids" "$data" # the image's user owns the host's data folder, as the station's account does
dialout=$(getent group dialout | cut -d: -f3)
plugdev=$(getent group plugdev | cut -d: -f3)

out=$("${docker_run[@]}" --rm --entrypoint neurohand-cli "$image" --version 2>/dev/null) ||
    fail "runc: neurohand-cli --version"
echo "test-oci: runc run: $out"
out=$("${docker_run[@]}" --rm -e QT_QPA_PLATFORM=offscreen "$image" --version 2>/dev/null) ||
    fail "runc: neurohand --version"
echo "test-oci: runc run: $out (offscreen)"
# The CLI line of docs/deployment.md, with a short demo.
rc=0
"${docker_run[@]}" --rm -v "$data:/data" --entrypoint neurohand-cli "$image" demo --trials 4 --rest 2 \
    --move 2 --seed 3 --db /data/demo-records.sqlite >"$work/runc-demo.log" 2>&1 || rc=$?
sessions=$(sqlite3 "$data/demo-records.sqlite" 'SELECT count(*) FROM sessions' 2>/dev/null || echo 0)
trials=$(sqlite3 "$data/demo-records.sqlite" 'SELECT count(*) FROM trials' 2>/dev/null || echo 0)
[ "$sessions" -ge 1 ] || { cat "$work/runc-demo.log" >&2; fail "runc: the demo recorded no session in the bind-mounted /data (exit $rc)"; }
echo "test-oci: runc run: headless demo, exit $rc: $sessions session(s), $trials trial(s) in the host's $data/demo-records.sqlite (owner $(stat -c %u:%g "$data/demo-records.sqlite")); $(grep 'session ended' "$work/runc-demo.log" | tail -n 1 | sed 's/^ *//' | cut -c1-100)"

# An X server with access control (an Xauthority cookie), as on the station's desktop.
display_no=$((80 + RANDOM % 9))
xauth_file="$work/Xauthority"
touch "$xauth_file"
xauth -q -f "$xauth_file" add ":$display_no" . "$(mcookie)"
chown "$ids" "$xauth_file" # the station account's own cookie file, as on its desktop
Xvfb ":$display_no" -screen 0 1024x600x24 -nolisten tcp -auth "$xauth_file" >/dev/null 2>&1 &
xvfb=$!
trap 'kill "$xvfb" 2>/dev/null; rm -rf "$work"' EXIT
for _ in $(seq 50); do [ -S "/tmp/.X11-unix/X$display_no" ] && break; sleep 0.1; done
export DISPLAY=":$display_no" XAUTHORITY="$xauth_file"
gui_run() { # gui_run NAME SECONDS COMMAND...: the command ended by SIGINT, a screenshot before
    local name="$1" seconds="$2"; shift 2
    (sleep $((seconds - 3)); import -window root "$shots/$arch-$name.png" 2>/dev/null) &
    local shot=$! rc=0
    timeout -s INT "$seconds" "$@" >"$work/$name.log" 2>&1 || rc=$?
    wait "$shot" || true
    echo "$rc"
}
# The GUI line of docs/deployment.md (no devices here: --device lines left out).
seconds=$((15 * slow))
rc=$(gui_run gui "$seconds" "${docker_run[@]}" --rm -it --name neurohand \
    --user "$(stat -c %u:%g "$data")" --group-add "$dialout" --group-add "$plugdev" \
    --ipc=host --hostname "$(uname -n)" -e DISPLAY -v /tmp/.X11-unix:/tmp/.X11-unix:ro \
    -e XAUTHORITY=/tmp/.Xauthority -v "$XAUTHORITY:/tmp/.Xauthority:ro" \
    -e QT_XCB_GL_INTEGRATION=none -e HOME=/data/home \
    -v "$data:/data" \
    "$image" --demo)
grep -q 'logged in: "demo"' "$work/gui.log" && grep -q 'exiting with code 0' "$work/gui.log" &&
    [ -s "$data/demo.sqlite" ] || { cat "$work/gui.log" >&2; fail "runc: GUI --demo on X11 (exit $rc)"; }
echo "test-oci: runc run: GUI --demo on X11 (Xvfb $DISPLAY, Xauthority cookie) for $seconds s as $(stat -c %u:%g "$data"), SIGINT -> exit 0; records in the host's $data/demo.sqlite; screenshot $shots/$arch-gui.png"
grep -q 'no audio output found' "$work/gui.log" || fail "runc: no 'no audio output found' line without a sound server"
echo "test-oci: runc run: without a sound server the GUI logged: $(grep -m1 'no audio output found' "$work/gui.log" | sed 's/.*neurohand.sounds: //')"

# Cue sounds: the same line with the sound server's socket (the commented lines of the docs),
# a therapy that plays cues (--demo-therapy), recorded from the server's null sink.
pulse="$work/pulse"
pa=$(bash "$src/packaging/pulse-capture.sh" start "$pulse") || fail "pulseaudio did not start"
trap 'kill "$xvfb" "$pa" 2>/dev/null; rm -rf "$work"' EXIT
seconds=$((20 * slow))
bash "$src/packaging/pulse-capture.sh" record "$pulse" "$seconds" "$work/sound.raw" &
rec=$!
rc=$(gui_run gui-sound "$seconds" "${docker_run[@]}" --rm -it --name neurohand-sound \
    --user "$(stat -c %u:%g "$data")" --group-add "$dialout" --group-add "$plugdev" \
    --ipc=host --hostname "$(uname -n)" -e DISPLAY -v /tmp/.X11-unix:/tmp/.X11-unix:ro \
    -e XAUTHORITY=/tmp/.Xauthority -v "$XAUTHORITY:/tmp/.Xauthority:ro" \
    -e QT_XCB_GL_INTEGRATION=none -e HOME=/data/home \
    -e PULSE_SERVER=unix:/tmp/pulse/native -v "$pulse/native:/tmp/pulse/native" \
    -v "$data:/data" \
    "$image" --demo --demo-therapy)
wait "$rec" || true
read -r tones _ recorded _ < <(bash "$src/packaging/pulse-capture.sh" analyse "$work/sound.raw")
if grep -q 'no audio output found' "$work/gui-sound.log" || [ "$tones" -lt 2 ]; then
    cat "$work/gui-sound.log" >&2
    fail "runc: $tones cue tones recorded from the container's GUI (exit $rc)"
fi
echo "test-oci: runc run: GUI --demo --demo-therapy with the PulseAudio socket bound in: $tones cue tones recorded from the host's null sink ($recorded s)"

# The kiosk unit: systemd's own check, then its ExecStart with its `docker run` done by runc.
unit="$src/packaging/kiosk/neurohand-kiosk-container.service"
verify=$(systemd-analyze verify "$unit" 2>&1 || true)
if echo "$verify" | grep -v '/usr/bin/docker' | grep -q .; then
    echo "$verify" >&2
    fail "systemd-analyze verify $unit"
fi
echo "test-oci: systemd-analyze verify: no complaint${verify:+ but that /usr/bin/docker is missing here}"
home="$work/kiosk-home"
mkdir -p "$home/NeuroHand-data"
chown "$ids" "$home/NeuroHand-data"
# systemd's %h and $$, the unit's Environment=, and its `docker run` -> docker-run-runc.py.
exec_start=$(sed -n 's/^ExecStart=//p' "$unit")
exec_start=${exec_start//%h/$home}
exec_start=${exec_start//\$\$/\$}
exec_start=${exec_start//\/usr\/bin\/docker run/python3 $src\/packaging\/docker-run-runc.py $runc_bundle -- run}
# The unit runs as the station's account, this check as root (runc): its ids are the account's.
exec_start=${exec_start//\$(id -u):\$(id -g)/$ids}
# shellcheck disable=SC2046 # the unit's Environment= line
export $(sed -n 's/^Environment=//p' "$unit")
export NEUROHAND_IMAGE="$image"
seconds=$((15 * slow))
export XDG_RUNTIME_DIR="$work" # the session's runtime folder: its sound server's socket is pulse/native
rc=$(eval "gui_run kiosk $seconds $exec_start")
grep -q 'exiting with code 0' "$work/kiosk.log" && [ -s "$home/NeuroHand-data/neurohand.sqlite" ] ||
    { cat "$work/kiosk.log" >&2; fail "runc: the kiosk unit's ExecStart (exit $rc)"; }
! grep -q 'no audio output found' "$work/kiosk.log" ||
    { cat "$work/kiosk.log" >&2; fail "runc: the kiosk unit did not pass the sound server's socket"; }
echo "test-oci: runc run: the kiosk unit's ExecStart (--kiosk, full screen) for $seconds s as $ids (the station account), SIGINT -> exit 0, the sound server found through its socket; records in $home/NeuroHand-data/neurohand.sqlite; screenshot $shots/$arch-kiosk.png"
echo "test-oci: ok"
