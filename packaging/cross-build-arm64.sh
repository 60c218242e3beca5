#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# Cross-builds NeuroHand for arm64 (NVIDIA Jetson and other aarch64 boards with a Debian 12 /
# Ubuntu 22.04 userland) on a Debian 12 amd64 machine with Debian multiarch, runs the engine's
# unit tests under qemu-user, and optionally builds the arm64 .deb.
#
#   bash packaging/cross-build-arm64.sh [--gui] [--deb] [--no-tests] [--build-dir DIR] [--jobs N]
#
#   (default)   the engine libraries, neurohand-cli and the engine unit-test programs (GUI off,
#               trainer off); each test program then runs to its end under qemu-aarch64-static,
#               bounded by NEUROHAND_QEMU_TIMEOUT seconds (default 900) per program; the
#               pass/fail counts land in <build-dir>/qemu-tests.txt
#   --gui       also the Qt Widgets GUI (needs the :arm64 Qt Widgets/Svg/PrintSupport/Linguist,
#               Multimedia, TextToSpeech (whose CMake package needs qt6-declarative-dev) and
#               QCustomPlot -dev packages, installed by this script); `neurohand --version`
#               runs under qemu (offscreen)
#   --deb       then `cpack -G DEB`: <build-dir>/packages/neurohand_<version>-<release>_arm64.deb,
#               checked (dpkg-deb -I/-c: Architecture arm64, Depends on installed arm64
#               packages) and its programs run under qemu from a `dpkg -x` root (--version;
#               with the GUI also `neurohand --demo` offscreen for 30 s)
#
# One command for everything: bash packaging/cross-build-arm64.sh --gui --deb
#
# What it installs (once; see docs/deployment.md for which -dev packages cannot be co-installed
# with their amd64 twins and how that is worked around): crossbuild-essential-arm64,
# qemu-user-static, and the :arm64 libraries the engine links.
set -euo pipefail
cd "$(dirname "$0")/.."

gui=OFF
deb=0
tests=1
build_dir=build/arm64
jobs=$(nproc)
while [ $# -gt 0 ]; do
    case "$1" in
        --gui) gui=ON ;;
        --deb) deb=1 ;;
        --no-tests) tests=0 ;;
        --build-dir) build_dir="$2"; shift ;;
        --jobs) jobs="$2"; shift ;;
        -h|--help) sed -n '3,25p' "$0"; exit 0 ;;
        *) echo "cross-build-arm64: unknown argument '$1' (see --help)" >&2; exit 2 ;;
    esac
    shift
done

SUDO=""
if [ "$(id -u)" -ne 0 ]; then SUDO="sudo"; fi
export DEBIAN_FRONTEND=noninteractive

# 1. Debian multiarch: the arm64 architecture, the cross toolchain, qemu, the :arm64 libraries.
#    Every package here is Multi-Arch: same (co-installs with the amd64 one) or foreign. Not
#    installable next to amd64 and therefore NOT in this list: libopencv-dev (the CMake config;
#    packaging/cross/opencv4 replaces it) and libbiosig-dev (pulls libdcmtk-dev, not
#    Multi-Arch: same; the header biosig.h comes from the amd64 libbiosig-dev and the library
#    from libbiosig3:arm64). Eigen, nlohmann-json and GoogleTest's sources are
#    architecture-independent and come from the amd64 installation.
arm64_packages=(
    qt6-base-dev:arm64 qt6-serialport-dev:arm64 qt6-websockets-dev:arm64 libqt6sql6-sqlite:arm64
    libopencv-core-dev:arm64 libopencv-imgproc-dev:arm64 libopencv-dnn-dev:arm64
    libopencv-ml-dev:arm64 libbiosig3:arm64 libpugixml-dev:arm64 libsqlite3-dev:arm64
    libsodium-dev:arm64 libhidapi-dev:arm64 libssl-dev:arm64 libgl-dev:arm64
    libgtest-dev:arm64 libgmock-dev:arm64
)
if [ "$gui" = ON ]; then
    arm64_packages+=(qt6-svg-dev:arm64 qt6-tools-dev:arm64 libqcustomplot-dev:arm64
                     qt6-multimedia-dev:arm64 qt6-speech-dev:arm64 qt6-declarative-dev:arm64
                     libqt6svg6:arm64 qt6-qpa-plugins:arm64)
fi
host_packages=(crossbuild-essential-arm64 qemu-user-static binfmt-support dpkg-dev
               qt6-base-dev qt6-base-dev-tools libbiosig-dev libeigen3-dev nlohmann-json3-dev
               ninja-build cmake ccache)

