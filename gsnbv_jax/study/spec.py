"""Sweep files (TOML, data only): parsed, checked and expanded into points before any compile.

A sweep file names planners, scenes, trials per point, a preset and the parameters
to vary::

    name = "ring_radius"
    planners = ["gsnbv"]
    preset = "paper"            # `gsnbv sweep --quick` overrides it
    trials = 10                 # seeded trials per point and scene
    [scenes]
    groups = [1, 2]             # and/or files = [...], family = {seed = 0, count = 100}
    [search]
    kind = "grid"               # or "random" with count and seed
    [params]
    noise_on = 1.0              # a shared knob, plain name: fixed for every point
    gsnbv.ring_radius = { range = { start = 0.15, stop = 0.29, num = 8 } }
    [static]
    samples_per_iteration = { values = [4, 6] }   # one compile per static value

Traced parameters (``config.Params``) become a batch axis of one compiled call;
static ones (``config.StaticConfig``) group points, one compile a group. A planner's
own knobs are named with its prefix (``gsnbv.ring_radius``, ``gnbv.learning_rate``:
a TOML dotted key, or ``[params.gsnbv]``); the knobs the planners share keep plain
names. Names and ranges come from the fields' metadata and the planner registry.
"""

from __future__ import annotations

import contextlib
import contextvars
import dataclasses
import functools
import hashlib
import itertools
import json
import math
import pathlib
import tomllib
from collections.abc import Iterator
from typing import Any

import numpy as np

from gsnbv_jax import config, presets
from gsnbv_jax.curation import suite as suite_mod
from gsnbv_jax.curation.parse import SuiteFileError
from gsnbv_jax.files import loader, output
from gsnbv_jax.perception import components
from gsnbv_jax.planners import catalog

TOP_KEYS = {
    "name",
    "description",
    "planners",
    "preset",
    "trials",
    "first_seed",
    "scenes",
    "search",
    "params",
    "static",
}
AXIS_KINDS = ("values", "range", "uniform", "log_uniform", "choice")
# Static fields a sweep may not set: they name the planner or come from the preset name.
STATIC_RESERVED = ("planner",)
MAX_POINTS = 100_000
# Trial keys take a uint32 seed (runner, jax.random.key): a larger one would alias a
# smaller one, or overflow, so every seed a run uses lies in [0, 2**32).
SEED_LIMIT = 2**32


class SweepFileError(ValueError):
    """A sweep file that cannot run: the message names the key and the allowed values."""


@dataclasses.dataclass(frozen=True)
class Axis:
    name: str
    static: bool
    kind: str  # one of AXIS_KINDS
    spec: Any  # the list of values, or (lo, hi) for uniform / log_uniform


@dataclasses.dataclass(frozen=True)
class FamilySpec:
    seed: int
    count: int
    directory: str | None = None  # a folder written by `gsnbv family` instead of generating


@dataclasses.dataclass(frozen=True)
class SceneSpec:
    groups: tuple[int, ...] = ()
    files: tuple[str, ...] = ()
    family: FamilySpec | None = None
    # A suite's files carry their best oracle view's s_pick and their stratum (aligned
    # with ``files``; empty otherwise): trials.csv gets regret and a stratum column.
    oracle_s_pick: tuple[float | None, ...] = ()
    strata: tuple[str, ...] = ()
    suite: str | None = None
    strata_order: tuple[str, ...] = ()  # the suite's strata, easiest last
    tracks: tuple[str, ...] = ()  # each file's track (a suite with tracks; empty otherwise)
    track_order: tuple[str, ...] = ()
    oracle_preset: str | None = None  # the preset oracle_s_pick was computed at


@dataclasses.dataclass(frozen=True)
class Point:
    """One planner at one assignment of the swept values."""

    index: int
    planner: str
    values: tuple[tuple[str, Any], ...]  # (axis name, value) in axis order

    @property
    def static_values(self) -> dict[str, Any]:
        return {k: v for k, v in self.values if k in static_fields()}

    @property
    def traced_values(self) -> dict[str, Any]:
        return {k: v for k, v in self.values if k not in static_fields()}


