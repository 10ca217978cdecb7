"""The one parser of scene curation's files: each file's model, schema and checks.

* a suite file (``suites/<name>.toml``): ``parse_suite`` / ``read_suite`` give its
  ``Suite`` (tracks, strata, the oracle's ring, the rules), every error one line
  naming the key (``SuiteFileError``);
* a built suite's ``manifest.json``, ``progress.jsonl`` and ``sessions.jsonl``
  (``read_built_manifest``, ``read_progress``, ``read_sessions``);
* a scene family's ``family.json`` (``read_family``).

The stored files are read through ``files.loader`` (its schemas: ``Doc``), a suite
file through ``tomllib`` and the checks here. ``suite`` and ``families`` write these
files and read them only through this module.
"""

from __future__ import annotations

import dataclasses
import hashlib
import pathlib
import tomllib
from typing import Any, NamedTuple

from gsnbv_jax import presets
from gsnbv_jax.curation import oracle
from gsnbv_jax.files import loader
from gsnbv_jax.files.loader import BOOL, INT, NUMBER, OBJECT, STR, Doc
from gsnbv_jax.sim import canopy

# ---------------------------------------------------------------- a suite file

TOP_KEYS = (
    "name",
    "version",
    "description",
    "generator",
    "seeds",
    "statistics",
    "rules",
    "strata",
    "tracks",
    "prior",
)
# A suite's [prior] keys: the no-detection prior a study on it uses (perception/prior.py).
PRIOR_KEYS = ("aim_error_deg", "depth_m")


class SuiteFileError(ValueError):
    """A suite file that cannot be used: the message names the key."""


@dataclasses.dataclass(frozen=True)
class Stratum:
    name: str
    lo: float  # the oracle pickable fraction's interval [lo, hi)
    hi: float
    count: int
    track: str = ""  # the track it belongs to ("": a suite without tracks)

    def holds(self, fraction: float) -> bool:
        return self.lo <= fraction < self.hi

    @property
    def key(self) -> tuple[str, str]:
        return (self.track, self.name)


@dataclasses.dataclass(frozen=True)
class Track:
    """Scenes of one kind of start, by their initial view at the study's preset (noise
    off): a track with rules takes the scenes that meet them all; one without takes the
    rest (the last track). A suite without tracks has one, named ""."""

    name: str
    min_s_dis: float | None
    min_visible_fraction: float | None
    strata: tuple[Stratum, ...]

    def takes(self, initial: dict) -> bool:
        if self.min_s_dis is not None and initial["s_dis"] < self.min_s_dis:
            return False
        vf = self.min_visible_fraction
        return vf is None or initial["visible_fraction"] >= vf


@dataclasses.dataclass(frozen=True)
class Suite:
    name: str
    version: int
    description: str
    generator: str
    generator_version: str
    canopy_overrides: dict[str, Any]
    first_seed: int
    max_seeds: int
    preset: str
    ring: oracle.OracleRing  # the oracle's ring: [statistics] ring_radius, ring_points
    initial_view_pickable: bool  # False: a scene whose initial view is pickable is skipped
    min_oracle_pickable: int
    tracks: tuple[Track, ...]
    text_sha256: str
    # The presets the initial view's rules are checked at (the strata's preset first).
    initial_presets: tuple[str, ...] = ()
    # The study's preset: tracks are decided there and, for kept scenes, the ring oracle
    # is recomputed there (regret at the study's fidelity). None: ``preset``, no recompute.
    study_preset: str | None = None
    max_initial_s_pick: float | None = None  # noise off, at every initial preset
    prior: tuple[tuple[str, float], ...] = ()  # shared knobs a study on the suite sets

    @property
    def canopy_config(self) -> canopy.CanopyConfig:
        return dataclasses.replace(canopy.CanopyConfig(), **self.canopy_overrides)

    @property
    def strata(self) -> tuple[Stratum, ...]:
        return tuple(s for t in self.tracks for s in t.strata)

    @property
    def total(self) -> int:
        return sum(s.count for s in self.strata)

    @property
    def track_preset(self) -> str:
        return self.study_preset or self.preset

    def track_of(self, initial: dict) -> Track:
        return next(t for t in self.tracks if t.takes(initial))


