#!/usr/bin/env bash
# Configures the sanitizer build (default build/asan): clang with AddressSanitizer + UndefinedBehaviorSanitizer
# (no recovery) and libFuzzer's coverage on every target, the GUI and the tests included, LibTorch training
# and the Python module left out (neither LibTorch nor the interpreter is instrumented). One build serves the
# sanitizer test run (scripts/test-sanitizers.sh) and the fuzz targets (scripts/fuzz.sh). -O1 and line tables
# only: the stack traces name file and line, at a fraction of full debug information's compile and link time.
set -euo pipefail
cd "$(dirname "$0")/.."
dir=${1:-build/asan}
# A tree configured before with another compiler (gcc) is configured afresh.
if [ -f "$dir/CMakeCache.txt" ] && ! grep -q "CMAKE_CXX_COMPILER:.*clang++" "$dir/CMakeCache.txt"; then rm -rf "$dir"; fi
CC=clang CXX=clang++ cmake -S . -B "$dir" -G Ninja -DCMAKE_BUILD_TYPE=RelWithDebInfo -DCMAKE_CXX_FLAGS_RELWITHDEBINFO="-O1 -gline-tables-only -DNDEBUG" \
  -DOGSGG_SANITIZE=ON -DOGSGG_FUZZ=ON -DOGSGG_TRAINING=OFF -DOGSGG_BUILD_BENCH=OFF