@dataclasses.dataclass(frozen=True)
class SweepSpec:
    name: str
    description: str
    planners: tuple[str, ...]
    preset: str
    trials: int
    first_seed: int
    scenes: SceneSpec
    search: str  # "grid" or "random"
    axes: tuple[Axis, ...]
    fixed_params: dict[str, Any]
    fixed_static: dict[str, Any]
    points: tuple[Point, ...]
    text_hash: str  # sha256 of the file's bytes (a study: of its definition)
    kind: str = "sweep"  # "sweep" (a file) or "study" (``study_spec``: no axes)

    def static_for(self, point: Point) -> config.StaticConfig:
        cfg = catalog.preset(self.preset, point.planner, **self.fixed_static, **point.static_values)
        return cfg.static

    def params_for(self, point: Point) -> config.Params:
        params = catalog.preset(self.preset, point.planner).params
        return params.replace_dotted({**self.fixed_params, **point.traced_values})

    def group_key(self, point: Point) -> tuple:
        """Points of one key share a compiled call."""
        return (point.planner, tuple(sorted(point.static_values.items())))


def _check_study_args(
    planners: tuple[str, ...],
    scenes: SceneSpec,
    trials: int,
    preset: str,
    first_seed: int,
    sensor: str,
) -> None:
    """``study_spec``'s input checks, each refusal named by its CLI flag."""
    if not planners:
        raise _fail("--planners", "give at least one planner")
    for name in planners:
        catalog.check_planner(name, "--planners")
    if len(set(planners)) != len(planners):
        raise _fail("--planners", f"lists a planner twice: {', '.join(planners)}")
    if not 1 <= trials <= 100_000:
        raise _fail("--trials", f"must be in [1, 100000], got {trials}")
    check_seed(first_seed, "--first-seed", trials)
    if problem := presets.refusal(preset):
        raise _fail("preset", problem)
    if not scenes.groups and not scenes.files:
        raise _fail("--groups", "give at least one scene")
    if sensor not in components.sensing_names():
        names = ", ".join(components.sensing_names())
        raise _fail("--sensor", f"must be one of {names}, got {sensor!r}")


def _suite_definition(scenes: SceneSpec) -> dict:
    """A suite study's scene fields in study.json (none for other scenes; the tracks only
    for a suite with tracks)."""
    if not scenes.suite:
        return {}
    tracks = {}
    if any(scenes.tracks):
        tracks = {
            "tracks": list(scenes.tracks),
            "track_order": list(scenes.track_order),
            "oracle_preset": scenes.oracle_preset,
        }
    return {
        "suite": scenes.suite,
        "oracle_s_pick": list(scenes.oracle_s_pick),
        "strata": list(scenes.strata),
        "strata_order": list(scenes.strata_order),
        **tracks,
    }


def _study_definition(
    planners: tuple[str, ...],
    scenes: SceneSpec,
    trials: int,
    preset: str,
    noise: bool,
    first_seed: int,
) -> dict:
    """study.json's fields, less the shared knobs and the static values."""
    return {
        "kind": "study",
        "planners": list(planners),
        "scenes": {"groups": list(scenes.groups), "files": list(scenes.files)},
        **_suite_definition(scenes),
        "trials": trials,
        "first_seed": first_seed,
        "preset": preset,
        "noise": noise,
    }


def study_spec(
    planners: tuple[str, ...],
    scenes: SceneSpec,
    trials: int,
    preset: str,
    noise: bool = True,
    first_seed: int = 0,
    static: dict[str, Any] | None = None,
    sensor: str = "ideal",
    params: dict[str, float] | None = None,
) -> tuple[SweepSpec, str]:
    """The paper study (``gsnbv bench``) as a spec: one point per planner and no axes.

    ``static`` sets StaticConfig fields for every planner (e.g. ``config.AUTHORS_CODE``,
    the authors' code's flags), checked like a sweep file's [static] values.

    Returns the spec and its definition text (JSON, kept in the run folder as
    ``study.json``; its hash names the run for resuming). Bad input is refused by the
    CLI flag's name.
    """
    _check_study_args(planners, scenes, trials, preset, first_seed, sensor)
    definition = _study_definition(planners, scenes, trials, preset, noise, first_seed)
    if params:  # shared knobs a suite sets (its [prior]): part of the study's definition
        definition["params"] = dict(sorted(params.items()))
    static = dict(static or {})
    if sensor != "ideal":  # --sensor picks the depth sensor and the detector of one name
        static.update(sensor=sensor, detector=sensor)
    static = {k: _check_static_value(k, v, f"static.{k}") for k, v in static.items()}
    if static:
        definition["static"] = static
    text = json.dumps(definition, indent=1, sort_keys=True) + "\n"
    spec = SweepSpec(
        name="study",
        description="",
        planners=tuple(planners),
        preset=preset,
        trials=trials,
        first_seed=first_seed,
        scenes=scenes,
        search="none",
        axes=(),
        fixed_params={**(params or {}), **({} if noise else {"noise_on": 0.0})},
        fixed_static=static,
        points=tuple(Point(i, planner, ()) for i, planner in enumerate(planners)),
        text_hash=hashlib.sha256(text.encode()).hexdigest(),
        kind="study",
    )
    _check_points(spec)
    return spec, text


