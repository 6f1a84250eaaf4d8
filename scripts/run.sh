#!/usr/bin/env bash
# Set-up and the main job on a fresh Debian 12 machine: installs the packages, builds, and opens
# the studio on the sample data; with no display it runs the headless `ogsgg` equivalent instead.
# Extra arguments go to the studio (or to `ogsgg ontology info` when headless).
set -euo pipefail
cd "$(dirname "$0")/.."
bash scripts/install-deps.sh
cmake -S . -B build/gui -G Ninja -DCMAKE_BUILD_TYPE=Release
cmake --build build/gui -j"$(nproc)"
ontology=${1:-ontologies/teresa.owl}
if [ -n "${DISPLAY:-}${WAYLAND_DISPLAY:-}" ]; then
  exec build/gui/app/ogsgg-studio "$ontology"
fi
echo "No display: running the headless CLI on $ontology"
build/gui/app/ogsgg ontology info "$ontology"
build/gui/app/ogsgg ontology constraints "$ontology" -o build/constraints.json
build/gui/app/ogsgg ontology check "$ontology" tests/data/scenes/teresa-check.json
