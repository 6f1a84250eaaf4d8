"""ogsgg.Ontology, its constraint tensor against the CLI's .npy, closure() and violations()."""

import json

import numpy as np
import pytest

import ogsgg
from conftest import ONTOLOGY, run_cli


def test_classes_predicates_and_axioms(ontology):
    assert "chair" in ontology.classes and "furniture" in ontology.classes
    assert {"on top of", "below", "next to", "sitting on"} <= set(ontology.predicates) and len(ontology.predicates) == 8
    assert "furniture" not in ontology.leaves and "chair" in ontology.leaves
    assert ontology.is_subclass("chair", "furniture") and not ontology.is_subclass("person", "furniture")
    axioms = {a["predicate"]: a for a in ontology.axioms}
    assert set(axioms["sitting on"]["characteristics"]) == {"functional", "inverse functional"}
    assert axioms["sitting on"]["domain"] == "person" and axioms["sitting on"]["range"] == "chair"
    assert axioms["next to"]["characteristics"] == ["symmetric"]
    assert axioms["on top of"]["inverses"] == ["below"]
    assert isinstance(ontology.report, list)
    assert repr(ontology).endswith(f"teresa.owl: {len(ontology.classes)} classes, 8 predicates>")


@pytest.mark.parametrize("classes", ["all", "leaves"])
def test_constraints_equal_the_cli_npy_bit_for_bit(ontology, tmp_path, classes):
    out = tmp_path / "C.npy"
    run_cli("ontology", "constraints", ONTOLOGY, "--classes", classes, "-o", out)
    expected = np.load(out)
    got = ontology.constraints(classes)
    assert got.dtype == np.bool_ and expected.dtype == np.bool_
    assert got.shape == expected.shape == (len(ontology.constraint_classes(classes)),) * 2 + (len(ontology.predicates),)
    assert got.tobytes() == expected.tobytes()
    # Written by numpy the same way, the file is the CLI's byte for byte.
    mine = tmp_path / "mine.npy"
    np.save(mine, got)
    assert mine.read_bytes() == out.read_bytes()
    packed = tmp_path / "P.npy"
    run_cli("ontology", "constraints", ONTOLOGY, "--classes", classes, "--packbits", "-o", packed)
    assert np.array_equal(np.packbits(got, axis=-1), np.load(packed))
    # The axes, with IRIs: the CLI's names file beside the array, and the labels constraint_classes gives.
    axes = ontology.constraint_axes(classes)
    assert axes == json.loads((tmp_path / "C-names.json").read_text())
    assert axes["classes"] == ontology.constraint_classes(classes)
    assert axes["predicates"] == ontology.predicates
    assert all(iri.startswith("http") for iri in axes["class_iris"] + axes["predicate_iris"])


def test_constraints_are_the_paper_rule(ontology):
    C = ontology.constraints("all")
    cls, pred = ontology.constraint_classes("all"), ontology.predicates
    sitting_on = pred.index("sitting on")
    assert C[cls.index("person"), cls.index("chair"), sitting_on]
    assert not C[cls.index("chair"), cls.index("person"), sitting_on]
    assert not C[cls.index("person"), cls.index("table"), sitting_on]
    assert C.flags.c_contiguous and C.flags.writeable


def test_constraints_by_names_and_bad_names(ontology):
    C = ontology.constraints(["person", "chair"])
    assert C.shape == (2, 2, len(ontology.predicates))
    with pytest.raises(ogsgg.Error, match="no such"):
        ontology.constraints(["person", "no such class"])
    with pytest.raises(ogsgg.Error, match="leaves"):
        ontology.constraints("some")


def test_load_errors_are_the_cli_messages(tmp_path):
    bad = tmp_path / "broken.owl"
    bad.write_text("<rdf:RDF xmlns:rdf='http://www.w3.org/1999/02/22-rdf-syntax-ns#'>\n<owl:Class\n")
    cli = run_cli("ontology", "info", bad, check=False)
    assert cli.returncode == 1
    with pytest.raises(ogsgg.Error) as e:
        ogsgg.Ontology(str(bad))
    assert "ogsgg: " + str(e.value) == cli.stderr.strip().splitlines()[-1]
    with pytest.raises(ogsgg.Error, match="missing.owl"):
        ogsgg.Ontology(str(tmp_path / "missing.owl"))
    with pytest.raises(ogsgg.Error, match="follow"):
        ogsgg.Ontology(str(ONTOLOGY), imports="maybe")


NAMES = {"objs": ["person", "chair", "table", "cup"], "rels": ["next to", "sitting on", "on top of", "below"]}


def scene(*rels):
    objs = [{"v": 0, "bb": [0, 0, 10, 30]}, {"v": 1, "bb": [0, 10, 10, 20]}, {"v": 2, "bb": [20, 10, 20, 10]}, {"v": 3, "bb": [25, 5, 4, 5]}]
    return {"id": 7, "w": 64, "h": 48, "objs": objs, "rels": [{"si": s, "sv": objs[s]["v"], "di": o, "dv": objs[o]["v"], "v": [p]} for s, p, o in rels]}


def triplets(image):
    return sorted((r["si"], p, r["di"]) for r in image["rels"] for p in r["v"])