def _fail(key: str, message: str) -> SweepFileError:
    return SweepFileError(f"{loader.printable(key)}: {message}")


def check_seed(value: Any, key: str, count: int = 1) -> int:
    """A seed, or the first of ``count`` consecutive trial seeds: each in [0, 2**32)."""
    top = SEED_LIMIT - count
    if not isinstance(value, int) or isinstance(value, bool) or not 0 <= value <= top:
        span = (
            f"[0, 2**32) = [0, {top}]"
            if count == 1
            else f"[0, {top}] (its {count} trial seeds must lie in [0, 2**32))"
        )
        raise _fail(key, f"must be an integer in {span}, got {value!r}")
    return value


def owner_of(key: str) -> str | None:
    """The planner whose knob or static field ``key`` is: its dotted prefix
    (``gsnbv.ring_radius``, ``gnbv.ray_stride``); None for one every planner reads."""
    group, dot, _ = key.partition(".")
    return group if dot else None


def static_fields() -> tuple[str, ...]:
    """Every static field a sweep may name: the shared ones, each planner's dotted."""
    return _static_fields_of(tuple(catalog.registry()))


@functools.lru_cache(maxsize=8)
def _static_fields_of(planners: tuple[str, ...]) -> tuple[str, ...]:
    return catalog.static_field_names()


def unit_of(key: str) -> str:
    """A swept name's unit as its field declares it ("" where it has none)."""
    knob = _knobs().get(key)
    if knob is not None:
        return knob[0].metadata.get("unit", "")
    field = next((f for f in dataclasses.fields(config.StaticConfig) if f.name == key), None)
    return "" if field is None else field.metadata.get("unit", "")


def with_unit(key: str) -> str:
    """A column header: the name and its unit in parentheses, where it has one."""
    unit = unit_of(key).strip()
    return f"{key} ({unit})" if unit else key


def _knobs() -> dict[str, tuple[dataclasses.Field, Any]]:
    """Every traced knob by (dotted) name, at its default: the registered planners' too
    (read only; made once for each registry, as a parse asks for it once a value)."""
    return _knobs_of(tuple((name, r.params) for name, r in catalog.registry().items()))


@functools.lru_cache(maxsize=8)
def _knobs_of(planners: tuple) -> dict[str, tuple[dataclasses.Field, Any]]:
    # default_params makes device arrays: about 15 ms, once a value of a 10 000-point range
    return {name: (field, value) for name, field, value in config.knobs(catalog.default_params())}


def _old_names() -> dict[str, list[str]]:
    """The flat names planner knobs had before their groups (each knob's ``was=``
    metadata), to their dotted names."""
    out: dict[str, list[str]] = {}
    for name, (field, _) in _knobs().items():
        if "." in name and "was" in field.metadata:
            out.setdefault(field.metadata["was"], []).append(name)
    return out


def _renamed() -> dict[str, str]:
    return {old: " or ".join(new) for old, new in _old_names().items()}


def aliases() -> dict[str, str]:
    """The alias table for stored results: old flat name -> its one name now.

    It is the knobs' and the static fields' ``was=`` metadata (config.knob,
    config.setting), nothing else; an old name shared by two knobs maps to neither. Only
    ``old_names_read`` applies it: a new sweep file with an old name is refused
    ("renamed; use ...").
    """
    knobs = {old: new[0] for old, new in _old_names().items() if len(new) == 1}
    return {**knobs, **catalog.static_renamed()}


