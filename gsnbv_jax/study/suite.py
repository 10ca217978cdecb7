"""Frozen scene suites: seeded canopies chosen by scene statistics into difficulty strata.

A suite file (``suites/<name>.toml``, data only) names the generator and its version,
the seed range, the preset and ring the statistics are computed at, and the rules.
``build_suite`` draws seeds in order, computes each candidate's statistics with
``canopy_stats`` (initial view, culled ring oracle), applies the rules and puts the
scene in its stratum until that stratum is full; it writes ``<out>/<name>/`` (one MJCF
per kept scene, ``manifest.json``). Scene statistics decide, never a planner: this
module imports none (an import-linter contract in pyproject.toml). A frozen suite is
never edited; a changed suite file is a new version (docs/suites.md).
"""

from __future__ import annotations

import dataclasses
import hashlib
import json
import math
import pathlib
import time
import tomllib
from collections.abc import Callable
from typing import Any

import jax
import numpy as np

from gsnbv_jax import geometry
from gsnbv_jax.sim import arm as arm_mod
from gsnbv_jax.sim import canopy
from gsnbv_jax.sim.builder import layout_to_mjcf
from gsnbv_jax.sim.scene import load_scene_xml
from gsnbv_jax.study import canopy_stats, io

SUITES_DIR = pathlib.Path("suites")
PROGRESS_FILE = "progress.jsonl"  # one record per drawn seed, appended as it is decided
MANIFEST_FILE = "manifest.json"
TOP_KEYS = ("name", "version", "description", "generator", "seeds", "statistics", "rules", "strata")


class SuiteFileError(ValueError):
    """A suite file that cannot be used: the message names the key."""


@dataclasses.dataclass(frozen=True)
class Stratum:
    name: str
    lo: float  # the oracle pickable fraction's interval [lo, hi)
    hi: float
    count: int

    def holds(self, fraction: float) -> bool:
        return self.lo <= fraction < self.hi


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
    ring_points: int
    ring_radius: float
    initial_view_pickable: bool  # False: a scene whose initial view is pickable is skipped
    min_oracle_pickable: int
    strata: tuple[Stratum, ...]
    text_sha256: str

    @property
    def canopy_config(self) -> canopy.CanopyConfig:
        return dataclasses.replace(canopy.CanopyConfig(), **self.canopy_overrides)

    @property
    def total(self) -> int:
        return sum(s.count for s in self.strata)


def _fail(key: str, message: str) -> SuiteFileError:
    return SuiteFileError(f"{key}: {message}")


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


def parse(text: str, source: str = "<suite>") -> Suite:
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
    seeds = _table(data, "seeds", ("first", "max"))
    first = _int(seeds, "first", "seeds", 0, 2**31 - 1)
    max_seeds = _int(seeds, "max", "seeds", 1, 10_000_000)
    stats = _table(data, "statistics", ("preset", "ring_points", "ring_radius"))
    preset = stats.get("preset")
    if preset not in ("quick", "paper"):
        raise _fail("statistics.preset", f"must be 'quick' or 'paper', got {preset!r}")
    ring_points = _int(stats, "ring_points", "statistics", 4, 100_000)
    ring_radius = _number(stats, "ring_radius", "statistics", 0.05, 1.0)
    rules = _table(data, "rules", ("initial_view_pickable", "min_oracle_pickable"))
    pickable = rules.get("initial_view_pickable")
    if not isinstance(pickable, bool):
        raise _fail("rules.initial_view_pickable", f"must be true or false, got {pickable!r}")
    min_picks = _int(rules, "min_oracle_pickable", "rules", 1, 100_000)
    body = data.get("strata")
    if not isinstance(body, list) or not body:
        raise _fail("strata", "must be a list of tables {name, lo, hi, count}")
    strata = []
    for i, s in enumerate(body):
        where = f"strata[{i}]"
        if not isinstance(s, dict) or set(s) != {"name", "lo", "hi", "count"}:
            raise _fail(where, "must be a table with exactly name, lo, hi, count")
        if not isinstance(s["name"], str):
            raise _fail(f"{where}.name", f"must be a string, got {s['name']!r}")
        lo, hi = _number(s, "lo", where, 0.0, 1.0), _number(s, "hi", where, 0.0, 1.0)
        if not lo < hi:
            raise _fail(f"{where}.hi", f"must be > lo ({lo}), got {hi}")
        if strata and lo < strata[-1].hi:
            raise _fail(f"{where}.lo", f"overlaps the previous stratum (ends at {strata[-1].hi})")
        strata.append(Stratum(s["name"], lo, hi, _int(s, "count", where, 1, 100_000)))
    return Suite(
        name=name,
        version=version,
        description=str(data.get("description", "")),
        generator="canopy",
        generator_version=gen["version"],
        canopy_overrides=overrides,
        first_seed=first,
        max_seeds=max_seeds,
        preset=preset,
        ring_points=ring_points,
        ring_radius=ring_radius,
        initial_view_pickable=pickable,
        min_oracle_pickable=min_picks,
        strata=tuple(strata),
        text_sha256=hashlib.sha256(text.encode()).hexdigest(),
    )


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


