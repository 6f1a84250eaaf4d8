"""agreement() and merge(): the same documents as `ogsgg agree -o agreement.json` and `ogsgg merge`; provenance kept."""

import json

import pytest

import ogsgg
from conftest import ONTOLOGY, run_cli


def two_annotators(ontology, sample, tmp_path):
    images, names = sample
    a, _ = ogsgg.inject_noise(ontology, images, names, wrong=0.1, missing=0.1, duplicate=0.05, seed=1)
    b, _ = ogsgg.inject_noise(ontology, images, names, wrong=0.1, missing=0.1, duplicate=0.05, seed=2)
    a[0]["annotator"], a[0]["annotated"] = "ana", "2026-12-20T07:00:00Z"
    for name, imgs in (("A", a), ("B", b)):
        ogsgg.write_dataset(str(tmp_path / f"{name}.json"), imgs, names)
    return {"A": (a, names), "B": (b, names)}


def test_agreement_equals_the_cli(tmp_path, ontology, sample):
    annotations = two_annotators(ontology, sample, tmp_path)
    mine = ogsgg.agreement(ontology, annotations)
    run_cli("agree", "--ontology", ONTOLOGY, tmp_path / "A.json", tmp_path / "B.json", "-o", tmp_path / "agree.json")
    assert mine == json.loads((tmp_path / "agree.json").read_text())
    assert mine["annotators"] == ["A", "B"]
    assert 0 < mine["pairs"][0]["triplet_f1"] < 1
    assert mine["alpha"]["units"] > 0
    strict = ogsgg.agreement(ontology, annotations, iou=0.99, class_aware=True)
    assert strict["iou"] == 0.99 and strict["class_aware"]


def test_merge_equals_the_cli(tmp_path, ontology, sample):
    annotations = two_annotators(ontology, sample, tmp_path)
    images, names, conflicts = ogsgg.merge(ontology, annotations, policy="union")
    run_cli("merge", "--ontology", ONTOLOGY, tmp_path / "A.json", tmp_path / "B.json", "--policy", "union", "-o", tmp_path / "m.json",
            "--conflicts", tmp_path / "c.json")
    theirs, their_names = ogsgg.read_dataset(str(tmp_path / "m.json"))
    assert images == theirs and names == their_names
    assert conflicts == json.loads((tmp_path / "c.json").read_text())
    assert conflicts["policy"] == "union" and conflicts["conflicts"]
    # Provenance rides along the images: read, written and read again.
    assert annotations["A"][0][0]["annotator"] == "ana"
    back, _ = ogsgg.read_dataset(str(tmp_path / "A.json"))
    assert back[0]["annotator"] == "ana" and back[0]["annotated"] == "2026-12-20T07:00:00Z"


def test_bad_arguments_are_named(ontology, sample):
    images, names = sample
    with pytest.raises(TypeError, match="annotator name"):
        ogsgg.agreement(ontology, [(images, names)])
    with pytest.raises(TypeError, match=r'annotations\["A"\]'):
        ogsgg.agreement(ontology, {"A": images, "B": (images, names)})
    with pytest.raises(ValueError, match="iou"):
        ogsgg.agreement(ontology, {"A": (images, names), "B": (images, names)}, iou=2)
    with pytest.raises(Exception, match="majority, union or intersection"):
        ogsgg.merge(ontology, {"A": (images, names), "B": (images, names)}, policy="vote")
    with pytest.raises(Exception, match="at least two annotators"):
        ogsgg.agreement(ontology, {"A": (images, names)})