# The (old, new) names mapped while reading stored files (old_names_read); None outside.
_MAPPED: contextvars.ContextVar[list[tuple[str, str]] | None] = contextvars.ContextVar(
    "gsnbv_jax.old_names_mapped", default=None
)


@contextlib.contextmanager
def old_names_read() -> Iterator[list[tuple[str, str]]]:
    """Within it, ``parse`` reads old flat knob names by the alias table and
    ``output.read_csv`` renames such columns, so a folder written before the knobs moved
    into planner groups is redrawn from its files; the files' old names are not written
    back. Yields the (old, new) pairs mapped, each once."""
    mapped: list[tuple[str, str]] = []
    token = _MAPPED.set(mapped)
    try:
        with output.renamed_columns(aliases()):
            yield mapped
    finally:
        _MAPPED.reset(token)


def old_names(text: str) -> list[tuple[str, str]]:
    """The (old, new) knob names of the alias table that a sweep file's text uses."""
    try:
        data = tomllib.loads(text)
    except tomllib.TOMLDecodeError:
        return []
    table = aliases()
    found = []
    for section in ("params", "static"):
        body = data.get(section, {})
        names = [name for name, _ in _dotted_items(body)] if isinstance(body, dict) else []
        found += [(name, table[name]) for name in names if name in table]
    return found


def _read_name(name: str) -> str:
    """A section's key as parsed: its dotted name where ``old_names_read`` maps it."""
    mapped = _MAPPED.get()
    new = aliases().get(name) if mapped is not None else None
    if new is None:
        return name
    if (name, new) not in mapped:
        mapped.append((name, new))
    return new


def _check_owner(name: str, section: str, planners: list[str]) -> None:
    """A planner's knob in a run without that planner would change nothing: its points
    would be identical runs."""
    owner = owner_of(name)
    if owner is not None and owner not in planners:
        raise _fail(
            f"{section}.{name}",
            f"is a knob of {owner}, which this sweep does not run (planners: "
            f"{', '.join(planners)}); add {owner} to planners or drop the knob",
        )


def _refuse_repeats(values: list, key: str) -> None:
    """Equal values of one axis would run identical points: refused, naming the value."""
    for i, value in enumerate(values):
        if value in values[:i]:
            raise _fail(
                key,
                f"gives {_short(value)} twice (entries {values.index(value)} and {i}); "
                "each value would run the same points again",
            )


def _is_number(value: Any) -> bool:
    # TOML's true/false and strings are not numbers here, even where numpy would convert.
    return isinstance(value, (int, float)) and not isinstance(value, bool)


def _check_traced_value(name: str, value: Any, key: str) -> Any:
    field, default = _knobs()[name]
    shape = tuple(np.shape(default))
    want = "a number" if not shape else f"a list of {shape[0]} numbers"
    items = value if isinstance(value, list) else [value]
    if not all(_is_number(v) for v in items):
        raise _fail(key, f"must be {want}, got {value!r}")
    arr = np.asarray(value, dtype=np.float64)
    if arr.shape != shape:
        raise _fail(key, f"must be {want}, got {value!r}")
    lo, hi = field.metadata["range"]
    if not np.all(np.isfinite(arr)) or np.any(arr < lo) or np.any(arr > hi):
        raise _fail(key, f"must be in [{lo}, {hi}], got {value!r}")
    return arr.tolist()


def _check_static_value(name: str, value: Any, key: str) -> Any:
    default = catalog.get_static(config.StaticConfig(), name)
    if isinstance(default, bool):
        ok = isinstance(value, bool)
    elif isinstance(default, int):
        ok = isinstance(value, int) and not isinstance(value, bool)
    elif isinstance(default, float):
        ok = isinstance(value, (int, float)) and not isinstance(value, bool)
    elif isinstance(default, tuple):
        ok = isinstance(value, list) and len(value) == len(default)
        value = tuple(value) if ok else value
    else:
        ok = isinstance(value, type(default))
    if not ok:
        raise _fail(
            key, f"must be like the default {default!r} ({type(default).__name__}), got {value!r}"
        )
    try:
        catalog.replace_static(config.StaticConfig(), {name: value})
    except ValueError as err:
        raise _fail(key, str(err)) from None
    return value