def _fail(key: str, message: str) -> SuiteFileError:
    return SuiteFileError(f"{loader.printable(key)}: {message}")


def _int(body: dict, key: str, where: str, lo: int, hi: int) -> int:
    v = body.get(key)
    if not isinstance(v, int) or isinstance(v, bool) or not lo <= v <= hi:
        raise _fail(f"{where}.{key}", f"must be an integer in [{lo}, {hi}], got {v!r}")
    return v


def _number(body: dict, key: str, where: str, lo: float, hi: float) -> float:
    v = body.get(key)
    if not isinstance(v, (int, float)) or isinstance(v, bool) or not lo <= v <= hi:
        raise _fail(f"{where}.{key}", f"must be a number in [{lo}, {hi}], got {v!r}")
    return float(v)


def _table(data: dict, key: str, allowed: tuple[str, ...]) -> dict:
    body = data.get(key)
    if not isinstance(body, dict):
        raise _fail(key, f"must be a table with {', '.join(allowed)}")
    for k in body:
        if k not in allowed:
            raise _fail(f"{key}.{k}", f"unknown key; allowed: {', '.join(allowed)}")
    return body


def _generator(data: dict) -> tuple[str, dict]:
    """[generator]: (its version, the CanopyConfig fields it overrides, each checked)."""
    gen = _table(data, "generator", ("name", "version", "config"))
    if gen.get("name") != "canopy":
        raise _fail("generator.name", f"must be 'canopy', got {gen.get('name')!r}")
    if gen.get("version") != canopy.GENERATOR_VERSION:
        raise _fail(
            "generator.version",
            f"is {gen.get('version')!r} but sim/canopy.py is {canopy.GENERATOR_VERSION!r}: "
            "a changed generator makes a new suite version",
        )
    overrides = gen.get("config", {})
    fields = {f.name: f for f in dataclasses.fields(canopy.CanopyConfig)}
    if not isinstance(overrides, dict):
        raise _fail("generator.config", "must be a table of CanopyConfig fields")
    for k, v in overrides.items():
        if k not in fields:
            raise _fail(f"generator.config.{k}", "unknown CanopyConfig field")
        default = getattr(canopy.CanopyConfig(), k)
        overrides[k] = _as_like(v, default, f"generator.config.{k}")
    return gen["version"], overrides


class _Statistics(NamedTuple):
    """[statistics]: where the scene statistics are computed."""

    preset: str
    ring_points: int
    ring_radius: float
    initial_presets: tuple[str, ...]
    study_preset: str | None


def _statistics(data: dict) -> _Statistics:
    stats = _table(
        data,
        "statistics",
        ("preset", "ring_points", "ring_radius", "initial_presets", "study_preset"),
    )
    preset = _preset(stats.get("preset"), "statistics.preset")
    ring_points = _int(stats, "ring_points", "statistics", 4, 100_000)
    ring_radius = _number(stats, "ring_radius", "statistics", 0.05, 1.0)
    initial = stats.get("initial_presets", [preset])
    if not isinstance(initial, list) or not initial:
        raise _fail("statistics.initial_presets", f"must be a list of presets, got {initial!r}")
    initial = tuple(_preset(p, "statistics.initial_presets") for p in initial)
    if initial[0] != preset or len(set(initial)) != len(initial):
        raise _fail(
            "statistics.initial_presets",
            f"must start with statistics.preset ({preset!r}) and name each preset once",
        )
    study_preset = stats.get("study_preset")
    if study_preset is not None:
        study_preset = _preset(study_preset, "statistics.study_preset")
        if study_preset not in initial:
            raise _fail("statistics.study_preset", "must be one of statistics.initial_presets")
    return _Statistics(preset, ring_points, ring_radius, initial, study_preset)


