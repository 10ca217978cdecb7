"""Frozen scene suites: seeded canopies chosen by scene statistics into difficulty strata.

A suite file (``suites/<name>.toml``, data only) names the generator and its version,
the seed range, the preset and ring the statistics are computed at, and the rules.
``build_suite`` draws seeds in order, computes each candidate's statistics with
``canopy_stats`` (initial view, culled ring oracle), applies the rules and puts the
scene in its stratum until that stratum is full; it writes ``<out>/<name>/`` (one MJCF
per kept scene, ``manifest.json``). The suite file and the built suite's files are read
and checked by ``parse`` (curation's one parser). Scene statistics decide, never a
planner: this module imports none (an import-linter contract in pyproject.toml). A
frozen suite is never edited; a changed suite file is a new version (docs/suites.md).
"""

from __future__ import annotations

import dataclasses
import functools
import hashlib
import json
import math
import pathlib
import time
from collections.abc import Callable
from typing import NamedTuple

import jax

from gsnbv_jax import backend
from gsnbv_jax.curation import canopy_stats, parse
from gsnbv_jax.files import output
from gsnbv_jax.sim import canopy
from gsnbv_jax.sim.arm import load_arm
from gsnbv_jax.sim.builder import layout_to_mjcf
from gsnbv_jax.sim.scene import load_scene_xml

# The suites that come with the package: a checkout's top-level suites/ (beside
# gsnbv_jax/). A name is looked up in --suites-dir first, then there, so that
# `gsnbv bench --suite hard-v2` works from any working directory.
PACKAGE_SUITES = pathlib.Path(__file__).resolve().parents[2] / "suites"
SUITES_DIR = PACKAGE_SUITES if PACKAGE_SUITES.is_dir() else pathlib.Path("suites")
PROGRESS_FILE = "progress.jsonl"  # one record per drawn seed, appended as it is decided
MANIFEST_FILE = "manifest.json"


def suite_path(name: str, suites_dir: pathlib.Path = SUITES_DIR) -> pathlib.Path:
    return pathlib.Path(suites_dir) / f"{name}.toml"


def suites_home(name: str, suites_dir: pathlib.Path = SUITES_DIR) -> pathlib.Path:
    """Where suite ``name`` lives: ``suites_dir`` if it has the suite's file, else the
    package's suites if they do, else ``suites_dir`` (whose absence the error names)."""
    for home in (pathlib.Path(suites_dir), PACKAGE_SUITES):
        if suite_path(name, home).is_file():
            return home
    return pathlib.Path(suites_dir)


def load(name_or_path: str | pathlib.Path, suites_dir: pathlib.Path = SUITES_DIR):
    """(Suite, text) from a suite name (``suites/<name>.toml``) or a path to a .toml."""
    path = pathlib.Path(name_or_path)
    if path.suffix != ".toml":
        path = suite_path(str(name_or_path), suites_home(str(name_or_path), suites_dir))
    return parse.read_suite(path)


# ---------------------------------------------------------------- selection


def initial_at(stats: dict, preset: str, suite: parse.Suite) -> dict | None:
    """The initial view's statistics at ``preset`` (the strata's preset: the flat keys)."""
    return stats if preset == suite.preset else stats.get(f"initial_{preset}")


def rule_failure(stats: dict, suite: parse.Suite) -> str | None:
    """Why a scene fails the suite's rules (None: it passes)."""
    if not suite.initial_view_pickable and stats["pickable"]:
        return "initial view pickable"
    margin = suite.max_initial_s_pick
    for preset in suite.initial_presets if margin is not None else ():
        initial = initial_at(stats, preset, suite)
        if initial is not None and initial["s_pick"] > margin:
            return f"initial s_pick {initial['s_pick']:.3f} > {margin} at {preset}"
    picks = stats.get("oracle_pickable_views")
    if picks is not None and picks < suite.min_oracle_pickable:
        return f"{picks} pickable reachable ring points (< {suite.min_oracle_pickable})"
    return None


def stratum_of(fraction: float, suite: parse.Suite, track: str = "") -> parse.Stratum | None:
    return next((s for s in suite.strata if s.track == track and s.holds(fraction)), None)


