#!/usr/bin/env bash
# The project as others use it: `cmake --install` of a build into a temporary prefix, then from there
#   - the installed ogsgg finds its command modules and shipped data (no source tree involved);
#   - `import ogsgg` works from the installed Python package, outside the source tree;
#   - tests/consumer builds with find_package(OgSgg CONFIG) and with pkg-config, runs, and agrees with
#     the CLI and the Python module; no Qt on its compile or link lines.
# Usage: scripts/test-install.sh [BUILD_DIR]   (default build/gui; called by scripts/test.sh)
set -euo pipefail
cd "$(dirname "$0")/.."
build=${1:-build/gui}
src=$PWD
prefix=$(mktemp -d /tmp/ogsgg-install.XXXXXX)
trap 'rm -rf "$prefix"' EXIT
fail() { echo "test-install: FAILED: $*" >&2; exit 1; }

cmake --install "$build" --prefix "$prefix" > "$prefix/install.log"
echo "test-install: installed $(wc -l < "$build/install_manifest.txt") files into $prefix"
cd "$prefix"  # nothing below may read the source tree by accident

# The CLI, its modules and data, found relative to the installed bin/.
data=$(ls -d "$prefix"/share/ogsgg)
"$prefix/bin/ogsgg" ontology constraints "$data/ontologies/teresa.owl" --classes leaves -o "$prefix/C.npy" 2> "$prefix/cli.log"
allowed=$(sed -n 's/.* \([0-9]*\) allowed cells/\1/p' "$prefix/cli.log")
[ -n "$allowed" ] || fail "ogsgg ontology constraints printed: $(cat "$prefix/cli.log")"
# predict with the default vectors: the shipped data is found from bin/ (OGSGG_DATA_DIR unset).
env -u OGSGG_DATA_DIR "$prefix/bin/ogsgg" predict --model "$data/resources/models/embedded.safetensors" \
  --test "$data/sample_data/teresa-like/teresa-like.json" -o "$prefix/scores.zip" > /dev/null 2>&1 || fail "installed ogsgg predict"
[ -s "$prefix/share/man/man1/ogsgg.1" ] || fail "no man page"
[ -s "$prefix/share/bash-completion/completions/ogsgg" ] || fail "no bash completion"

# Python, from the installed package.
site="$prefix/lib/python3/dist-packages"
if [ -d "$site/ogsgg" ]; then
  expected=$(PYTHONPATH="$site" /usr/bin/python3 - "$data/ontologies/teresa.owl" "$prefix/C.npy" <<'PY'
import sys, numpy as np, ogsgg
assert ogsgg.__file__.startswith(sys.argv[2].rsplit("/", 1)[0]), ogsgg.__file__
o = ogsgg.Ontology(sys.argv[1])
C = o.constraints("leaves")
assert C.tobytes() == np.load(sys.argv[2]).tobytes(), "installed Python tensor != installed CLI's"
cls = o.constraint_classes("leaves")
p, c = cls.index("person"), cls.index("chair")
print(int(C[p, c].sum() + C[c, p].sum()))
PY
  ) || fail "import ogsgg from the installed package"
  echo "test-install: import ogsgg from $site: constraint tensor equals the installed CLI's"
else
  expected=""
  echo "test-install: no Python package in this build; skipped"
fi

# The consumer project, through the CMake package.
# Built outside the prefix's layout, so only the run path the package adds leads to the image codecs module.
cmake -S "$src/tests/consumer" -B "$prefix/build/consumer" -G Ninja -DCMAKE_PREFIX_PATH="$prefix" -DCMAKE_EXPORT_COMPILE_COMMANDS=ON > "$prefix/consumer.log" \
  || { cat "$prefix/consumer.log"; fail "configuring tests/consumer"; }
cmake --build "$prefix/build/consumer" -v > "$prefix/consumer-build.log" 2>&1 || { cat "$prefix/consumer-build.log"; fail "building tests/consumer"; }
if grep -iE -- '-I[^ ]*qt|qt6|libQt' "$prefix/consumer-build.log"; then fail "Qt on the consumer's compile or link line"; fi
line=$(LD_DEBUG=files LD_DEBUG_OUTPUT="$prefix/ld" "$prefix/build/consumer/consumer" "$data/ontologies/teresa.owl" \
  "$data/sample_data/teresa-like/images/1.png") || fail "running the consumer"
grep -qh "file=$prefix/.*/ogsgg/libogsgg_imagecodecs.so" "$prefix"/ld.* || fail "the consumer did not load the installed image codecs module"
echo "test-install: consumer (CMake): $line"
[[ $line == "leaves 16 predicates 8 allowed $allowed kept "* ]] || fail "consumer's tensor differs from the CLI's ($allowed allowed)"
[[ -z $expected || $line == *" kept $expected image 640x480" ]] || fail "consumer kept other triplets than the Python module allows ($expected)"

# And through pkg-config.
pcdir=$(dirname "$(find "$prefix" -name ogsgg.pc | head -1)")
flags=$(PKG_CONFIG_PATH="$pcdir" pkg-config --cflags --libs ogsgg) || fail "pkg-config ogsgg"
# shellcheck disable=SC2086
g++ -O1 "$src/tests/consumer/main.cpp" -o "$prefix/consumer-pc" $flags > "$prefix/pc-build.log" 2>&1 \
  || { cat "$prefix/pc-build.log"; fail "building the consumer with pkg-config"; }
[ "$("$prefix/consumer-pc" "$data/ontologies/teresa.owl" "$data/sample_data/teresa-like/images/1.png")" == "$line" ] || fail "pkg-config consumer differs"
echo "test-install: consumer (pkg-config): same output"
echo "test-install: passed"
