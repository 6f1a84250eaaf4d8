#!/usr/bin/env python3
"""ogsgg (the C++ core through Python) against plain numpy written from the paper's text.

    PYTHONPATH=build/gui/python python3 python/bench/bench_vs_numpy.py [--images N] [--repeat R]

Two jobs a Python training loop does (OG-SGG §3.3, §4.4), on the same inputs both ways:
  1. the domain/range constraint tensor C[s, o, p] of an ontology (s satisfies every domain of p, o
     every range), for a generated ontology of 150 classes x 50 predicates (VG-SGG's sizes) and one of
     2,000 x 50;
  2. R@K and mR@K (K = 20, 50, 100; graph constraint k = 1 and k = P) at the "constraints" level over
     N images with random scores, each image's scores masked with C as the paper's code does.
numpy's numbers are checked against ogsgg's before any time is reported. Prints the median of R runs.
"""

import argparse
import os
import statistics
import sys
import tempfile
import time

import numpy as np

import ogsgg


def median_time(fn, repeat):
    times = []
    for _ in range(repeat):
        t = time.perf_counter()
        fn()
        times.append(time.perf_counter() - t)
    return statistics.median(times)


# ---- a generated ontology: a class tree, properties with a named class or a union as domain and range
def make_ontology(classes, predicates, seed):
    rng = np.random.default_rng(seed)
    parent = [-1] + [int(rng.integers(0, c)) for c in range(1, classes)]  # parent index < child: a tree
    doms = [sorted(set(rng.integers(0, classes, size=int(rng.integers(1, 3))).tolist())) for _ in range(predicates)]
    rans = [sorted(set(rng.integers(0, classes, size=int(rng.integers(1, 3))).tolist())) for _ in range(predicates)]
    lines = ["@prefix : <http://example.org/bench#> .", "@prefix owl: <http://www.w3.org/2002/07/owl#> .",
             "@prefix rdfs: <http://www.w3.org/2000/01/rdf-schema#> .", "<http://example.org/bench> a owl:Ontology ."]
    for c in range(classes):
        lines.append(f":C{c} a owl:Class ; rdfs:label \"class {c}\"" + (f" ; rdfs:subClassOf :C{parent[c]}" if parent[c] >= 0 else "") + " .")

    def expr(members):
        if len(members) == 1:
            return f":C{members[0]}"
        return "[ a owl:Class ; owl:unionOf ( " + " ".join(f":C{m}" for m in members) + " ) ]"

    for p in range(predicates):
        lines.append(f":p{p:03d} a owl:ObjectProperty ; rdfs:label \"predicate {p:03d}\" ; rdfs:domain {expr(doms[p])} ; rdfs:range {expr(rans[p])} .")
    return "\n".join(lines) + "\n", parent, doms, rans


def numpy_constraints(parent, doms, rans):
    """C from the paper's definition: s may be the subject of p iff s is a subclass of p's domain."""
    n = len(parent)
    ancestors = np.zeros((n, n), dtype=bool)
    for c in range(n):  # parents come first: each row is its parent's row plus itself
        if parent[c] >= 0:
            ancestors[c] = ancestors[parent[c]]
        ancestors[c, c] = True
    D = np.stack([ancestors[:, d].any(axis=1) for d in doms], axis=1)  # [classes, P]
    R = np.stack([ancestors[:, r].any(axis=1) for r in rans], axis=1)
    return D[:, None, :] & R[None, :, :]


# ---- the paper's metrics, per image, as numpy code usually does them
def pair_index(n):
    s, o = np.divmod(np.arange(n * (n - 1)), n - 1)
    o = o + (o >= s)
    return s, o


