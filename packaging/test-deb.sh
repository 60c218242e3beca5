#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# Checks built NeuroHand packages without installing them:
#   bash packaging/test-deb.sh [--lintian] DEB...
# Each .deb is extracted with `dpkg -x` into a temporary root; the extracted programs run against
# the system's libraries (arm64 packages on an amd64 machine run under qemu-aarch64-static -L
# /usr/aarch64-linux-gnu). neurohand_*.deb: neurohand-cli --version, neurohand --version
# (QT_QPA_PLATFORM=offscreen), every library resolved, the model bundle complete and loadable (a
# 1-trial headless demo on it), man pages (groff-clean, every option of --help documented), the
# desktop entry (desktop-file-validate) and its icon, both udev rules, the kiosk unit and
# autostart entry, copyright and changelog. neurohand-trainer_*.deb: neurohand-train runs, its
# man page and doc files. Prints one line per failed check and a summary
# "test-deb: N passed, M failed"; exits 1 on any failure, 2 on bad usage.
set -uo pipefail

run_lintian=0
debs=()
for arg in "$@"; do
    case "$arg" in
        --lintian) run_lintian=1 ;;
        -h|--help) sed -n '3,14p' "$0"; exit 0 ;;
        -*) echo "test-deb: unknown option '$arg'" >&2; exit 2 ;;
        *) debs+=("$arg") ;;
    esac
