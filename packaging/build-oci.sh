#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# Builds the NeuroHand container image without a container daemon: a Debian 12 root made by
# mmdebstrap with the neurohand .deb installed (apt resolves its Depends from the Debian archive),
# turned into an OCI image with umoci.
#
#   bash packaging/build-oci.sh [amd64|arm64] --deb FILE [--out DIR] [--tag TAG]
#
#   amd64|arm64   the image's architecture (default: this machine's); arm64 on an amd64 machine
#                 needs qemu-user-static registered in binfmt_misc (mmdebstrap runs the arm64
#                 maintainer scripts through it)
#   --deb FILE    the neurohand_<version>-<release>_<arch>.deb (packaging/build-deb.sh, or
#                 packaging/cross-build-arm64.sh --gui --deb for arm64)
#   --out DIR     default build/oci
#   --tag TAG     default <version>-<arch>
#
# Result: DIR/neurohand-oci-<arch>/ (an OCI image layout), DIR/neurohand-<TAG>.oci.tar (the same as
# one file, for podman/skopeo) and DIR/neurohand-<TAG>.docker.tar (docker-archive, made by skopeo:
# `docker load -i` it on the Jetson; the image is then neurohand:TAG). How to run it:
# docs/deployment.md ("Container image").
# The image: entrypoint /usr/bin/neurohand (the GUI; `--entrypoint neurohand-cli` for the CLI),
# user neurohand (uid 1000, groups dialout and plugdev), data folder /data (a volume;
# NEUROHAND_DATA_DIR=/data), fonts DejaVu (Latin, Arabic), Qt's X11 (xcb), Wayland is not included
# (Debian 12's Qt 6.4 Wayland plugin is qt6-wayland: add it with NEUROHAND_OCI_EXTRA=qt6-wayland).
set -euo pipefail
cd "$(dirname "$0")/.."

arch=$(dpkg --print-architecture)
deb=""
out=build/oci
tag=""
while [ $# -gt 0 ]; do
    case "$1" in
        amd64|arm64) arch="$1" ;;
        --deb) deb="$2"; shift ;;
        --out) out="$2"; shift ;;
        --tag) tag="$2"; shift ;;
        -h|--help) sed -n '3,/^set /{/^set /d;s/^# \{0,1\}//;p}' "$0"; exit 0 ;;
        *) echo "build-oci: unknown argument '$1' (see --help)" >&2; exit 2 ;;
    esac
    shift
done
[ -f "$deb" ] || { echo "build-oci: --deb FILE is required (the neurohand .deb)" >&2; exit 2; }
deb=$(readlink -f "$deb")
[ "$(dpkg-deb -f "$deb" Package)" = neurohand ] || { echo "build-oci: $deb is not the neurohand package" >&2; exit 2; }
[ "$(dpkg-deb -f "$deb" Architecture)" = "$arch" ] ||
    { echo "build-oci: $deb is $(dpkg-deb -f "$deb" Architecture), not $arch" >&2; exit 2; }
version=$(dpkg-deb -f "$deb" Version)
tag=${tag:-${version%-*}-$arch}
[ "$(id -u)" -eq 0 ] || { echo "build-oci: needs root (mmdebstrap root mode, umoci file owners)" >&2; exit 2; }

need=(mmdebstrap umoci skopeo dpkg-dev) # dpkg-dev: dpkg-architecture, for the eatmydata hook
if [ "$arch" != "$(dpkg --print-architecture)" ]; then need+=(qemu-user-static binfmt-support arch-test); fi
bash packaging/install-missing.sh build-oci "${need[@]}"

mkdir -p "$out"
out=$(cd "$out" && pwd)
work=$(mktemp -d "$out/.work.XXXXXX")
trap 'rm -rf "$work"' EXIT
rootfs_tar="$work/rootfs.tar"

