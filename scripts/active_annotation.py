#!/usr/bin/env python3
"""Active annotation, simulated on the synthetic robot world (issue: the review queue, item 6).

Per seed: a start set of annotated images, a pool whose annotations are revealed only for the images a policy
picks, a test set and a validation set (for early stopping), all from `ogsgg synth --profile teresa-like`. Each
round every policy picks the next batch from what is left of the pool (`ogsgg rank` with the current model and the
set labelled so far), the chosen images join the labelled set with their true annotations, a Simple Semantic
network is trained again from scratch (`ogsgg train`), and R@20 / mR@20 (k = 1) on the test set are recorded at
every post-processing level (`ogsgg evaluate`). Writes OUT/active.csv (every measurement), OUT/active.md (the
table, seed means and spread, and how many labelled images each policy needs to reach random's final mR@20) and
OUT/active.svg (the curves; active.png beside it when rsvg-convert, Debian's librsvg2-bin, is there).

    python3 scripts/active_annotation.py --ogsgg build/gui/app/ogsgg --out /tmp/active
"""

import argparse
import csv
import json
import os
import shutil
import subprocess
import sys
import tempfile


def run(cmd, log):
    log.write("$ " + " ".join(cmd) + "\n")
    log.flush()
    done = subprocess.run(cmd, stdout=subprocess.PIPE, stderr=subprocess.STDOUT, text=True)
    log.write(done.stdout)
    if done.returncode != 0:
        sys.exit("failed (%d): %s\n%s" % (done.returncode, " ".join(cmd), done.stdout[-2000:]))
    return done.stdout


def main():
    ap = argparse.ArgumentParser(description=__doc__.split("\n\n")[0])
    ap.add_argument("--ogsgg", default="ogsgg")
    ap.add_argument("--python-path", default="", help="folder of the ogsgg Python module (default: beside --ogsgg's build)")
    ap.add_argument("--ontology", default=os.path.join(os.path.dirname(__file__), "..", "ontologies", "teresa.owl"))
    ap.add_argument("--out", required=True)
    ap.add_argument("--seeds", default="1,2,3")
    ap.add_argument("--start", type=int, default=50)
    ap.add_argument("--pool", type=int, default=2000)
    ap.add_argument("--batch", type=int, default=50)
    ap.add_argument("--rounds", type=int, default=10)
    ap.add_argument("--test", type=int, default=300)
    ap.add_argument("--val", type=int, default=100)
    ap.add_argument("--policies", default="uncertainty,coverage,disagreement,combined,random")
    ap.add_argument("--epochs", type=int, default=8)
    ap.add_argument("--arch", default="simple-semantic", help="the network retrained each round (simple-semantic, simple-semantic-positional)")
    ap.add_argument("--threads", type=int, default=0)
    args = ap.parse_args()
    here = os.path.dirname(os.path.abspath(args.ogsgg)) if os.sep in args.ogsgg else ""
    sys.path.insert(0, args.python_path or os.path.join(here, "..", "python"))
    import ogsgg  # noqa: E402  (the project's module, for reading and writing datasets)

    os.makedirs(args.out, exist_ok=True)
    log = open(os.path.join(args.out, "active.log"), "w")
    work = tempfile.mkdtemp(prefix="ogsgg-active-")
    threads = ["--threads", str(args.threads)] if args.threads else []
    policies = args.policies.split(",")
    rows = []

    def train(images, names, val, seed, tag):
        path = os.path.join(work, tag + ".json")
        ogsgg.write_dataset(path, images, names)
        model = os.path.join(work, tag + ".safetensors")
        small = ["--mask-size", "32", "--mask-channels", "32,64,32", "--mask-dense", "128", "--hidden", "512"] if args.arch != "simple-semantic" else []
        run([args.ogsgg, "train", "--arch", args.arch, "--train", path, "--val", val, "--epochs", str(args.epochs), "--lr", "1e-3",
             "--seed", str(seed), "-o", model] + small + threads, log)
        return model, path

    def evaluate(model, test, seed, policy, labelled):
        report = os.path.join(work, "eval.json")
        run([args.ogsgg, "evaluate", "--ontology", args.ontology, "--test", test, "--model", model, "--K", "20", "--k", "1", "-o", report] + threads, log)
        for row in json.load(open(report))["rows"]:
            m = row["metrics"][0]
            rows.append({"seed": seed, "policy": policy, "labelled": labelled, "level": row["post"], "R@20": m["R"], "mR@20": m["mR"]})

    for seed in [int(s) for s in args.seeds.split(",")]:
        def synth(n, s, name):
            folder = os.path.join(work, "%s-%d" % (name, seed))
            run([args.ogsgg, "synth", "--profile", "teresa-like", "--images", str(n), "--seed", str(s), "--out", folder] + threads, log)
            return os.path.join(folder, "teresa-like.json")
        world = synth(args.start + args.pool, 1000 + seed, "world")
        test = synth(args.test, 2000 + seed, "test")
        val = synth(args.val, 3000 + seed, "val")
        images, names = ogsgg.read_dataset(world)
        start, pool = images[:args.start], images[args.start:]
        model0, _ = train(start, names, val, seed, "start-%d" % seed)
        for policy in policies:
            evaluate(model0, test, seed, policy, len(start))
        for policy in policies:
            labelled, left, model = list(start), list(pool), model0
            for r in range(args.rounds):
                pool_path = os.path.join(work, "pool.json")
                ann_path = os.path.join(work, "labelled.json")
                ogsgg.write_dataset(pool_path, left, names)
                ogsgg.write_dataset(ann_path, labelled, names)
                order = run([args.ogsgg, "rank", "--ontology", args.ontology, "--pool", pool_path, "--annotated", ann_path, "--model", model,
                             "--policy", policy, "--seed", str(seed * 100 + r), "-n", str(args.batch)] + threads, log)
                ids = set(str(g["id"]) for g in left)
                chosen = set(line.strip() for line in order.splitlines()) & ids  # (stderr's messages are in the output too)
                picked = [g for g in left if str(g["id"]) in chosen]
                if len(picked) != args.batch:
                    sys.exit("rank gave %d of %d images" % (len(picked), args.batch))
                labelled += picked
                left = [g for g in left if str(g["id"]) not in chosen]
                model, _ = train(labelled, names, val, seed, "%s-%d-%d" % (policy, seed, r))
                evaluate(model, test, seed, policy, len(labelled))
                print("seed %d %s %d labelled" % (seed, policy, len(labelled)), flush=True)
        with open(os.path.join(args.out, "active.csv"), "w", newline="") as f:  # after every seed: a partial run keeps its data
            w = csv.DictWriter(f, fieldnames=list(rows[0].keys()))
            w.writeheader()
            w.writerows(rows)
    shutil.rmtree(work, ignore_errors=True)
    summarize(rows, policies, args.out)


