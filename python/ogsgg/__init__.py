"""OG-SGG: ontology-guided scene graph generation (Python interface of OG-SGG Studio's core).

The native part (ogsgg._core) is the same C++ the ``ogsgg`` CLI runs: ontologies and their
constraint tensor, scene reasoning, post-processing, R@K / mR@K / zR@K, dataset and score files.
Arrays are numpy; scenes are og-sgg JSON dicts ({"objs": [{"v", "bb"}], "rels": [{"si", "di", "v"}]})
with a names dict ({"objs": [...], "rels": [...]}). Errors raise ogsgg.Error with the CLI's message.
"""

from ogsgg._core import __version__  # noqa: F401  (the project's version, as `ogsgg --version`)
from ogsgg._core import (  # noqa: F401
    Error,
    Evaluator,
    Ontology,
    PostProcessor,
    agreement,
    closure,
    dataset_formats,
    inject_noise,
    merge,
    post_process,
    rank,
    read_dataset,
    read_scores,
    review,
    violations,
    write_dataset,
    write_scores,
)


def training_triplets(images, names):
    """The (subject class, predicate, object class) names of a training set, for Evaluator(train=...)."""
    objs, rels = names["objs"], names["rels"]
    seen = set()
    for image in images:
        classes = [objs[o["v"]] for o in image["objs"]]
        for r in image.get("rels", []):
            for p in r["v"]:
                seen.add((classes[r["si"]], rels[p], classes[r["di"]]))
    return sorted(seen)