def _classify(name: str, section: str) -> bool:
    """True for a static name; errors for unknown names or the wrong section."""
    knob_names = tuple(_knobs())
    traced = name in knob_names
    static = name in static_fields()
    moved = {**_renamed(), **catalog.static_renamed()}
    renamed = moved.get(name) if not traced and not static else None
    if renamed:
        raise _fail(f"{section}.{name}", f"renamed; use {renamed}")
    if section == "params":
        if static:
            raise _fail(
                f"params.{name}",
                "is a static (shape-deciding) parameter; put it under "
                "[static], where each value compiles once",
            )
        if not traced:
            raise _fail(
                f"params.{name}",
                f"unknown parameter; traced parameters are {', '.join(knob_names)}",
            )
        return False
    if traced:
        raise _fail(
            f"static.{name}",
            "is a traced parameter; put it under [params], where its values share one compile",
        )
    if not static or name in STATIC_RESERVED:
        allowed = [f for f in static_fields() if f not in STATIC_RESERVED]
        raise _fail(
            f"static.{name}",
            f"unknown static parameter; static parameters are {', '.join(allowed)}",
        )
    return True


def _dotted_items(body: dict) -> list[tuple[str, Any]]:
    """A section's entries with planner groups flattened to dotted names: TOML reads
    ``gsnbv.ring_radius = ...`` (or a ``[params.gsnbv]`` table) as a nested table."""
    out = []
    for key, value in body.items():
        is_group = (
            isinstance(value, dict)
            and key not in _knobs()
            and key not in static_fields()
            and not any(k in AXIS_KINDS for k in value)
        )
        if is_group:
            out += [(f"{key}.{name}", v) for name, v in value.items()]
        else:
            out.append((key, value))
    return out


def _parse_axis(name: str, body: dict, static: bool, search: str) -> Axis:
    key = f"{'static' if static else 'params'}.{name}"
    kinds = [k for k in body if k in AXIS_KINDS]
    extra = [k for k in body if k not in AXIS_KINDS]
    if extra:
        raise _fail(f"{key}.{extra[0]}", f"unknown key; an axis has one of {', '.join(AXIS_KINDS)}")
    if len(kinds) != 1:
        raise _fail(key, f"give exactly one of {', '.join(AXIS_KINDS)}")
    kind = kinds[0]
    spec = body[kind]
    check = _check_static_value if static else _check_traced_value
    if search == "grid" and kind in ("uniform", "log_uniform", "choice"):
        raise _fail(
            f"{key}.{kind}",
            'is for random search ([search] kind = "random"); a grid takes values or range',
        )
    if kind in ("values", "choice"):
        if not isinstance(spec, list) or not spec:
            raise _fail(f"{key}.{kind}", "must be a non-empty list of values")
        values = [check(name, v, f"{key}.{kind}[{i}]") for i, v in enumerate(spec)]
        if kind == "values":  # a repeated choice weights the random draw: kept
            _refuse_repeats(values, f"{key}.values")
        return Axis(name, static, kind, values)
    if kind == "range":
        if not isinstance(spec, dict) or set(spec) != {"start", "stop", "num"}:
            raise _fail(f"{key}.range", "must be a table {start, stop, num}")
        num = spec["num"]
        if not isinstance(num, int) or isinstance(num, bool) or not 1 <= num <= 10_000:
            raise _fail(f"{key}.range.num", f"must be an integer in [1, 10000], got {num!r}")
        for end in ("start", "stop"):
            if not _is_number(spec[end]):
                raise _fail(f"{key}.range.{end}", f"must be a number, got {spec[end]!r}")
        values = np.linspace(float(spec["start"]), float(spec["stop"]), num).tolist()
        if static:
            ints = isinstance(getattr(config.StaticConfig(), name), int)
            values = [int(round(v)) for v in values] if ints else values
        values = [check(name, v, f"{key}.range") for v in values]
        if num > 1 and spec["start"] == spec["stop"]:
            raise _fail(
                f"{key}.range",
                f"start = stop = {spec['start']} gives {num} identical points; "
                f"use values = [{spec['start']}]",
            )
        _refuse_repeats(values, f"{key}.range")  # e.g. integers rounded to one value
        return Axis(name, static, "values", values)
    # uniform / log_uniform: (lo, hi)
    if static:
        raise _fail(
            f"{key}.{kind}", "static parameters take values or choice (each value compiles once)"
        )
    if not isinstance(spec, list) or len(spec) != 2:
        raise _fail(f"{key}.{kind}", "must be [low, high]")
    lo, hi = (check(name, v, f"{key}.{kind}") for v in spec)
    if not lo < hi:
        raise _fail(f"{key}.{kind}", f"needs low < high, got {spec!r}")
    if kind == "log_uniform" and lo <= 0:
        raise _fail(f"{key}.{kind}", f"needs low > 0, got {spec!r}")
    return Axis(name, static, kind, (lo, hi))


