#!/usr/bin/env bash
# Installs the four packages on this machine, uses each, and removes them again (root; not run by CI):
#   ogsgg          /usr/bin/ogsgg finds its modules and data; `man ogsgg` shows the page; bash completion;
#   python3-ogsgg  `import ogsgg` with Debian's python3, from outside the source tree;
#   libogsgg-dev   tests/consumer builds against /usr with find_package(OgSgg) and runs;
#   ogsgg-studio   starts (offscreen) and saves a screenshot of the sample data; .desktop, icon, MIME type.
# dpkg -r then leaves none of the packages' files behind.
# Usage: scripts/test-packages.sh [build/package]   (after scripts/build-packages.sh)
set -euo pipefail
cd "$(dirname "$0")/.."
src=$PWD
dir=${1:-build/package}
names=(ogsgg python3-ogsgg libogsgg-dev ogsgg-studio)
fail() { echo "test-packages: FAILED: $*" >&2; exit 1; }
debs=()
for n in "${names[@]}"; do
  debs+=("$(ls "$dir/${n}"_*.deb)")
  if dpkg -s "$n" > /dev/null 2>&1; then fail "package $n is already installed; dpkg -r it first"; fi
done
[ ! -e /usr/bin/ogsgg ] || fail "/usr/bin/ogsgg exists already"
for d in "${debs[@]}"; do echo "test-packages: $(dpkg-deb -f "$d" Package Version Depends | tr '\n' ' ')"; done
files=$(for d in "${debs[@]}"; do dpkg-deb -c "$d"; done | awk '{print $6}' | sed 's|^\./|/|' | grep -v '/$' | sort -u)
remove() { dpkg -r ogsgg-studio libogsgg-dev python3-ogsgg ogsgg > /dev/null 2>&1 || true; }
dpkg -i "${debs[@]}"
trap remove EXIT
work=$(mktemp -d)
cd "$work"

# ogsgg
[ "$(command -v ogsgg)" = /usr/bin/ogsgg ] || fail "ogsgg is not /usr/bin/ogsgg"
ogsgg --version
ogsgg ontology info /usr/share/ogsgg/ontologies/teresa.owl | head -3
ogsgg predict --model /usr/share/ogsgg/resources/models/embedded.safetensors \
  --test /usr/share/ogsgg/sample_data/teresa-like/teresa-like.json -o scores.zip
ogsgg evaluate --ontology /usr/share/ogsgg/ontologies/teresa.owl --test /usr/share/ogsgg/sample_data/teresa-like/teresa-like.json \
  --scores scores.zip --post axioms --K 20 -o report.json | tail -2
MANWIDTH=100 man ogsgg 2>/dev/null | col -b > page.txt || fail "man ogsgg"
head -5 page.txt
grep -q "ogsgg evaluate" page.txt || fail "the man page has no section for ogsgg evaluate"
man -w ogsgg | grep -q /usr/share/man/man1/ogsgg.1 || fail "man ogsgg does not find the page"
bash -c 'source /usr/share/bash-completion/completions/ogsgg; COMP_WORDS=(ogsgg eva); COMP_CWORD=1; _ogsgg; echo "completion: ogsgg eva -> ${COMPREPLY[*]}"; [ "${COMPREPLY[*]}" = evaluate ]' \
  || fail "bash completion"

# python3-ogsgg: the metrics of the installed CLI's report, recomputed in Python.
/usr/bin/python3 - <<'PY' || fail "import ogsgg from /usr"
import json, ogsgg
assert ogsgg.__file__.startswith("/usr/lib/python3/dist-packages/ogsgg/"), ogsgg.__file__
data = "/usr/share/ogsgg/"
onto = ogsgg.Ontology(data + "ontologies/teresa.owl")
images, names = ogsgg.read_dataset(data + "sample_data/teresa-like/teresa-like.json")
tables, _ = ogsgg.read_scores("scores.zip")
ev = ogsgg.Evaluator(names["rels"], K=(20,), ontology=onto, classes=names["objs"], levels=["axioms"])
for image in images:
    ev.add(tables[str(image["id"])], image)
report = json.load(open("report.json"))
for row in report["rows"]:
    del row["variant"]
assert ev.result() == report, "Python's metrics differ from the installed CLI's"
print("python3-ogsgg:", ogsgg.__file__, ogsgg.__version__, "metrics equal the CLI's report")
PY

# libogsgg-dev: the consumer project against /usr, no prefix given.
cmake -S "$src/tests/consumer" -B consumer -G Ninja > /dev/null || fail "configuring tests/consumer against /usr"
cmake --build consumer > consumer.log 2>&1 || { cat consumer.log; fail "building tests/consumer against /usr"; }
echo "libogsgg-dev: $(./consumer/consumer /usr/share/ogsgg/ontologies/teresa.owl /usr/share/ogsgg/sample_data/teresa-like/images/1.png)"

# ogsgg-studio
QT_QPA_PLATFORM=offscreen timeout 60 ogsgg-studio --screenshot shot.png > studio.log 2>&1 || { cat studio.log; fail "ogsgg-studio"; }
[ -s shot.png ] || fail "ogsgg-studio wrote no screenshot"
for f in /usr/share/applications/ogsgg-studio.desktop /usr/share/mime/packages/ogsgg-project.xml /usr/share/icons/hicolor/scalable/apps/ogsgg-studio.svg; do
  [ -s "$f" ] || fail "no $f"
done
echo "ogsgg-studio: started on the installed sample data, screenshot $(stat -c %s shot.png) bytes"

cd /
rm -rf "$work"
dpkg -r ogsgg-studio libogsgg-dev python3-ogsgg ogsgg
trap - EXIT
left=0
for f in $files; do
  if [ -e "$f" ]; then echo "left behind: $f"; left=1; fi
done
[ $left -eq 0 ] || fail "dpkg -r left files"
[ ! -d /usr/share/ogsgg ] && [ ! -d /usr/lib/python3/dist-packages/ogsgg ] && [ ! -d /usr/include/ogsgg ] || fail "a package folder is still there"
echo "test-packages: installed, used and removed cleanly ($(echo "$files" | wc -l) files in ${#names[@]} packages)"
