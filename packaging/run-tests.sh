#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# The test command of README.md: installs what is missing, builds, and runs the whole suite:
# the libFuzzer targets (clang build, NEUROHAND_FUZZ_RUNS inputs each, fixed seed) and then all of
# ctest.
set -euo pipefail
cd "$(dirname "$0")/.."

bash packaging/setup-deps.sh
jobs=$(nproc)

# 1. libFuzzer targets, built with clang in their own tree.
cmake -S . -B build/fuzz -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo \
    -DCMAKE_C_COMPILER=clang-16 -DCMAKE_CXX_COMPILER=clang++-16 \
    -DNEUROHAND_FUZZ=ON -DNEUROHAND_BUILD_GUI=OFF -DNEUROHAND_BUILD_BENCHMARKS=OFF \
    -DNEUROHAND_WITH_TRAINER=OFF -DNEUROHAND_FUZZ_RUNS="${NEUROHAND_FUZZ_RUNS:-20000}" \
    -DCMAKE_C_FLAGS_RELWITHDEBINFO="-O2 -DNDEBUG" -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O2 -DNDEBUG" \
    >/dev/null
cmake --build build/fuzz --target fuzzers -j "$jobs"
ctest --test-dir build/fuzz -L fuzz --output-on-failure -j "$jobs"

# 2. Everything else (unit, ui, integration, data), GCC, warnings as errors, in the tree build/ci:
#    the dev preset's flags without debug information (-O2 -DNDEBUG), which builds about a third
#    faster on two cores. A throw-away
#    PostgreSQL server on 127.0.0.1:55432 runs the same repository tests on QPSQL; if it cannot
#    start, those variants are skipped visibly.
if NEUROHAND_TEST_PG_URL="$(bash packaging/test-postgres.sh start)"; then
    export NEUROHAND_TEST_PG_URL
    trap 'bash packaging/test-postgres.sh stop >/dev/null 2>&1 || true' EXIT
else
    echo "run-tests: PostgreSQL test server did not start; PostgreSQL variants will be skipped" >&2
fi
cmake --preset ci
cmake --build --preset ci -j "$jobs"
ctest --preset ci "$@"

# 3. The Debian packages, made from the tree just built (no compiling): extracted with
#    dpkg -x and their programs run against the system libraries; lintian errors fail.
bash packaging/build-deb.sh --tree build/ci
bash packaging/test-deb.sh --lintian build/ci/packages/*.deb

# 4. Only with NEUROHAND_BUNDLE_CHECK=1 (minutes: a Debian 11 chroot is made with mmdebstrap on
#    the first run): the self-contained amd64 bundle from that tree, run in that chroot
#    (packaging/test-bundle.sh); also the arm64 bundle when a cross-built GUI tree build/arm64
#    exists (bash packaging/cross-build-arm64.sh --gui). Off by default: CI has no time for it.
if [ "${NEUROHAND_BUNDLE_CHECK:-0}" = 1 ]; then
    bash packaging/make-bundle.sh amd64 --tree build/ci --no-tarball
    bundle_dirs=(build/ci/bundle/neurohand-*-amd64)
    if [ -x build/arm64/app/neurohand ] && [ -x build/arm64/app/neurohand-cli ]; then
        bash packaging/make-bundle.sh arm64 --tree build/arm64 --no-tarball
        bundle_dirs+=(build/arm64/bundle/neurohand-*-arm64)
    fi
    bash packaging/test-bundle.sh "${bundle_dirs[@]}"
fi

# 5. Only with NEUROHAND_OCI_CHECK=1 (about 10 minutes: the Debian 12 root is made with mmdebstrap
#    from the archive): the amd64 container image from that tree's .deb, checked from a chroot and
#    run with runc (packaging/test-oci.sh: the documented docker run lines and the kiosk unit).
if [ "${NEUROHAND_OCI_CHECK:-0}" = 1 ]; then
    debs=(build/ci/packages/neurohand_*_amd64.deb)
    bash packaging/build-oci.sh amd64 --deb "${debs[0]}"
    tag=$(dpkg-deb -f "${debs[0]}" Version)
    tag=${tag%-*}-amd64
    bash packaging/test-oci.sh build/oci/neurohand-oci-amd64 "$tag" "build/oci/neurohand-$tag.docker.tar"
fi
