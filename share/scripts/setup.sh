#!/usr/bin/env bash
# Installs the Debian 12 packages the suite needs (only those missing) and builds it in build/.
# Idempotent: a second run neither reinstalls nor rebuilds from scratch.
set -euo pipefail
top=$(cd "$(dirname "${BASH_SOURCE[0]}")/../.." && pwd)

packages=(build-essential cmake pkg-config libeigen3-dev libvtk9-dev libboost-program-options-dev
          libboost-dev libgtest-dev libgmock-dev libgmsh-dev gmsh gnuplot-nox libopenmpi-dev
          openmpi-bin libtrilinos-zoltan-dev)
missing=()
for p in "${packages[@]}"; do
  dpkg-query -W -f='${Status}' "$p" 2>/dev/null | grep -q "install ok installed" || missing+=("$p")
done
if [ ${#missing[@]} -gt 0 ]; then
  echo "setup: installing ${missing[*]}"
  export DEBIAN_FRONTEND=noninteractive
  apt-get update -q
  apt-get install -y -q --no-install-recommends "${missing[@]}"
fi

build=${SPH_BUILD_DIR:-$top/build}
if [ ! -f "$build/CMakeCache.txt" ]; then
  cmake -S "$top" -B "$build" -DCMAKE_BUILD_TYPE=Release
fi
cmake --build "$build" -j"$(nproc)"