SUITE_SCENE_KEYS = ("suite", "track", "count")


def _suite_scenes(body: dict, preset: str) -> tuple[SceneSpec, dict[str, float]]:
    """[scenes] suite = NAME (a built suite), track = NAME and count = N (its first N
    scenes) optional: the scenes and the shared knobs the suite sets (its [prior])."""
    for k in body:
        if k not in SUITE_SCENE_KEYS:
            raise _fail(f"scenes.{k}", f"with suite, allowed: {', '.join(SUITE_SCENE_KEYS)}")
    name, track, count = body["suite"], body.get("track"), body.get("count")
    if not isinstance(name, str) or not name:
        raise _fail("scenes.suite", f"must be a built suite's name, got {name!r}")
    if track is not None and not isinstance(track, str):
        raise _fail("scenes.track", f"must be a track's name, got {track!r}")
    if count is not None and (not isinstance(count, int) or isinstance(count, bool)):
        raise _fail("scenes.count", f"must be an integer, got {count!r}")
    try:
        on = suite_mod.suite_study(name, count, suite_mod.SUITES_DIR, preset, track)
    except SuiteFileError as err:
        raise _fail("scenes", str(err)) from None
    tracked = any(on.tracks)
    scenes = SceneSpec(
        files=on.files,
        oracle_s_pick=on.oracle_s_pick,
        strata=on.strata,
        suite=name,
        strata_order=on.strata_order,
        tracks=on.tracks if tracked else (),
        track_order=on.track_order if tracked else (),
        oracle_preset=on.oracle_preset,
    )
    return scenes, on.params


def _parse_scenes(body: Any, here: pathlib.Path) -> SceneSpec:
    if not isinstance(body, dict) or not body:
        raise _fail("scenes", "must be a table with groups, files and/or family, or a suite")
    for k in body:
        if k not in ("groups", "files", "family"):
            raise _fail(f"scenes.{k}", "unknown key; allowed: groups, files, family, suite")
    groups = body.get("groups", [])
    if not isinstance(groups, list) or any(g not in (1, 2) or isinstance(g, bool) for g in groups):
        raise _fail("scenes.groups", f"must be a list of paper groups 1 and/or 2, got {groups!r}")
    if len(set(groups)) != len(groups):
        raise _fail("scenes.groups", f"lists a group twice: {groups!r}")
    files = body.get("files", [])
    if not isinstance(files, list) or not all(isinstance(f, str) for f in files):
        raise _fail("scenes.files", f"must be a list of MJCF paths, got {files!r}")
    files = [str(here / f) if not pathlib.Path(f).is_absolute() else f for f in files]
    family = None
    if "family" in body:
        fam = body["family"]
        if not isinstance(fam, dict) or not set(fam) <= {"seed", "count", "dir"}:
            raise _fail("scenes.family", "must be a table {seed, count} or {dir}")
        if "dir" in fam:
            family = FamilySpec(seed=-1, count=0, directory=str(here / fam["dir"]))
        else:
            seed, count = fam.get("seed", 0), fam.get("count")
            check_seed(seed, "scenes.family.seed")
            if not isinstance(count, int) or isinstance(count, bool) or not 1 <= count <= 10_000:
                raise _fail(
                    "scenes.family.count", f"must be an integer in [1, 10000], got {count!r}"
                )
            family = FamilySpec(seed=seed, count=count)
    if not groups and not files and family is None:
        raise _fail("scenes", "name at least one scene (groups, files or family)")
    return SceneSpec(tuple(groups), tuple(files), family)