# 1. The root: Debian 12 minbase, the .deb and its dependencies, fonts, the station account;
#    apt's lists and caches removed.
#    Made to be quick under qemu (arm64 on an amd64 machine runs every arm64 dpkg and maintainer
#    script through qemu-user): the .deb is given to mmdebstrap's --include (its
#    file-mirror-automount hook binds it into the root for dpkg), so the host's own apt resolves
#    it with the rest (no apt under qemu, no second apt run); dpkg runs under
#    eatmydata (mmdebstrap's eatmydata hook: no fsync of each unpacked file; removed at the end)
#    and leaves out manuals, documentation (but the copyright files and NeuroHand's guides) and
#    message catalogues, which a kiosk image does not need: fewer files for dpkg to unpack and a
#    smaller image.
# shellcheck disable=SC2016 # the hooks are run by mmdebstrap with $1 = the root
include=ca-certificates,fonts-dejavu-core,$deb
if [ -n "${NEUROHAND_OCI_EXTRA:-}" ]; then include+=",$NEUROHAND_OCI_EXTRA"; fi
case "$deb" in *[,\ ]*) echo "build-oci: the .deb's path must not hold a comma or a space: $deb" >&2; exit 2 ;; esac
start=$(date +%s)
mmdebstrap --variant=minbase --architectures="$arch" --mode=root --format=tar \
    --include="$include" \
    --hook-dir=/usr/share/mmdebstrap/hooks/file-mirror-automount \
    --hook-dir=/usr/share/mmdebstrap/hooks/eatmydata \
    --dpkgopt='path-exclude=/usr/share/man/*' --dpkgopt='path-exclude=/usr/share/info/*' \
    --dpkgopt='path-exclude=/usr/share/locale/*' --dpkgopt='path-include=/usr/share/locale/locale.alias' \
    --dpkgopt='path-exclude=/usr/share/doc/*' --dpkgopt='path-include=/usr/share/doc/*/copyright' \
    --dpkgopt='path-include=/usr/share/doc/neurohand/*' \
    --customize-hook='chroot "$1" sh -c "useradd --uid 1000 --create-home --groups dialout,plugdev --shell /bin/bash neurohand 2>/dev/null || { groupadd -f plugdev && useradd --uid 1000 --create-home --groups dialout,plugdev --shell /bin/bash neurohand; }; mkdir -p /data && chown neurohand:neurohand /data"' \
    --customize-hook='rm -rf "$1"/var/lib/apt/lists/* "$1"/var/cache/apt/*.bin "$1"/var/log/apt/* "$1"/var/log/dpkg.log' \
    bookworm "$rootfs_tar" http://deb.debian.org/debian
echo "build-oci: root file system $(du -h "$rootfs_tar" | cut -f1), $(tar -tf "$rootfs_tar" | grep -c '^./var/lib/dpkg/info/.*\.list$') packages, mmdebstrap took $(( $(date +%s) - start )) s"

# 2. The OCI image: one layer with the root, the run configuration.
layout="$out/neurohand-oci-$arch"
rm -rf "$layout"
umoci init --layout "$layout"
umoci new --image "$layout:$tag"
umoci unpack --image "$layout:$tag" "$work/bundle" >/dev/null
tar -C "$work/bundle/rootfs" -xf "$rootfs_tar"
umoci repack --image "$layout:$tag" "$work/bundle"
umoci config --image "$layout:$tag" --architecture "$arch" --os linux \
    --config.user neurohand --config.workingdir /home/neurohand \
    --config.env NEUROHAND_DATA_DIR=/data --config.env LANG=C.UTF-8 \
    --config.env XDG_RUNTIME_DIR=/tmp/runtime-neurohand \
    --config.volume /data --config.entrypoint /usr/bin/neurohand \
    --config.label org.opencontainers.image.title=NeuroHand \
    --config.label "org.opencontainers.image.version=$version" \
    --config.label org.opencontainers.image.licenses=GPL-3.0-or-later \
    --config.label "org.opencontainers.image.description=NeuroHand BCI hand rehabilitation (Debian 12, $arch)"
umoci gc --layout "$layout"
tar -C "$layout" -cf "$out/neurohand-$tag.oci.tar" .
# The same image as a docker-archive (the `docker save` format) named neurohand:TAG, which every
# Docker version loads (older ones do not read OCI archives).
rm -f "$out/neurohand-$tag.docker.tar"
skopeo copy --quiet "oci:$layout:$tag" "docker-archive:$out/neurohand-$tag.docker.tar:neurohand:$tag"
echo "build-oci: $layout (tag $tag)"
echo "build-oci: $out/neurohand-$tag.oci.tar ($(du -h "$out/neurohand-$tag.oci.tar" | cut -f1))"
echo "build-oci: $out/neurohand-$tag.docker.tar ($(du -h "$out/neurohand-$tag.docker.tar" | cut -f1)), docker load -i it"