def _rules(data: dict) -> tuple[bool, int, float | None]:
    """[rules]: (initial_view_pickable, min_oracle_pickable, max_initial_s_pick)."""
    rules = _table(
        data, "rules", ("initial_view_pickable", "min_oracle_pickable", "max_initial_s_pick")
    )
    pickable = rules.get("initial_view_pickable")
    if not isinstance(pickable, bool):
        raise _fail("rules.initial_view_pickable", f"must be true or false, got {pickable!r}")
    min_picks = _int(rules, "min_oracle_pickable", "rules", 1, 100_000)
    margin = rules.get("max_initial_s_pick")
    if margin is not None:
        margin = _number(rules, "max_initial_s_pick", "rules", 0.0, 1.0)
    return pickable, min_picks, margin


def _tracks_or_strata(data: dict) -> tuple[Track, ...]:
    """The tracks, or the one unnamed track of a suite with strata alone."""
    if "tracks" in data and "strata" in data:
        raise _fail("strata", "give either strata or tracks (each with its strata), not both")
    if "tracks" in data:
        return _tracks(data["tracks"])
    return (Track("", None, None, _strata(data.get("strata"), "strata", "")),)


def parse_suite(text: str, source: str = "<suite>") -> Suite:
    """Parse and check a suite file's text; every error names its key."""
    try:
        data = tomllib.loads(text)
    except tomllib.TOMLDecodeError as err:
        raise SuiteFileError(f"{source}: not valid TOML ({err})") from None
    for k in data:
        if k not in TOP_KEYS:
            raise _fail(k, f"unknown key; allowed: {', '.join(TOP_KEYS)}")
    name = data.get("name")
    if not isinstance(name, str) or not name or "/" in name:
        raise _fail("name", f"must be a file-name string, got {name!r}")
    version = _int(data, "version", "suite", 1, 10_000)
    generator_version, overrides = _generator(data)
    seeds = _table(data, "seeds", ("first", "max"))
    first = _int(seeds, "first", "seeds", 0, 2**31 - 1)
    max_seeds = _int(seeds, "max", "seeds", 1, 10_000_000)
    stats = _statistics(data)
    pickable, min_picks, margin = _rules(data)
    tracks = _tracks_or_strata(data)
    return Suite(
        name=name,
        version=version,
        description=str(data.get("description", "")),
        generator="canopy",
        generator_version=generator_version,
        canopy_overrides=overrides,
        first_seed=first,
        max_seeds=max_seeds,
        preset=stats.preset,
        ring=oracle.OracleRing(radius_m=stats.ring_radius, points=stats.ring_points),
        initial_view_pickable=pickable,
        min_oracle_pickable=min_picks,
        tracks=tracks,
        text_sha256=hashlib.sha256(text.encode()).hexdigest(),
        initial_presets=stats.initial_presets,
        study_preset=stats.study_preset,
        max_initial_s_pick=margin,
        prior=_prior(data.get("prior")),
    )


def _preset(value, key: str) -> str:
    if problem := presets.refusal(value):
        raise _fail(key, problem)
    return value


def _strata(body, where: str, track: str) -> tuple[Stratum, ...]:
    if not isinstance(body, list) or not body:
        raise _fail(where, "must be a list of tables {name, lo, hi, count}")
    strata: list[Stratum] = []
    for i, s in enumerate(body):
        at = f"{where}[{i}]"
        if not isinstance(s, dict) or set(s) != {"name", "lo", "hi", "count"}:
            raise _fail(at, "must be a table with exactly name, lo, hi, count")
        if not isinstance(s["name"], str):
            raise _fail(f"{at}.name", f"must be a string, got {s['name']!r}")
        lo, hi = _number(s, "lo", at, 0.0, 1.0), _number(s, "hi", at, 0.0, 1.0)
        if not lo < hi:
            raise _fail(f"{at}.hi", f"must be > lo ({lo}), got {hi}")
        if strata and lo < strata[-1].hi:
            raise _fail(f"{at}.lo", f"overlaps the previous stratum (ends at {strata[-1].hi})")
        strata.append(Stratum(s["name"], lo, hi, _int(s, "count", at, 1, 100_000), track))
    return tuple(strata)


