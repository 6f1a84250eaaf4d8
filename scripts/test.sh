#!/usr/bin/env bash
# Set-up and tests on a fresh Debian 12 machine: installs the packages, builds with and without
# the GUI, and runs every test (GUI tests offscreen). Run from anywhere; needs root or sudo for apt.
set -euo pipefail
cd "$(dirname "$0")/.."
# ccache: paths relative to the checkout, so builds (debug info included) hit the cache from any checkout folder.
export CCACHE_NOHASHDIR=1 CCACHE_BASEDIR="$PWD"
bash scripts/install-deps.sh
jobs=$(nproc)

cmake -S . -B build/gui -G Ninja -DCMAKE_BUILD_TYPE=Release
cmake --build build/gui -j"$jobs"
# Without a network (only the loopback): nothing the project does may reach for one (owl:imports included).
offline=(bash scripts/offline.sh)
QT_QPA_PLATFORM=offscreen "${offline[@]}" ctest --test-dir build/gui --output-on-failure -j"$jobs"
# As others use it: installed into a temporary prefix; the CLI, `import ogsgg` and a consumer project from there.
bash scripts/test-install.sh build/gui

# The core alone, as a robot links it: no Qt anywhere, and no LibTorch (as on a machine without
# libtorch-dev): everything else builds, and `ogsgg train` says what is missing (a CLI test checks).
# (The Python module is built and tested once, in the GUI build above.)
cmake -S . -B build/headless -G Ninja -DCMAKE_BUILD_TYPE=Release -DOGSGG_BUILD_GUI=OFF -DOGSGG_BUILD_BENCH=OFF -DOGSGG_TRAINING=OFF -DOGSGG_PYTHON=OFF
cmake --build build/headless -j"$jobs"
"${offline[@]}" ctest --test-dir build/headless --output-on-failure -j"$jobs"


# Every test again under AddressSanitizer + UndefinedBehaviorSanitizer (no recovery), GUI tests offscreen.
bash scripts/test-sanitizers.sh
