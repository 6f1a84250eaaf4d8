"""review(), rank() and inject_noise(): the same documents as `ogsgg review`, `ogsgg rank` and `ogsgg synth --noise`."""

import json

import pytest

import ogsgg
from conftest import MODEL, ONTOLOGY, SAMPLE, run_cli


def scores_of(path):
    tables, columns = ogsgg.read_scores(str(path))
    return tables, columns


def test_review_equals_the_cli(tmp_path, ontology, sample):
    images, names = sample
    noisy, manifest = ogsgg.inject_noise(ontology, images, names, wrong=0.1, reversed=0.05, missing=0.2, duplicate=0.05, seed=4)
    assert manifest["counts"]["wrong-predicate"] > 0 and manifest["counts"]["duplicate-box"] > 0
    assert len(manifest["errors"]) == sum(manifest["counts"].values())
    noisy_path = tmp_path / "noisy.json"
    ogsgg.write_dataset(str(noisy_path), noisy, names)
    run_cli("predict", "--model", MODEL, "--test", noisy_path, "-o", tmp_path / "scores.json")
    tables, columns = scores_of(tmp_path / "scores.json")
    assert columns == names["rels"]
    mine = ogsgg.review(ontology, noisy, names, scores=tables)
    run_cli("review", "--ontology", ONTOLOGY, "--dataset", noisy_path, "--scores", tmp_path / "scores.json", "-o", tmp_path / "review.json")
    theirs = json.loads((tmp_path / "review.json").read_text())
    assert mine == theirs
    assert mine["counts"]["duplicate-box"] == manifest["counts"]["duplicate-box"]
    kinds = {f["kind"] for f in mine["findings"]}
    assert {"wrong-predicate", "missing", "duplicate-box"} <= kinds
    # Dismissed findings (as the studio keeps them beside the dataset) are left out, as with --dismissed.
    first = mine["findings"][0]
    entry = {"image": first["image"], "kind": first["kind"], "objects": first["objects"]}
    if "triplet" in first:
        entry["triplet"] = first["triplet"]
    if first["kind"] == "violation":
        entry["axiom"] = first["evidence"].split(": ")[0]
    dismissed = tmp_path / "noisy.json.dismissed.json"
    dismissed.write_text(json.dumps({"format": "ogsgg-dismissed-findings", "version": 1, "dismissed": [entry]}))
    left = ogsgg.review(ontology, noisy, names, scores=tables, dismissed=str(dismissed))
    assert left["findings"] == mine["findings"][1:]
    run_cli("review", "--ontology", ONTOLOGY, "--dataset", noisy_path, "--scores", tmp_path / "scores.json", "--dismissed", dismissed,
            "-o", tmp_path / "left.json")
    assert left == json.loads((tmp_path / "left.json").read_text())
    # Without scores: only what needs no model.
    bare = ogsgg.review(ontology, noisy, names)
    assert {f["kind"] for f in bare["findings"]} <= {"violation", "expected-missing", "duplicate-box"}


def test_rank_equals_the_cli(tmp_path, ontology, sample):
    images, names = sample
    run_cli("predict", "--model", MODEL, "--test", SAMPLE, "-o", tmp_path / "scores.json")
    tables, _ = scores_of(tmp_path / "scores.json")
    for policy in ("uncertainty", "coverage", "disagreement", "combined", "random"):
        mine = ogsgg.rank(ontology, images[5:], names, tables, images[:5], names, policy=policy, seed=3)
        pool = tmp_path / "pool.json"
        annotated = tmp_path / "annotated.json"
        ogsgg.write_dataset(str(pool), images[5:], names)
        ogsgg.write_dataset(str(annotated), images[:5], names)
        out = tmp_path / ("order-%s.csv" % policy)
        run_cli("rank", "--ontology", ONTOLOGY, "--pool", pool, "--annotated", annotated, "--scores", tmp_path / "scores.json", "--policy", policy,
                "--seed", 3, "-o", out)
        rows = out.read_text().splitlines()[1:]
        assert [r.split(",")[1] for r in rows] == [m["image"] for m in mine]
        assert [float(r.split(",")[2]) for r in rows] == pytest.approx([m["score"] for m in mine], abs=1e-6)


def test_bad_arguments_are_named(ontology, sample):
    images, names = sample
    with pytest.raises(TypeError, match="scores: expected a dict"):
        ogsgg.review(ontology, images, names, scores=[1, 2])
    with pytest.raises(ogsgg.Error, match="must be an array of shape"):
        ogsgg.review(ontology, images, names, scores={str(images[0]["id"]): [[1.0]]})
    with pytest.raises(ogsgg.Error, match="unknown policy"):
        ogsgg.rank(ontology, images, names, {}, images, names, policy="smart")
    with pytest.raises(ogsgg.Error, match="not a rate"):
        ogsgg.inject_noise(ontology, images, names, wrong=2.0)
