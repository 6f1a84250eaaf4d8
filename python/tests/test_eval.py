"""post_process(), PostProcessor and Evaluator: hand-computed cases, and the CLI's evaluation of the
sample set reproduced number for number."""

import json
import math

import numpy as np
import pytest

import ogsgg
from conftest import MODEL, ONTOLOGY, SAMPLE, run_cli


def row(s, o, n):
    return s * (n - 1) + (o if o < s else o - 1)


def test_post_process_prunes_with_reasons(ontology):
    # person 0, chair 1, table 2; columns are the ontology's predicates.
    P = len(ontology.predicates)
    sitting_on, sitting_at = ontology.predicates.index("sitting on"), ontology.predicates.index("sitting at")
    scores = np.full((6, P), np.nan, dtype=np.float32)
    scores[row(0, 1, 3), sitting_on] = 0.9  # allowed
    scores[row(1, 0, 3), sitting_on] = 0.8  # domain and range violated
    scores[row(0, 2, 3), sitting_at] = 0.7  # allowed
    scores[row(0, 2, 3), sitting_on] = 0.6  # range violated
    out = ogsgg.post_process(ontology, scores, ["person", "chair", "table"], level="constraints")
    assert out["triplets"].tolist() == [[0, sitting_on, 1], [0, sitting_at, 2]]
    assert out["scores"].tolist() == pytest.approx([0.9, 0.7])
    assert not out["implied"].any()
    reasons = {(p["s"], p["predicate"], p["o"]): p["axiom"] for p in out["pruned"]}
    assert reasons[(1, "sitting on", 0)] == "the domain of sitting on is person; the subject is a chair"
    assert "range of sitting on is chair" in reasons[(0, "sitting on", 2)]
    none = ogsgg.post_process(ontology, scores, ["person", "chair", "table"], level="none")
    assert len(none["triplets"]) == 4 and none["pruned"] == []


def test_axioms_level_culls_a_functional_second_object(ontology):
    P = len(ontology.predicates)
    sitting_on = ontology.predicates.index("sitting on")
    scores = np.full((6, P), np.nan, dtype=np.float32)
    scores[row(0, 1, 3), sitting_on] = 0.9
    scores[row(0, 2, 3), sitting_on] = 0.8  # person 0 already sits on chair 1
    post = ogsgg.PostProcessor(ontology, ["person", "chair"], level="axioms")
    out = post(scores, [0, 1, 1])
    assert out["triplets"].tolist() == [[0, sitting_on, 1]]
    assert out["pruned"][0]["conflict"] == (0, sitting_on, 1)
    assert "functional" in out["pruned"][0]["axiom"]


def test_shape_and_class_errors(ontology):
    with pytest.raises(ogsgg.Error, match=r"shape \(6, 8\)"):
        ogsgg.post_process(ontology, np.zeros((5, 8), np.float32), ["person", "chair", "table"])
    with pytest.raises(ogsgg.Error, match="at least two"):
        ogsgg.post_process(ontology, np.zeros((0, 8), np.float32), ["person"])
    with pytest.raises(ogsgg.Error, match="need ontology"):
        ogsgg.Evaluator(["a", "b"], levels=["axioms"])


def test_evaluator_by_hand():
    # 3 objects, 2 predicates; GT (0, 0, 1) and (2, 1, 0). Scores rank (0,0,1) first, (1,1,2) second,
    # (2,1,0) third: R@1 = 1/min(1, 2), R@2 = 1/2, R@3 = 2/2. mR@1: p0 1/1, p1 0/1 -> (1 + 0) / 2.
    scores = np.full((6, 2), np.nan, dtype=np.float32)
    scores[row(0, 1, 3), 0] = 0.9
    scores[row(1, 2, 3), 1] = 0.8
    scores[row(2, 0, 3), 1] = 0.7
    ev = ogsgg.Evaluator(2, K=(1, 2, 3), k=(1,))
    ev.add(scores, np.array([[0, 0, 1], [2, 1, 0]]))
    ev.add(np.zeros((0, 2), np.float32), {"objs": [{"v": 0}], "rels": []})  # one object: skipped
    r = ev.result()
    assert (r["images_evaluated"], r["images_skipped"]) == (1, 1)
    m = {x["K"]: x for x in r["rows"][0]["metrics"]}
    assert (m[1]["R"], m[2]["R"], m[3]["R"]) == (1.0, 0.5, 1.0)
    assert m[1]["mR"] == 0.5 and m[3]["mR"] == 1.0
    assert m[2]["per_predicate_R"] == {"0": 1.0, "1": 0.0}
    gt = ogsgg.Evaluator(2, K=(1,), k=(1,), divisor="gt")
    gt.add(scores, np.array([[0, 0, 1], [2, 1, 0]]))
    assert gt.result()["rows"][0]["metrics"][0]["R"] == 0.5
    with pytest.raises(ogsgg.Error, match="does not fit"):
        ev.add(scores, np.array([[0, 5, 1]]))


