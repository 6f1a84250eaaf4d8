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
  # With no arguments the studio opens the sample robot images, their annotations and teresa.owl.
  if [ $# -eq 0 ]; then exec build/gui/app/ogsgg-studio; fi
  exec build/gui/app/ogsgg-studio "$ontology" "${@:2}"
fi
echo "No display: the headless equivalent, with $ontology and the sample robot test set"
build/gui/app/ogsgg ontology info "$ontology"
build/gui/app/ogsgg ontology check "$ontology" sample_data/teresa-like/teresa-like.json
# The embedded model on the sample images' boxes, baseline vs ontology post-processing (OG-SGG §3.3).
build/gui/app/ogsgg evaluate --ontology "$ontology" --test sample_data/teresa-like/teresa-like.json \
  --model resources/models/embedded.safetensors -o build/sample-report.md
echo "report: build/sample-report.md"
