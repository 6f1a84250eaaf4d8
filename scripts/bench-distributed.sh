#!/usr/bin/env bash
# Data-parallel training on this machine: 1 process x 2 threads against 2 processes x 1 thread (Gloo on
# 127.0.0.1), and 1 process x 1 thread as the base, for Simple Semantic-Positional and VRD-RANS at their
# CPU sizes; images/s of the last epoch (training and validation) and the all-reduce per optimizer step. Results in docs/models.md ("Training on several processes").
# Usage: scripts/bench-distributed.sh [BUILD_DIR] [IMAGES] [EPOCHS]   (default build/gui 240 2)
set -euo pipefail
cd "$(dirname "$0")/.."
ogsgg=${1:-build/gui}/app/ogsgg
images=${2:-240}
epochs=${3:-2}
work=$(mktemp -d /tmp/ogsgg-bench-dist.XXXXXX)
trap 'rm -rf "$work"' EXIT
"$ogsgg" synth --profile teresa-like --images "$images" --seed 11 --render --out "$work/train" > /dev/null 2>&1
"$ogsgg" synth --profile teresa-like --images 40 --seed 12 --render --out "$work/val" > /dev/null 2>&1
declare -A sizes=(
  [simple-semantic-positional]="--mask-size 32 --mask-channels 32,64,32 --mask-dense 128 --hidden 512"
  [vrd-rans]="--mask-size 32 --mask-channels 32,64,32 --mask-dense 512"
)
# The last epoch's images/s (the first includes start-up), and the all-reduce line of rank 0.
rate() { grep -o '[0-9]* images/s' "$1" | tail -1 | cut -d' ' -f1; }
echo "| network | 1 process x 1 thread | 1 process x 2 threads | 2 processes x 1 thread (sum) | all-reduce per step | floats per all-reduce |"
echo "|---|---|---|---|---|---|"
for arch in simple-semantic-positional vrd-rans; do
  args="train --arch $arch ${sizes[$arch]} --train $work/train/teresa-like.json --val $work/val/teresa-like.json --epochs $epochs --patience $epochs --lr 1e-3"
  "$ogsgg" $args --threads 1 -o "$work/single.safetensors" > "$work/single.log" 2>&1
  "$ogsgg" $args --threads 2 -o "$work/one.safetensors" > "$work/one.log" 2>&1
  port=$((29700 + RANDOM % 200))
  "$ogsgg" $args --threads 1 --world-size 2 --rank 1 --master-port $port -o "$work/r1.safetensors" > "$work/r1.log" 2>&1 &
  "$ogsgg" $args --threads 1 --world-size 2 --rank 0 --master-port $port -o "$work/r0.safetensors" > "$work/r0.log" 2>&1
  wait
  single=$(rate "$work/single.log"); one=$(rate "$work/one.log"); r0=$(rate "$work/r0.log"); r1=$(rate "$work/r1.log")
  ar=$(grep -o 'all-reduce [0-9.]* ms/step ([0-9]* floats)' "$work/r0.log" | tail -1)
  echo "| $arch | $single images/s | $one images/s | $((r0 + r1)) images/s ($r0 + $r1) | $(echo "$ar" | cut -d' ' -f2) ms | $(echo "$ar" | grep -o '([0-9]*' | tr -d '(') |"
done
