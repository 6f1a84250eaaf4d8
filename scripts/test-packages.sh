#!/usr/bin/env bash
# Installs the CLI package on this machine, checks it, and removes it again (root; not run by CI):
# dpkg -i gives a working /usr/bin/ogsgg that finds its modules and data, `man ogsgg` shows the page,
# the bash completion is in place; dpkg -r leaves none of the package's files behind.
# Usage: scripts/test-packages.sh [build/package]   (after scripts/build-packages.sh)
set -euo pipefail
cd "$(dirname "$0")/.."
dir=${1:-build/package}
deb=$(ls "$dir"/ogsgg_*.deb)
fail() { echo "test-packages: FAILED: $*" >&2; exit 1; }
if dpkg -s ogsgg > /dev/null 2>&1; then fail "package ogsgg is already installed; dpkg -r ogsgg first"; fi
[ ! -e /usr/bin/ogsgg ] || fail "/usr/bin/ogsgg exists already"
echo "test-packages: $(dpkg-deb -f "$deb" Package Version Depends | tr '\n' ' ')"
files=$(dpkg-deb -c "$deb" | awk '{print $6}' | sed 's|^\./|/|' | grep -v '/$')
dpkg -i "$deb"
trap 'dpkg -r ogsgg > /dev/null 2>&1 || true' EXIT
work=$(mktemp -d)
cd "$work"
[ "$(command -v ogsgg)" = /usr/bin/ogsgg ] || fail "ogsgg is not /usr/bin/ogsgg"
ogsgg --version
ogsgg ontology info /usr/share/ogsgg/ontologies/teresa.owl | head -3
ogsgg predict --model /usr/share/ogsgg/resources/models/embedded.safetensors \
  --test /usr/share/ogsgg/sample_data/teresa-like/teresa-like.json -o scores.zip
ogsgg evaluate --ontology /usr/share/ogsgg/ontologies/teresa.owl --test /usr/share/ogsgg/sample_data/teresa-like/teresa-like.json \
  --scores scores.zip --post axioms --K 20 | tail -4
MANWIDTH=100 man ogsgg 2>/dev/null | col -b | head -12
man -w ogsgg | grep -q /usr/share/man/man1/ogsgg.1 || fail "man ogsgg does not find the page"
bash -c 'source /usr/share/bash-completion/completions/ogsgg; COMP_WORDS=(ogsgg eva); COMP_CWORD=1; _ogsgg; echo "completion: ogsgg eva -> ${COMPREPLY[*]}"'
cd /
rm -rf "$work"
dpkg -r ogsgg
trap - EXIT
left=0
for f in $files; do
  if [ -e "$f" ]; then echo "left behind: $f"; left=1; fi
done
[ $left -eq 0 ] || fail "dpkg -r left files"
[ ! -d /usr/share/ogsgg ] || fail "/usr/share/ogsgg is still there"
echo "test-packages: installed, used and removed cleanly ($(echo "$files" | wc -l) files)"
