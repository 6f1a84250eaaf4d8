"""Shared fixtures: the repository's files, the CLI to compare with, a scratch folder."""

import json
import os
import pathlib
import subprocess

import pytest

ROOT = pathlib.Path(__file__).resolve().parents[2]
ONTOLOGY = ROOT / "ontologies" / "teresa.owl"
SAMPLE = ROOT / "sample_data" / "teresa-like" / "teresa-like.json"
MODEL = ROOT / "resources" / "models" / "embedded.safetensors"


def cli():
    exe = os.environ.get("OGSGG_CLI")
    if not exe:
        pytest.skip("OGSGG_CLI is not set (ctest sets it to the built ogsgg)")
    return exe


def run_cli(*args, check=True):
    return subprocess.run([cli(), *map(str, args)], capture_output=True, text=True, check=check)


@pytest.fixture
def ontology():
    import ogsgg

    return ogsgg.Ontology(str(ONTOLOGY))


@pytest.fixture
def sample():
    import ogsgg

    return ogsgg.read_dataset(str(SAMPLE))


@pytest.fixture
def names():
    return json.loads((SAMPLE.parent / "teresa-like-names.json").read_text())
