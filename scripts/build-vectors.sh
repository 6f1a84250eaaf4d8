#!/usr/bin/env bash
# Rebuilds resources/vectors/wordnet-250.vec from Debian's WordNet (wordnet-base): a WordNet-graph
# random-indexing embedding (core/model/wordnet_embedding.h), 250-d, seed 20221. Deterministic:
# the same WordNet gives the same file. Takes about a second once ogsgg is built.
set -euo pipefail
cd "$(dirname "$0")/.."
ogsgg=${OGSGG:-build/gui/app/ogsgg}
[ -x "$ogsgg" ] || ogsgg=build/headless/app/ogsgg
"$ogsgg" vectors build --wordnet /usr/share/wordnet --words resources/vectors/words.txt --dim 250 --seed 20221 \
  -o resources/vectors/wordnet-250.vec
"$ogsgg" vectors check resources/vectors/wordnet-250.vec --words resources/vectors/words.txt | head -20