def summarize(rows, policies, out, level="constraints"):
    import statistics
    counts = sorted(set(r["labelled"] for r in rows))
    seeds = sorted(set(r["seed"] for r in rows))
    def series(policy, metric):
        by = {}
        for r in rows:
            if r["policy"] == policy and r["level"] == level:
                by.setdefault(r["labelled"], {})[r["seed"]] = r[metric]
        return by
    lines = ["# Active annotation (simulated)", "",
             "mR@20 and R@20 (k = 1, %s level) on the test set after each round; mean over seeds %s, with the smallest and "
             "largest seed in brackets." % (level, ", ".join(map(str, seeds))), "",
             "| labelled | " + " | ".join(policies) + " |", "|---:|" + "---|" * len(policies)]
    mr = {p: series(p, "mR@20") for p in policies}
    rr = {p: series(p, "R@20") for p in policies}
    for n in counts:
        cells = []
        for p in policies:
            v = list(mr[p].get(n, {}).values())
            cells.append("%.1f [%.1f, %.1f]" % (100 * statistics.mean(v), 100 * min(v), 100 * max(v)) if v else "")
        lines.append("| %d | %s |" % (n, " | ".join(cells)))
    lines += ["", "R@20:", "", "| labelled | " + " | ".join(policies) + " |", "|---:|" + "---|" * len(policies)]
    for n in counts:
        cells = []
        for p in policies:
            v = list(rr[p].get(n, {}).values())
            cells.append("%.1f" % (100 * statistics.mean(v)) if v else "")
        lines.append("| %d | %s |" % (n, " | ".join(cells)))
    if "random" in policies:
        final = counts[-1]
        target = statistics.mean(mr["random"][final].values())
        start = statistics.mean(mr["random"][counts[0]].values())
        if target <= start:
            lines += ["", "Random's final mean mR@20 (%.1f at %d labelled) is not above the start's (%.1f at %d): the labels added did "
                      "not make the model better, so how soon a policy reaches it says nothing about the policy. Per policy, the "
                      "best seed mean after the start, and where:" % (100 * target, final, 100 * start, counts[0]), ""]
            for p in policies:
                after = {n: statistics.mean(v.values()) for n, v in mr[p].items() if n > counts[0]}
                n = max(after, key=lambda k: (after[k], -k)) if after else None
                lines.append("- %s: %s" % (p, "%.1f at %d" % (100 * after[n], n) if n is not None else "no rounds"))
            open(os.path.join(out, "active.md"), "w").write("\n".join(lines) + "\n")
            write_svg(mr, counts, policies, os.path.join(out, "active.svg"), level)
            if shutil.which("rsvg-convert"):
                subprocess.run(["rsvg-convert", "-o", os.path.join(out, "active.png"), os.path.join(out, "active.svg")])
            return
        lines += ["", "Labelled images to reach random's final mean mR@20 (%.1f at %d labelled), per policy: the seed mean's "
                  "first round at or above it, and per seed (each against its own seed's random run):" % (100 * target, final), ""]
        for p in policies:
            def first(values_by_n, goal):
                for n in counts:
                    if n in values_by_n and values_by_n[n] >= goal:
                        return n
                return None
            mean_by_n = {n: statistics.mean(v.values()) for n, v in mr[p].items()}
            reach = first(mean_by_n, target)
            per_seed = []
            for s in seeds:
                goal = mr["random"][final].get(s)
                per_seed.append(first({n: v[s] for n, v in mr[p].items() if s in v}, goal) if goal is not None else None)
            fmt = lambda n: "never" if n is None else "%d (%.0f %%)" % (n, 100.0 * n / final)
            lines.append("- %s: %s; per seed %s" % (p, fmt(reach), ", ".join(fmt(n) for n in per_seed)))
    open(os.path.join(out, "active.md"), "w").write("\n".join(lines) + "\n")
    write_svg(mr, counts, policies, os.path.join(out, "active.svg"), level)
    if shutil.which("rsvg-convert"):  # Debian's librsvg2-bin; without it the SVG alone is written
        subprocess.run(["rsvg-convert", "-o", os.path.join(out, "active.png"), os.path.join(out, "active.svg")])


