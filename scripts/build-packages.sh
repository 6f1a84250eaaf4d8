#!/usr/bin/env bash
# Builds the four Debian packages with CPack into build/package/:
#   ogsgg (CLI, modules, data, man page, bash completion), ogsgg-studio, libogsgg-dev, python3-ogsgg.
# A release build for a portable x86-64 level (not -march=native): x86-64-v2 (SSE4.2, POPCNT; every
# x86-64 CPU since 2009, Intel Atom/Celeron since Silvermont included). Override with OGSGG_ARCH=...
# The command that writes the packages is `cpack -G DEB` in the build folder.
set -euo pipefail
cd "$(dirname "$0")/.."
export CCACHE_NOHASHDIR=1 CCACHE_BASEDIR="$PWD"
arch=${OGSGG_ARCH:-x86-64-v2}
cmake -S . -B build/package -G Ninja -DCMAKE_BUILD_TYPE=Release -DCMAKE_INSTALL_PREFIX=/usr \
  -DOGSGG_NATIVE=OFF -DOGSGG_ARCH="$arch" -DOGSGG_BUILD_TESTS=OFF -DOGSGG_BUILD_BENCH=OFF
cmake --build build/package -j"$(nproc)"
(cd build/package && cpack -G DEB)
ls -l build/package/*.deb
