"""The field's formats as other tools read them: what ogsgg writes in SGG-Benchmark's COCO with relations and
OpenPSG's psg.json, read back by readers written here from the formats' published descriptions (plain `json`),
every field checked against the og-sgg dataset it came from; and both read back by ogsgg as they were."""

import json
import os

import pytest

import ogsgg
from conftest import SAMPLE


def og_boxes(image, names):
    """(class name, [x, y, w, h]) per object, and (s, predicate name, o) per triplet, of an og-sgg image dict."""
    boxes = [(names["objs"][o["v"]], o["bb"]) for o in image["objs"]]
    triplets = sorted((r["si"], names["rels"][p], r["di"]) for r in image["rels"] for p in r["v"])
    return boxes, triplets


def read_sgg_coco(path):
    """SGG-Benchmark's RelationDataset layout: COCO images / categories / annotations (bbox x, y, w, h; global box
    ids), plus rel_categories and rel_annotations {subject_id, predicate_id, object_id, image_id}."""
    doc = json.load(open(path))
    classes = {c["id"]: c["name"] for c in doc["categories"]}
    predicates = {c["id"]: c["name"] for c in doc["rel_categories"]}
    images = {}
    for img in doc["images"]:
        assert isinstance(img["id"], int) and isinstance(img["width"], int) and isinstance(img["height"], int)
        images[img["id"]] = {"name": os.path.splitext(os.path.basename(img["file_name"]))[0], "w": img["width"], "h": img["height"],
                             "boxes": [], "rels": []}
    where = {}
    for a in doc["annotations"]:
        assert set(a) >= {"id", "image_id", "category_id", "bbox", "area", "iscrowd"}
        x, y, w, h = a["bbox"]
        assert a["area"] == pytest.approx(w * h)
        im = images[a["image_id"]]
        where[a["id"]] = (a["image_id"], len(im["boxes"]))
        im["boxes"].append((classes[a["category_id"]], [x, y, w, h]))
    for r in doc["rel_annotations"]:
        (si, s), (oi, o) = where[r["subject_id"]], where[r["object_id"]]
        assert si == oi == r["image_id"]
        images[si]["rels"].append((s, predicates[r["predicate_id"]], o))
    return [images[i["id"]] for i in doc["images"]]


def read_psg(path):
    """OpenPSG's psg.json: thing + stuff classes, data[] with annotations (bbox x1, y1, x2, y2, bbox_mode 0,
    category_id into things + stuff) and relations [s, o, p]; test_image_ids."""
    doc = json.load(open(path))
    classes = doc["thing_classes"] + doc["stuff_classes"]
    out = []
    for d in doc["data"]:
        assert set(d) >= {"file_name", "image_id", "width", "height", "annotations", "relations"}
        boxes = []
        for a in d["annotations"]:
            assert a["bbox_mode"] == 0
            x1, y1, x2, y2 = a["bbox"]
            boxes.append((classes[a["category_id"]], [x1, y1, x2 - x1, y2 - y1]))
        rels = [(s, doc["predicate_classes"][p], o) for s, o, p in d["relations"]]
        out.append({"name": os.path.splitext(os.path.basename(d["file_name"]))[0], "w": d["width"], "h": d["height"], "boxes": boxes, "rels": rels})
    assert doc["test_image_ids"] == []
    return out


@pytest.mark.parametrize("fmt,reader", [("sgg-coco", read_sgg_coco), ("psg", read_psg)])
def test_written_files_are_what_the_formats_describe(tmp_path, fmt, reader):
    images, names = ogsgg.read_dataset(str(SAMPLE))
    out = tmp_path / "set.json"
    ogsgg.write_dataset(str(out), images, names, format=fmt)
    theirs = reader(out)
    assert len(theirs) == len(images)
    for mine, got in zip(images, theirs):
        boxes, triplets = og_boxes(mine, names)
        assert got["name"] == str(mine["id"]) and got["w"] == mine["w"] and got["h"] == mine["h"]
        assert got["boxes"] == boxes
        assert sorted(got["rels"]) == triplets
    # And ogsgg reads it back as it was, telling the format by content.
    assert ogsgg.read_dataset(str(out), split="all") == (images, names)


def test_formats_are_listed():
    assert {"ogsgg-json", "sgg-coco", "psg", "teresa", "vg-sgg"} <= set(ogsgg.dataset_formats())


