#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# Checks the container image of packaging/build-oci.sh without a container daemon:
#   bash packaging/test-oci.sh LAYOUT-DIR TAG [DOCKER-ARCHIVE]
# skopeo inspect of the image (architecture, entrypoint, user, volume, environment), its layout
# (umoci stat), then `umoci unpack` and, in a chroot of the unpacked root (own mount namespace,
# /proc and /dev, the image's environment, as its user), `neurohand-cli --version`, `neurohand
# --version` (offscreen) and a headless demo whose session must be recorded in /data. An arm64 image runs through
# qemu-user in binfmt_misc (there must be an F-flag qemu-aarch64 entry). With DOCKER-ARCHIVE, also
# skopeo inspect of that file. Needs root. Exits 1 on a failure.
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
echo "test-oci: ok"
