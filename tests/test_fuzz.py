"""Fuzzing (issue 25, item 7): sweep files, suite files and scene XML mutated from valid
ones (wrong types, missing keys, out-of-range numbers, unicode, duplicates). Each parser
either accepts the result or refuses it with its one-line error (a ValueError: the CLI
prints it as one line and exits 2); anything else is a bug. The parsers are called in
process at a small example count here, a large one under ``-m slow``; two examples go
through the CLI (``gsnbv sweep --dry-run`` in a subprocess, one of them valid): exit 0,
or exit 2 with one line, no traceback, and nothing written."""

from __future__ import annotations

import contextlib
import copy
import json
import math
import os
import pathlib
import subprocess
import sys
import tomllib
import xml.etree.ElementTree as ET

import mujoco
import pytest
from hypothesis import HealthCheck, example, given, settings
from hypothesis import strategies as st

from gsnbv_jax.curation.parse import SuiteFileError, parse_suite
from gsnbv_jax.sim import scene
from gsnbv_jax.study import spec

ROOT = pathlib.Path(__file__).resolve().parent.parent
# Hypothesis keeps its caches under .pytest_cache/, as pytest does, not in the cwd (it
# reads the variable when it first stores something, during a test).
os.environ.setdefault("HYPOTHESIS_STORAGE_DIRECTORY", str(ROOT / ".pytest_cache" / "hypothesis"))
# Valid files, each parsed in well under a second (no suite-based sweep: its parse reads
# a built suite's 300 scene files).
SWEEPS = ["ring_radius", "fruit_axis", "baselines_tuned", "families", "samples_per_iteration"]
SWEEP_TEXT = {name: (ROOT / "sweeps" / f"{name}.toml").read_text() for name in SWEEPS}
SUITE_TEXT = {
    name: (ROOT / "suites" / f"{name}.toml").read_text() for name in ("hard-v1", "hard-v2")
}
SCENE_TEXT = {
    name: (scene.SCENES_DIR / f"{name}.xml").read_text()
    for name in ("example_minimal", "paper_group1")
}
FAST = settings(
    max_examples=30,
    deadline=None,
    database=None,
    suppress_health_check=[HealthCheck.too_slow, HealthCheck.data_too_large],
)
SLOW = settings(FAST, max_examples=1000)

# ---------------------------------------------------------------- values and mutations

# Integers stay small or go far out of range: an in-range but large count (a random
# search of thousands of points) is valid and only slow to check.
INTS = st.one_of(st.integers(-3, 12), st.sampled_from([2**31, 2**32, 2**63, -(2**63), 10**30]))
FLOATS = st.one_of(
    st.floats(allow_nan=True, allow_infinity=True),
    st.sampled_from([0.0, -0.0, -1.0, 1e-12, 1e30, -1e30]),
)
WORDS = st.one_of(
    st.text(max_size=8),
    st.sampled_from(["", "gsnbv", "quick", "paper", "grid", "random", "é", "🍐", "a\u0000b"]),
)
SCALARS = st.one_of(st.booleans(), INTS, FLOATS, WORDS)
VALUES = st.one_of(
    SCALARS,
    st.lists(SCALARS, max_size=4),
    st.dictionaries(WORDS, SCALARS, max_size=2),
)


def _paths(node, at=()) -> list[tuple]:
    """Every key path into a parsed TOML document (dict keys and list indices)."""
    found = []
    items = node.items() if isinstance(node, dict) else enumerate(node)
    for key, value in items:
        found.append((*at, key))
        if isinstance(value, dict | list):
            found += _paths(value, (*at, key))
    return found


def _parent(doc, path):
    for key in path[:-1]:
        doc = doc[key]
    return doc


def _mutate(doc: dict, data) -> None:
    """One mutation of ``doc`` in place: drop, retype, rescale, duplicate or rename."""
    paths = _paths(doc)
    path = data.draw(st.sampled_from(paths)) if paths else ()
    kind = data.draw(st.sampled_from(["drop", "retype", "scale", "duplicate", "rename", "add"]))
    if not path:
        doc[data.draw(WORDS)] = data.draw(VALUES)
        return
    parent, key = _parent(doc, path), path[-1]
    value = parent[key]
    if kind == "drop":
        del parent[key]
    elif kind == "retype":
        parent[key] = data.draw(VALUES)
    elif kind == "scale" and isinstance(value, int | float) and not isinstance(value, bool):
        factor = data.draw(st.sampled_from([-1, 0, 1e-9, 1e6, 1e300, math.inf, math.nan]))
        scaled = value * factor
        parent[key] = int(scaled) if isinstance(value, int) and math.isfinite(scaled) else scaled
    elif kind == "duplicate" and isinstance(value, list) and value:
        value.append(copy.deepcopy(data.draw(st.sampled_from(value))))
    elif kind == "duplicate" and isinstance(parent, list):
        parent.append(copy.deepcopy(value))
    elif kind == "rename" and isinstance(parent, dict):
        parent[data.draw(WORDS)] = parent.pop(key)
    elif isinstance(value, dict):
        value[data.draw(WORDS)] = data.draw(VALUES)
    else:
        parent[key] = data.draw(VALUES)