def read_label_studio(path):
    """Label Studio's JSON export: tasks with data.image and annotations[].result of rectanglelabels (percent of
    original_width / original_height) and relation results {from_id, to_id, direction, labels}."""
    out = []
    for task in json.load(open(path)):
        (ann,) = task["annotations"]
        boxes, rels, index = [], [], {}
        for r in ann["result"]:
            if r["type"] == "rectanglelabels":
                v, w, h = r["value"], r["original_width"], r["original_height"]
                assert v["rotation"] == 0 and len(v["rectanglelabels"]) == 1
                index[r["id"]] = len(boxes)
                boxes.append((v["rectanglelabels"][0], [v["x"] * w / 100, v["y"] * h / 100, v["width"] * w / 100, v["height"] * h / 100], w, h))
        for r in ann["result"]:
            if r["type"] == "relation":
                assert r["direction"] == "right" and len(r["labels"]) == 1
                rels.append((index[r["from_id"]], r["labels"][0], index[r["to_id"]]))
        out.append({"name": os.path.splitext(os.path.basename(task["data"]["image"]))[0], "boxes": boxes, "rels": rels,
                    "annotator": ann["completed_by"]})
    return out


def test_label_studio_export_and_config_are_what_label_studio_reads(tmp_path):
    images, names = ogsgg.read_dataset(str(SAMPLE))
    out = tmp_path / "tasks.json"
    ogsgg.write_dataset(str(out), images, names, format="label-studio")
    theirs = read_label_studio(out)
    for mine, got in zip(images, theirs):
        boxes, triplets = og_boxes(mine, names)
        assert got["name"] == str(mine["id"])
        assert [b[0] for b in got["boxes"]] == [b[0] for b in boxes]
        for (_, xywh, w, h), (_, bb) in zip(got["boxes"], boxes):
            assert (w, h) == (mine["w"], mine["h"]) and xywh == pytest.approx(bb, abs=1e-9)
        assert sorted(got["rels"]) == triplets
    config = (tmp_path / "tasks-config.xml").read_text()
    import xml.etree.ElementTree as ET
    view = ET.fromstring(config)
    assert [l.get("value") for l in view.find("RectangleLabels")] == names["objs"]
    assert [r.get("value") for r in view.find("Relations")] == names["rels"]
    assert view.find("RectangleLabels").get("toName") == view.find("Image").get("name")


def test_label_studio_config_for_an_ontology_offers_all_its_names(tmp_path, ontology):
    images, names = ogsgg.read_dataset(str(SAMPLE))
    out = tmp_path / "tasks.json"
    ogsgg.write_dataset(str(out), images[:3], names, format="label-studio", ontology=ontology)
    import xml.etree.ElementTree as ET
    view = ET.fromstring((tmp_path / "tasks-config.xml").read_text())
    labels = [l.get("value") for l in view.find("RectangleLabels")]
    relations = [r.get("value") for r in view.find("Relations")]
    assert labels[:len(names["objs"])] == names["objs"]  # the dataset's own first, in their order
    assert len(labels) == 18 and {"furniture", "grabbable object"} <= set(labels)
    assert relations == names["rels"]  # the sample already uses all 8 predicates
    assert [t["rels"] for t in read_label_studio(out)] == [t["rels"] for t in read_label_studio_written(images[:3], names, tmp_path)]


def read_label_studio_written(images, names, tmp_path):
    plain = tmp_path / "plain.json"
    ogsgg.write_dataset(str(plain), images, names, format="label-studio")
    return read_label_studio(plain)


def test_label_studio_with_two_annotators_asks_whose(tmp_path):
    images, names = ogsgg.read_dataset(str(SAMPLE))
    one = tmp_path / "one.json"
    ogsgg.write_dataset(str(one), images[:2], names, format="label-studio")
    tasks = json.load(open(one))
    for t in tasks:  # a second annotator, who left out the triplets
        second = json.loads(json.dumps(t["annotations"][0]))
        second["completed_by"] = {"id": 4, "email": "b@example.org"}
        second["result"] = [r for r in second["result"] if r["type"] != "relation"]
        t["annotations"].append(second)
    both = tmp_path / "both.json"
    both.write_text(json.dumps(tasks))
    with pytest.raises(ogsgg.Error, match=r"2 annotators \(1, b@example.org\)"):
        ogsgg.read_dataset(str(both))
    a, _ = ogsgg.read_dataset(str(both), annotator="1")
    b, _ = ogsgg.read_dataset(str(both), annotator="b@example.org")
    assert [len(i["rels"]) > 0 for i in a] == [len(i["rels"]) > 0 for i in images[:2]]
    assert all(i["rels"] == [] for i in b)