def write_svg(mr, counts, policies, path, level):
    import statistics
    W, H, L, R, T, B = 720, 440, 60, 150, 30, 50
    values = [v for p in policies for by in mr[p].values() for v in by.values()]
    lo, hi = min(values), max(values)
    lo, hi = max(0.0, lo - 0.02), min(1.0, hi + 0.02)
    x = lambda n: L + (W - L - R) * (n - counts[0]) / max(1, counts[-1] - counts[0])
    y = lambda v: H - B - (H - T - B) * (v - lo) / max(1e-9, hi - lo)
    colours = ["#1f77b4", "#ff7f0e", "#2ca02c", "#d62728", "#7f7f7f", "#9467bd", "#8c564b"]
    s = ['<svg xmlns="http://www.w3.org/2000/svg" width="%d" height="%d" font-family="sans-serif" font-size="12">' % (W, H),
         '<rect width="100%" height="100%" fill="white"/>',
         '<rect x="%d" y="%d" width="%d" height="%d" fill="none" stroke="#bbb"/>' % (L, T, W - L - R, H - T - B)]
    for i in range(6):
        v = lo + (hi - lo) * i / 5
        s.append('<text x="%d" y="%.1f" text-anchor="end">%.1f</text>' % (L - 6, y(v) + 4, 100 * v))
    for n in counts:
        s.append('<text x="%.1f" y="%d" text-anchor="middle">%d</text>' % (x(n), H - B + 16, n))
    s.append('<text x="%d" y="%d" text-anchor="middle">labelled images</text>' % ((L + W - R) // 2, H - 12))
    s.append('<text x="14" y="%d" transform="rotate(-90 14 %d)" text-anchor="middle">mR@20 (%s), %%</text>' % (H // 2, H // 2, level))
    for i, p in enumerate(policies):
        c = colours[i % len(colours)]
        pts = [(n, statistics.mean(mr[p][n].values()), min(mr[p][n].values()), max(mr[p][n].values())) for n in counts if n in mr[p]]
        s.append('<polyline fill="none" stroke="%s" stroke-width="2" points="%s"/>' % (c, " ".join("%.1f,%.1f" % (x(n), y(m)) for n, m, _, _ in pts)))
        for n, m, a, b in pts:
            s.append('<line x1="%.1f" x2="%.1f" y1="%.1f" y2="%.1f" stroke="%s"/>' % (x(n), x(n), y(a), y(b), c))
        s.append('<text x="%d" y="%d" fill="%s">%s</text>' % (W - R + 10, T + 16 + 18 * i, c, p))
    s.append("</svg>")
    open(path, "w").write("\n".join(s) + "\n")


def resummarize(csv_path, out):
    """Rewrites the table and the plot from an active.csv (python3 scripts/active_annotation.py --summarize CSV OUT)."""
    rows = []
    for r in csv.DictReader(open(csv_path)):
        rows.append({"seed": int(r["seed"]), "policy": r["policy"], "labelled": int(r["labelled"]), "level": r["level"],
                     "R@20": float(r["R@20"]), "mR@20": float(r["mR@20"])})
    policies = list(dict.fromkeys(r["policy"] for r in rows))
    os.makedirs(out, exist_ok=True)
    summarize(rows, policies, out)


if __name__ == "__main__":
    if len(sys.argv) == 4 and sys.argv[1] == "--summarize":
        resummarize(sys.argv[2], sys.argv[3])
    else:
        main()
