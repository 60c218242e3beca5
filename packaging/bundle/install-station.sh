#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# Station settings for a NeuroHand bundle (the folder this script is in), for a system where the
# .deb cannot be installed (NVIDIA Jetson Linux / Ubuntu 18.04 or 22.04): run as root, once after
# extracting the bundle (e.g. into /opt), again after moving it; it changes nothing the second time.
#
#   sudo ./install-station.sh [--user NAME]... [--root DIR] [--uninstall]
#
# Places (paths under --root DIR, default /):
#   etc/udev/rules.d/60-neurohand-epoc.rules, 60-neurohand-exo.rules   the EPOC receiver and the
#        exoskeleton's USB-serial port for the groups plugdev and dialout (/dev/neurohand-exo)
#   groups plugdev and dialout (created when missing); each --user NAME is added to both
#   etc/systemd/user/neurohand-kiosk.service   the kiosk session (installed disabled; enable it as
#        the station's account: systemctl --user enable --now neurohand-kiosk.service)
#   usr/local/share/neurohand/kiosk/neurohand-kiosk.desktop   its XDG-autostart alternative (copy
#        into ~/.config/autostart of the kiosk account)
#   usr/local/bin/neurohand, neurohand-cli   links to the bundle's launchers
#   usr/local/share/applications/neurohand.desktop, usr/local/share/icons/.../neurohand.svg
#   usr/local/lib64/libflite_cmu_us_*.so.1   links to the bundle's flite voices (spoken cues)
#   var/lib/neurohand-bundle/installed   the bundle path and the files placed (for --uninstall)
# The unit and the desktop entries are the bundle's copies of packaging/kiosk and
# packaging/neurohand.desktop with /usr/bin/neurohand replaced by the bundle's launcher.
#
# --uninstall removes every file it placed (and reloads udev); groups and memberships stay, since
# other software uses plugdev and dialout.
set -euo pipefail

bundle=$(cd "$(dirname "$(readlink -f "${BASH_SOURCE[0]}")")" && pwd)
root=/
users=()
uninstall=0
while [ $# -gt 0 ]; do
    case "$1" in
        --user) users+=("$2"); shift ;;
        --root) root="$2"; shift ;;
        --uninstall) uninstall=1 ;;
        -h|--help) sed -n '3,/^set /{/^set /d;s/^# \{0,1\}//;p}' "$0"; exit 0 ;;
        *) echo "install-station: unknown argument '$1' (see --help)" >&2; exit 2 ;;
    esac
    shift
done
root=$(cd "$root" && pwd)
if [ "$(id -u)" -ne 0 ] && [ "$root" = / ]; then
    echo "install-station: run as root (sudo $0 $*)" >&2
    exit 1
fi
r=${root%/}
state="$r/var/lib/neurohand-bundle/installed"
say() { echo "install-station: $*"; }

udev_reload() {
    if [ "$root" = / ] && command -v udevadm >/dev/null && [ -d /run/udev ]; then
        udevadm control --reload-rules && udevadm trigger --subsystem-match=tty \
            --subsystem-match=hidraw --subsystem-match=usb || say "udevadm failed (reboot to apply the rules)"
    fi
}

if [ "$uninstall" = 1 ]; then
    if [ ! -f "$state" ]; then
        say "nothing installed under $root"
        exit 0
    fi
    while read -r f; do
        case "$f" in bundle=*) continue ;; esac
        if [ -e "$r$f" ] || [ -L "$r$f" ]; then rm -f "$r$f"; say "removed $f"; fi
    done <"$state"
    rm -f "$state"
    rmdir --ignore-fail-on-non-empty "$r/var/lib/neurohand-bundle" "$r/usr/local/share/neurohand/kiosk" \
        "$r/usr/local/share/neurohand" "$r/usr/local/lib64" 2>/dev/null || true
    udev_reload
    say "uninstalled (groups plugdev/dialout and their members are kept)"
    exit 0
fi

# A bundle without the GUI (make-bundle.sh --cli-only) gets the udev rules, groups and CLI link.
gui=0
required=(lib/udev/rules.d/60-neurohand-epoc.rules lib/udev/rules.d/60-neurohand-exo.rules neurohand-cli)
if [ -x "$bundle/bin/neurohand" ]; then
    gui=1
    required+=(share/neurohand/kiosk/neurohand-kiosk.service share/neurohand/kiosk/neurohand-kiosk.desktop
               share/applications/neurohand.desktop share/icons/hicolor/scalable/apps/neurohand.svg neurohand)
fi
for f in "${required[@]}"; do
    [ -e "$bundle/$f" ] || { echo "install-station: $bundle/$f is missing (not a NeuroHand bundle?)" >&2; exit 1; }
done

