#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# Checks a bundle's install-station.sh (packaging/bundle/install-station.sh) in a scratch root:
#   bash packaging/test-install-station.sh BUNDLE-DIR
# The root gets an /etc/passwd and /etc/group with a therapist account and no plugdev group; the
# script runs twice with --user therapist (the second run must change nothing), the placed files
# are compared with the bundle's (udev rules byte for byte, the kiosk unit and desktop entries
# naming the bundle's launcher), then --uninstall must remove every file it placed.
# Needs root (groupadd/usermod --root). Exits 1 on a failure.
set -euo pipefail

[ $# -eq 1 ] || { echo "test-install-station: usage: test-install-station.sh BUNDLE-DIR" >&2; exit 2; }
bundle=$(cd "$1" && pwd)
[ "$(id -u)" -eq 0 ] || { echo "test-install-station: needs root" >&2; exit 2; }
root=$(mktemp -d /tmp/neurohand-station-root.XXXXXX)
trap 'rm -rf "$root"' EXIT
mkdir -p "$root/etc"
cat >"$root/etc/passwd" <<'EOF'
root:x:0:0:root:/root:/bin/bash
therapist:x:1000:1000:Therapist:/home/therapist:/bin/bash
EOF
cat >"$root/etc/group" <<'EOF'
root:x:0:
dialout:x:20:
therapist:x:1000:
EOF
printf 'root:*:19000:0:99999:7:::\ntherapist:*:19000:0:99999:7:::\n' >"$root/etc/shadow"
printf 'root:*::\ndialout:*::\ntherapist:!::\n' >"$root/etc/gshadow"
chmod 600 "$root/etc/shadow" "$root/etc/gshadow"

fail() { echo "test-install-station: FAIL $*" >&2; exit 1; }
first=$("$bundle/install-station.sh" --root "$root" --user therapist)
echo "$first"
second=$("$bundle/install-station.sh" --root "$root" --user therapist)
echo "$second"
[ "$second" = "install-station: already installed, nothing changed" ] ||
    fail "the second run changed something: $second"

for r in 60-neurohand-epoc.rules 60-neurohand-exo.rules; do
    cmp "$bundle/lib/udev/rules.d/$r" "$root/etc/udev/rules.d/$r" || fail "udev rule $r"
done
grep -qx "ExecStart=$bundle/neurohand --kiosk" "$root/etc/systemd/user/neurohand-kiosk.service" ||
    fail "kiosk unit ExecStart"
grep -q "until $bundle/neurohand --kiosk" "$root/usr/local/share/neurohand/kiosk/neurohand-kiosk.desktop" ||
    fail "kiosk autostart entry"
grep -qx "Exec=$bundle/neurohand" "$root/usr/local/share/applications/neurohand.desktop" ||
    fail "menu entry Exec"
[ "$(readlink "$root/usr/local/bin/neurohand-cli")" = "$bundle/neurohand-cli" ] || fail "neurohand-cli link"
[ "$(readlink "$root/usr/local/bin/neurohand")" = "$bundle/neurohand" ] || fail "neurohand link"
for v in "$bundle"/lib/libflite_cmu_us_*.so.1; do
    [ -e "$v" ] || continue
    [ "$(readlink "$root/usr/local/lib64/${v##*/}")" = "$v" ] || fail "flite voice link ${v##*/}"
done
grep -q '^plugdev:x:[0-9]*:therapist$' "$root/etc/group" || fail "plugdev group with therapist"
grep -q '^dialout:x:20:therapist$' "$root/etc/group" || fail "therapist in dialout"
if command -v desktop-file-validate >/dev/null; then
    desktop-file-validate "$root/usr/local/share/applications/neurohand.desktop" || fail "menu entry invalid"
fi
if command -v systemd-analyze >/dev/null; then
    # Only the unit's syntax: the launcher path it names does not exist in the scratch root.
    systemd-analyze verify --man=no "$root/etc/systemd/user/neurohand-kiosk.service" 2>&1 |
        grep -v 'is not executable\|No such file\|Failed to prepare filename\|Command .* is not\|Unit .* not found' |
        grep . && fail "systemd-analyze verify"
fi
echo "test-install-station: placed and idempotent"

"$bundle/install-station.sh" --root "$root" --uninstall
left=$(cd "$root" && find . -type f -o -type l | grep -v '^./etc/\(passwd\|group\|shadow\|gshadow\|.pwd.lock\)$' |
       grep -v -- '-$' || true)
[ -z "$left" ] || fail "left after --uninstall: $left"
"$bundle/install-station.sh" --root "$root" --uninstall | grep -q 'nothing installed' ||
    fail "a second --uninstall"
echo "test-install-station: ok (installed twice, uninstalled)"
