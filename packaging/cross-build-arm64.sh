#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# Cross-builds NeuroHand for arm64 (NVIDIA Jetson and other aarch64 boards with a Debian 12 /
# Ubuntu 22.04 userland) on a Debian 12 amd64 machine with Debian multiarch, runs the engine's
# unit tests under qemu-user, and optionally builds the arm64 .deb.
#
#   bash packaging/cross-build-arm64.sh [--gui] [--deb] [--no-tests] [--build-dir DIR] [--jobs N]
#
#   (default)   the engine libraries, neurohand-cli and the engine unit tests (GUI off, trainer
#               off); the tests run under qemu-aarch64 (ctest -L unit on the engine tests)
#   --gui       also the Qt Widgets GUI (needs the :arm64 Qt Widgets/Svg/PrintSupport/Linguist
#               and QCustomPlot -dev packages, installed by this script)
#   --deb       then `cpack -G DEB`: build/arm64/packages/neurohand_<version>_arm64.deb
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
        -h|--help) sed -n '3,18p' "$0"; exit 0 ;;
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
    "${launcher[@]}"

# 3. Build: the CLI (and the GUI) and the engine's unit-test executables.
engine_tests=(neurohand_engine_core_test neurohand_dsp_test neurohand_data_test
              neurohand_model_test neurohand_emotiv_test neurohand_exo_test
              neurohand_realtime_test neurohand_session_test)
targets=(neurohand-cli)
if [ "$gui" = ON ]; then targets+=(neurohand); fi
if [ "$tests" = 1 ]; then targets+=("${engine_tests[@]}"); fi
nice cmake --build "$build_dir" --target "${targets[@]}" -j "$jobs"

for t in "${targets[@]}"; do
    f=$(find "$build_dir" -type f -name "$t" -perm -u+x | head -n 1)
    file -b "$f" | grep -q 'ARM aarch64' ||
        { echo "cross-build-arm64: $t is not an arm64 executable: $(file -b "$f")" >&2; exit 1; }
done
echo "cross-build-arm64: built for arm64: ${targets[*]}"

# 4. The engine unit tests under qemu-user, each executable run directly (no binfmt_misc needed):
#    qemu-aarch64-static -L /usr/aarch64-linux-gnu <test>. Tests that need ../shared/data run
#    when it is there and are skipped visibly when not.
if [ "$tests" = 1 ]; then
    qemu=(qemu-aarch64-static -L /usr/aarch64-linux-gnu)
    "${qemu[@]}" "$build_dir"/app/neurohand-cli --version
    export QT_QPA_PLATFORM=offscreen
    export NEUROHAND_SHARED_DATA_DIR="${NEUROHAND_SHARED_DATA_DIR:-$PWD/../shared/data}"
    failed=()
    for t in "${engine_tests[@]}"; do
        f=$(find "$build_dir/tests" -type f -name "$t" -perm -u+x | head -n 1)
        echo "cross-build-arm64: running $t under qemu-aarch64"
        # Emulation is slow (minutes for the model and realtime tests on 2 cores): bounded.
        if ! timeout "${NEUROHAND_QEMU_TIMEOUT:-1800}" "${qemu[@]}" "$f" --gtest_brief=1 >"$build_dir/$t.qemu.log" 2>&1; then
            failed+=("$t")
        fi
        grep -E '^\[  (PASSED|FAILED|SKIPPED) |tests? ran' "$build_dir/$t.qemu.log" || true
    done
    if [ ${#failed[@]} -gt 0 ]; then
        echo "cross-build-arm64: FAILED under qemu: ${failed[*]} (logs: $build_dir/<test>.qemu.log)" >&2
        exit 1
    fi
    echo "cross-build-arm64: all ${#engine_tests[@]} engine unit-test executables passed under qemu-aarch64"
fi

# 5. The arm64 package (dpkg-shlibdeps resolves the arm64 libraries with DEB_HOST_ARCH=arm64).
if [ "$deb" = 1 ]; then
    (cd "$build_dir" && DEB_HOST_ARCH=arm64 cpack -G DEB)
    ls -l "$build_dir"/packages/*.deb
fi
