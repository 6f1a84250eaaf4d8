#!/usr/bin/env bash
# Whole-process benchmark of the commands a user runs: median wall time and median peak memory
# (max RSS) over several runs each, written as a Markdown table (docs/cli-benchmark.md, which the
# README links to). Uses the build in build/gui (run scripts/test.sh or scripts/run.sh first).
#   bash scripts/bench-cli.sh [RUNS]     (default 7 runs a command)
set -euo pipefail
cd "$(dirname "$0")/.."
runs=${1:-7}
bin=build/gui/app/ogsgg
gen=build/gui/tests/bench/bench_generate_ontology
for f in "$bin" "$gen"; do
  [ -x "$f" ] || { echo "bench-cli: $f is missing; build first (cmake --build build/gui)"; exit 1; }
done
work=$(mktemp -d)
trap 'rm -rf "$work"' EXIT
"$gen" "$work/generated.ttl"  # 2,000 classes x 50 predicates, as tests/bench/ontology_bench.cpp
"$gen" "$work/restricted.ttl" 2000 6 50 7 300  # the same with 300 class restrictions and 30 property chains
teleporta=../shared/reference/TeleportaOnto.owl
out=docs/cli-benchmark.md

# name | command line (split on spaces and run directly, no shell; stdout and stderr to /dev/null)
cases=(
  "start-up: ogsgg --version|$bin --version"
  "teresa constraints to JSON|$bin ontology constraints ontologies/teresa.owl -o $work/x.json"
  "teresa constraints to .npy|$bin ontology constraints ontologies/teresa.owl -o $work/x.npy"
  "evaluate 25 sample images, embedded model|$bin evaluate --ontology ontologies/teresa.owl --test sample_data/teresa-like/teresa-like.json --model resources/models/embedded.safetensors -o $work/r.md"
  "generated 2,000 x 50 ontology to .npy|$bin ontology constraints $work/generated.ttl -o $work/g.npy"
  "generated 2,000 x 50 ontology to packed .npy|$bin ontology constraints $work/generated.ttl -o $work/g.npy --packbits"
  "generated 2,000 x 50 ontology, JSON on stdout|$bin ontology constraints $work/generated.ttl"
  "generated 2,000 x 50 + 300 restrictions, 30 chains, to .npy|$bin ontology constraints $work/restricted.ttl -o $work/r.npy"
  "the same, --semantics paper|$bin ontology constraints $work/restricted.ttl -o $work/r.npy --semantics paper"
)
if [ -f "$teleporta" ]; then
  cases+=("TeleportaOnto check of the sample scene|$bin ontology check $teleporta sample_data/teresa-like/teresa-like.json")
else
  echo "bench-cli: $teleporta not found (../shared absent): the TeleportaOnto row is skipped"
fi

/usr/bin/python3 - "$runs" "$out" "${cases[@]}" <<'PY'
import os, statistics, subprocess, sys, time, platform
runs, out, cases = int(sys.argv[1]), sys.argv[2], sys.argv[3:]
rows = []
for case in cases:
    name, cmd = case.split("|", 1)
    walls, peaks, rc = [], [], 0
    for _ in range(runs):
        t0 = time.perf_counter()
        # Wall time on a run of its own; the peak RSS on a second run under /usr/bin/time, which reports the
        # command's own maximum resident set (written to a pipe, so the command's stderr stays apart).
        p = subprocess.run(cmd.split(), stdout=subprocess.DEVNULL, stderr=subprocess.DEVNULL)
        walls.append(time.perf_counter() - t0)
        rc = rc or p.returncode
        r, w = os.pipe()
        q = subprocess.Popen(["/usr/bin/time", "-f", "%M", "-o", f"/dev/fd/{w}"] + cmd.split(), stdout=subprocess.DEVNULL,
                             stderr=subprocess.DEVNULL, pass_fds=(w,))
        q.wait()
        os.close(w)
        peaks.append(int(os.read(r, 100).decode().strip().splitlines()[-1]) / 1024)
        os.close(r)
    rows.append((name, statistics.median(walls) * 1000, statistics.median(peaks), min(walls) * 1000, max(walls) * 1000, rc))
    print(f"{name:52s} {rows[-1][1]:9.1f} ms  {rows[-1][2]:7.1f} MiB  (exit {rc})", flush=True)
cpu = next((l.split(":", 1)[1].strip() for l in open("/proc/cpuinfo") if l.startswith("model name")), platform.machine())
with open(out, "w") as f:
    f.write("# Whole-process benchmark of the CLI\n\n")
    f.write(f"`bash scripts/bench-cli.sh {runs}`: each command run {runs} times as a user runs it (a new process, output to "
            "/dev/null); the median wall time, its range, and the median peak memory (max RSS from /usr/bin/time). "
            f"Machine: {os.cpu_count()} cores, {cpu}; Release build with -march=native.\n\n")
    f.write("| command | median wall | range | median peak memory | exit |\n|---|---:|---:|---:|---:|\n")
    for name, med, peak, lo, hi, rc in rows:
        f.write(f"| {name} | {med:.1f} ms | {lo:.1f}–{hi:.1f} ms | {peak:.1f} MiB | {rc} |\n")
print(f"wrote {out}")
PY
