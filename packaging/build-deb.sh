#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# Builds the Debian packages of NeuroHand:
#   bash packaging/build-deb.sh [amd64|arm64] [--tree DIR] [--trainer ON|OFF|AUTO] [--lintian]
#
#   amd64 (default: this machine's architecture)
#           configures a Release tree build/deb-amd64 with Debian's hardening flags
#           (dpkg-buildflags), builds it and runs `cpack -G DEB`
#   arm64   the same through packaging/cross-build-arm64.sh (Debian multiarch cross-build;
#           GUI included when its :arm64 packages are installable, see docs/deployment.md)
#   --tree DIR     package an already built tree instead (e.g. build/dev after its build;
#                  nothing is compiled)
#   --trainer X    NEUROHAND_WITH_TRAINER of the new tree (default AUTO: the neurohand-trainer
#                  package is built when libtorch is installed)
#   --lintian      run lintian on the result (errors fail the script)
#
# The packages land in <tree>/packages/:
#   neurohand_<version>-<release>_<arch>.deb, neurohand-trainer_<version>-<release>_<arch>.deb
set -euo pipefail
cd "$(dirname "$0")/.."

arch=$(dpkg --print-architecture)
tree=""
trainer=AUTO
lintian=0
while [ $# -gt 0 ]; do
    case "$1" in
        amd64|arm64) arch="$1" ;;
        --tree) tree="$2"; shift ;;
        --trainer) trainer="$2"; shift ;;
        --lintian) lintian=1 ;;
        -h|--help) sed -n '3,18p' "$0"; exit 0 ;;
        *) echo "build-deb: unknown argument '$1' (see --help)" >&2; exit 2 ;;
    esac
    shift
done

# dpkg-shlibdeps (Depends), strip, lintian.
need=(dpkg-dev file)
if [ "$lintian" = 1 ]; then need+=(lintian); fi
missing=()
for p in "${need[@]}"; do
    dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q 'install ok installed' || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
    SUDO=""; if [ "$(id -u)" -ne 0 ]; then SUDO="sudo"; fi
    $SUDO apt-get update -qq
    DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi

if [ -n "$tree" ]; then
    [ -f "$tree/CPackConfig.cmake" ] ||
        { echo "build-deb: $tree is not a configured NeuroHand build tree" >&2; exit 2; }
    built_arch=$(sed -n 's/^set(CPACK_DEBIAN_PACKAGE_ARCHITECTURE "\(.*\)")$/\1/p' "$tree/CPackConfig.cmake")
    if [ "$built_arch" != "$arch" ]; then
        echo "build-deb: $tree builds $built_arch, not $arch" >&2
        exit 2
    fi
    # The tree is packaged as built (building all of a dev tree here would also build its tests);
    # cpack stops with "file INSTALL cannot find" when a program is missing.
elif [ "$arch" = arm64 ] && [ "$(dpkg --print-architecture)" != arm64 ]; then
    tree=build/deb-arm64
    gui_flag=()
    # The GUI cross-builds when its :arm64 -dev packages co-install (see docs/deployment.md).
    if [ "${NEUROHAND_ARM64_GUI:-1}" = 1 ]; then gui_flag=(--gui); fi
    bash packaging/cross-build-arm64.sh "${gui_flag[@]}" --no-tests --build-dir "$tree"
else
    tree=build/deb-$arch
    launcher=()
    if command -v ccache >/dev/null; then
        launcher=(-DCMAKE_C_COMPILER_LAUNCHER=ccache -DCMAKE_CXX_COMPILER_LAUNCHER=ccache)
    fi
    # Debian's hardening flags (stack protector, fortify, format security, relro/now); -g
    # dropped: the packaged binaries are stripped anyway.
    export DEB_BUILD_MAINT_OPTIONS="hardening=+all"
    strip_g() { sed -e 's/\(^\| \)-g\( \|$\)/ /g'; }
    cflags="$(dpkg-buildflags --get CFLAGS | strip_g) $(dpkg-buildflags --get CPPFLAGS)"
    cxxflags="$(dpkg-buildflags --get CXXFLAGS | strip_g) $(dpkg-buildflags --get CPPFLAGS)"
    ldflags="$(dpkg-buildflags --get LDFLAGS)"
    cmake -S . -B "$tree" -G Ninja -DCMAKE_BUILD_TYPE=Release \
        -DNEUROHAND_BUILD_TESTS=OFF -DNEUROHAND_BUILD_BENCHMARKS=OFF \
        -DNEUROHAND_WITH_TRAINER="$trainer" \
        -DCMAKE_C_FLAGS="$cflags" -DCMAKE_CXX_FLAGS="$cxxflags" \
        -DCMAKE_EXE_LINKER_FLAGS="$ldflags" "${launcher[@]}"
    nice cmake --build "$tree" -j "$(nproc)"
fi

rm -f "$tree"/packages/*.deb
# dpkg-shlibdeps must resolve the target architecture's libraries.
(cd "$tree" && DEB_HOST_ARCH="$arch" cpack -G DEB)
debs=("$tree"/packages/*.deb)
[ -e "${debs[0]}" ] || { echo "build-deb: cpack made no package" >&2; exit 1; }
for d in "${debs[@]}"; do
    echo "build-deb: $d ($(du -h "$d" | cut -f1))"
done
if [ "$lintian" = 1 ]; then
    status=0
    for d in "${debs[@]}"; do
        lintian --tag-display-limit 0 "$d" || true
        if lintian "$d" 2>&1 | grep -q '^E: '; then status=1; fi
    done
    [ "$status" -eq 0 ] || { echo "build-deb: lintian reported errors" >&2; exit 1; }
fi