def track_full(track: str, suite: parse.Suite, counts: dict) -> bool:
    strata = [s for s in suite.strata if s.track == track]
    return all(counts.get(s.key, 0) >= s.count for s in strata)


def decide(
    stats: dict, suite: parse.Suite, counts: dict
) -> tuple[parse.Stratum | None, str | None]:
    """(stratum, None) for a kept scene, (None, reason) for a skipped one. ``counts`` holds
    the kept scenes by (track, stratum name)."""
    reason = rule_failure(stats, suite)
    if reason is not None:
        return None, reason
    track = stats.get("track", "")
    if track_full(track, suite, counts):
        return None, f"track {track} full"
    fraction = float(stats["oracle_pickable_fraction"])
    stratum = stratum_of(fraction, suite, track)
    if stratum is None:
        return None, f"oracle pickable fraction {fraction:.3f} in no stratum"
    if counts.get(stratum.key, 0) >= stratum.count:
        return None, f"stratum {stratum.name} full"
    return stratum, None


def kept_counts(records: list[dict]) -> dict[tuple[str, str], int]:
    counts: dict[tuple[str, str], int] = {}
    for r in records:
        if r["kept"]:
            key = (r.get("track", ""), r["stratum"])
            counts[key] = counts.get(key, 0) + 1
    return counts


def select(
    suite: parse.Suite,
    stats_of: Callable[[int], dict],
    done: list[dict] | None = None,
    on_record: Callable[[dict], None] | None = None,
    should_stop: Callable[[], bool] | None = None,
    counts: dict | None = None,
) -> list[dict]:
    """Draw seeds in order from ``suite.first_seed``; each goes to its stratum until that is
    full. Returns one record per drawn seed ({seed, kept, [track], stratum | reason,
    stats, index}), ``done`` (earlier records, resumed) first. ``stats_of(seed)`` returns
    the scene's statistics (``oracle_*`` absent where the initial view already failed or
    the scene's track is full). ``counts`` (a dict, filled here) lets ``stats_of`` see
    which tracks are full."""
    records = list(done or [])
    counts = counts if counts is not None else {}
    counts.clear()
    counts.update(kept_counts(records))
    kept = sum(counts.values())
    next_seed = records[-1]["seed"] + 1 if records else suite.first_seed
    for seed in range(next_seed, suite.first_seed + suite.max_seeds):
        if kept >= suite.total or (should_stop is not None and should_stop()):
            break
        stats = stats_of(seed)
        stratum, reason = decide(stats, suite, counts)
        record = {"seed": seed, "kept": stratum is not None, "stats": stats}
        if stratum is not None:
            counts[stratum.key] = counts.get(stratum.key, 0) + 1
            if stratum.track:
                record["track"] = stratum.track
            record.update(stratum=stratum.name, index=kept)
            kept += 1
        else:
            record["reason"] = reason
        records.append(record)
        if on_record is not None:
            on_record(record)
    return records


def is_complete(suite: parse.Suite, records: list[dict]) -> bool:
    return sum(r["kept"] for r in records) >= suite.total


# ---------------------------------------------------------------- generation


def scene_name(suite: parse.Suite, index: int) -> str:
    return f"{suite.name}-{index:03d}"


def scene_xml(suite: parse.Suite, seed: int, name: str) -> str:
    return layout_to_mjcf(canopy.generate_canopy(seed, suite.canopy_config).layout, name=name)


