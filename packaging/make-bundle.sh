#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# Makes the self-contained NeuroHand bundle of one architecture: a folder and a tarball that run
# on a Linux system without Debian 12 or Qt (NVIDIA Jetson Linux / Ubuntu 18.04 or 22.04, older
# Debian ...): the programs, the model, the translations, the Qt plugins and every shared library
# they load from this Debian 12 machine, glibc and its loader included, started by a launcher
# through the bundled loader (`ld-linux… --library-path <bundle>/lib`).
#
#   bash packaging/make-bundle.sh [amd64|arm64] [--tree DIR] [--out DIR] [--no-tarball]
#
#   amd64 (default: this machine's architecture)  from the build tree build/dev
#   arm64   from the cross-build tree build/arm64 (bash packaging/cross-build-arm64.sh --gui)
#   --tree DIR     the built tree to take the programs from (neurohand and neurohand-cli built)
#   --out DIR      where the bundle goes (default <tree>/bundle)
#   --no-tarball   the folder only
#   --cli-only     without the GUI (a tree where only neurohand-cli is built); the Qt plugins and
#                  the station script are bundled all the same
#
# Result: <out>/neurohand-<version>-<arch>/ and <out>/neurohand-<version>-<arch>.tar.xz.
# The library closure follows the ELF DT_NEEDED entries (readelf, which reads any architecture's
# ELF files; no ldd, so an arm64 bundle is made on an amd64 machine) of the programs and of the
# Qt plugins, looked up in RUNPATH and the multiarch directories of the target. Each bundled file's
# Debian package is found with `dpkg -S`; its /usr/share/doc/<package>/copyright is copied into
# share/doc/licences/<package>/ and the list of files, packages and versions goes into
# share/doc/neurohand-bundle/MANIFEST. What comes from the host at run time: see
# docs/deployment.md ("Self-contained bundle").
set -euo pipefail
cd "$(dirname "$0")/.."

arch=$(dpkg --print-architecture)
tree=""
out=""
tarball=1
gui=1
while [ $# -gt 0 ]; do
    case "$1" in
        amd64|arm64) arch="$1" ;;
        --tree) tree="$2"; shift ;;
        --out) out="$2"; shift ;;
        --no-tarball) tarball=0 ;;
        --cli-only) gui=0 ;;
        -h|--help) sed -n '3,/^set /{/^set /d;s/^# \{0,1\}//;p}' "$0"; exit 0 ;;
        *) echo "make-bundle: unknown argument '$1' (see --help)" >&2; exit 2 ;;
    esac
    shift
done
case "$arch" in
    amd64) triplet=x86_64-linux-gnu; machine='Advanced Micro Devices X86-64'; loader=ld-linux-x86-64.so.2 ;;
    arm64) triplet=aarch64-linux-gnu; machine='AArch64'; loader=ld-linux-aarch64.so.1 ;;
esac
if [ -z "$tree" ]; then
    if [ "$arch" = "$(dpkg --print-architecture)" ]; then tree=build/dev; else tree=build/$arch; fi
fi
[ -x "$tree/app/neurohand-cli" ] && { [ "$gui" = 0 ] || [ -x "$tree/app/neurohand" ]; } ||
    { echo "make-bundle: $tree/app has no neurohand and neurohand-cli (build them first)" >&2; exit 2; }
out=${out:-$tree/bundle}

# What the bundle takes from Debian besides the programs' own libraries: the Qt plugins, fonts,
# keyboard data, X11 locale data, Qt's own translations. Installed when missing.
suffix=""
if [ "$arch" != "$(dpkg --print-architecture)" ]; then suffix=":$arch"; fi
need=(binutils file xz-utils dpkg-dev fonts-dejavu-core fonts-noto-core xkb-data libx11-data
      fontconfig-config qt6-translations-l10n libc-bin
      "qt6-qpa-plugins$suffix" "libqt6sql6-sqlite$suffix" "libqt6sql6-psql$suffix"
      "libqt6svg6$suffix")
