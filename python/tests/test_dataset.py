"""read_dataset / write_dataset for the formats, score files, and their errors."""

import json

import numpy as np
import pytest

import ogsgg
from conftest import SAMPLE


def test_read_the_sample_set(sample, names):
    images, got_names = sample
    assert len(images) == 25
    assert got_names["objs"] == names["objs"] and got_names["rels"] == names["rels"]
    first = json.loads(SAMPLE.read_text())[0]
    assert images[0] == first


def test_write_and_read_back_og_sgg_json_and_teresa(sample, tmp_path):
    images, names = sample
    ogsgg.write_dataset(str(tmp_path / "copy.json.xz"), images, names)
    assert (tmp_path / "copy-names.json").exists()
    assert ogsgg.read_dataset(str(tmp_path / "copy.json.xz")) == (images, names)
    ogsgg.write_dataset(str(tmp_path / "teresa"), images[:3], names, format="teresa")
    back, back_names = ogsgg.read_dataset(str(tmp_path / "teresa"))
    assert len(back) == 3 and [len(i["objs"]) for i in back] == [len(i["objs"]) for i in images[:3]]
    assert {"ogsgg-json", "teresa", "vg-sgg"} <= set(ogsgg.dataset_formats())


def test_dataset_errors_name_the_file_and_field(tmp_path, names):
    with pytest.raises(ogsgg.Error, match="missing.json"):
        ogsgg.read_dataset(str(tmp_path / "missing.json"))
    bad = [{"id": 1, "w": 10, "h": 10, "objs": [{"v": 99, "bb": [0, 0, 1, 1]}], "rels": []}]
    with pytest.raises(ogsgg.Error, match="out.json") as e:
        ogsgg.write_dataset(str(tmp_path / "out.json"), bad, names)
    assert "99" in str(e.value)
    assert not (tmp_path / "out.json").exists()


def test_scores_round_trip_without_copies(tmp_path):
    tables = {"1": np.arange(12, dtype=np.float32).reshape(6, 2), "2": np.array([[np.nan, 1.5], [0.25, 2]], dtype=np.float32)}
    ogsgg.write_scores(str(tmp_path / "s.zip"), tables)
    back, columns = ogsgg.read_scores(str(tmp_path / "s.zip"))
    assert columns == [] and back.keys() == tables.keys()
    for k in tables:
        assert back[k].dtype == np.float32 and np.array_equal(back[k], tables[k], equal_nan=True)
        assert not back[k].flags.owndata
    with pytest.raises(ogsgg.Error, match="n\\(n-1\\)"):
        ogsgg.write_scores(str(tmp_path / "t.zip"), {"1": np.zeros((5, 2), np.float32)})


def test_version_is_the_cli_s():
    from conftest import run_cli

    assert run_cli("--version").stdout.strip() == "ogsgg " + ogsgg.__version__