def numpy_recall(images, C, P, Ks, k):
    """Per-image R@K and mR@K (divisor min(K, |GT|), |GT| counting at most k predicates per pair) averaged."""
    recall = {K: 0.0 for K in Ks}
    pred_sum = {K: np.zeros(P) for K in Ks}
    pred_images = np.zeros(P)
    pairs = {}
    for classes, gt, scores in images:
        n = len(classes)
        if n not in pairs:
            pairs[n] = pair_index(n)
        s, o = pairs[n]
        masked = np.where(C[classes[s], classes[o]], scores, -np.inf)
        if k < P:
            cols = np.argpartition(-masked, k - 1, axis=1)[:, :k]
        else:
            cols = np.broadcast_to(np.arange(P), masked.shape)
        vals = np.take_along_axis(masked, cols, axis=1).ravel()
        keys = (np.repeat(np.arange(len(s)), cols.shape[1]) * P + cols.ravel())
        keep = np.isfinite(vals)
        vals, keys = vals[keep], keys[keep]
        order = np.argsort(-vals, kind="stable")
        keys = keys[order]
        gt_rows = gt[:, 0] * (n - 1) + gt[:, 2] - (gt[:, 2] > gt[:, 0])
        gt_keys = np.unique(gt_rows * P + gt[:, 1])
        _, per_pair = np.unique(gt_keys // P, return_counts=True)
        gt_size = np.minimum(per_pair, k).sum()
        hit = np.isin(keys, gt_keys)
        gt_pred = np.bincount(gt_keys % P, minlength=P)
        present = gt_pred > 0
        pred_images += present
        for K in Ks:
            top = hit[:K]
            recall[K] += top.sum() / min(K, gt_size)
            matched = np.bincount(keys[:K][top] % P, minlength=P)
            pred_sum[K][present] += matched[present] / np.minimum(K, gt_pred[present])
    N = len(images)
    with np.errstate(invalid="ignore"):
        return {K: (recall[K] / N, float(np.nansum(pred_sum[K] / pred_images) / P)) for K in Ks}


def random_images(N, classes, P, seed):
    rng = np.random.default_rng(seed)
    out = []
    for _ in range(N):
        n = int(rng.integers(4, 21))
        cls = rng.integers(0, classes, size=n)
        m = int(rng.integers(1, 2 * n))
        s = rng.integers(0, n, size=m)
        o = (s + rng.integers(1, n, size=m)) % n
        gt = np.stack([s, rng.integers(0, P, size=m), o], axis=1)
        out.append((cls, gt, rng.random((n * (n - 1), P), dtype=np.float32)))
    return out


def ogsgg_recall(onto, classes, predicates, images, Ks, ks):
    ev = ogsgg.Evaluator(predicates, K=Ks, k=ks, ontology=onto, classes=classes, levels=["constraints"])
    for cls, gt, scores in images:
        ev.add(scores, gt, cls)
    return ev.result()


def main():
    ap = argparse.ArgumentParser(description=__doc__, formatter_class=argparse.RawDescriptionHelpFormatter)
    ap.add_argument("--images", type=int, default=5000)
    ap.add_argument("--repeat", type=int, default=5)
    a = ap.parse_args()
    print(f"numpy {np.__version__}, Python {sys.version.split()[0]}, {os.cpu_count()} cores; median of {a.repeat} runs")
    Ks = (20, 50, 100)
    with tempfile.TemporaryDirectory() as tmp:
        for n_classes, n_preds, metrics in ((150, 50, True), (2000, 50, False)):
            text, parent, doms, rans = make_ontology(n_classes, n_preds, seed=n_classes)
            path = os.path.join(tmp, f"bench-{n_classes}.ttl")
            with open(path, "w") as f:
                f.write(text)
            onto = ogsgg.Ontology(path)
            classes = [f"class {c}" for c in range(n_classes)]
            predicates = [f"predicate {p:03d}" for p in range(n_preds)]  # the ontology orders its properties by IRI: zero-padded, that is this order
            mine = onto.constraints(classes)
            theirs = numpy_constraints(parent, doms, rans)
            assert np.array_equal(mine, theirs), "numpy's tensor differs from ogsgg's"
            t_ours = median_time(lambda: onto.constraints(classes), a.repeat)
            t_np = median_time(lambda: numpy_constraints(parent, doms, rans), a.repeat)
            t_load = median_time(lambda: ogsgg.Ontology(path).constraints(classes), a.repeat)
            print(f"constraint tensor {n_classes} x {n_classes} x {n_preds} ({mine.sum():,} allowed): ogsgg {1e3 * t_ours:.1f} ms "
                  f"(with loading the Turtle file {1e3 * t_load:.1f} ms), numpy {1e3 * t_np:.1f} ms from the parsed hierarchy: "
                  f"{t_np / t_ours:.1f}x")
            if not metrics:
                continue
            images = random_images(a.images, n_classes, n_preds, seed=7)
            result = ogsgg_recall(onto, classes, predicates, images, Ks, (1, "P"))
            for k in (1, n_preds):
                expected = numpy_recall(images, theirs, n_preds, Ks, k)
                for m in result["rows"][0]["metrics"]:
                    if m["k"] == k:
                        R, mR = expected[m["K"]]
                        assert abs(R - m["R"]) < 1e-9 and abs(mR - m["mR"]) < 1e-9, (k, m["K"], R, m["R"], mR, m["mR"])
            t_ours = median_time(lambda: ogsgg_recall(onto, classes, predicates, images, Ks, (1, "P")), a.repeat)
            t_np = median_time(lambda: [numpy_recall(images, theirs, n_preds, Ks, k) for k in (1, n_preds)], a.repeat)
            r20 = next(m["R"] for m in result["rows"][0]["metrics"] if m["k"] == 1 and m["K"] == 20)
            print(f"R@K + mR@K, {a.images} images x {n_preds} predicates, k = 1 and P, K = 20/50/100 (R@20 k=1 {100 * r20:.1f} %, same in both): "
                  f"ogsgg.Evaluator {1e3 * t_ours:.0f} ms ({a.images / t_ours:,.0f} images/s), numpy {1e3 * t_np:.0f} ms "
                  f"({a.images / t_np:,.0f} images/s): {t_np / t_ours:.1f}x")


if __name__ == "__main__":
    main()
