#!/usr/bin/env bash
# The review's measurements of docs/curation.md, from nothing: a Simple Semantic-Positional network trained on 2,000
# clean synthetic robot images (what a team has once part of its set is annotated), five 300-image robot sets with
# known errors (5 % wrong predicates, 3 % reversed, 20 % dropped, 1 % duplicate boxes; seeds 12-16, none seen in
# training or while the scores were designed, which used seed 11), each reviewed with that model and with the shipped
# embedded one, scored against its noise manifest.
#   bash scripts/measure-review.sh [BUILD_DIR] [WORK_DIR]     (about 6 minutes on two cores, most of it training)
set -euo pipefail
cd "$(dirname "$0")/.."
build=${1:-build/gui}
work=${2:-$(mktemp -d)}
ogsgg="$build/app/ogsgg"
mkdir -p "$work"
if [ ! -f "$work/review-model.safetensors" ]; then
  "$ogsgg" synth --profile teresa-like --images 2000 --seed 5 --out "$work/train-src" >/dev/null
  "$ogsgg" dataset split "$work/train-src/teresa-like.json" -o "$work/train" --ratio 0.1 >/dev/null
  "$ogsgg" train --arch simple-semantic-positional --train "$work/train-train.json.xz" --val "$work/train-val.json.xz" \
    --mask-size 32 --mask-channels 32,64,32 --mask-dense 128 --hidden 512 --epochs 8 --lr 1e-3 --seed 2022 --half \
    -o "$work/review-model.safetensors" >/dev/null
fi
for seed in 12 13 14 15 16; do
  "$ogsgg" synth --profile teresa-like --images 300 --seed $seed --out "$work/noisy-$seed" \
    --noise wrong=0.05,reversed=0.03,missing=0.2,duplicate=0.01 --noise-manifest "$work/noisy-$seed/manifest.json" 2>/dev/null >/dev/null
  for model in "$work/review-model.safetensors" resources/models/embedded.safetensors; do
    echo "## seed $seed, $(basename "$model")"
    "$ogsgg" review --ontology ontologies/teresa.owl --dataset "$work/noisy-$seed/teresa-like.json" --model "$model" \
      --manifest "$work/noisy-$seed/manifest.json" --show 0 2>/dev/null | sed -n '/Against the manifest/,$p' | tail -n +3
  done
done