def _toml_value(value) -> str:
    if isinstance(value, bool):
        return "true" if value else "false"
    if isinstance(value, int):
        return str(value)
    if isinstance(value, float):
        return "nan" if math.isnan(value) else repr(value)  # inf, -inf, 1e+30 are TOML
    if isinstance(value, str):
        return json.dumps(value, ensure_ascii=False).replace("\x7f", "\\u007f")
    if isinstance(value, list):
        return "[" + ", ".join(_toml_value(v) for v in value) + "]"
    return "{" + ", ".join(f"{_toml_key(k)} = {_toml_value(v)}" for k, v in value.items()) + "}"


def _toml_key(key: str) -> str:
    bare = key and all(c.isascii() and (c.isalnum() or c in "_-") for c in key)
    return key if bare else _toml_value(key)


def _toml(doc: dict) -> str:
    """A document as TOML, every table inline (the same data as any other layout)."""
    return "".join(f"{_toml_key(k)} = {_toml_value(v)}\n" for k, v in doc.items())


@st.composite
def mutated_toml(draw, texts: dict[str, str]):
    """(name, text): a valid file's document mutated 1-3 times, or its text spoiled (a
    character inserted, a line repeated or dropped)."""
    name = draw(st.sampled_from(sorted(texts)))
    text = texts[name]
    if draw(st.integers(0, 4)) == 0:
        lines = text.splitlines(keepends=True)
        i = draw(st.integers(0, len(lines) - 1))
        how = draw(st.sampled_from(["insert", "repeat", "drop"]))
        if how == "insert":
            j = draw(st.integers(0, len(lines[i])))
            lines[i] = lines[i][:j] + draw(st.text(min_size=1, max_size=3)) + lines[i][j:]
        elif how == "repeat":  # a key given twice
            lines.insert(i, lines[i])
        else:
            del lines[i]
        return name, "".join(lines)
    doc = tomllib.loads(text)
    for _ in range(draw(st.integers(1, 3))):
        _mutate(doc, draw(st.data()))
    return name, _toml(doc)


def _accepted_or_one_line(parse, *args) -> None:
    """``parse`` returns, or raises a ValueError whose message is one non-empty line."""
    try:
        parse(*args)
    except ValueError as err:  # SweepFileError, SuiteFileError, SceneError
        message = str(err)
        assert message and "\n" not in message and "Traceback" not in message, message


# ---------------------------------------------------------------- sweep and suite files


def _parse_sweep(case) -> None:
    name, text = case
    _accepted_or_one_line(spec.parse, text, str(ROOT / "sweeps" / f"{name}.toml"))


def _parse_suite(case) -> None:
    _accepted_or_one_line(parse_suite, case[1], f"{case[0]}.toml")


@FAST
@given(mutated_toml(SWEEP_TEXT))
def test_mutated_sweep_files_parse_or_are_refused_in_one_line(case):
    _parse_sweep(case)


@FAST
@given(mutated_toml(SUITE_TEXT))
def test_mutated_suite_files_parse_or_are_refused_in_one_line(case):
    _parse_suite(case)


@pytest.mark.slow
@SLOW
@given(mutated_toml(SWEEP_TEXT))
def test_many_mutated_sweep_files(case):
    _parse_sweep(case)


@pytest.mark.slow
@SLOW
@given(mutated_toml(SUITE_TEXT))
def test_many_mutated_suite_files(case):
    _parse_suite(case)


# ---------------------------------------------------------------- scene XML

ATTRIBUTE_VALUES = st.one_of(
    WORDS,
    st.sampled_from(["0", "-1", "1e30", "nan", "inf", "0 0", "1 2 3 4 5 6 7", "avocado"]),
    st.lists(FLOATS, min_size=1, max_size=4).map(lambda v: " ".join(map(repr, v))),
)


@st.composite
def mutated_xml(draw) -> str:
    """A shipped scene's MJCF with 1-3 mutations: an element dropped or repeated (a
    second fruit body, a repeated name), an attribute dropped, set to a bad value
    (wrong type, out of range, unicode) or added; or its text spoiled."""
    text = SCENE_TEXT[draw(st.sampled_from(sorted(SCENE_TEXT)))]
    if draw(st.integers(0, 5)) == 0:
        i = draw(st.integers(0, len(text)))
        return text[:i] + draw(st.text(min_size=1, max_size=3)) + text[i:]
    root = ET.fromstring(text)
    for _ in range(draw(st.integers(1, 3))):
        parents = [p for p in root.iter() if len(p)]
        parent = draw(st.sampled_from(parents))
        child = draw(st.sampled_from(list(parent)))
        how = draw(st.sampled_from(["drop", "repeat", "attribute", "unset", "add"]))
        if how == "drop":
            parent.remove(child)
        elif how == "repeat":
            parent.append(copy.deepcopy(child))
        elif how in ("attribute", "unset") and child.attrib:
            key = draw(st.sampled_from(sorted(child.attrib)))
            if how == "unset":
                del child.attrib[key]
            else:
                child.set(key, draw(ATTRIBUTE_VALUES))
        else:
            child.set(draw(st.sampled_from(["size", "pos", "type", "name", "zz"])), "1")
    return ET.tostring(root, encoding="unicode")