def _draw(axis: Axis, rng: np.random.Generator) -> Any:
    if axis.kind in ("values", "choice"):
        return axis.spec[int(rng.integers(len(axis.spec)))]
    lo, hi = (np.asarray(v, np.float64) for v in axis.spec)
    draw = (
        rng.uniform(lo, hi)
        if axis.kind == "uniform"
        else np.exp(rng.uniform(np.log(lo), np.log(hi)))
    )
    return np.asarray(draw).tolist()


def _read_toml(text: str, source: str, allowed: set[str]) -> dict:
    """A TOML file's top-level table, every key one of ``allowed``."""
    try:
        data = tomllib.loads(text)
    except tomllib.TOMLDecodeError as err:
        raise SweepFileError(f"{source}: not valid TOML ({err})") from None
    for k in data:
        if k not in allowed:
            raise _fail(k, f"unknown key; allowed: {', '.join(sorted(allowed))}")
    return data


def _parse_planners(data: dict) -> list[str]:
    planners = data.get("planners", list(catalog.default_planners()[:1]))
    registered = catalog.registry()
    if (
        not isinstance(planners, list)
        or not planners
        or not all(isinstance(p, str) and p in registered for p in planners)
    ):
        raise _fail(
            "planners",
            f"must be a non-empty list of {', '.join(catalog.planner_names())}, got {planners!r}",
        )
    if len(set(planners)) != len(planners):
        raise _fail("planners", f"lists a planner twice: {planners!r}")
    return planners


def _parse_trials(data: dict) -> int:
    trials = data.get("trials", 10)
    if not isinstance(trials, int) or isinstance(trials, bool) or not 1 <= trials <= 100_000:
        raise _fail("trials", f"must be an integer in [1, 100000], got {trials!r}")
    return trials


def _parse_search(data: dict) -> tuple[str, dict]:
    """(search kind, the [search] table)."""
    search_body = data.get("search", {"kind": "grid"})
    if not isinstance(search_body, dict):
        raise _fail("search", "must be a table {kind, count, seed}")
    search = search_body.get("kind", "grid")
    if search not in ("grid", "random"):
        raise _fail("search.kind", f"must be 'grid' or 'random', got {search!r}")
    for k in search_body:
        if k not in ("kind", "count", "seed"):
            raise _fail(f"search.{k}", "unknown key; allowed: kind, count, seed")
    return search, search_body


def _parse_sections(data: dict, planners: list[str], search: str):
    """The [params] and [static] entries: (axes, fixed traced values, fixed static values)."""
    axes: list[Axis] = []
    fixed_params: dict[str, Any] = {}
    fixed_static: dict[str, Any] = {}
    for section in ("params", "static"):
        body = data.get(section, {})
        if not isinstance(body, dict):
            raise _fail(section, "must be a table of parameter = value or axis")
        for key, value in _dotted_items(body):
            pname = _read_name(key)
            static = _classify(pname, section)
            _check_owner(pname, section, planners)
            if isinstance(value, dict):
                axes.append(_parse_axis(pname, value, static, search))
            elif static:
                fixed_static[pname] = _check_static_value(pname, value, f"static.{pname}")
            else:
                fixed_params[pname] = _check_traced_value(pname, value, f"params.{pname}")
    return axes, fixed_params, fixed_static


def _combinations(axes: list[Axis], search: str, search_body: dict, n_planners: int) -> list:
    """The swept values of every point: the grid's product, or ``count`` random draws."""
    if search == "grid":
        if "count" in search_body or "seed" in search_body:
            raise _fail("search.count", "is for random search; a grid runs every combination")
        size = math.prod(len(a.spec) for a in axes)  # before the product is made
        if size * n_planners > MAX_POINTS:
            raise _fail("params", f"{size * n_planners} points; at most {MAX_POINTS}")
        combos = list(itertools.product(*(a.spec for a in axes)))
    else:
        count = search_body.get("count")
        seed = search_body.get("seed", 0)
        if not isinstance(count, int) or isinstance(count, bool) or not 1 <= count <= MAX_POINTS:
            raise _fail("search.count", f"must be an integer in [1, {MAX_POINTS}], got {count!r}")
        check_seed(seed, "search.seed")
        rng = np.random.default_rng(seed)
        combos = [tuple(_draw(a, rng) for a in axes) for _ in range(count)]
    if len(combos) * n_planners > MAX_POINTS:
        raise _fail("params", f"{len(combos) * n_planners} points; at most {MAX_POINTS}")
    return combos


