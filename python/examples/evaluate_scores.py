#!/usr/bin/env python3
"""The paper's evaluation loop (OG-SGG §4.4) over a score zip, in Python.

    python3 evaluate_scores.py ONTOLOGY TEST_SET SCORES.zip [TRAIN_SET]

SCORES.zip holds <image id>.npy, float32 [n(n-1), P] per image (what the paper's code and
`ogsgg predict` write). Prints R@K and mR@K at each post-processing level for k = 1 and k = P,
the numbers `ogsgg evaluate` reports (and zR@K when a training set is given).
"""

import sys

import ogsgg


def main(argv):
    if len(argv) not in (4, 5):
        sys.exit(__doc__)
    ontology = ogsgg.Ontology(argv[1])
    images, names = ogsgg.read_dataset(argv[2], split="test")
    tables, columns = ogsgg.read_scores(argv[3])
    if columns and columns != names["rels"]:
        sys.exit("the score columns are not the test set's predicates")
    train = None
    if len(argv) == 5:
        train = ogsgg.training_triplets(*ogsgg.read_dataset(argv[4]))
    evaluator = ogsgg.Evaluator(names["rels"], ontology=ontology, classes=names["objs"], train=train)
    for image in images:
        scores = tables.get(str(image["id"]))
        if scores is None and len(image["objs"]) >= 2 and image["rels"]:
            sys.exit(f"image {image['id']} has no scores in {argv[3]}")
        evaluator.add(scores if scores is not None else ogsgg_empty(len(names["rels"])), image)
    result = evaluator.result()
    P = len(names["rels"])
    print(f"{result['images_evaluated']} images ({result['images_skipped']} skipped); recall / {result['divisor']}; values in %")
    print(f"{'post':<12}" + "".join(f"{name + '@' + str(K) + ' k=' + ('P' if k == P else str(k)):>16}"
                                    for name in ("R", "mR") for k in result["k"] for K in result["K"]))
    for row in result["rows"]:
        values = {(m["k"], m["K"]): m for m in row["metrics"]}
        cells = [values[(k, K)][name] for name in ("R", "mR") for k in result["k"] for K in result["K"]]
        print(f"{row['post']:<12}" + "".join(f"{100 * v:>16.1f}" for v in cells))


def ogsgg_empty(P):
    import numpy

    return numpy.zeros((0, P), numpy.float32)


if __name__ == "__main__":
    main(sys.argv)