done
if [ ${#debs[@]} -eq 0 ]; then
    echo "test-deb: usage: test-deb.sh [--lintian] DEB..." >&2
    exit 2
fi
for tool in dpkg dpkg-deb desktop-file-validate man gzip; do
    command -v "$tool" >/dev/null ||
        { echo "test-deb: '$tool' is missing (bash packaging/setup-deps.sh)" >&2; exit 2; }
done

passed=0
failed=0
ok() { passed=$((passed + 1)); echo "test-deb: ok   $*"; }
bad() { failed=$((failed + 1)); echo "test-deb: FAIL $*"; }
check() { # check "description" command...
    local what="$1"; shift
    if "$@" >/dev/null 2>&1; then ok "$what"; else bad "$what"; fi
}

work=$(mktemp -d /tmp/neurohand-test-deb.XXXXXX)
trap 'rm -rf "$work"' EXIT
# A clean user: no settings or data of whoever runs this leak into the checks.
export HOME="$work/home" XDG_CONFIG_HOME="$work/home/.config" XDG_DATA_HOME="$work/home/.local/share"
mkdir -p "$HOME"
unset NEUROHAND_DATA_DIR NEUROHAND_BUNDLE

host_arch=$(dpkg --print-architecture)

check_main() { # root deb
    local root="$1" deb="$2" runner=("${@:3}")
    local version
    version=$(dpkg-deb -f "$deb" Version)
    local upstream="${version%-*}"

    # Programs against the system libraries.
    local out
    out=$("${runner[@]}" "$root/usr/bin/neurohand-cli" --version 2>&1)
    if [ "$out" = "neurohand-cli $upstream" ]; then ok "neurohand-cli --version = '$out'"
    else bad "neurohand-cli --version printed '$out', expected 'neurohand-cli $upstream'"; fi
    if [ -x "$root/usr/bin/neurohand" ]; then
        out=$(QT_QPA_PLATFORM=offscreen "${runner[@]}" "$root/usr/bin/neurohand" --version 2>&1)
        if [ "$out" = "neurohand $upstream" ]; then ok "neurohand --version = '$out' (offscreen)"
        else bad "neurohand --version printed '$out', expected 'neurohand $upstream'"; fi
    else
        bad "usr/bin/neurohand is missing"
    fi
    if [ ${#runner[@]} -eq 0 ]; then
        for exe in "$root"/usr/bin/*; do
            if ldd "$exe" 2>&1 | grep -q 'not found'; then
                bad "$(basename "$exe"): unresolved libraries: $(ldd "$exe" | grep 'not found' | tr -s ' \t\n' ' ')"
            else
                ok "$(basename "$exe"): every library resolved (ldd)"
            fi
        done
    fi

    # The bundled models: complete (the default MDM bundle and the method's CAE bundle), and the
    # default loads and decodes (headless demo, simulated devices).
    local bundle="$root/usr/share/neurohand/models/default"
    local f
    for f in features.xml classifier.xml preprocess.json model.json; do
        if [ -s "$bundle/$f" ]; then ok "default model bundle has $f"; else bad "default model bundle lacks $f"; fi
    done
    for f in encoder.onnx encoder_fp16.onnx classifier.xml preprocess.json model.json; do
        if [ -s "$root/usr/share/neurohand/models/cae/$f" ]; then ok "CAE model bundle has $f"
        else bad "CAE model bundle lacks $f"; fi
    done
    # Passes when the bundle loads and the session runs to its end; how many decisions fit into
    # the 4 s depends on the machine's load, so that count is only shown.
    if out=$(timeout 120 "${runner[@]}" "$root/usr/bin/neurohand-cli" demo --bundle "$bundle" \
                 --trials 2 --rest 2 --move 2 --seed 3 2>&1) &&
        grep -q 'decoding with' <<<"$out"; then
        ok "headless demo runs on the packaged model bundle ($(grep -oE 'decisions [0-9]+' <<<"$out" | tail -n 1))"
    else
        bad "headless demo on the packaged bundle failed: $(tail -n 2 <<<"$out" | tr '\n' ' ')"
    fi

    # Man pages: present, gzip-valid, no groff warnings, every long option of --help documented.
    local page
    for page in neurohand neurohand-cli; do
        local gz="$root/usr/share/man/man1/$page.1.gz"
        if [ ! -f "$gz" ]; then bad "man page $page.1.gz is missing"; continue; fi
        local warnings
        warnings=$(LC_ALL=C.UTF-8 MANWIDTH=80 man --warnings -l -Tutf8 "$gz" 2>&1 >/dev/null)
        if [ -z "$warnings" ]; then ok "man page $page.1.gz renders without groff warnings"
        else bad "man page $page.1.gz: $(head -n 1 <<<"$warnings")"; fi
        local text help missing=()
        text=$(LC_ALL=C.UTF-8 MANWIDTH=200 man -l "$gz" 2>/dev/null | col -b)
        help=$(QT_QPA_PLATFORM=offscreen "${runner[@]}" "$root/usr/bin/$page" --help 2>&1)
        local opt
        for opt in $(grep -oE -- '--[a-z][a-z0-9-]+' <<<"$help" | sort -u); do
            grep -qF -- "$opt" <<<"$text" || missing+=("$opt")
        done
        if [ "$page" = neurohand-cli ]; then
            local cmd
            for cmd in $(sed -n '/^Commands:/,/^$/p' <<<"$help" | awk 'NF > 1 {print $1}'); do
                grep -qE "^ +$cmd( |$)" <<<"$text" || missing+=("command $cmd")
            done
        fi
        if [ ${#missing[@]} -eq 0 ]; then ok "man page $page.1 documents everything in '$page --help'"
        else bad "man page $page.1 does not document: ${missing[*]}"; fi
    done

    # Desktop entry and icon.
    local desktop="$root/usr/share/applications/neurohand.desktop"
    if [ -f "$desktop" ]; then
        local msg
        msg=$(desktop-file-validate "$desktop" 2>&1 | grep -v ': hint: ')
        if [ -z "$msg" ]; then ok "desktop entry passes desktop-file-validate"
        else bad "desktop entry: $(head -n 1 <<<"$msg")"; fi
        local exec_name
        exec_name=$(sed -n 's/^Exec=\([^ ]*\).*/\1/p' "$desktop")
        check "desktop entry Exec=$exec_name is in the package" test -x "$root/usr/bin/$exec_name"
    else
        bad "usr/share/applications/neurohand.desktop is missing"
    fi
    check "icon share/icons/hicolor/scalable/apps/neurohand.svg" \
        grep -q '<svg' "$root/usr/share/icons/hicolor/scalable/apps/neurohand.svg"

    # udev rules: the EPOC receivers and the exoskeleton's USB-serial adapters.
    local rules="$root/usr/lib/udev/rules.d"
    check "udev rule for the EPOC+/EPOC X receiver (1234:ed02)" \
        grep -q 'ATTRS{idVendor}=="1234", ATTRS{idProduct}=="ed02"' "$rules/60-neurohand-epoc.rules"
    check "udev rule for the original EPOC receiver (21a1:0001)" \
        grep -q 'ATTRS{idVendor}=="21a1", ATTRS{idProduct}=="0001"' "$rules/60-neurohand-epoc.rules"
    check "udev rule for the exoskeleton's CP210x adapter, /dev/neurohand-exo" \
        grep -q 'ATTRS{idVendor}=="10c4", ATTRS{idProduct}=="ea60".*SYMLINK+="neurohand-exo"' \
        "$rules/60-neurohand-exo.rules"

    # Kiosk: the user unit (not enabled: no symlink in any .wants), the autostart entry only as a
    # file to copy, never in /etc/xdg/autostart.
    local unit="$root/usr/lib/systemd/user/neurohand-kiosk.service"
    check "kiosk user unit runs /usr/bin/neurohand --kiosk" \
        grep -qx 'ExecStart=/usr/bin/neurohand --kiosk' "$unit"
    check "kiosk user unit restarts on failure" grep -qx 'Restart=on-failure' "$unit"
    check "kiosk is not enabled by the package" \
        test -z "$(find "$root" -path '*.wants/*' -o -path '*/etc/xdg/autostart/*')"
    local autostart="$root/usr/share/neurohand/kiosk/neurohand-kiosk.desktop"
    check "kiosk autostart entry passes desktop-file-validate" desktop-file-validate "$autostart"

    # Translations, copyright, changelog.
    local qm
    qm=$(find "$root/usr/share/neurohand/translations" -name '*.qm' 2>/dev/null | wc -l)
    if [ "$qm" -gt 0 ]; then ok "translations: $qm .qm file(s)"; else bad "no translations (.qm)"; fi
    check "copyright file (machine-readable, GPL-3.0+)" \
        grep -q '^License: GPL-3.0+' "$root/usr/share/doc/neurohand/copyright"
    check "changelog.Debian.gz is valid gzip" gzip -t "$root/usr/share/doc/neurohand/changelog.Debian.gz"
}

check_trainer() { # root deb runner...
    local root="$1" runner=("${@:3}")
    check "neurohand-train is in the package" test -x "$root/usr/bin/neurohand-train"
    local out
    out=$("${runner[@]}" "$root/usr/bin/neurohand-train" --help 2>&1)
    if grep -q 'Usage: neurohand-train' <<<"$out"; then ok "neurohand-train --help runs"
    else bad "neurohand-train --help: $(head -n 1 <<<"$out")"; fi
    check "trainer package carries no GUI or CLI" test ! -e "$root/usr/bin/neurohand" -a ! -e "$root/usr/bin/neurohand-cli"
    check "neurohand-train man page" gzip -t "$root/usr/share/man/man1/neurohand-train.1.gz"
    check "trainer copyright file" test -s "$root/usr/share/doc/neurohand-trainer/copyright"
}

for deb in "${debs[@]}"; do
    if [ ! -f "$deb" ]; then bad "$deb: no such file"; continue; fi
    name=$(basename "$deb")
    package=$(dpkg-deb -f "$deb" Package 2>/dev/null)
    arch=$(dpkg-deb -f "$deb" Architecture 2>/dev/null)
    version=$(dpkg-deb -f "$deb" Version 2>/dev/null)
    echo "test-deb: $name: package $package $version ($arch)"
    if [ "$name" = "${package}_${version}_${arch}.deb" ]; then ok "$name: file name is <package>_<version>_<arch>.deb"
    else bad "$name: file name should be ${package}_${version}_${arch}.deb"; fi
    depends=$(dpkg-deb -f "$deb" Depends 2>/dev/null)
    if grep -q 'libc6' <<<"$depends"; then ok "$package: Depends computed ($depends)"
    else bad "$package: Depends lacks the computed libraries: '$depends'"; fi

    root="$work/root-$package"
    rm -rf "$root"
    if ! dpkg -x "$deb" "$root"; then bad "$name: dpkg -x failed"; continue; fi
    runner=()
    if [ "$arch" != "$host_arch" ] && [ "$arch" != all ]; then
        if [ "$arch" = arm64 ] && command -v qemu-aarch64-static >/dev/null; then
            runner=(qemu-aarch64-static -L /usr/aarch64-linux-gnu)
        else
            bad "$name: cannot run $arch programs on $host_arch (qemu-user-static missing)"
            continue
        fi
    fi
    case "$package" in
        neurohand) check_main "$root" "$deb" "${runner[@]}" ;;
        neurohand-trainer) check_trainer "$root" "$deb" "${runner[@]}" ;;
        *) bad "$name: unknown package '$package'" ;;
    esac
    if [ "$run_lintian" = 1 ]; then
        if command -v lintian >/dev/null; then
            errors=$(lintian --tag-display-limit 0 "$deb" 2>&1 | grep '^E: ')
            if [ -z "$errors" ]; then ok "$name: lintian reports no errors"
            else bad "$name: lintian errors: $(tr '\n' ';' <<<"$errors")"; fi
        else
            bad "lintian is missing (bash packaging/setup-deps.sh)"
        fi
    fi
done

echo "test-deb: $passed passed, $failed failed"
[ "$failed" -eq 0 ]
