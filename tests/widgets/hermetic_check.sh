#!/usr/bin/env bash
# The GUI tests are hermetic: with an autosave a studio session left beside the sample data and a
# recent-projects list in the user's settings, they pass unchanged (and never meet the recovery question).
#   hermetic_check.sh SOURCE_DIR TEST_BINARY...
set -euo pipefail
src=$1; shift
sample="$src/sample_data/teresa-like/teresa-like.json"
home=$(mktemp -d)
made=()
cleanup() { rm -f "${made[@]}"; rm -rf "$home"; }
trap cleanup EXIT
# The user's settings (real and test-mode locations) name a recent project; HOME is a scratch folder.
for dir in "$home/.config/ogsgg" "$home/.qttest/config/ogsgg-tests"; do
  mkdir -p "$dir"
  for app in "OG-SGG Studio" annotate predict ontology_window; do
    printf '[General]\nrecentProjects=%s\n' "$src/ontologies/teresa.owl\\n$sample\\n$src/sample_data/teresa-like/images" > "$dir/$app.conf"
  done
done
# A newer autosave beside the sample dataset, as a crashed studio session leaves it (one already there is
# left alone): the tests work on copies, so it must not matter. ctest runs this test alone (RUN_SERIAL).
for f in autosave.json autosave-names.json; do
  if [ ! -e "$sample.$f" ]; then
    if [ $f = autosave.json ]; then cp "$sample" "$sample.$f"; else cp "${sample%.json}-names.json" "$sample.$f"; fi
    made+=("$sample.$f")
  fi
done
for t in "$@"; do
  echo "== $t"
  HOME="$home" XDG_CONFIG_HOME="$home/.config" QT_QPA_PLATFORM=offscreen timeout 170 "$t"
done