@contextlib.contextmanager
def _mujoco_warnings_kept():
    """MuJoCo's warnings (a NaN in the XML) to a list, not to MUJOCO_LOG.TXT in the cwd."""
    old, kept = mujoco.get_mju_user_warning(), []
    mujoco.set_mju_user_warning(kept.append)
    try:
        yield kept
    finally:
        mujoco.set_mju_user_warning(old)


def _load_xml(xml: str) -> None:
    with _mujoco_warnings_kept():
        _accepted_or_one_line(scene.load_scene_xml, xml, "fuzzed")


@FAST
@given(mutated_xml())
def test_mutated_scene_xml_loads_or_is_refused_in_one_line(xml):
    _load_xml(xml)


@pytest.mark.slow
@SLOW
@given(mutated_xml())
def test_many_mutated_scene_xml(xml):
    _load_xml(xml)


# ---------------------------------------------------------------- through the CLI


@settings(FAST, max_examples=1)
@given(mutated_toml(SWEEP_TEXT))
@example(("ring_radius", SWEEP_TEXT["ring_radius"]))  # valid: exit 0, nothing written
def test_a_mutated_sweep_through_the_cli_exits_0_or_2_with_one_line(tmp_path_factory, case):
    tmp = tmp_path_factory.mktemp("fuzz")
    path, out = tmp / "sweeps" / f"{case[0]}.toml", tmp / "out"
    path.parent.mkdir()
    path.write_text(case[1], encoding="utf-8")
    done = subprocess.run(
        [sys.executable, "-m", "gsnbv_jax", "sweep", str(path), "--dry-run", "--out", str(out)],
        cwd=ROOT,
        env={**os.environ, "JAX_PLATFORMS": "cpu"},
        capture_output=True,
        text=True,
        timeout=300,
    )
    assert done.returncode in (0, 2), done.stderr[-2000:]
    assert "Traceback" not in done.stderr, done.stderr[-2000:]
    if done.returncode == 2:
        lines = done.stderr.strip().splitlines()
        assert len(lines) == 1 and lines[0].startswith("gsnbv: error: "), lines
    assert not out.exists()  # a dry run writes nothing, nor does a refused one


# ---------------------------------------------------------------- what the fuzzing found


def test_found_a_planner_that_is_not_a_name_is_one_line_not_a_type_error():
    with pytest.raises(spec.SweepFileError, match="planners: must be a non-empty list"):
        spec.parse(SWEEP_TEXT["baselines_tuned"].replace('["gnbv", "scnbvp"]', '[[], "scnbvp"]'))


def test_found_a_key_with_a_newline_is_named_on_one_line():
    """A TOML key may hold any character (here "\n", written as its escape); the message
    escapes it back, in sweep and suite files alike."""
    sweep = (
        'planners = ["gsnbv"]\npreset = "quick"\ntrials = 1\n'
        'scenes = {groups = [1, 2], "\\n" = false}\n'
    )
    with pytest.raises(spec.SweepFileError) as err:
        spec.parse(sweep, str(ROOT / "sweeps" / "ring_radius.toml"))
    assert str(err.value).startswith("scenes.\\n: unknown key"), str(err.value)
    assert "\n" not in str(err.value)
    with pytest.raises(SuiteFileError) as err:
        parse_suite('"a\\nb" = 1\n' + SUITE_TEXT["hard-v2"], "hard-v2.toml")
    assert "a\\nb" in str(err.value) and "\n" not in str(err.value), str(err.value)


def test_found_a_nan_in_a_scene_is_refused_naming_the_geom():
    xml = SCENE_TEXT["example_minimal"].replace('pos="0.03 -0.30 0.58"', 'pos="0.03 nan 0.58"')
    with _mujoco_warnings_kept(), pytest.raises(scene.SceneError, match="geom 'leaf_0'"):
        scene.load_scene_xml(xml, "nan")


def test_a_grid_too_big_is_refused_before_it_is_made():
    axes = "\n".join(
        f"gsnbv.{k} = {{ range = {{ start = 0.1, stop = 0.3, num = 2000 }} }}"
        for k in ("ring_radius", "gain_min")
    )
    with pytest.raises(spec.SweepFileError, match="4000000 points; at most 100000"):
        spec.parse(f"[scenes]\ngroups = [1]\n[params]\n{axes}\n")