if ! dpkg --print-foreign-architectures | grep -qx arm64; then
    echo "cross-build-arm64: adding the arm64 architecture (dpkg --add-architecture arm64)"
    $SUDO dpkg --add-architecture arm64
    $SUDO apt-get update -qq
fi
missing=()
for p in "${host_packages[@]}" "${arm64_packages[@]}"; do
    if ! dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q 'install ok installed'; then
        missing+=("$p")
    fi
done
if [ ${#missing[@]} -gt 0 ]; then
    echo "cross-build-arm64: installing ${#missing[@]} package(s): ${missing[*]}"
    $SUDO apt-get update -qq
    $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
fi

# 2. Configure with the multiarch toolchain file.
launcher=()
if command -v ccache >/dev/null; then
    launcher=(-DCMAKE_C_COMPILER_LAUNCHER=ccache -DCMAKE_CXX_COMPILER_LAUNCHER=ccache)
fi
cmake -S . -B "$build_dir" -G Ninja --toolchain packaging/aarch64-linux-gnu.cmake \
    -DCMAKE_BUILD_TYPE=Release -DNEUROHAND_BUILD_GUI="$gui" -DNEUROHAND_WITH_TRAINER=OFF \
    -DNEUROHAND_BUILD_BENCHMARKS=OFF -DNEUROHAND_BUILD_TESTS="$([ "$tests" = 1 ] && echo ON || echo OFF)" \
    -DNEUROHAND_BIOSIG_LIBRARY=/usr/lib/aarch64-linux-gnu/libbiosig.so.3 \
    -U CMAKE_CROSSCOMPILING_EMULATOR "${launcher[@]}"

# 3. Build: the CLI (and the GUI) and the engine's unit-test executables.
engine_tests=(neurohand_engine_core_test neurohand_dsp_test neurohand_data_test
              neurohand_model_test neurohand_calibration_test neurohand_emotiv_test
              neurohand_exo_test neurohand_realtime_test neurohand_session_test)
targets=(neurohand-cli)
if [ "$gui" = ON ]; then targets+=(neurohand); fi
if [ "$tests" = 1 ]; then targets+=("${engine_tests[@]}"); fi
nice -n 10 cmake --build "$build_dir" --target "${targets[@]}" -j "$jobs"

for t in "${targets[@]}"; do
    f=$(find "$build_dir" -type f -name "$t" -perm -u+x | head -n 1)
    file -b "$f" | grep -q 'ARM aarch64' ||
        { echo "cross-build-arm64: $t is not an arm64 executable: $(file -b "$f")" >&2; exit 1; }
done
echo "cross-build-arm64: built for arm64: ${targets[*]}"

# qemu-user runs each arm64 program directly (no binfmt_misc needed) and WITHOUT `-L`: the
# program's interpreter /lib/ld-linux-aarch64.so.1 and every library then come from the
# multiarch :arm64 packages (libc6:arm64 ...). `-L /usr/aarch64-linux-gnu` must not be used:
# qemu then loads the dynamic loader of the cross toolchain (libc6-arm64-cross, a different
# glibc build) while libc.so.6 and everything else still come from /lib/aarch64-linux-gnu,
# and with that mismatched ld.so/libc pair the first pthread_create of a process never
# returns (qemu spins in ld.so's symbol lookup): every test that starts a thread "hung".
unset QEMU_LD_PREFIX
qemu=(qemu-aarch64-static)
export QT_QPA_PLATFORM=offscreen
failed=() # test programs that failed under qemu: reported (exit 1) after the package is built

# 4. The engine unit tests under qemu-user, each program to its end (or its timeout). Tests that
#    need ../shared/data run when it is there and are skipped visibly when not.
if [ "$tests" = 1 ]; then
    "${qemu[@]}" "$build_dir"/app/neurohand-cli --version
    export NEUROHAND_SHARED_DATA_DIR="${NEUROHAND_SHARED_DATA_DIR:-$PWD/../shared/data}"
    summary="$build_dir/qemu-tests.txt"
    printf '%-28s %6s %6s %6s %7s %6s %8s\n' program tests passed failed skipped exit seconds >"$summary"
    for t in "${engine_tests[@]}"; do
        f=$(find "$build_dir/tests" -type f -name "$t" -perm -u+x | head -n 1)
        log="$build_dir/$t.qemu.log"
        echo "cross-build-arm64: running $t under qemu-aarch64"
        start=$(date +%s)
        rc=0
        timeout "${NEUROHAND_QEMU_TIMEOUT:-900}" "${qemu[@]}" "$f" >"$log" 2>&1 || rc=$?
        seconds=$(( $(date +%s) - start ))
        # Counted from the per-test lines, so a program stopped by the timeout still shows how
        # far it got (exit 124).
        started=$(grep -c '^\[ RUN      \]' "$log" || true)
        passed=$(grep -c '^\[       OK \]' "$log" || true)
        failures=$(grep -cE '^\[  FAILED  \] [^ ]+ \(' "$log" || true)
        skipped=$(grep -cE '^\[  SKIPPED \] [^ ]+ \(' "$log" || true)
        printf '%-28s %6s %6s %6s %7s %6s %8s\n' "$t" "$started" "$passed" "$failures" \
            "$skipped" "$rc" "$seconds" | tee -a "$summary"
        if [ "$rc" -ne 0 ]; then failed+=("$t"); fi
    done
    if [ ${#failed[@]} -eq 0 ]; then
        echo "cross-build-arm64: all ${#engine_tests[@]} engine unit-test programs passed under qemu-aarch64 ($summary)"
    fi
fi
if [ "$gui" = ON ]; then
    "${qemu[@]}" "$build_dir"/app/neurohand --version
fi

# 5. The arm64 package (dpkg-shlibdeps resolves the arm64 libraries with DEB_HOST_ARCH=arm64),
#    checked, extracted into a temporary root and its programs run from there under qemu.
if [ "$deb" = 1 ]; then
    rm -f "$build_dir"/packages/*.deb
    (cd "$build_dir" && DEB_HOST_ARCH=arm64 cpack -G DEB)
    ls -l "$build_dir"/packages/*.deb
    main_deb=$(ls "$build_dir"/packages/neurohand_*_arm64.deb)
    dpkg-deb -I "$main_deb"
    [ "$(dpkg-deb -f "$main_deb" Architecture)" = arm64 ] ||
        { echo "cross-build-arm64: $main_deb is not Architecture: arm64" >&2; exit 1; }
    # Every package Depends names must be an installed :arm64 (or :all) package, i.e.
    # dpkg-shlibdeps looked at the arm64 libraries, not at their amd64 twins.
    for dep in $(dpkg-deb -f "$main_deb" Depends | tr ',|' '\n' | sed 's/(.*)//; s/ //g' | sort -u); do
        ok=$( (dpkg-query -W -f='${Status} ${Architecture}\n' "$dep:arm64" 2>/dev/null;
               dpkg-query -W -f='${Status} ${Architecture}\n' "$dep" 2>/dev/null) |
             grep -cE '^install ok installed (arm64|all)$' || true)
        if [ "$ok" -eq 0 ]; then # a virtual package (qt6-websockets-abi): Provided by one?
            ok=$(dpkg-query -W -f='${Status} ${Architecture} ${Provides}\n' |
                 grep -E '^install ok installed arm64 ' | sed 's/([^)]*)//g; s/,/ /g' |
                 grep -cw -- "$dep" || true)
        fi
        [ "$ok" -gt 0 ] || { echo "cross-build-arm64: Depends '$dep' is no installed arm64 package" >&2; exit 1; }
    done
    echo "cross-build-arm64: every Depends of $(basename "$main_deb") is an installed arm64/all package"
    dpkg-deb -c "$main_deb"
    root=$(mktemp -d)
    trap 'rm -rf "$root"' EXIT
    dpkg -x "$main_deb" "$root"
    for p in "$root"/usr/bin/*; do
        file -b "$p" | grep -q 'ARM aarch64' ||
            { echo "cross-build-arm64: $p in the package is not arm64" >&2; exit 1; }
        echo "cross-build-arm64: from the extracted package: $("${qemu[@]}" "$p" --version)"
    done
    # The extracted GUI in demo mode (offscreen, its own data folder) for 30 s: it must create
    # the demo database, log the demo therapist in and end with 0 on SIGINT.
    if [ -x "$root/usr/bin/neurohand" ]; then
        HOME="$root/home" timeout -s INT 30 "${qemu[@]}" "$root/usr/bin/neurohand" --demo \
            --data-dir "$root/data" --page session >"$build_dir/gui-demo.qemu.log" 2>&1 || true
        if grep -q 'logged in: "demo"' "$build_dir/gui-demo.qemu.log" &&
           grep -q 'exiting with code 0' "$build_dir/gui-demo.qemu.log" &&
           [ -s "$root/data/demo.sqlite" ]; then
            echo "cross-build-arm64: extracted neurohand --demo ran 30 s under qemu and ended with 0"
        else
            echo "cross-build-arm64: extracted neurohand --demo failed (log: $build_dir/gui-demo.qemu.log)" >&2
            failed+=(neurohand--demo)
        fi
    fi
fi

if [ ${#failed[@]} -gt 0 ]; then
    echo "cross-build-arm64: FAILED under qemu: ${failed[*]} (logs: $build_dir/<test>.qemu.log," \
         "counts: $build_dir/qemu-tests.txt)" >&2
    exit 1
fi
