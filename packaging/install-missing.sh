#!/usr/bin/env bash
# SPDX-License-Identifier: GPL-3.0-or-later
# Installs those of the named Debian packages that are not installed yet (apt-get, without
# recommends; as root, or through sudo), for the packaging scripts' own tools:
#   bash packaging/install-missing.sh WHO PACKAGE...
# WHO names the calling script in the message. Prints nothing when everything is there.
set -euo pipefail

[ $# -ge 2 ] || { echo "install-missing: usage: install-missing.sh WHO PACKAGE..." >&2; exit 2; }
who="$1"
shift
missing=()
for p in "$@"; do
    dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q 'install ok installed' || missing+=("$p")
done
[ ${#missing[@]} -gt 0 ] || exit 0
echo "$who: installing ${#missing[@]} package(s): ${missing[*]}"
SUDO=""
if [ "$(id -u)" -ne 0 ]; then SUDO="sudo"; fi
$SUDO apt-get update -qq
DEBIAN_FRONTEND=noninteractive $SUDO apt-get install -y -qq --no-install-recommends "${missing[@]}"
