"""Issue 28: arguments of the wrong kind are a TypeError naming the argument, never a crash. Each case ran in a
child interpreter before the fix and died with SIGSEGV or SIGBUS; here it must raise in this one."""

import numpy as np
import pytest

import ogsgg


def scores(n=2):
    return np.zeros((n * (n - 1), 8), np.float32)


@pytest.mark.parametrize(
    "call, named",
    [
        (lambda o: ogsgg.post_process(None, scores(), ["person", "chair"]), "ontology: expected an ogsgg.Ontology, got None"),
        (lambda o: ogsgg.post_process("teresa.owl", scores(), ["person", "chair"]), "ontology: expected an ogsgg.Ontology, got str"),
        (lambda o: ogsgg.PostProcessor(None, ["person"]), "ontology: expected an ogsgg.Ontology, got None"),
        (lambda o: ogsgg.Evaluator(8, ontology=42), "ontology: expected an ogsgg.Ontology, got int"),
        (lambda o: ogsgg.closure(None, {}, {}), "ontology: expected an ogsgg.Ontology, got None"),
        (lambda o: ogsgg.violations(None, {}, {}), "ontology: expected an ogsgg.Ontology, got None"),
        (lambda o: ogsgg.Ontology.iri.fget(None), "self: expected an ogsgg.Ontology, got None"),
        (lambda o: ogsgg.Ontology.__new__(ogsgg.Ontology).classes, "never loaded (made by __new__ without __init__)"),
        (lambda o: ogsgg.post_process(ogsgg.Ontology.__new__(ogsgg.Ontology), scores(), ["person", "chair"]), "never loaded"),
    ],
)
def test_not_an_ontology_is_a_type_error(ontology, call, named):
    with pytest.raises(TypeError, match=named.replace("(", r"\(").replace(")", r"\)").replace(".", r"\.")):
        call(ontology)


@pytest.mark.parametrize(
    "call",
    [
        lambda o: ogsgg.PostProcessor.classes.fget(None),
        lambda o: ogsgg.PostProcessor.predicates.fget(None),
        lambda o: ogsgg.PostProcessor.__call__(None, scores(), np.array([0, 1])),
        lambda o: ogsgg.Evaluator.result(None),
        lambda o: ogsgg.Evaluator.add(None, scores(), np.zeros((0, 3), np.int64), np.array([0, 1])),
        lambda o: ogsgg.Evaluator.images_evaluated.fget(None),
        lambda o: ogsgg.Ontology.constraints(None),
        lambda o: ogsgg.Ontology.is_subclass(None, "chair", "furniture"),
    ],
)
def test_methods_called_unbound_with_none_raise(ontology, call):
    with pytest.raises(TypeError):
        call(ontology)


def test_the_objects_still_work(ontology):
    post = ogsgg.PostProcessor(ontology, ["person", "chair"])
    assert post.classes == ["person", "chair"]
    out = post(scores(), np.array([0, 1], np.int32), k=1)
    assert out["triplets"].shape[1] == 3
    ev = ogsgg.Evaluator(len(ontology.predicates), ontology=None)
    assert ev.images_evaluated == 0


@pytest.mark.parametrize(
    "kwargs, message",
    [
        (dict(predicates=["a", "a"]), 'predicates: "a" is given twice'),
        (dict(predicates=10**9), "between 1 and 100,000 predicates"),
        (dict(predicates=2, K=[20, 20]), "each K once"),
        (dict(predicates=2, levels=[]), "levels: give at least one"),
    ],
)
def test_evaluator_arguments_that_would_mislead_are_refused(kwargs, message):
    with pytest.raises(Exception, match=message):
        ogsgg.Evaluator(**kwargs)


def test_a_nul_in_a_path_is_refused(tmp_path):
    with pytest.raises(ValueError, match="path: the path holds a NUL byte"):
        ogsgg.Ontology("ontologies/teresa.owl\0junk")
    with pytest.raises(ValueError, match="path: the path holds a NUL byte"):
        ogsgg.read_dataset(str(tmp_path / "a.json") + "\0b")


def test_two_keys_of_one_image_are_refused(tmp_path):
    a = np.zeros((2, 3), np.float32)
    with pytest.raises(Exception, match='two tables are for image "1"'):
        ogsgg.write_scores(str(tmp_path / "s.zip"), {1: a, "1": a}, ["x", "y", "z"])


def test_ids_that_would_wrap_or_be_cut_are_refused(ontology):
    post = ogsgg.PostProcessor(ontology, ["person", "chair"])
    with pytest.raises(ValueError, match="value 4294967296 .* is out of range"):
        post(scores(), np.array([2**32, 1], np.int64))
    with pytest.raises(TypeError, match="expected integers, got dtype float64"):
        post(scores(), np.array([0.0, 1.9]))
    ev = ogsgg.Evaluator(8)
    with pytest.raises(ValueError, match="value 4294967298"):
        ev.add(scores(), np.array([[2**32 + 2, 0, 1]], np.int64), np.array([0, 1]))
    ev.add(scores(), np.zeros((0, 3), np.int64), np.array([0, 1]))
    ev.add(scores(), [], np.array([0, 1]))  # an empty list is float64 to numpy: fine when empty


# Every public callable given values of the wrong type (None, numbers, strings, bytes, lists, dicts, arrays, an
# ontology) in its first three places: a TypeError or our own error, never pybind11's "Unable to cast Python
# instance to C++ type" (Evaluator(None) gave it: issue 28).
def test_wrong_types_never_surface_pybind11s_cast_message(ontology, tmp_path, monkeypatch):
    import itertools

    monkeypatch.chdir(tmp_path)  # a writer given "x" writes there

    wrong = [None, 1, 1.5, "x", b"x", [1], {"a": 1}, object(), np.zeros(3), ontology]
    callables = [getattr(ogsgg, n) for n in dir(ogsgg) if not n.startswith("_") and callable(getattr(ogsgg, n)) and n != "Error"]
    ev = ogsgg.Evaluator(8)
    post = ogsgg.PostProcessor(ontology, ["person", "chair"])
    callables += [ev.add, post, ontology.constraints]
    for f in callables:
        for n in (1, 2, 3):
            for args in itertools.product(wrong, repeat=n):
                try:
                    f(*args)
                except Exception as e:  # noqa: BLE001 (any error of ours is fine: the message is what is checked)
                    assert "Unable to cast" not in str(e), (f, args, e)
