#!/usr/bin/env bash
# The layer rules README.md states, checked on the source tree (run by ctest as `layers`):
# widgets only show what core computes; one renderer; the trainer and the model stay below what uses them.
set -uo pipefail
cd "${1:-$(dirname "$0")/..}"
status=0
rule() {  # rule "what must hold" COMMAND...: the command's output must be empty
  local what=$1; shift
  local found
  found=$("$@" 2>/dev/null)
  if [ -n "$found" ]; then
    echo "layers: $what, but:"; echo "$found" | sed 's/^/  /'; status=1
  fi
}
rule "no file under widgets/ post-processes, accumulates metrics or calls Graphviz" \
  grep -rnE "PostProcessor|MetricsAccumulator|graphviz/|\bgv[A-Z][A-Za-z]*\(|\bag(open|node|edge|safeset)\(" widgets
rule "only core/inspect/scene_graph_layout.cpp calls gvLayout" \
  sh -c 'grep -rln "gvLayout(" core app widgets tests python 2>/dev/null | grep -v "^core/inspect/scene_graph_layout.cpp$"'
rule "core/train includes nothing from core/synth or core/experiment" grep -rnE '#include "core/(synth|experiment)/' core/train
rule "core/model includes nothing from core/eval" grep -rn '#include "core/eval/' core/model
rule "core/scores includes nothing above it" grep -rnE '#include "core/(eval|model|inspect|ontology|train)/' core/scores
rule "core/ never includes Qt" grep -rnE '#include <Q[A-Za-z]+>|#include <Qt' core
rule "the Python module (python/) binds the core only: no widgets, no app, no Qt" \
  grep -rnE '#include "(widgets|app)/|#include <Q[A-Za-z]+>|#include <Qt' python
[ $status -eq 0 ] && echo "layers: every rule holds"
exit $status
