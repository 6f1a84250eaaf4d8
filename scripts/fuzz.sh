#!/usr/bin/env bash
# Builds the libFuzzer targets (tests/fuzz, clang with ASan + UBSan) in the sanitizer build (build/asan, as
# scripts/test-sanitizers.sh configures it: the targets are made from the objects the sanitizer tests ran),
# seeds a corpus for each from the repository's own files, and runs every target for N seconds, one per core
# at a time. New crashes, leaks and timeouts are kept in build/asan/fuzz/findings/<target>/; the script exits
# non-zero if there is any.
#   bash scripts/fuzz.sh [--seconds N] [TARGET...]     (default 60 s a target, every target)
set -euo pipefail
cd "$(dirname "$0")/.."
# ccache: paths relative to the checkout, so builds (debug info included) hit the cache from any checkout folder.
export CCACHE_NOHASHDIR=1 CCACHE_BASEDIR="$PWD"
seconds=60
targets=()
while [ $# -gt 0 ]; do
  case "$1" in
    --seconds) seconds=$2; shift 2 ;;
    *) targets+=("$1"); shift ;;
  esac
done
all=(rdfxml turtle ntriples catalog ogsgg_json sgg_coco psg label_studio noise_manifest dismissed_findings sgb_predictions teresa vgsgg gqa_tags name_map npy scores safetensors vectors detector darknet_cfg onnx_check project autosave)
[ ${#targets[@]} -eq 0 ] && targets=("${all[@]}")

command -v clang++ > /dev/null || { echo "fuzz.sh: clang++ is missing (apt-get install clang libclang-rt-14-dev)"; exit 1; }
build=build/asan
# The sanitizer build's configuration (scripts/test-sanitizers.sh), made here when it is not there yet.
if [ ! -f "$build/build.ninja" ]; then
  bash scripts/configure-sanitizers.sh "$build" > build/asan-configure.log 2>&1 || { cat build/asan-configure.log; exit 1; }
fi
ninja -C "$build" $(printf 'tests/fuzz/fuzz_%s ' "${targets[@]}")
out=$build/fuzz
mkdir -p "$out"

corpus=$out/corpus
seed() {  # seed TARGET FILE...: copies files (that exist) into the target's corpus
  local t=$1; shift
  mkdir -p "$corpus/$t"
  for f in "$@"; do [ -f "$f" ] && cp "$f" "$corpus/$t/$(echo "$f" | tr '/' '_')"; done
  return 0
}
mkdir -p "$corpus/darknet_cfg" "$corpus/onnx_check"
# A minimal ModelProto: ir_version 7, a graph with one Identity node and one FLOAT initializer [2] of raw data.
python3 -c 'import sys; node = b"\x0a\x01x\x12\x01y\x22\x08Identity"; t = b"\x08\x02\x10\x01\x42\x01w\x4a\x08" + b"\x00\x00\x80\x3f\x00\x00\x00\x40"; g = b"\x0a" + bytes([len(node)]) + node + b"\x2a" + bytes([len(t)]) + t; sys.stdout.buffer.write(b"\x08\x07\x3a" + bytes([len(g)]) + g)' > "$corpus/onnx_check/tiny.onnx"
printf '[net]\nwidth=32\nheight=32\nchannels=3\n\n[maxpool]\nsize=8\nstride=8\n\n[convolutional]\nfilters=18\nsize=1\nstride=1\npad=0\nactivation=linear\n\n[route]\nlayers=-1,0\n\n[shortcut]\nfrom=-2\n\n[yolo]\nmask=0,1,2\nanchors=8,8, 10,10, 4,4\nclasses=1\nnum=3\n' > "$corpus/darknet_cfg/tiny.cfg"
# A network small enough for the whole load (the target's second part): a 1x1 convolution of 6 filters and a
# [yolo] head of one anchor and one class, then "----" and its .weights (header 0.2.0, 6 biases + 18 weights).
python3 -c 'import sys, struct; cfg = b"[net]\nwidth=8\nheight=8\nchannels=3\n\n[convolutional]\nfilters=6\nsize=1\nstride=1\npad=0\nactivation=linear\n\n[yolo]\nmask=0\nanchors=2,2\nclasses=1\nnum=1\n"; w = struct.pack("<iiiQ", 0, 2, 0, 0) + struct.pack("<24f", *([0.1] * 24)); sys.stdout.buffer.write(cfg + b"\n----\n" + w)' > "$corpus/darknet_cfg/tiny-net"
join_parts() {  # join_parts OUT FILE...: the files separated by "\n----\n" lines (the split the targets use)
  local out=$1; shift
  : > "$out"
  local first=1
  for f in "$@"; do
    [ $first -eq 1 ] || printf '\n----\n' >> "$out"
    first=0
    head -c 20000 "$f" >> "$out"
  done
}
seed rdfxml tests/data/ontology/kitchen.owl ../shared/reference/pizza.owl ../shared/reference/TeleportaOnto.owl
seed turtle ontologies/teresa.owl tests/data/ontology/kitchen-restrictions.ttl tests/data/ontology/kitchen.ttl tests/data/ontology/flawed.ttl tests/data/ontology/modular-combined.ttl
seed ntriples tests/data/ontology/kitchen.nt
seed catalog $(find tests/data/ontology -name catalog-v001.xml)
mkdir -p "$corpus/ogsgg_json" "$corpus/teresa" "$corpus/npy" "$corpus/scores" "$corpus/gqa_tags" "$corpus/vgsgg" "$corpus/vectors"
join_parts "$corpus/ogsgg_json/teresa-like" sample_data/teresa-like/teresa-like.json sample_data/teresa-like/teresa-like-names.json
for f in tests/data/scenes/*.json; do case "$f" in *-names.json|*-coco.json|*-psg.json|*-label-studio.json) ;; *) seed ogsgg_json "$f" ;; esac; done
seed sgg_coco tests/data/scenes/kitchen-coco.json
seed psg tests/data/scenes/kitchen-psg.json
seed label_studio tests/data/scenes/kitchen-label-studio.json
mkdir -p "$corpus/sgb_predictions"
join_parts "$corpus/sgb_predictions/kitchen" tests/data/scenes/kitchen-sgb/custom_prediction.json tests/data/scenes/kitchen-sgb/custom_data_info.json
join_parts "$corpus/teresa/sample" sample_data/teresa-like/teresa/labels.txt sample_data/teresa-like/teresa/1.txt sample_data/teresa-like/teresa/relations.txt
seed name_map resources/maps/synth-teresa.toml resources/maps/vg-teresa.toml tests/data/scenes/teresa-map.toml ../shared/reference/og-sgg-config.toml
printf '\x93NUMPY\x01\x00\x76\x00{'"'"'descr'"'"': '"'"'<f4'"'"', '"'"'fortran_order'"'"': False, '"'"'shape'"'"': (2, 2), }%*s\n' 58 '' > "$corpus/npy/2x2"
head -c 16 /dev/zero >> "$corpus/npy/2x2"
printf '{"predicates": ["on", "near"], "images": [{"id": 1, "objects": 2, "scores": [[0.5, null], [1, 2]]}]}' > "$corpus/scores/json"
printf '{"1": {"location": "indoors"}, "2": {"location": "outdoors"}}' > "$corpus/gqa_tags/tags"
printf '\x89HDF\r\n\x1a\n' > "$corpus/vgsgg/magic"
seed safetensors resources/models/embedded.safetensors
head -n 20 resources/vectors/wordnet-250.vec > "$corpus/vectors/head"
mkdir -p "$corpus/detector"
printf '\x00person\nbicycle\ncar\n' > "$corpus/detector/names"
printf '\x01person\nchair\ncouch\n\x00[teresa.class_map]\nperson = ["person"]\nfurniture = ["chair", "couch"]\n' > "$corpus/detector/map"
printf '\x02\x01\x01\x06\x10\x0c' > "$corpus/detector/v5"; head -c 168 /dev/zero >> "$corpus/detector/v5"
mkdir -p "$corpus/noise_manifest"
printf '{"seed": 3, "rates": {"wrong": 0.1}, "errors": [{"image": "1", "kind": "wrong-predicate", "s": 0, "p": "behind", "o": 1, "truth": [0, "next to", 1]}, {"image": "2", "kind": "missing", "truth": [0, "sitting on", 2]}, {"image": "2", "kind": "duplicate-box", "object": 2, "of": 1}, {"image": "1", "kind": "reversed", "s": 1, "p": "behind", "o": 0, "truth": [0, "behind", 1]}]}' > "$corpus/noise_manifest/manifest"
mkdir -p "$corpus/dismissed_findings"
printf '{"format": "ogsgg-dismissed-findings", "version": 1, "dismissed": [{"image": "12", "kind": "wrong-predicate", "objects": [0, 1], "triplet": [0, "on", 1]}, {"image": "3", "kind": "violation", "objects": [2], "triplet": [2, "holding", 0], "axiom": "domain"}, {"image": "3", "kind": "duplicate-box", "objects": [4, 5]}]}' > "$corpus/dismissed_findings/dismissed"
mkdir -p "$corpus/project" "$corpus/autosave"
printf '{"ontology": "../ontologies/teresa.owl", "dataset": "teresa-like.json", "images": "images"}' > "$corpus/project/project"
join_parts "$corpus/autosave/teresa-check" tests/data/scenes/teresa-check.json tests/data/scenes/teresa-check-names.json

# One target per core at a time; each writes its own log, and the verdicts are read after all have run.
run_target() {
  local t=$1 findings=$out/findings/$1
  mkdir -p "$findings" "$corpus/$t"
  ls "$findings" | wc -l > "$out/$t.before"
  # -timeout: a run over 10 s is a hang; -rss_limit_mb: over 2 GiB is unbounded work.
  local rc=0
  LSAN_OPTIONS=suppressions="$PWD/tests/fuzz/lsan.supp" "$build/tests/fuzz/fuzz_$t" "$corpus/$t" -max_total_time="$seconds" -timeout=10 -rss_limit_mb=2048 \
    -max_len=262144 -artifact_prefix="$findings/" -print_final_stats=1 > "$out/$t.log" 2>&1 || rc=$?
  echo "$rc" > "$out/$t.rc"
}
jobs=$(nproc)
echo "== ${#targets[@]} fuzz targets, $seconds s each, $jobs at a time"
running=0
for t in "${targets[@]}"; do
  run_target "$t" &
  running=$((running + 1))
  if [ "$running" -ge "$jobs" ]; then
    wait -n || true
    running=$((running - 1))
  fi
done
wait || true

status=0
for t in "${targets[@]}"; do
  findings=$out/findings/$t
  rc=$(cat "$out/$t.rc")
  before=$(cat "$out/$t.before")
  after=$(ls "$findings" | wc -l)
  echo "fuzz_$t: $(grep -E "stat::number_of_executed_units|stat::peak_rss_mb" "$out/$t.log" | tr '\n' ' ')"
  if [ "$rc" -ne 0 ] || [ "$after" -gt "$before" ]; then
    echo "fuzz_$t: FOUND a problem (exit $rc); inputs in $findings, log in $out/$t.log"
    grep -E "ERROR|SUMMARY|runtime error" "$out/$t.log" | head -5
    status=1
  fi
done
exit $status