# Spoken cues (a GUI built with Qt TextToSpeech): its two Debian engines, flite (voices inside the
# bundle) and speechd (the host's speech-dispatcher).
speech=0
if [ "$gui" = 1 ] && readelf -d "$tree/app/neurohand" | grep -q 'NEEDED.*\[libQt6TextToSpeech\.so'; then
    speech=1
    need+=("qt6-speech-flite-plugin$suffix" "qt6-speech-speechd-plugin$suffix")
fi
missing=()
for p in "${need[@]}"; do
    dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q 'install ok installed' || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
    echo "make-bundle: installing ${#missing[@]} package(s): ${missing[*]}"
    SUDO=""; if [ "$(id -u)" -ne 0 ]; then SUDO="sudo"; fi
    $SUDO apt-get update -qq
    DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi
strip_tool=strip
if [ "$arch" = arm64 ] && [ "$(dpkg --print-architecture)" != arm64 ]; then
    strip_tool=aarch64-linux-gnu-strip
fi

version=$(sed -n 's/^set(CPACK_PACKAGE_VERSION "\(.*\)")$/\1/p' "$tree/CPackConfig.cmake")
name=neurohand-$version-$arch
bundle=$out/$name
rm -rf "$bundle" "$out/$name.tar.xz"
mkdir -p "$bundle"
bundle=$(cd "$bundle" && pwd)

# 1. The programs, model, man pages, desktop entry, kiosk files, udev rules and documents, as the
#    .deb has them (cmake --install per component, stripped), under the bundle instead of /usr.
components=(cli model udev docs)
if [ "$gui" = 1 ]; then components+=(gui); fi
for c in "${components[@]}"; do
    cmake --install "$tree" --prefix "$bundle" --component "$c" >/dev/null