@pytest.fixture(scope="module")
def cli_report(tmp_path_factory):
    """The embedded model's scores on the sample set, and ogsgg evaluate's JSON of them (with zR@K
    against the first ten images as a training set)."""
    d = tmp_path_factory.mktemp("eval")
    images, names = ogsgg.read_dataset(str(SAMPLE))
    ogsgg.write_dataset(str(d / "train.json"), images[:10], names)
    run_cli("predict", "--model", MODEL, "--test", SAMPLE, "-o", d / "scores.zip")
    run_cli("evaluate", "--ontology", ONTOLOGY, "--test", SAMPLE, "--scores", d / "scores.zip", "--train", d / "train.json",
            "-o", d / "report.json")
    return d, json.loads((d / "report.json").read_text())


def test_metrics_equal_ogsgg_evaluate(cli_report):
    d, report = cli_report
    onto = ogsgg.Ontology(str(ONTOLOGY))
    images, names = ogsgg.read_dataset(str(SAMPLE))
    train_images, train_names = ogsgg.read_dataset(str(d / "train.json"))
    tables, columns = ogsgg.read_scores(str(d / "scores.zip"))
    assert columns == [] and len(tables) == len(images)
    ev = ogsgg.Evaluator(names["rels"], ontology=onto, classes=names["objs"], train=ogsgg.training_triplets(train_images, train_names))
    for image in images:
        ev.add(tables[str(image["id"])], image)
    mine = ev.result()
    for row in report["rows"]:
        del row["variant"]
    assert mine == report  # every number, exactly (the same code, the same order of sums)
    assert any(m["zR"] > 0 for m in mine["rows"][0]["metrics"]) and any(not math.isnan(m["R"]) for m in mine["rows"][2]["metrics"])


@pytest.mark.parametrize("implied", ["count", "none"])
def test_implied_triplets_as_ogsgg_evaluate_implied(cli_report, implied):
    d, _ = cli_report
    run_cli("evaluate", "--ontology", ONTOLOGY, "--test", SAMPLE, "--scores", d / "scores.zip", "--post", "axioms", "--implied", implied,
            "-o", d / f"report-{implied}.json")
    report = json.loads((d / f"report-{implied}.json").read_text())
    onto = ogsgg.Ontology(str(ONTOLOGY))
    images, names = ogsgg.read_dataset(str(SAMPLE))
    tables, _ = ogsgg.read_scores(str(d / "scores.zip"))
    ev = ogsgg.Evaluator(names["rels"], ontology=onto, classes=names["objs"], levels=["axioms"], implied=implied)
    free = ogsgg.Evaluator(names["rels"], ontology=onto, classes=names["objs"], levels=["axioms"])
    for image in images:
        ev.add(tables[str(image["id"])], image)
        free.add(tables[str(image["id"])], image)
    for row in report["rows"]:
        del row["variant"]
    assert ev.result() == report and report["rows"][0]["implied"] == implied
    # Free implied triplets never lower R@K below counting them (the counted ranking is a prefix of the free one).
    if implied == "count":
        for a, b in zip(free.result()["rows"][0]["metrics"], report["rows"][0]["metrics"]):
            assert a["R"] >= b["R"]
    with pytest.raises(ogsgg.Error, match="free, count, none"):
        ogsgg.Evaluator(names["rels"], ontology=onto, classes=names["objs"], implied="counted")


def test_the_example_script_prints_the_cli_table(cli_report):
    import subprocess
    import sys
    import pathlib

    d, report = cli_report
    script = pathlib.Path(__file__).resolve().parents[1] / "examples" / "evaluate_scores.py"
    out = subprocess.run([sys.executable, str(script), str(ONTOLOGY), str(SAMPLE), str(d / "scores.zip")], capture_output=True, text=True,
                         check=True).stdout
    r20 = next(m["R"] for m in report["rows"][2]["metrics"] if m["K"] == 20 and m["k"] == 1)
    assert "axioms" in out and f"{100 * r20:.1f}" in out


def test_threads_feeding_one_evaluator_give_the_serial_result():
    import threading

    rng = np.random.default_rng(3)
    images = []
    for _ in range(200):
        n = int(rng.integers(2, 9))
        s = rng.integers(0, n, size=4)
        o = (s + rng.integers(1, n, size=4)) % n
        images.append((rng.random((n * (n - 1), 5), dtype=np.float32), np.stack([s, rng.integers(0, 5, size=4), o], axis=1)))
    serial = ogsgg.Evaluator(5, K=(5,), k=(1,), divisor="gt")
    for scores, gt in images:
        serial.add(scores, gt)
    shared = ogsgg.Evaluator(5, K=(5,), k=(1,), divisor="gt")
    threads = [threading.Thread(target=lambda part: [shared.add(sc, gt) for sc, gt in part], args=(images[i::4],)) for i in range(4)]
    for t in threads:
        t.start()
    for t in threads:
        t.join()
    a, b = serial.result(), shared.result()
    assert b["images_evaluated"] == 200
    # Per-image recalls summed in another order may differ in the last bits only.
    assert b["rows"][0]["metrics"][0]["R"] == pytest.approx(a["rows"][0]["metrics"][0]["R"], abs=1e-12)