def culled_min_capacity(suite: parse.Suite) -> int:
    """On a GPU every culled scene is padded to the canopy's whole capacity: one shape,
    one compile (a geom more costs a GPU little; a compile costs ~a minute). On a CPU the
    culled scenes keep their own size (the renderer's cost is geoms x pixels there).
    Padding changes no statistic (padded geoms are NO_GEOM)."""
    if backend.on_cpu():
        return 0
    step = canopy_stats.CAPACITY_STEP
    return -(-suite.canopy_config.capacity // step) * step


def scene_statistics(suite: parse.Suite, seed: int, arm, counts: dict | None = None) -> dict:
    """One candidate's statistics: the initial view at each of the suite's initial presets
    first (cheap), then its track; the culled ring oracle at the strata's preset only
    where the initial view passes and its track still has room (``counts``: kept scenes
    by (track, stratum)), with the best oracle view's pose."""
    loaded = load_scene_xml(scene_xml(suite, seed, f"seed{seed}"), f"seed{seed}")
    pad = culled_min_capacity(suite)
    stats: dict = {"preset": suite.preset}
    for preset in suite.initial_presets or (suite.preset,):
        static, params = canopy_stats.shared_preset(preset)
        initial = canopy_stats.initial_view_stats(loaded.scene, static, params, pad)
        if preset == suite.preset:
            stats.update(initial)
        else:
            stats[f"initial_{preset}"] = initial
        if rule_failure(stats, suite) is not None:
            return stats
    if suite.tracks[0].name:
        stats["track"] = suite.track_of(initial_at(stats, suite.track_preset, suite)).name
    if counts is not None and track_full(stats.get("track", ""), suite, counts):
        return stats
    static, params = canopy_stats.shared_preset(suite.preset)
    result = canopy_stats.culled_ring_oracle(loaded.scene, arm, static, params, suite.ring, pad)
    stats.update(canopy_stats.oracle_summary(result, with_pose=True))
    return stats


def study_oracle(suite: parse.Suite, seed: int, arm) -> dict:
    """A kept scene's ring oracle at the study's preset (``statistics.study_preset``): the
    oracle that regret is measured against at the study's fidelity. Selection never
    reads it."""
    loaded = load_scene_xml(scene_xml(suite, seed, f"seed{seed}"), f"seed{seed}")
    static, params = canopy_stats.shared_preset(suite.study_preset)
    result = canopy_stats.culled_ring_oracle(
        loaded.scene, arm, static, params, suite.ring, culled_min_capacity(suite)
    )
    return {"preset": suite.study_preset, **canopy_stats.oracle_summary(result, with_pose=True)}


def _frozen_build(suite: parse.Suite, folder: pathlib.Path) -> dict | None:
    """A suite whose manifest is written is frozen: build_suite's result for it (after
    checking it was built from this suite file), or None where it is still to build."""
    if not (folder / MANIFEST_FILE).is_file():
        return None
    manifest = parse.read_built_manifest(folder / MANIFEST_FILE, suite.name)
    if manifest.get("suite_sha256") != suite.text_sha256:
        raise parse.SuiteFileError(
            f"{folder}: a frozen suite built from another suite file; make a new version"
        )
    return {"complete": True, "kept": len(manifest["scenes"]), "drawn": None, "folder": folder}


def _open_progress(progress_path: pathlib.Path, suite: parse.Suite) -> list[dict]:
    """The records of the seeds decided so far; a new progress file gets its header."""
    done = parse.read_progress(progress_path, suite)
    if not progress_path.is_file():
        header = {"suite": suite.name, "suite_sha256": suite.text_sha256}
        progress_path.write_text(json.dumps(header) + "\n")
    return done


def _write_kept_scene(suite: parse.Suite, folder: pathlib.Path, record: dict, oracle_of) -> str:
    """A kept seed's scene file (and its study oracle, with ``oracle_of``), named in its
    record; the log's words for it."""
    if oracle_of is not None:
        record["stats"]["study_oracle"] = oracle_of(record["seed"])
    name = scene_name(suite, record["index"])
    xml = scene_xml(suite, record["seed"], name)
    output.atomic_write_text(folder / f"{name}.xml", xml)
    record["file"] = f"{name}.xml"
    record["sha256"] = hashlib.sha256(xml.encode()).hexdigest()
    return f"kept as {name} ({record['stratum']})"


class _Recorder:
    """build_suite's ``on_record``: a decided seed's scene file (kept), its log line and its
    line in progress.jsonl; ``drawn`` counts the seeds decided in this session."""

    def __init__(self, suite: parse.Suite, folder: pathlib.Path, oracle_of, log, t0: float):
        self.suite, self.folder, self.oracle_of, self.log = suite, folder, oracle_of, log
        self.last, self.drawn = t0, 0  # the previous record's time; seeds decided here

    def __call__(self, record: dict) -> None:
        now = time.perf_counter()
        took, self.last = now - self.last, now
        if record["kept"]:
            what = _write_kept_scene(self.suite, self.folder, record, self.oracle_of)
        else:
            what = f"skipped: {record['reason']}"
        frac = record["stats"].get("oracle_pickable_fraction")
        self.log(
            f"seed {record['seed']}: "
            + (f"oracle pickable fraction {frac:.3f}; " if frac is not None else "")
            + what
            + f" ({took:.1f} s)"
        )
        with (self.folder / PROGRESS_FILE).open("a") as f:
            f.write(json.dumps(record) + "\n")
        self.drawn += 1  # once its record is on disk


def _append_session(
    folder: pathlib.Path, started: str, t0: float, drawn: int, command: str, code_and_device: dict
) -> None:
    """One line of sessions.jsonl for this build session (an interrupted one too)."""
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


def build_suite(
    suite: parse.Suite,
    text: str,
    out_dir: pathlib.Path,
    command: str,
    log: Callable[[str], None] = print,
    budget_s: float | None = None,
    stats_of: Callable[[int], dict] | None = None,
    oracle_of: Callable[[int], dict] | None = None,
) -> dict:
    """Generate and select ``suite`` into ``out_dir/<name>/``; resumable from progress.jsonl.

    Returns {"complete": bool, "kept": n, "drawn": n, "folder": path}; the manifest is
    written once every stratum is full (or the seed range is spent)."""
    folder = pathlib.Path(out_dir) / suite.name
    folder.mkdir(parents=True, exist_ok=True)
    frozen = _frozen_build(suite, folder)
    if frozen is not None:
        return frozen
    done = _open_progress(folder / PROGRESS_FILE, suite)
    t0 = time.perf_counter()
    started = time.strftime("%Y-%m-%dT%H:%M:%SZ", time.gmtime())
    # The statistics are float32 renders: a resumed build names each session's device and
    # code (as they were when it started) so a scene decided elsewhere can be told apart.
    code_and_device = {"device": jax.devices()[0].device_kind, "git_commit": output.git_commit()}
    counts: dict = {}  # kept scenes by (track, stratum), kept current by select
    arm = load_arm()  # every canopy has its arm base at the origin
    if stats_of is None:
        stats_of = functools.partial(scene_statistics, suite, arm=arm, counts=counts)
    if oracle_of is None and suite.study_preset not in (None, suite.preset):
        oracle_of = functools.partial(study_oracle, suite, arm=arm)
    recorder = _Recorder(suite, folder, oracle_of, log, t0)
    stop = None if budget_s is None else (lambda: time.perf_counter() - t0 > budget_s)
    try:
        records = select(suite, stats_of, done, recorder, stop, counts)
    finally:  # an interrupted session (Ctrl-C) is recorded too
        _append_session(folder, started, t0, recorder.drawn, command, code_and_device)
    kept = sum(r["kept"] for r in records)
    spent = bool(records) and records[-1]["seed"] >= suite.first_seed + suite.max_seeds - 1
    complete = is_complete(suite, records)
    if complete or spent:
        write_manifest(folder, command, manifest_record(suite, folder, records, complete))
    return {"complete": complete, "kept": kept, "drawn": len(records), "folder": folder}


@dataclasses.dataclass(frozen=True)
class SuiteManifest:
    """What a built suite's manifest.json records after the command and the environment,
    field by field in the file's order (``write_manifest``; ``parse`` reads it back)."""

    suite: str
    version: int
    suite_file: str
    suite_sha256: str
    generator: str
    generator_version: str
    canopy_config: dict
    preset: str
    ring_points: int
    ring_radius: float
    complete: bool
    strata: dict | None  # a suite without tracks: its strata; else None
    tracks: dict | None  # a suite with tracks: each track's rules and strata; else None
    initial_presets: list
    study_preset: str | None
    max_initial_s_pick: float | None
    prior: dict
    scenes: list
    skipped: list
    seeds_drawn: int
    sessions: list
    generation_wall_s: float

    def fields(self) -> dict:
        return {f.name: getattr(self, f.name) for f in dataclasses.fields(self)}


def _scene_entry(suite: parse.Suite, r: dict) -> dict:
    """A kept scene's manifest entry, from its progress record."""
    st = r["stats"]
    entry = {
        "file": r["file"],
        "name": r["file"].removesuffix(".xml"),
        "seed": r["seed"],
        "sha256": r["sha256"],
        **({"track": r["track"]} if "track" in r else {}),
        "stratum": r["stratum"],
        "initial_view": _initial_entry(st),
        "oracle_reachable_views": st["oracle_reachable_views"],
        "oracle_pickable_views": st["oracle_pickable_views"],
        "oracle_pickable_fraction": st["oracle_pickable_fraction"],
        "oracle_best": _best_entry(st),
    }
    for preset in suite.initial_presets[1:]:
        entry[f"initial_view_{preset}"] = _initial_entry(st[f"initial_{preset}"])
    if "study_oracle" in st:
        so = st["study_oracle"]
        entry["study_oracle"] = {
            "preset": so["preset"],
            "oracle_reachable_views": so["oracle_reachable_views"],
            "oracle_pickable_views": so["oracle_pickable_views"],
            "oracle_pickable_fraction": so["oracle_pickable_fraction"],
            "oracle_best": _best_entry(so),
        }
    return entry


def _strata_entry(strata) -> dict:
    return {s.name: {"lo": s.lo, "hi": s.hi, "count": s.count} for s in strata}


def _tracks_entry(suite: parse.Suite) -> dict:
    return {
        t.name: {
            "min_s_dis": t.min_s_dis,
            "min_visible_fraction": t.min_visible_fraction,
            "strata": _strata_entry(t.strata),
        }
        for t in suite.tracks
    }


def manifest_record(
    suite: parse.Suite, folder: pathlib.Path, records: list[dict], complete: bool
) -> SuiteManifest:
    """The built suite's manifest record: the suite file's settings, the kept scenes and
    the skipped seeds (``records``), and the sessions of sessions.jsonl."""
    sessions = parse.read_sessions(folder / "sessions.jsonl")
    tracked = bool(suite.tracks[0].name)
    return SuiteManifest(
        suite=suite.name,
        version=suite.version,
        suite_file=f"{suite.name}.toml",
        suite_sha256=suite.text_sha256,
        generator=suite.generator,
        generator_version=suite.generator_version,
        canopy_config=dataclasses.asdict(suite.canopy_config),
        preset=suite.preset,
        ring_points=suite.ring.points,
        ring_radius=suite.ring.radius_m,
        complete=complete,
        strata=_strata_entry(suite.strata) if not tracked else None,
        tracks=_tracks_entry(suite) if tracked else None,
        initial_presets=list(suite.initial_presets),
        study_preset=suite.study_preset,
        max_initial_s_pick=suite.max_initial_s_pick,
        prior=dict(suite.prior),
        scenes=[_scene_entry(suite, r) for r in records if r["kept"]],
        skipped=[{"seed": r["seed"], "reason": r["reason"]} for r in records if not r["kept"]],
        seeds_drawn=len(records),
        sessions=sessions,
        generation_wall_s=round(sum(s["wall_s"] for s in sessions), 1),
    )


def write_manifest(folder: pathlib.Path, command: str, record: SuiteManifest) -> dict:
    """The built suite's manifest.json: the command, the environment, then ``record``."""
    manifest = output.manifest(command, **record.fields())
    output.write_json(folder / MANIFEST_FILE, manifest)
    return manifest


def _initial_entry(st: dict) -> dict:
    keys = ("visible_fraction", "unoccluded_rate", "s_dis", "s_pick", "pickable")
    return {k: st[k] for k in keys}


def _best_entry(st: dict) -> dict:
    return {
        "theta_deg": st["oracle_best_theta_deg"],
        "s_pick": st["oracle_best_s_pick"],
        "position": st.get("oracle_best_position"),
        "quat": st.get("oracle_best_quat"),
    }


def read_manifest(name: str, suites_dir: pathlib.Path = SUITES_DIR) -> tuple[pathlib.Path, dict]:
    """(folder, manifest) of a built suite, every scene file present and unchanged; one
    line naming what is wrong otherwise."""
    suites_dir = suites_home(name, suites_dir)
    folder = pathlib.Path(suites_dir) / name
    path = folder / MANIFEST_FILE
    if not suite_path(name, suites_dir).is_file():
        raise parse.SuiteFileError(f"--suite: no suite file {suite_path(name, suites_dir)}")
    if not path.is_file():
        raise parse.SuiteFileError(
            f"--suite {name}: not built yet ({path} missing; run `gsnbv build-suite {name}`)"
        )
    manifest = parse.read_built_manifest(path, name)
    for entry in manifest["scenes"]:
        scene_file = folder / entry["file"]
        if not scene_file.is_file():
            raise parse.SuiteFileError(f"--suite {name}: scene file {scene_file} missing")
        if output.sha256_file(scene_file) != entry["sha256"]:
            raise parse.SuiteFileError(
                f"--suite {name}: {scene_file} differs from its manifest sha256"
            )
    return folder, manifest


class SuiteStudy(NamedTuple):
    """What a study on a built suite runs, aligned with ``files``."""

    files: tuple[str, ...]
    oracle_s_pick: tuple[float | None, ...]  # the best oracle view's, at ``oracle_preset``
    strata: tuple[str, ...]
    strata_order: tuple[str, ...]  # the suite's strata, in file order, names once each
    tracks: tuple[str, ...]  # each scene's track ("" for a suite without tracks)
    track_order: tuple[str, ...]
    params: dict[str, float]  # the shared knobs the suite sets ([prior])
    oracle_preset: str  # the preset the oracle s_pick was computed at


def suite_study(
    name: str,
    n_scenes: int | None = None,
    suites_dir: pathlib.Path = SUITES_DIR,
    preset: str | None = None,
    track: str | None = None,
) -> SuiteStudy:
    """The first ``n_scenes`` scenes of a built suite in manifest order (all for None),
    of one ``track`` if given, with the oracle at ``preset`` where the suite stores one
    there (``statistics.study_preset``); checked first (``read_manifest``), so a bad name
    or a missing file is one line before any compile."""
    suites_dir = suites_home(name, suites_dir)
    folder, manifest = read_manifest(name, suites_dir)
    suite_obj, _ = load(name, suites_dir)
    if manifest.get("suite_sha256") != suite_obj.text_sha256:
        raise parse.SuiteFileError(
            f"--suite {name}: {suite_path(name, suites_dir)} changed since the suite was built "
            "(a changed suite is a new version)"
        )
    entries = manifest["scenes"]
    names = [t.name for t in suite_obj.tracks]
    if track is not None:
        if track not in names or not track:
            raise parse.SuiteFileError(f"--track must be one of {', '.join(names)}, got {track!r}")
        entries = [e for e in entries if e.get("track") == track]
    if n_scenes is not None:
        if not 1 <= n_scenes <= len(entries):
            raise parse.SuiteFileError(f"--scenes must be in [1, {len(entries)}], got {n_scenes}")
        entries = entries[:n_scenes]
    studied = [e.get("study_oracle") for e in entries]
    at_study = preset is not None and all(o and o["preset"] == preset for o in studied)
    best = [
        o["oracle_best"] if at_study else e["oracle_best"]
        for e, o in zip(entries, studied, strict=True)
    ]
    strata = tuple(e["stratum"] for e in entries)
    return SuiteStudy(
        files=tuple(str(folder / e["file"]) for e in entries),
        oracle_s_pick=tuple(_none_or_float(b["s_pick"]) for b in best),
        strata=strata,
        strata_order=tuple(dict.fromkeys(s.name for s in suite_obj.strata)),
        tracks=tuple(e.get("track", "") for e in entries),
        track_order=tuple(n for n in names if track is None or n == track),
        params=dict(suite_obj.prior),
        oracle_preset=preset if at_study else manifest.get("preset", suite_obj.preset),
    )


def study_scenes(name: str, n_scenes: int | None = None, suites_dir: pathlib.Path = SUITES_DIR):
    """(files, oracle s_pick, strata, strata order) of ``suite_study``."""
    study = suite_study(name, n_scenes, suites_dir)
    return study.files, study.oracle_s_pick, study.strata, study.strata_order


def _none_or_float(value) -> float | None:
    return None if value is None or (isinstance(value, float) and math.isnan(value)) else value