placed=()
changed=0
place() { # place MODE DEST < content: writes DEST (under the root) only when it differs
    local mode="$1" dest="$2" tmp
    tmp=$(mktemp)
    cat >"$tmp"
    mkdir -p "$(dirname "$r$dest")"
    if [ -f "$r$dest" ] && [ ! -L "$r$dest" ] && cmp -s "$tmp" "$r$dest"; then
        rm -f "$tmp"
    else
        rm -f "$r$dest"
        install -m "$mode" "$tmp" "$r$dest"
        rm -f "$tmp"
        say "placed $dest"
        changed=1
    fi
    chmod "$mode" "$r$dest"
    placed+=("$dest")
}
link() { # link TARGET DEST
    mkdir -p "$(dirname "$r$2")"
    if [ "$(readlink "$r$2" 2>/dev/null)" != "$1" ]; then
        rm -f "$r$2"
        ln -s "$1" "$r$2"
        say "linked $2 -> $1"
        changed=1
    fi
    placed+=("$2")
}
# The bundle's files name /usr/bin/neurohand (the .deb's path): the bundle's launcher instead.
to_bundle() { sed -e "s|/usr/bin/neurohand|$bundle/neurohand|g" "$1"; }

# 1. udev rules (the .deb puts them in /lib/udev/rules.d; an admin's copy goes to /etc).
udev_before=$changed
place 644 /etc/udev/rules.d/60-neurohand-epoc.rules <"$bundle/lib/udev/rules.d/60-neurohand-epoc.rules"
place 644 /etc/udev/rules.d/60-neurohand-exo.rules <"$bundle/lib/udev/rules.d/60-neurohand-exo.rules"
udev_changed=$((changed - udev_before))

# 2. Groups, and the therapist accounts in them (groupadd/usermod act on --root's /etc).
shadow_root=()
if [ "$root" != / ]; then shadow_root=(--root "$root"); fi
for g in plugdev dialout; do
    if ! grep -q "^$g:" "$r/etc/group"; then
        groupadd "${shadow_root[@]}" --system "$g"
        say "created group $g"
    fi
done
for u in "${users[@]}"; do
    grep -q "^$u:" "$r/etc/passwd" || { echo "install-station: no account '$u' in $r/etc/passwd" >&2; exit 1; }
    for g in plugdev dialout; do
        if ! grep -E "^$g:" "$r/etc/group" | cut -d: -f4 | tr ',' '\n' | grep -qx "$u"; then
            usermod "${shadow_root[@]}" -a -G "$g" "$u"
            say "added $u to $g (takes effect at the next login)"
        fi
    done
done

# 3. Kiosk session, program links, menu entry.
link "$bundle/neurohand-cli" /usr/local/bin/neurohand-cli
if [ "$gui" = 1 ]; then
    # (place reads a process substitution, not a pipe: it must run in this shell to record the file.)
    place 644 /etc/systemd/user/neurohand-kiosk.service \
        < <(to_bundle "$bundle/share/neurohand/kiosk/neurohand-kiosk.service")
    place 644 /usr/local/share/neurohand/kiosk/neurohand-kiosk.desktop \
        < <(to_bundle "$bundle/share/neurohand/kiosk/neurohand-kiosk.desktop")
    link "$bundle/neurohand" /usr/local/bin/neurohand
    place 644 /usr/local/share/applications/neurohand.desktop \
        < <(sed -e "s|^Exec=neurohand|Exec=$bundle/neurohand|" "$bundle/share/applications/neurohand.desktop")
    place 644 /usr/local/share/icons/hicolor/scalable/apps/neurohand.svg \
        <"$bundle/share/icons/hicolor/scalable/apps/neurohand.svg"
    # Spoken cues with the bundled flite voices: Qt's flite engine looks for voice libraries only
    # in fixed folders (/usr/lib64, /usr/local/lib64, /usr/lib/<triplet>, /usr/lib), never in the
    # bundle, then loads each by name (from the bundle's lib/). /usr/local/lib64 is in no
    # ld.so.conf of Debian or Ubuntu, so no other program sees these links.
    for v in "$bundle"/lib/libflite_cmu_us_*.so.1; do
        if [ -e "$v" ]; then link "$v" "/usr/local/lib64/${v##*/}"; fi
    done
fi

# 4. What was placed, for --uninstall.
placed+=(/var/lib/neurohand-bundle/installed)
place 644 /var/lib/neurohand-bundle/installed < <(echo "bundle=$bundle"; printf '%s\n' "${placed[@]}")
if [ "$udev_changed" -gt 0 ]; then udev_reload; fi
if [ "$changed" = 1 ]; then
    say "done; enable the kiosk as the station's account: systemctl --user enable --now neurohand-kiosk.service"
else
    say "already installed, nothing changed"
fi