def test_closure_adds_symmetric_and_inverse_triplets(ontology):
    closed, implied = ogsgg.closure(ontology, scene((0, 0, 2), (3, 2, 2)), NAMES, explain=True)
    assert triplets(closed) == [(0, 0, 2), (2, 0, 0), (2, 3, 3), (3, 2, 2)]
    rules = {(i["s"], i["p"], i["o"]): i["rule"] for i in implied}
    assert rules[(2, "next to", 0)] == "symmetric"
    assert "inverse" in rules[(2, "below", 3)]
    assert triplets(ogsgg.closure(ontology, scene((0, 0, 2)), NAMES)) == [(0, 0, 2), (2, 0, 0)]


def test_violations_name_the_axiom(ontology):
    found = ogsgg.violations(ontology, scene((1, 1, 0)), NAMES)  # the chair sitting on the person
    kinds = {v["kind"] for v in found}
    assert {"domain", "range"} <= kinds
    assert all(v["predicate"] == "sitting on" for v in found)
    assert any("domain of sitting on" == v["axiom"] for v in found)
    assert ogsgg.violations(ontology, scene((0, 1, 1)), NAMES) == []


def test_bad_scene_is_an_error_naming_the_field(ontology):
    broken = scene((0, 0, 2))
    broken["rels"][0]["di"] = 9
    with pytest.raises(ogsgg.Error, match=r"scene \(\[0\]\.rels\[0\]\): object index out of range"):
        ogsgg.violations(ontology, broken, NAMES)
    with pytest.raises(ogsgg.Error, match="JSON"):
        ogsgg.closure(ontology, {"objs": [object()]}, NAMES)


KITCHEN = ONTOLOGY.parents[1] / "tests" / "data" / "ontology" / "kitchen-restrictions.ttl"
KITCHEN_NAMES = {"objs": ["person", "chair", "drawer", "knob", "room"], "rels": ["sitting on", "has part", "on", "in"]}


def kitchen_scene(*rels):
    classes = [0, 1, 1, 2, 3, 4]  # person, chair 1, chair 2, drawer, knob, room
    objs = [{"v": c, "bb": [10 * i, 0, 10, 10]} for i, c in enumerate(classes)]
    return {"id": 1, "w": 100, "h": 100, "objs": objs,
            "rels": [{"si": s, "sv": classes[s], "di": o, "dv": classes[o], "v": [p]} for s, p, o in rels]}


def test_the_semantics_switch_reaches_constraints_closure_violations_and_post_processing(tmp_path):
    kitchen = ogsgg.Ontology(str(KITCHEN))
    c = kitchen.constraints("all")
    paper = kitchen.constraints("all", semantics="paper")
    assert c.sum() == 191 and paper.sum() == 203  # as the CLI test computes by hand
    out = tmp_path / "c.npy"
    run_cli("ontology", "constraints", KITCHEN, "-o", out)
    assert np.array_equal(np.load(out), c)
    run_cli("ontology", "constraints", KITCHEN, "-o", out, "--semantics", "paper")
    assert np.array_equal(np.load(out), paper)
    with pytest.raises(ogsgg.Error, match="unknown semantics \"owl\""):
        kitchen.constraints("all", semantics="owl")

    drawer = kitchen.restrictions("drawer")
    assert [(r["text"], r["use"]) for r in drawer] == [("\u2200 has part.handle", "prunes"), ("\u2203 has part.handle", "expected")]
    assert drawer[0]["file"].endswith("kitchen-restrictions.ttl") and drawer[0]["line"] > 0 and not drawer[0]["inherited"]
    assert kitchen.chains() == [{"predicate": "in", "steps": ["on", "in"], "text": "on \u2218 in \u2291 in"}]

    # knob 1 on drawer 1, drawer 1 in room 1: the chain gives knob 1 in room 1, under restrictions only.
    s = kitchen_scene((4, 2, 3), (3, 3, 5))
    closed, implied = ogsgg.closure(kitchen, s, KITCHEN_NAMES, explain=True)
    assert (4, 3, 5) in triplets(closed)
    assert [i["rule"] for i in implied] == ["chain on \u2218 in \u2291 in"]
    assert (4, 3, 5) not in triplets(ogsgg.closure(kitchen, s, KITCHEN_NAMES, semantics="paper"))

    two_chairs = kitchen_scene((0, 0, 1), (0, 0, 2), (3, 1, 4))
    kinds = [v["kind"] for v in ogsgg.violations(kitchen, two_chairs, KITCHEN_NAMES)]
    assert sorted(kinds) == ["at most one", "class restriction"]
    assert ogsgg.violations(kitchen, two_chairs, KITCHEN_NAMES, semantics="paper") == []

    # The axioms level keeps the person's best chair only; the paper's keeps both.
    classes = ["person", "chair", "chair"]
    scores = np.full((6, 5), np.nan, dtype=np.float32)
    sitting = kitchen.predicates.index("sitting on")
    scores[0, sitting], scores[1, sitting] = 0.9, 0.8  # rows (0, 1) and (0, 2)
    kept = ogsgg.post_process(kitchen, scores, classes, level="axioms")
    assert kept["triplets"].tolist() == [[0, sitting, 1]]
    assert "at most one" in kept["pruned"][0]["axiom"]
    assert len(ogsgg.post_process(kitchen, scores, classes, level="axioms", semantics="paper")["triplets"]) == 2