done
for p in "$bundle"/bin/*; do "$strip_tool" --strip-unneeded "$p"; done

# 2. Qt plugins (dlopen()ed, so not in DT_NEEDED): the display back-ends (xcb for X11, eglfs and
#    linuxfb for a screen without a desktop, offscreen/minimal for headless runs, vnc), their GL
#    integrations, touch/keyboard input for eglfs/linuxfb, images, SVG icons, SQL drivers, TLS.
qtplugins=/usr/lib/$triplet/qt6/plugins
plugin_groups=(platforms xcbglintegrations egldeviceintegrations generic imageformats iconengines
               sqldrivers tls platforminputcontexts)
for g in "${plugin_groups[@]}"; do
    [ -d "$qtplugins/$g" ] || { echo "make-bundle: $qtplugins/$g is missing" >&2; exit 1; }
    mkdir -p "$bundle/lib/qt6/plugins/$g"
    cp -L "$qtplugins/$g"/*.so "$bundle/lib/qt6/plugins/$g/"
done
for want in platforms/libqxcb.so platforms/libqeglfs.so platforms/libqlinuxfb.so \
            platforms/libqoffscreen.so sqldrivers/libqsqlite.so sqldrivers/libqsqlpsql.so; do
    [ -f "$bundle/lib/qt6/plugins/$want" ] ||
        { echo "make-bundle: Qt plugin $want is missing for $arch" >&2; exit 1; }
done
# Sound: Qt Multimedia 6.4 plays the cue sounds (QSoundEffect) through its built-in PulseAudio
# client (libpulse, a DT_NEEDED library: talks to the host's PulseAudio or PipeWire server over
# its socket); its media plugins (multimedia/: GStreamer, FFmpeg) are not loaded by NeuroHand (seen
# in /proc/PID/maps while cues played) and are left out.
# Speech: Qt prefers the speechd engine (priority 80, over flite's 50) and, when the host has no
# speech-dispatcher, does not fall back to flite: so the speechd plugin sits in a plugin folder of
# its own that the launcher adds only on a host with speech-dispatcher (packaging/bundle/launcher.in).
# flite's voices are dlopen()ed by name (libflite_cmu_us_<voice>.so.1): bundled below.
if [ "$speech" = 1 ]; then
    mkdir -p "$bundle/lib/qt6/plugins/texttospeech" "$bundle/lib/qt6/plugins-speechd/texttospeech"
    cp -L "$qtplugins/texttospeech/libqtexttospeech_flite.so" "$bundle/lib/qt6/plugins/texttospeech/"
    cp -L "$qtplugins/texttospeech/libqtexttospeech_speechd.so" \
        "$bundle/lib/qt6/plugins-speechd/texttospeech/"
fi

# 3. The library closure over DT_NEEDED, resolved like ld.so would on the build machine (RUNPATH,
#    then the target's multiarch directories), every candidate checked for the target machine.
search_dirs=(/lib/$triplet /usr/lib/$triplet)
for conf in /etc/ld.so.conf.d/*.conf; do
    while read -r d; do
        case "$d" in /*"$triplet"*) [ -d "$d" ] && search_dirs+=("$d") ;; esac
    done <"$conf"
done
declare -A origin=()  # bundled soname -> the file it was copied from
queue=()
elf_machine() { readelf -h "$1" 2>/dev/null | sed -n 's/^ *Machine: *//p'; }
needed_of() { readelf -d "$1" | sed -n 's/.*(NEEDED).*\[\(.*\)\]/\1/p'; }
runpath_of() { readelf -d "$1" | sed -n 's/.*(R\(UN\)\{0,1\}PATH).*\[\(.*\)\]/\2/p' | tr ':' '\n'; }
resolve() { # resolve SONAME FROM-FILE: prints the path of the library, or nothing
    local so="$1" from="$2" d rp
    local dirs=()
    while read -r rp; do
        [ -n "$rp" ] && dirs+=("${rp//\$ORIGIN/$(dirname "$(readlink -f "$from")")}")
    done < <(runpath_of "$from")
    dirs+=("${search_dirs[@]}")
    for d in "${dirs[@]}"; do
        if [ -e "$d/$so" ] && [ "$(elf_machine "$d/$so")" = "$machine" ]; then
            echo "$d/$so"
            return
        fi
    done
}
add_deps_of() {
    local f="$1" so path
    for so in $(needed_of "$f"); do
        [ -n "${origin[$so]:-}" ] && continue
        path=$(resolve "$so" "$f")
        [ -n "$path" ] || { echo "make-bundle: $so (needed by $f) not found for $arch" >&2; exit 1; }
        origin[$so]=$path
        cp -L "$path" "$bundle/lib/$so"
        chmod u+w "$bundle/lib/$so"
        queue+=("$bundle/lib/$so")
    done
}
mkdir -p "$bundle/lib"
plugin_dirs=("$bundle/lib/qt6/plugins")
if [ "$speech" = 1 ]; then plugin_dirs+=("$bundle/lib/qt6/plugins-speechd"); fi
while read -r f; do queue+=("$f"); done < <(find "$bundle/bin" "${plugin_dirs[@]}" -type f)
# glibc's NSS modules beyond files/dns (which libc.so.6 holds since 2.34) are dlopen()ed:
# compat and hesiod from libc6 itself, so that "passwd: compat" of an older nsswitch.conf works.
dlopened=(libnss_compat.so.2 libnss_hesiod.so.2)
if [ "$speech" = 1 ]; then
    for p in /usr/lib/$triplet/libflite_cmu_us_*.so.1; do dlopened+=("$(basename "$p")"); done
fi
for so in "${dlopened[@]}"; do
    p=$(resolve "$so" "$bundle/bin/neurohand-cli")
    if [ -n "$p" ]; then origin[$so]=$p; cp -L "$p" "$bundle/lib/$so"; queue+=("$bundle/lib/$so"); fi
