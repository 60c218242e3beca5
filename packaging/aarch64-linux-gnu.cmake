# SPDX-License-Identifier: GPL-3.0-or-later
# CMake toolchain: Debian 12 amd64 -> arm64 (NVIDIA Jetson, Raspberry Pi 4/5 ...) with Debian
# multiarch. No sysroot: crossbuild-essential-arm64 provides aarch64-linux-gnu-gcc/g++, which
# search /usr/include/aarch64-linux-gnu and /usr/lib/aarch64-linux-gnu by themselves, and the
# :arm64 -dev packages install their libraries and CMake configs under
# /usr/lib/aarch64-linux-gnu. packaging/cross-build-arm64.sh installs all of it and uses this file:
#   cmake -S . -B build/arm64 --toolchain packaging/aarch64-linux-gnu.cmake ...
set(CMAKE_SYSTEM_NAME Linux)
set(CMAKE_SYSTEM_PROCESSOR aarch64)
set(CMAKE_LIBRARY_ARCHITECTURE aarch64-linux-gnu)

set(CMAKE_C_COMPILER aarch64-linux-gnu-gcc)
set(CMAKE_CXX_COMPILER aarch64-linux-gnu-g++)
set(CMAKE_STRIP aarch64-linux-gnu-strip CACHE FILEPATH "strip for the target (CPack)")

# No CMAKE_FIND_ROOT_PATH: with CMAKE_LIBRARY_ARCHITECTURE set, find_library and find_package
# look in /usr/lib/aarch64-linux-gnu (and the architecture-independent /usr/share), never in
# /usr/lib/x86_64-linux-gnu; programs (moc, rcc, lrelease, gzip) come from the build machine.

# pkg-config (libsodium, hidapi): the arm64 .pc files only.
set(ENV{PKG_CONFIG_LIBDIR} "/usr/lib/aarch64-linux-gnu/pkgconfig:/usr/share/pkgconfig")
unset(ENV{PKG_CONFIG_PATH})

# Qt 6: target libraries from qt6-base-dev:arm64 etc., host tools (moc, rcc, uic, lrelease)
# from the amd64 Qt of the build machine.
set(QT_HOST_PATH /usr CACHE PATH "Qt host tools prefix")
set(QT_HOST_PATH_CMAKE_DIR /usr/lib/x86_64-linux-gnu/cmake CACHE PATH "Qt host tools CMake dir")

# libopencv-dev (which holds OpenCV's CMake config) is not Multi-Arch: same and cannot be
# installed next to the amd64 one; the module -dev packages can. packaging/cross/opencv4 declares
# the modules NeuroHand uses from those.
set(OpenCV_DIR "${CMAKE_CURRENT_LIST_DIR}/cross/opencv4" CACHE PATH "OpenCV config for arm64")

# Run target programs (gtest discovery, tests) through qemu-user, WITHOUT `-L
# /usr/aarch64-linux-gnu`: that prefix makes qemu load the cross toolchain's ld.so
# (libc6-arm64-cross) next to the multiarch libc.so.6 (libc6:arm64), a mismatched pair under
# which a program's first pthread_create never returns. Without it the program's
# /lib/ld-linux-aarch64.so.1 and all its libraries come from the :arm64 packages.
# A plain variable (not a cache entry), so that a tree configured with the old value picks it up.
find_program(NEUROHAND_QEMU_AARCH64 NAMES qemu-aarch64-static qemu-aarch64)
if(NEUROHAND_QEMU_AARCH64)
    set(CMAKE_CROSSCOMPILING_EMULATOR "${NEUROHAND_QEMU_AARCH64}")
endif()