def parse(text: str, source: str = "<sweep>", preset_override: str | None = None) -> SweepSpec:
    """Parse and check a sweep file's text; every error names its key."""
    data = _read_toml(text, source, TOP_KEYS)
    name = data.get("name", pathlib.Path(source).stem)
    if not isinstance(name, str):
        raise _fail("name", f"must be a string, got {name!r}")
    planners = _parse_planners(data)
    # The file's preset is checked whatever the flags say: --quick must not hide a typo.
    preset = data.get("preset", "paper")
    if problem := presets.refusal(preset):
        raise _fail("preset", problem)
    preset = preset_override or preset
    trials = _parse_trials(data)
    first_seed = check_seed(data.get("first_seed", 0), "first_seed", trials)
    # Scene files are named relative to the sweep file's folder.
    here = pathlib.Path(source).parent if source != "<sweep>" else pathlib.Path(".")
    scenes_body = data.get("scenes", {"groups": [1, 2]})
    suite_params: dict[str, float] = {}
    if isinstance(scenes_body, dict) and "suite" in scenes_body:
        scenes, suite_params = _suite_scenes(scenes_body, preset)
    else:
        scenes = _parse_scenes(scenes_body, here)
    search, search_body = _parse_search(data)
    axes, fixed_params, fixed_static = _parse_sections(data, planners, search)
    # The suite's knobs ([prior]) hold unless the file sets them itself.
    fixed_params = {**suite_params, **fixed_params}
    if not axes:
        raise _fail(
            "params",
            "no parameter to vary: give at least one axis, e.g. near = { values = [0.03, 0.05] }",
        )
    combos = _combinations(axes, search, search_body, len(planners))
    names = [a.name for a in axes]
    points = tuple(
        Point(i * len(planners) + j, planner, tuple(zip(names, combo, strict=True)))
        for i, combo in enumerate(combos)
        for j, planner in enumerate(planners)
    )
    spec = SweepSpec(
        name,
        str(data.get("description", "")),
        tuple(planners),
        preset,
        trials,
        first_seed,
        scenes,
        search,
        tuple(axes),
        fixed_params,
        fixed_static,
        points,
        hashlib.sha256(text.encode()).hexdigest(),
    )
    _check_points(spec)
    return spec


def _check_points(spec: SweepSpec) -> None:
    """Every point's full config must be valid (cross-field rules) before any compile."""
    for point in spec.points:
        try:
            static = spec.static_for(point)
            config.check_params(spec.params_for(point), static)
        except ValueError as err:
            where = ", ".join(f"{k}={_short(v)}" for k, v in point.values)
            raise SweepFileError(f"point {point.index} ({point.planner}, {where}): {err}") from None


def _short(value: Any) -> str:
    if isinstance(value, float):
        return f"{value:.4g}"
    if isinstance(value, list):
        return "[" + ", ".join(_short(v) for v in value) + "]"
    return str(value)


def value_label(value: Any) -> str:
    """A CSV cell for a swept value (vectors as space-separated numbers)."""
    if isinstance(value, (list, tuple)):
        return " ".join(value_label(v) for v in value)
    if isinstance(value, float):
        return f"{value:.6g}" if math.isfinite(value) else str(value)
    return str(value).lower() if isinstance(value, bool) else str(value)


def load(path: pathlib.Path, preset_override: str | None = None) -> tuple[SweepSpec, str]:
    """Read and parse a sweep file; returns the spec and the file's text."""
    path = pathlib.Path(path)
    if not path.is_file():
        raise SweepFileError(f"{path}: no such sweep file")
    try:
        text = loader.read_text(path, "save it as UTF-8 text")
    except loader.ResultsFileError as err:
        raise SweepFileError(str(err)) from None
    return parse(text, str(path), preset_override), text