def _tracks(body) -> tuple[Track, ...]:
    """[[tracks]]: name, optional rules (min_s_dis, min_visible_fraction), strata; the last
    track, and only it, may have no rule (it takes the rest)."""
    if not isinstance(body, list) or not body:
        raise _fail("tracks", "must be a list of tables {name, [rules], strata}")
    allowed = {"name", "min_s_dis", "min_visible_fraction", "strata"}
    tracks = []
    for i, t in enumerate(body):
        at = f"tracks[{i}]"
        if not isinstance(t, dict) or not set(t) <= allowed or "name" not in t:
            raise _fail(at, f"must be a table with name, strata and optionally {allowed}")
        name = t["name"]
        if not isinstance(name, str) or not name.isidentifier():
            raise _fail(f"{at}.name", f"must be an identifier, got {name!r}")
        if name in {x.name for x in tracks}:
            raise _fail(f"{at}.name", f"names track {name!r} twice")
        rules = {
            k: _number(t, k, at, 0.0, 1.0) if k in t else None
            for k in ("min_s_dis", "min_visible_fraction")
        }
        if all(v is None for v in rules.values()) and i != len(body) - 1:
            raise _fail(at, "only the last track may have no rule (it takes the rest)")
        strata = _strata(t.get("strata"), f"{at}.strata", name)
        tracks.append(Track(name, rules["min_s_dis"], rules["min_visible_fraction"], strata))
    if tracks[-1].min_s_dis is not None or tracks[-1].min_visible_fraction is not None:
        raise _fail("tracks", "the last track must have no rule, so that every scene has one")
    return tuple(tracks)


def _prior(body) -> tuple[tuple[str, float], ...]:
    """[prior]: aim_error_deg and depth_m = [min, max], as the shared knobs they set."""
    if body is None:
        return ()
    if not isinstance(body, dict) or not set(body) <= set(PRIOR_KEYS):
        raise _fail("prior", f"must be a table of {', '.join(PRIOR_KEYS)}")
    out = []
    if "aim_error_deg" in body:
        out.append(("prior_aim_error_deg", _number(body, "aim_error_deg", "prior", 0.0, 45.0)))
    if "depth_m" in body:
        depth = body["depth_m"]
        ok = isinstance(depth, list) and len(depth) == 2
        ok = ok and all(isinstance(v, (int, float)) and not isinstance(v, bool) for v in depth)
        if not ok or not 0.03 <= depth[0] <= depth[1] <= 2.0:
            raise _fail("prior.depth_m", f"must be [min, max] within [0.03, 2.0] m, got {depth!r}")
        out += [("prior_depth_min", float(depth[0])), ("prior_depth_max", float(depth[1]))]
    return tuple(out)


def _as_like(value: Any, default: Any, key: str) -> Any:
    """A TOML value as the type of the CanopyConfig default (lists become tuples)."""
    if isinstance(default, tuple):
        if not isinstance(value, list) or len(value) != len(default):
            raise _fail(key, f"must be a list like {list(default)!r}, got {value!r}")
        return tuple(_as_like(v, d, key) for v, d in zip(value, default, strict=True))
    if isinstance(default, bool) or isinstance(value, bool):
        raise _fail(key, f"must be a number like {default!r}, got {value!r}")
    if isinstance(default, int) and not isinstance(value, int):
        raise _fail(key, f"must be an integer like {default!r}, got {value!r}")
    if not isinstance(value, (int, float)):
        raise _fail(key, f"must be a number like {default!r}, got {value!r}")
    return type(default)(value)