def suite_path(name: str, suites_dir: pathlib.Path = SUITES_DIR) -> pathlib.Path:
    return pathlib.Path(suites_dir) / f"{name}.toml"


def load(name_or_path: str | pathlib.Path, suites_dir: pathlib.Path = SUITES_DIR):
    """(Suite, text) from a suite name (``suites/<name>.toml``) or a path to a .toml."""
    path = pathlib.Path(name_or_path)
    if path.suffix != ".toml":
        path = suite_path(str(name_or_path), suites_dir)
    if not path.is_file():
        raise SuiteFileError(f"{path}: no such suite file")
    text = path.read_text()
    return parse(text, str(path)), text


# ---------------------------------------------------------------- selection


def rule_failure(stats: dict, suite: Suite) -> str | None:
    """Why a scene fails the suite's rules (None: it passes)."""
    if not suite.initial_view_pickable and stats["pickable"]:
        return "initial view pickable"
    picks = stats.get("oracle_pickable_views")
    if picks is not None and picks < suite.min_oracle_pickable:
        return f"{picks} pickable reachable ring points (< {suite.min_oracle_pickable})"
    return None


def stratum_of(fraction: float, suite: Suite) -> Stratum | None:
    return next((s for s in suite.strata if s.holds(fraction)), None)


def decide(stats: dict, suite: Suite, counts: dict[str, int]) -> tuple[str | None, str | None]:
    """(stratum name, None) for a kept scene, (None, reason) for a skipped one."""
    reason = rule_failure(stats, suite)
    if reason is not None:
        return None, reason
    fraction = float(stats["oracle_pickable_fraction"])
    stratum = stratum_of(fraction, suite)
    if stratum is None:
        return None, f"oracle pickable fraction {fraction:.3f} in no stratum"
    if counts.get(stratum.name, 0) >= stratum.count:
        return None, f"stratum {stratum.name} full"
    return stratum.name, None


def select(
    suite: Suite,
    stats_of: Callable[[int], dict],
    done: list[dict] | None = None,
    on_record: Callable[[dict], None] | None = None,
    should_stop: Callable[[], bool] | None = None,
) -> list[dict]:
    """Draw seeds in order from ``suite.first_seed``; each goes to its stratum until that is
    full. Returns one record per drawn seed ({seed, kept, stratum | reason, stats, index}),
    ``done`` (earlier records, resumed) first. ``stats_of(seed)`` returns the scene's
    statistics (``oracle_*`` absent where the initial view already failed)."""
    records = list(done or [])
    counts: dict[str, int] = {}
    for r in records:
        if r["kept"]:
            counts[r["stratum"]] = counts.get(r["stratum"], 0) + 1
    kept = sum(counts.values())
    next_seed = records[-1]["seed"] + 1 if records else suite.first_seed
    for seed in range(next_seed, suite.first_seed + suite.max_seeds):
        if kept >= suite.total or (should_stop is not None and should_stop()):
            break
        stats = stats_of(seed)
        stratum, reason = decide(stats, suite, counts)
        record = {"seed": seed, "kept": stratum is not None, "stats": stats}
        if stratum is not None:
            counts[stratum] = counts.get(stratum, 0) + 1
            record.update(stratum=stratum, index=kept)
            kept += 1
        else:
            record["reason"] = reason
        records.append(record)
        if on_record is not None:
            on_record(record)
    return records