done
i=0
while [ $i -lt ${#queue[@]} ]; do
    f=${queue[$i]}
    i=$((i + 1))
    [ "$(elf_machine "$f")" = "$machine" ] ||
        { echo "make-bundle: $f is not a $machine ELF file" >&2; exit 1; }
    add_deps_of "$f"
done
[ -f "$bundle/lib/$loader" ] || { echo "make-bundle: the loader $loader was not bundled" >&2; exit 1; }
chmod 755 "$bundle/lib/$loader"
# Debug sections of the copied libraries are already split off by Debian; the programs' own are
# stripped above.
echo "make-bundle: ${#origin[@]} libraries, $(find "${plugin_dirs[@]}" -name '*.so' | wc -l) Qt plugins"

# 4. Data the libraries open at run time: Qt's paths (qt.conf next to the loader, which is what
#    /proc/self/exe and so QCoreApplication::applicationDirPath() name when the programs start
#    through it, and next to the programs), fonts with their own fontconfig configuration, XKB
#    keyboard data, X11 compose tables, glibc's C.UTF-8 locale, Qt's translations.
for d in "$bundle/lib" "$bundle/bin"; do
    cat >"$d/qt.conf" <<'EOF'
[Paths]
Prefix=..
Libraries=lib
Plugins=lib/qt6/plugins
Translations=share/qt6/translations
Data=share/qt6
EOF
done
data_files=()
mkdir -p "$bundle/share/fonts" "$bundle/etc/fonts/conf.d"
for f in /usr/share/fonts/truetype/dejavu/DejaVuSans*.ttf \
         /usr/share/fonts/truetype/noto/NotoSans-{Regular,Bold}.ttf \
         /usr/share/fonts/truetype/noto/NotoSansArabic-{Regular,Bold}.ttf \
         /usr/share/fonts/truetype/noto/NotoNaskhArabic-{Regular,Bold}.ttf; do
    [ -f "$f" ] || continue
    cp "$f" "$bundle/share/fonts/"
    data_files+=("$f")
done
for f in /etc/fonts/conf.d/*.conf; do
    cp -L "$f" "$bundle/etc/fonts/conf.d/"
    data_files+=("$(readlink -f "$f")")
done
cat >"$bundle/etc/fonts/fonts.conf" <<'EOF'
<?xml version="1.0"?>
<!DOCTYPE fontconfig SYSTEM "urn:fontconfig:fonts.dtd">
<!-- NeuroHand bundle: only the bundled fonts, a cache of its own (never the host's). -->
<fontconfig>
  <dir prefix="relative">../../share/fonts</dir>
  <cachedir prefix="xdg">neurohand-bundle/fontconfig</cachedir>
  <include ignore_missing="yes" prefix="relative">conf.d</include>
</fontconfig>
EOF
mkdir -p "$bundle/share/X11"
cp -rL /usr/share/X11/xkb "$bundle/share/X11/xkb"
cp -rL /usr/share/X11/locale "$bundle/share/X11/locale"
data_files+=(/usr/share/X11/xkb/rules/evdev /usr/share/X11/locale/locale.alias)
mkdir -p "$bundle/lib/locale"
cp -r /usr/lib/locale/C.utf8 "$bundle/lib/locale/"
data_files+=(/usr/lib/locale/C.utf8/LC_CTYPE)
mkdir -p "$bundle/share/qt6/translations"
for ts in translations/neurohand_*.ts; do
    lang=${ts##*/neurohand_}; lang=${lang%.ts}
    for qm in /usr/share/qt6/translations/qt{base,_help}_"$lang".qm \
              /usr/share/qt6/translations/qtserialport_"$lang".qm \
              /usr/share/qt6/translations/qtwebsockets_"$lang".qm; do
        [ -f "$qm" ] || continue
        cp "$qm" "$bundle/share/qt6/translations/"
        data_files+=("$qm")
    done
done

# 5. The launchers: one per program, at the top of the bundle.
programs=(neurohand-cli)
if [ "$gui" = 1 ]; then programs+=(neurohand); fi
for prog in "${programs[@]}"; do
    sed -e "s|@PROGRAM@|$prog|g" -e "s|@LOADER@|$loader|g" packaging/bundle/launcher.in \
        >"$bundle/$prog"
    chmod 755 "$bundle/$prog"
done
cp packaging/bundle/install-station.sh "$bundle/install-station.sh"
chmod 755 "$bundle/install-station.sh"
cp packaging/bundle/README.bundle "$bundle/README"
cp COPYING "$bundle/COPYING"

# 6. Licences: the copyright file of every Debian package a bundled file comes from.
# One pass over dpkg's file lists (dpkg -S per file takes a second each): every spelling of each
# source path (as found, resolved, with and without the /usr of the merged /usr).
declare -A plugin_origin=() # bundled plugin (relative to the bundle) -> the file it came from
for d in "${plugin_dirs[@]}"; do
    while read -r f; do
        plugin_origin[${d#"$bundle"/}/${f#./}]=$qtplugins/${f#./}
    done < <(cd "$d" && find . -name '*.so')
done
sources=("${origin[@]}" "${data_files[@]}" "${plugin_origin[@]}")
spellings=$(mktemp)
for f in "${sources[@]}"; do
    r=$(readlink -f "$f")
    printf '%s\n' "$f" "$r" "${r#/usr}" "/usr$r" "$(dirname "$f")/$(basename "$r")"
done | sort -u >"$spellings"
declare -A owner=() # path spelling -> package
while read -r line; do # /var/lib/dpkg/info/<package>[:<arch>].list:<path>
    pkg=${line%%.list:*}
    pkg=${pkg##*/}
    owner[${line#*.list:}]=${pkg%%:*}
done < <(grep -H -F -x -f "$spellings" /var/lib/dpkg/info/*.list)
rm -f "$spellings"
package_of() { # the Debian package (without :arch) that holds a file, or nothing
    local f="$1" r p
    r=$(readlink -f "$f")
    for p in "$f" "$r" "${r#/usr}" "/usr$r" "$(dirname "$f")/$(basename "$r")"; do
        if [ -n "${owner[$p]:-}" ]; then echo "${owner[$p]}"; return; fi
    done
}
manifest="$bundle/share/doc/neurohand-bundle/MANIFEST"
mkdir -p "$(dirname "$manifest")" "$bundle/share/doc/licences"
{
    echo "# NeuroHand $version bundle for $arch, made $(date -u +%Y-%m-%dT%H:%M:%SZ) on $(. /etc/os-release && echo "$PRETTY_NAME")"
    echo "# bundled file <- host file (Debian package version)"
} >"$manifest"
declare -A packages=()
record() { # record BUNDLED SOURCE
    local pkg ver
    pkg=$(package_of "$2")
    [ -n "$pkg" ] || { echo "make-bundle: no Debian package holds $2" >&2; exit 1; }
    if [ -z "${packages[$pkg]:-}" ]; then
        ver=$( (dpkg-query -W -f='${Version}\n' "$pkg:$arch" 2>/dev/null ||
                dpkg-query -W -f='${Version}\n' "$pkg") | head -n 1)
        packages[$pkg]=$ver
        mkdir -p "$bundle/share/doc/licences/$pkg"
        cp -L "/usr/share/doc/$pkg/copyright" "$bundle/share/doc/licences/$pkg/copyright"
    fi
    echo "$1 <- $2 ($pkg ${packages[$pkg]})" >>"$manifest"
}
for so in $(printf '%s\n' "${!origin[@]}" | sort); do record "lib/$so" "${origin[$so]}"; done
for f in $(printf '%s\n' "${!plugin_origin[@]}" | sort); do record "$f" "${plugin_origin[$f]}"; done
for f in "${data_files[@]}"; do record "(data) $f" "$f"; done
echo "make-bundle: licences of ${#packages[@]} Debian packages in share/doc/licences"

# 7. The tarball.
if [ "$tarball" = 1 ]; then
    tar -C "$out" -cf - "$name" | nice xz -T2 -6 >"$out/$name.tar.xz"
    echo "make-bundle: $out/$name.tar.xz ($(du -h "$out/$name.tar.xz" | cut -f1))"
fi
echo "make-bundle: $bundle ($(du -sh "$bundle" | cut -f1))"