def read_suite(path: pathlib.Path) -> tuple[Suite, str]:
    """(Suite, text) of the suite file at ``path``, read as UTF-8 and checked."""
    path = pathlib.Path(path)
    if not path.is_file():
        raise SuiteFileError(f"{path}: no such suite file")
    try:
        text = loader.read_text(path, "save it as UTF-8 text")
    except loader.ResultsFileError as err:
        raise SuiteFileError(str(err)) from None
    return parse_suite(text, str(path)), text


# ---------------------------------------------------------------- a built suite's files

_BEST = Doc("an oracle's best view", keys={"s_pick": loader.optional(NUMBER)})
SCENE_ENTRY = Doc(
    "a suite scene's entry",
    keys={
        "file": STR,
        "name": STR,
        "seed": INT,
        "sha256": STR,
        "stratum": STR,
        "oracle_best": _BEST,
    },
    optional={
        "track": STR,
        "study_oracle": Doc("a study-preset oracle", keys={"preset": STR, "oracle_best": _BEST}),
    },
)
# A built suite's manifest.json (write_manifest): what a study on it reads.
MANIFEST = Doc(
    "a built suite's manifest",
    keys={"suite": STR, "suite_sha256": STR, "scenes": loader.list_of(SCENE_ENTRY)},
    optional={"preset": STR, "complete": BOOL, "version": INT, "skipped": loader.LIST},
)
PROGRESS_HEADER = Doc("progress.jsonl's first line", keys={"suite": STR, "suite_sha256": STR})
PROGRESS_RECORD = Doc(
    "a drawn seed's record",
    keys={"seed": INT, "kept": BOOL, "stats": OBJECT},
    optional={
        "reason": STR,
        "track": STR,
        "stratum": STR,
        "index": INT,
        "file": STR,
        "sha256": STR,
    },
)
SESSION = Doc(
    "a build session",
    keys={"wall_s": NUMBER},
    fix="delete the damaged line (only that session's record is lost)",
)


def read_built_manifest(path: pathlib.Path, name: str) -> dict:
    """A built suite's manifest.json, checked (a study reads its scenes from it)."""
    fix = (
        f"delete it and run `gsnbv build-suite {name}`: the manifest is written again "
        "from progress.jsonl"
    )
    return loader.load_json(path, MANIFEST, fix)


def _progress_fix(name: str) -> str:
    return (
        f"delete that line and the lines after it, then run `gsnbv build-suite {name}` "
        "(those seeds are drawn again)"
    )


def read_progress(path: pathlib.Path, suite: Suite) -> list[dict]:
    """A build's progress.jsonl records (none where it is missing), checked: written for
    this suite file (its sha256), each line a drawn seed's record."""
    if not path.is_file():
        return []
    lines = loader.load_jsonl(path, PROGRESS_RECORD, PROGRESS_HEADER, _progress_fix(suite.name))
    if lines and lines[0].get("suite_sha256") != suite.text_sha256:
        raise SuiteFileError(
            f"{path}: written for another version of the suite file (delete the folder "
            "or make a new suite version)"
        )
    return lines[1:]


def read_sessions(path: pathlib.Path) -> list[dict]:
    """A build's sessions.jsonl, checked (each line one session's record)."""
    return loader.load_jsonl(path, SESSION)


# ---------------------------------------------------------------- a family's family.json

FAMILY_FILE = "family.json"
FAMILY = Doc(
    "a scene family's family.json",
    keys={
        "scenes": loader.list_of(
            Doc(
                "a family's scene",
                keys={"name": STR},
                optional={"best_s_pick": loader.optional(NUMBER)},
            )
        )
    },
    optional={"seed": INT, "preset": loader.one_of(*presets.NAMES)},
    fix="write the family again with `gsnbv family` (or --force)",
)


def read_family(folder: pathlib.Path) -> dict:
    """A family folder's family.json, checked."""
    return loader.load_json(pathlib.Path(folder) / FAMILY_FILE, FAMILY)
