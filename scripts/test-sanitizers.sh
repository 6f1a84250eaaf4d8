#!/usr/bin/env bash
# Every test under AddressSanitizer + UndefinedBehaviorSanitizer, no recovery (GUI tests offscreen),
# except LibTorch training: LibTorch is not instrumented, and training is tested by scripts/test.sh.
# The same build makes the fuzz targets (scripts/fuzz.sh runs them).
set -euo pipefail
cd "$(dirname "$0")/.."
# ccache: paths relative to the checkout, so builds (debug info included) hit the cache from any checkout folder.
export CCACHE_NOHASHDIR=1 CCACHE_BASEDIR="$PWD"
bash scripts/install-deps.sh
jobs=$(nproc)
bash scripts/configure-sanitizers.sh build/asan
cmake --build build/asan -j"$jobs"
offline=(bash scripts/offline.sh)
ASAN_OPTIONS=detect_leaks=1:abort_on_error=1:strict_string_checks=1 UBSAN_OPTIONS=print_stacktrace=1:halt_on_error=1 \
  LSAN_OPTIONS=suppressions="$PWD/tests/sanitizer/lsan.supp" QT_QPA_PLATFORM=offscreen \
  "${offline[@]}" ctest --test-dir build/asan --output-on-failure -j"$jobs" --timeout 600