def is_complete(suite: Suite, records: list[dict]) -> bool:
    return sum(r["kept"] for r in records) >= suite.total


# ---------------------------------------------------------------- generation


def scene_name(suite: Suite, index: int) -> str:
    return f"{suite.name}-{index:03d}"


def scene_xml(suite: Suite, seed: int, name: str) -> str:
    return layout_to_mjcf(canopy.generate_canopy(seed, suite.canopy_config).layout, name=name)


def culled_min_capacity(suite: Suite) -> int:
    """On a GPU every culled scene is padded to the canopy's whole capacity: one shape,
    one compile (a geom more costs a GPU little; a compile costs ~a minute). On a CPU the
    culled scenes keep their own size (the renderer's cost is geoms x pixels there).
    Padding changes no statistic (padded geoms are NO_GEOM)."""
    if jax.default_backend() == "cpu":
        return 0
    step = canopy_stats.CAPACITY_STEP
    return -(-suite.canopy_config.capacity // step) * step


def scene_statistics(suite: Suite, seed: int, arm) -> dict:
    """One candidate's statistics: the initial view first (cheap); the culled ring oracle
    only where the initial view passes, with the best oracle view's pose."""
    loaded = load_scene_xml(scene_xml(suite, seed, f"seed{seed}"), f"seed{seed}")
    static, params = canopy_stats.shared_preset(suite.preset, ring_points=suite.ring_points)
    pad = culled_min_capacity(suite)
    initial = canopy_stats.initial_view_stats(loaded.scene, static, params, pad)
    if rule_failure(initial, suite) is not None:
        return {"preset": suite.preset, **initial}
    results: list = []
    stats = canopy_stats.canopy_scene_stats(
        loaded, suite.preset, arm, suite.ring_points, suite.ring_radius, results, pad
    )
    stats.pop("scene")
    result = results[0]
    best = result.best
    if best >= 0:
        stats["oracle_best_position"] = [round(float(v), 6) for v in result.position[best]]
        quat = np.asarray(geometry.mat_to_quat(result.rotation[best]))
        stats["oracle_best_quat"] = [round(float(v), 6) for v in quat]
    return stats


def _read_progress(path: pathlib.Path, suite: Suite) -> list[dict]:
    if not path.is_file():
        return []
    lines = [json.loads(line) for line in path.read_text().splitlines() if line.strip()]
    if lines and lines[0].get("suite_sha256") != suite.text_sha256:
        raise SuiteFileError(
            f"{path}: written for another version of the suite file (delete the folder "
            "or make a new suite version)"
        )
    return lines[1:]


def build_suite(
    suite: Suite,
    text: str,
    out_dir: pathlib.Path,
    command: str,
    log: Callable[[str], None] = print,
    budget_s: float | None = None,
    stats_of: Callable[[int], dict] | None = None,
) -> dict:
    """Generate and select ``suite`` into ``out_dir/<name>/``; resumable from progress.jsonl.

    Returns {"complete": bool, "kept": n, "drawn": n, "folder": path}; the manifest is
    written once every stratum is full (or the seed range is spent)."""
    folder = pathlib.Path(out_dir) / suite.name
    folder.mkdir(parents=True, exist_ok=True)
    if (folder / MANIFEST_FILE).is_file():
        manifest = json.loads((folder / MANIFEST_FILE).read_text())
        if manifest.get("suite_sha256") != suite.text_sha256:
            raise SuiteFileError(
                f"{folder}: a frozen suite built from another suite file; make a new version"
            )
        return {"complete": True, "kept": len(manifest["scenes"]), "drawn": None, "folder": folder}
    progress_path = folder / PROGRESS_FILE
    done = _read_progress(progress_path, suite)
    if not progress_path.is_file():
        header = {"suite": suite.name, "suite_sha256": suite.text_sha256}
        progress_path.write_text(json.dumps(header) + "\n")
    t0 = time.perf_counter()
    started = time.strftime("%Y-%m-%dT%H:%M:%SZ", time.gmtime())
    # The statistics are float32 renders: a resumed build names each session's device and
    # code (as they were when it started) so a scene decided elsewhere can be told apart.
    code_and_device = {"device": jax.devices()[0].device_kind, "git_commit": io.git_commit()}
    if stats_of is None:
        arm = arm_mod.load_arm()  # every canopy has its arm base at the origin

        def stats_of(seed: int) -> dict:
            return scene_statistics(suite, seed, arm)

    last, drawn = t0, 0  # the previous record's time; seeds decided in this session

    def on_record(record: dict) -> None:
        nonlocal last, drawn
        now = time.perf_counter()
        took, last = now - last, now
        if record["kept"]:
            name = scene_name(suite, record["index"])
            xml = scene_xml(suite, record["seed"], name)
            io.atomic_write_text(folder / f"{name}.xml", xml)
            record["file"] = f"{name}.xml"
            record["sha256"] = hashlib.sha256(xml.encode()).hexdigest()
            what = f"kept as {name} ({record['stratum']})"
        else:
            what = f"skipped: {record['reason']}"
        frac = record["stats"].get("oracle_pickable_fraction")
        log(
            f"seed {record['seed']}: "
            + (f"oracle pickable fraction {frac:.3f}; " if frac is not None else "")
            + what
            + f" ({took:.1f} s)"
        )
        with progress_path.open("a") as f:
            f.write(json.dumps(record) + "\n")
        drawn += 1  # once its record is on disk

    stop = None if budget_s is None else (lambda: time.perf_counter() - t0 > budget_s)
    try:
        records = select(suite, stats_of, done, on_record, stop)
    finally:  # an interrupted session (Ctrl-C) is recorded too
        session = {
            "started": started,
            "ended": time.strftime("%Y-%m-%dT%H:%M:%SZ", time.gmtime()),
            "wall_s": round(time.perf_counter() - t0, 1),
            "seeds_drawn": drawn,
            "command": command,
            **code_and_device,
        }
        with (folder / "sessions.jsonl").open("a") as f:
            f.write(json.dumps(session) + "\n")
    kept = sum(r["kept"] for r in records)
    spent = bool(records) and records[-1]["seed"] >= suite.first_seed + suite.max_seeds - 1
    complete = is_complete(suite, records)
    if complete or spent:
        write_manifest(suite, folder, records, command, complete)
    return {"complete": complete, "kept": kept, "drawn": len(records), "folder": folder}


def write_manifest(suite: Suite, folder: pathlib.Path, records, command: str, complete: bool):
    sessions = [
        json.loads(line)
        for line in (folder / "sessions.jsonl").read_text().splitlines()
        if line.strip()
    ]
    scenes = []
    for r in records:
        if not r["kept"]:
            continue
        st = r["stats"]
        scenes.append(
            {
                "file": r["file"],
                "name": r["file"].removesuffix(".xml"),
                "seed": r["seed"],
                "sha256": r["sha256"],
                "stratum": r["stratum"],
                "initial_view": {
                    k: st[k]
                    for k in ("visible_fraction", "unoccluded_rate", "s_dis", "s_pick", "pickable")
                },
                "oracle_reachable_views": st["oracle_reachable_views"],
                "oracle_pickable_views": st["oracle_pickable_views"],
                "oracle_pickable_fraction": st["oracle_pickable_fraction"],
                "oracle_best": {
                    "theta_deg": st["oracle_best_theta_deg"],
                    "s_pick": st["oracle_best_s_pick"],
                    "position": st.get("oracle_best_position"),
                    "quat": st.get("oracle_best_quat"),
                },
            }
        )
    skipped = [{"seed": r["seed"], "reason": r["reason"]} for r in records if not r["kept"]]
    manifest = io.manifest(
        command,
        suite=suite.name,
        version=suite.version,
        suite_file=f"{suite.name}.toml",
        suite_sha256=suite.text_sha256,
        generator=suite.generator,
        generator_version=suite.generator_version,
        canopy_config=dataclasses.asdict(suite.canopy_config),
        preset=suite.preset,
        ring_points=suite.ring_points,
        ring_radius=suite.ring_radius,
        complete=complete,
        strata={s.name: {"lo": s.lo, "hi": s.hi, "count": s.count} for s in suite.strata},
        scenes=scenes,
        skipped=skipped,
        seeds_drawn=len(records),
        sessions=sessions,
        generation_wall_s=round(sum(s["wall_s"] for s in sessions), 1),
    )
    io.write_json(folder / MANIFEST_FILE, manifest)
    return manifest


def read_manifest(name: str, suites_dir: pathlib.Path = SUITES_DIR) -> tuple[pathlib.Path, dict]:
    """(folder, manifest) of a built suite, every scene file present and unchanged; one
    line naming what is wrong otherwise."""
    folder = pathlib.Path(suites_dir) / name
    path = folder / MANIFEST_FILE
    if not suite_path(name, suites_dir).is_file():
        raise SuiteFileError(f"--suite: no suite file {suite_path(name, suites_dir)}")
    if not path.is_file():
        raise SuiteFileError(
            f"--suite {name}: not built yet ({path} missing; run `gsnbv build-suite {name}`)"
        )
    manifest = json.loads(path.read_text())
    for entry in manifest["scenes"]:
        scene_file = folder / entry["file"]
        if not scene_file.is_file():
            raise SuiteFileError(f"--suite {name}: scene file {scene_file} missing")
        if io.sha256_file(scene_file) != entry["sha256"]:
            raise SuiteFileError(f"--suite {name}: {scene_file} differs from its manifest sha256")
    return folder, manifest


def study_scenes(name: str, n_scenes: int | None = None, suites_dir: pathlib.Path = SUITES_DIR):
    """What a study on a built suite runs: (files, oracle s_pick, strata, strata order) of
    the first ``n_scenes`` scenes in manifest order (all of them for None); checked first
    (``read_manifest``), so a bad name or a missing file is one line before any compile."""
    folder, manifest = read_manifest(name, suites_dir)
    suite_obj, _ = load(name, suites_dir)
    if manifest.get("suite_sha256") != suite_obj.text_sha256:
        raise SuiteFileError(
            f"--suite {name}: {suite_path(name, suites_dir)} changed since the suite was built "
            "(a changed suite is a new version)"
        )
    entries = manifest["scenes"]
    if n_scenes is not None:
        if not 1 <= n_scenes <= len(entries):
            raise SuiteFileError(f"--scenes must be in [1, {len(entries)}], got {n_scenes}")
        entries = entries[:n_scenes]
    files = tuple(str(folder / e["file"]) for e in entries)
    best = tuple(_none_or_float(e["oracle_best"]["s_pick"]) for e in entries)
    strata = tuple(e["stratum"] for e in entries)
    return files, best, strata, tuple(s.name for s in suite_obj.strata)


def _none_or_float(value) -> float | None:
    return None if value is None or (isinstance(value, float) and math.isnan(value)) else value
