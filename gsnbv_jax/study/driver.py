"""The one experiment driver: a spec's points x scenes x seeds, batched, resumable.

``gsnbv bench`` (the paper study, a built-in spec: ``spec.study_spec``) and ``gsnbv
sweep`` (a sweep file) both run here. Points that share their static values form one
group and one compiled call, their traced values stacked on the runner's ``point``
axis; the groups are traced in turn and compiled at once in threads. The runner's
slots executor hands finished trials over as they end, about a slot count at a time,
and each batch is written to ``parts/`` (``folder``) at once, so a killed run resumes
where it stopped; once every trial is in, ``trials.csv``, ``views.csv``, the
tables and ``manifest.json`` are made from the files. Figures are drawn by ``viz``
from those files.
"""

from __future__ import annotations

import dataclasses
import json
import os
import pathlib
import threading
import time
from collections.abc import Callable

import jax
import numpy as np

from gsnbv_jax import backend, runner, trial
from gsnbv_jax.curation import families
from gsnbv_jax.curation.parse import read_family
from gsnbv_jax.files import loader, output
from gsnbv_jax.mapping.traversal import grid_spec
from gsnbv_jax.planners.base import CAND_EMPTY
from gsnbv_jax.sim import scene as scene_mod
from gsnbv_jax.sim.scene import LoadedScene
from gsnbv_jax.sim.stack import stacked_scenes
from gsnbv_jax.study import (
    compile_cache,
    estimate,
    folder,
    metrics,
    records,
    tables,
    timing,
    workers,
)
from gsnbv_jax.study.spec import SweepFileError, SweepSpec, parse, value_label

Progress = Callable[[int, int, str], None]  # (trials just finished, total, group label)

RESULT_FIELDS = (
    "success",
    "believed_success",
    "iterations",
    "pos_err_m",
    "axis_err_deg",
    "initial_unoccluded",
    "final_unoccluded",
    "final_s_pick",
    "failure_reason",
    "best_true_s_pick",
    "first_true_pickable_view",
    "view0_state",
    "view0_visible_fraction",
    "view0_true_s_dis",
    "prior_error_m",
    "oracle_s_pick",
    "regret_s_pick",
    "extra_iterations",
)


@dataclasses.dataclass(frozen=True)
class RunScene:
    loaded: LoadedScene
    path: pathlib.Path | None  # the MJCF file it was loaded from (None: generated in memory)
    oracle_s_pick: float | None  # the best oracle view's s_pick, where one is stored
    stratum: str | None = None  # a suite scene's difficulty stratum
    track: str | None = None  # a suite scene's track, where the suite has tracks


@dataclasses.dataclass(frozen=True)
class Item:
    """One trial of the run; ``id`` orders trials.csv."""

    id: int
    point: int
    scene: int
    seed: int


def items_of(spec: SweepSpec, n_scenes: int) -> list[Item]:
    out = []
    for point in spec.points:
        for s in range(n_scenes):
            for t in range(spec.trials):
                out.append(Item(len(out), point.index, s, spec.first_seed + t))
    return out


# A suite study's trials.csv adds these to DESIGN.md's schema.
SUITE_FIELDS = (
    "track",
    "stratum",
    "final_s_pick",
    "oracle_s_pick",
    "regret_s_pick",
    "extra_iterations",
)


def part_fields(spec: SweepSpec) -> tuple[str, ...]:
    """Columns of a parts file and of a sweep's trials.csv."""
    return (
        "item",
        "point",
        "planner",
        "scene",
        "seed",
        *(("track", "stratum") if spec.scenes.suite else ()),
        *(a.name for a in spec.axes),
        *RESULT_FIELDS,
    )


def trial_fields(spec: SweepSpec) -> tuple[str, ...]:
    """trials.csv's columns: DESIGN.md's schema for a study (a suite study: plus stratum
    and regret), plus swept values for a sweep."""
    if spec.kind != "study":
        return part_fields(spec)
    return records.TRIAL_FIELDS + (SUITE_FIELDS if spec.scenes.suite else ())


def load_scenes(spec: SweepSpec, out_dir: pathlib.Path, log: Callable[[str], None]):
    """The run's scenes in order: paper groups, files, then the family."""
    scenes = [
        RunScene(scene_mod.load_paper_scene(g), scene_mod.paper_scene_path(g), None)
        for g in spec.scenes.groups
    ]
    for i, name in enumerate(spec.scenes.files):
        path = pathlib.Path(name)
        best = spec.scenes.oracle_s_pick[i] if spec.scenes.oracle_s_pick else None
        stratum = spec.scenes.strata[i] if spec.scenes.strata else None
        track = spec.scenes.tracks[i] if spec.scenes.tracks else None
        scenes.append(RunScene(scene_mod.load_scene(path), path, best, stratum, track))
    fam = spec.scenes.family
    if fam is not None:
        place = pathlib.Path(fam.directory) if fam.directory else out_dir / "family"
        if not (place / "family.json").is_file():
            if fam.directory:
                raise SweepFileError(
                    f"scenes.family.dir: {place} has no family.json (write one with `gsnbv family`)"
                )
            families.write_family(fam.seed, fam.count, spec.preset, place, log)
        meta = read_family(place)
        for entry in meta["scenes"]:
            path = place / f"{entry['name']}.xml"
            scenes.append(RunScene(scene_mod.load_scene(path), path, entry.get("best_s_pick")))
    names = [s.loaded.name for s in scenes]
    if len(set(names)) != len(names):
        raise SweepFileError(f"scenes: two scenes share a name ({names}); rename a file")
    return scenes


def rows_of_chunk(spec, items, scenes, result, log) -> tuple[list[dict], list[dict]]:
    """Trial rows and view rows of one finished chunk (numpy arrays, item order)."""
    trial_rows, view_rows = [], []
    taken = np.asarray(log.taken)
    last = np.maximum(taken.sum(axis=1) - 1, 0)
    for j, item in enumerate(items):
        point = spec.points[item.point]
        sc = scenes[item.scene]
        row = records.trial_row(result, point.planner, sc.loaded.name, item.seed, index=j)
        row.update(item=item.id, point=point.index, **{k: value_label(v) for k, v in point.values})
        row["initial_unoccluded"] = float(np.asarray(log.unoccluded)[j, 0])
        row["final_s_pick"] = float(np.asarray(log.s_pick)[j, last[j]])
        if sc.oracle_s_pick is not None:
            row["oracle_s_pick"] = sc.oracle_s_pick
        if sc.stratum is not None:
            row["stratum"] = sc.stratum
            row["track"] = sc.track or ""
        trial_rows.append(metrics.derive_regret(row))
        for view in records.view_rows(log, point.planner, sc.loaded.name, item.seed, index=j):
            view_rows.append({"item": item.id, **view})
    return trial_rows, view_rows


@dataclasses.dataclass
class Group:
    """Points sharing their static values and scenes sharing their grid's shape and arm
    base (``trial.frame_key``): one context, one compiled call."""

    index: int
    label: str
    planner: str
    point_ids: list[int]
    static: dict
    ctx: trial.TrialContext
    params: object  # stacked Params, one row per point
    items: list[Item]  # this group's items still to run
    batch: list[runner.BatchItem]
    scene_ids: list[int] = dataclasses.field(default_factory=list)  # its scenes, by index
    frame: dict = dataclasses.field(default_factory=dict)  # their grid dims and arm base


def frame_groups(static, scenes: list[RunScene]) -> list[tuple[dict, list[int]]]:
    """The scenes by ``trial.frame_key`` at ``static``'s voxel size, in the order of their
    first scene: ({"grid": voxel counts, "arm_base": ...}, scene indices) each. A group's
    map boxes may lie anywhere: their place is data of one compiled program."""
    by_key: dict[tuple, list[int]] = {}
    for i, sc in enumerate(scenes):
        by_key.setdefault(trial.frame_key(static, sc.loaded.scene), []).append(i)
    return [({"grid": list(k[0]), "arm_base": list(k[1])}, ids) for k, ids in by_key.items()]


def frame_label(frame: dict, frames: list[dict]) -> str:
    """A scene group's name among ``frames``: its grid, and its arm base where theirs differ."""
    label = "x".join(str(n) for n in frame["grid"])
    if len({tuple(f["arm_base"]) for f in frames}) > 1:
        label += " base (" + ", ".join(f"{v:.3f}" for v in frame["arm_base"]) + ")"
    return f"grid {label}"


def make_groups(spec: SweepSpec, scenes: list[RunScene], todo: list[Item]) -> list[Group]:
    """One group a (static values, scene frame) pair with items to run, numbered over all
    pairs, so that a group keeps its number when a resumed run has less to do."""
    by_key: dict[tuple, list[int]] = {}
    for point in spec.points:
        by_key.setdefault(spec.group_key(point), []).append(point.index)
    groups, index = [], 0
    for key, point_ids in by_key.items():
        static = spec.static_for(spec.points[point_ids[0]])
        same_planner = sum(k[0] == key[0] for k in by_key)
        label = key[0] if same_planner == 1 else f"{key[0]} {dict(key[1])}"
        frames = frame_groups(static, scenes)
        in_key, params = set(point_ids), None
        for frame, scene_ids in frames:
            on_scenes = set(scene_ids)
            mine = [it for it in todo if it.point in in_key and it.scene in on_scenes]
            if mine:
                if params is None:  # built once per static group, shared by its frames
                    params = runner.stack([spec.params_for(spec.points[p]) for p in point_ids])
                if len(frames) > 1:
                    label_f = f"{label} [{frame_label(frame, [f for f, _ in frames])}]"
                else:
                    label_f = label
                groups.append(
                    _group(
                        key,
                        point_ids,
                        static,
                        params,
                        scenes,
                        scene_ids,
                        frame,
                        mine,
                        index,
                        label_f,
                    )
                )
            index += 1
    return groups


def _group(key, point_ids, static, params, scenes, scene_ids, frame, mine, index, label) -> Group:
    """The group of points ``point_ids`` (stacked ``params``) on scenes ``scene_ids``."""
    local = {p: k for k, p in enumerate(point_ids)}
    return Group(
        index=index,
        label=label,
        planner=key[0],
        point_ids=point_ids,
        static=dict(key[1]),
        ctx=trial.make_context(static, scenes[scene_ids[0]].loaded.scene),
        params=params,
        items=mine,
        batch=[
            runner.BatchItem(it.seed, it.scene, local[it.point], scenes[it.scene].loaded.stream)
            for it in mine
        ],
        scene_ids=scene_ids,
        frame=frame,
    )


class Status:
    """What a run says as it goes (the CLI draws it); every method is a no-op here.

    ``compiling(what, total, done)`` opens a count of ``total`` programs of which ``done``
    are compiled, ``compiled(key)`` comes as each compile ends, ``tick()`` about four
    times a second while the main thread waits for compiles, and ``phase(message)`` ends
    any count or bar and says what comes next."""

    def compiling(self, what: str, total: int, done: int = 0) -> None:
        pass

    def compiled(self, key) -> None:
        pass

    def tick(self) -> None:
        pass

    def phase(self, message: str) -> None:
        pass


COMPILE_WORKERS = 4  # threads compiling at once (each compile holds its own memory)


def _trial_job(group: Group, scenes, chunk_size: int, traced=None) -> Callable[[], runner.Compiled]:
    """A group's trace and compile; ``traced`` (a threading.Event) is set between them."""

    def job() -> runner.Compiled:
        return runner.compile_stored(
            group.ctx,
            scenes,
            group.params,
            group.batch,
            chunk_size,
            on_traced=None if traced is None else traced.set,
        )

    return job


def submit_groups(
    groups: list[Group], scenes, chunk_size: int, pool: workers.Pool, traced=None
) -> list:
    """Queue each group's trace and compile on ``pool``; the pool's keys of the jobs (none
    in a multi-process run, which compiles inside run_trials). ``traced``: an Event a
    group, set as its trace ends."""
    if jax.process_count() > 1:
        return []
    traced = traced or [None] * len(groups)
    jobs = {
        ("trial", g.index): _trial_job(g, scenes, chunk_size, t)
        for g, t in zip(groups, traced, strict=True)
    }
    pool.submit(jobs)
    return list(jobs)


def wait_groups(
    keys: list, pool: workers.Pool, status: Status, on_tick=None
) -> dict[int, runner.Compiled]:
    """{group index: compiled} once every group's compile is done (``submit_groups``);
    ``on_tick`` instead of ``status.tick`` while waiting."""

    def done(key) -> None:
        if key[0] == "trial":
            status.compiled(key)

    waited = pool.wait(keys, done, on_tick or status.tick)
    return {key[1]: value for key, value in waited.items()}


def compile_groups(
    groups: list[Group], scenes, chunk_size: int, status: Status | None = None
) -> dict[int, runner.Compiled]:
    """{group index: compiled}: each group traced and compiled in a thread of its own.

    XLA's compile releases the GIL, so the groups' compiles overlap, with each other and
    with the next group's trace; the main thread waits in short steps, so Ctrl-C acts at
    once (``workers``). The wall time is the run's compile_wall_s. A multi-process run
    compiles inside run_trials instead.
    """
    pool = workers.Pool(min(max(len(groups), 1), COMPILE_WORKERS))
    try:
        return wait_groups(
            submit_groups(groups, scenes, chunk_size, pool), pool, status or Status()
        )
    finally:
        pool.abandon()


def run(
    spec: SweepSpec,
    text: str,
    out_dir: pathlib.Path,
    command: str,
    *,
    force: bool = False,
    chunk_size: int = 0,
    time_stages: bool = False,
    progress: Progress | None = None,
    log: Callable[[str], None] = print,
    status: Status | None = None,
) -> dict:
    """Run what is left of ``spec`` in ``out_dir``; returns {"ran": n, "manifest": ...}.

    Every input is checked (scenes loaded, every map small enough) before the folder is
    claimed. Scenes of different grid shapes or arm bases run in groups of their own
    (``frame_groups``), each compiled once.
    """
    if chunk_size < 0:
        raise ValueError(f"--chunk must be >= 0 (0 = automatic), got {chunk_size}")
    out_dir = pathlib.Path(out_dir)
    scenes = load_scenes(spec, out_dir, log)
    for voxel_size in {spec.static_for(p).voxel_size for p in spec.points}:
        for sc in scenes:  # refuses a map too big to hold
            try:
                grid_spec(sc.loaded.scene.map_min, sc.loaded.scene.map_max, voxel_size)
            except ValueError as err:
                raise ValueError(f"scene {sc.loaded.name}: {err}") from None
    spec_file = "sweep.toml" if spec.kind == "sweep" else "study.json"
    if jax.process_index() == 0:  # one writer
        folder.prepare_folder(spec, text, spec_file, out_dir, force)
    items = items_of(spec, len(scenes))
    if (out_dir / "manifest.json").is_file() and not (out_dir / folder.PARTS).is_dir():
        manifest = loader.load_json(out_dir / "manifest.json", records.MANIFEST)
        if manifest.get("trials") == len(items):
            return {"ran": 0, "manifest": manifest}
    done = read_parts(spec, out_dir, items, scenes, log)[0]
    todo = [it for it in items if it.id not in done]
    if progress is not None:
        progress(len(items) - len(todo), len(items), "")
    if todo:
        _run_todo(
            spec,
            scenes,
            todo,
            out_dir,
            chunk_size,
            time_stages,
            len(items),
            progress,
            status or Status(),
        )
    if jax.process_index() == 0:
        (status or Status()).phase("assembling trials.csv, views.csv and the tables ...")
    manifest = assemble(spec, out_dir, items, scenes, command)
    return {"ran": len(todo), "manifest": manifest}


def _row_check(spec: SweepSpec, items: list[Item], scenes: list[RunScene]):
    """A parts row must be the trial its item id names in this run (point, planner,
    scene and seed): a chunk of another run is damaged."""

    def check(row: dict) -> str | None:
        i = int(row["item"])
        if not 0 <= i < len(items):
            return f"not one of this run's {len(items)} trials"
        item = items[i]
        want = {
            "point": item.point,
            "planner": spec.points[item.point].planner,
            "scene": scenes[item.scene].loaded.name,
            "seed": item.seed,
        }
        for key, value in want.items():
            got = int(row[key]) if isinstance(value, int) else row[key]
            if got != value:
                return f"{key} is {row[key]!r}, but this run's item {i} has {value!r}"
        return None

    return check


def read_parts(spec, out_dir, items, scenes, log=None):
    """The finished chunks' (trial rows, view rows) by item, each chunk checked against
    this run's columns and items. With ``log``, a damaged chunk is dropped with a
    one-line notice and its trials run again (they are seeded: the same trials); without
    it, or in a multi-process run (every process reads parts/), it is one line with the
    fix."""

    def drop(path: pathlib.Path, err: loader.ResultsFileError) -> None:
        folder.drop_chunk(path)
        log(f"notice: {err.fault}; that chunk is dropped and its trials run again")

    single = log is not None and jax.process_count() == 1
    view_fields = ("item", *records.VIEW_FIELDS)
    check = _row_check(spec, items, scenes)
    return folder.read_parts(
        out_dir, part_fields(spec), view_fields, check, on_damaged=drop if single else None
    )


def _run_todo(spec, scenes, todo, out_dir, chunk_size, time_stages, total, progress, status):
    """Compile, run every group, time Table II's stages (``time_stages``), then record the
    session. Table II's programs are traced once the trials' are (tracing holds the GIL:
    it would delay the trials' compiles) and compile in the same threads, beside the
    trials' compiles and then the trials; they are timed once every trial is in, so that
    the study's progress bar counts running trials only."""
    # The commit of the code this process runs, read as it starts: the checkout may move
    # on before the run ends (the manifest is written then).
    session = {
        "started": time.strftime("%Y-%m-%dT%H:%M:%S"),
        "git_commit": output.git_commit(),
        "trials": len(todo),
        "groups": [],
    }
    t0 = time.perf_counter()
    stacked = stacked_scenes([s.loaded for s in scenes])
    groups = make_groups(spec, scenes, todo)
    pool = workers.Pool(COMPILE_WORKERS)
    try:
        status.compiling(
            f"compiling {', '.join(g.label for g in groups)} for {len(todo)} trials", len(groups)
        )
        traced = [threading.Event() for _ in groups]
        keys = submit_groups(groups, stacked, chunk_size, pool, traced)
        stages = time_stages and jax.process_index() == 0
        queued = []

        def tick() -> None:  # Table II's programs queue once the trials' traces are done
            status.tick()
            if stages and not queued and all(t.is_set() for t in traced):
                queued.append(_submit_stages(groups, stacked, pool))

        compiled = wait_groups(keys, pool, status, tick)
        if stages and not queued:
            _submit_stages(groups, stacked, pool)
        session["compile_wall_s"] = time.perf_counter() - t0
        for group in groups:
            session["groups"].append(
                _run_group(spec, scenes, stacked, group, out_dir, chunk_size, total, progress,
                           compiled.get(group.index))
            )  # fmt: skip
        if stages:
            stage_times = _time_stages(pool, status)
            for group, record in zip(groups, session["groups"], strict=True):
                if group.label in stage_times:
                    record["stage_times"] = stage_times[group.label]
    finally:
        pool.abandon()  # a no-op once every job is done; else (an error) none is joined
    _finish_session(spec, out_dir, session, t0)


STAGE_SET = ("stages", "set")  # the pool's key of the job that lays out Table II's programs


def _submit_stages(groups: list[Group], stacked, pool: workers.Pool) -> None:
    """Queue Table II's programs for every group's planner on the first scene behind the
    trials' compiles: a job that traces them (``timing.StageSet``) and queues their
    compiles, so that the main thread goes on to wait (and to show the count). Only the
    groups of the first scene's grid and arm are timed (the stage programs map on the
    context's own grid; Table II is a planner's, not a scene's)."""
    first_scene = jax.tree.map(lambda a: a[0], stacked)
    planners = {
        g.label: (g.ctx, jax.tree.map(lambda a: a[0], g.params)) for g in groups if 0 in g.scene_ids
    }

    def lay_out():
        stage_set = timing.StageSet(planners, first_scene)
        jobs = {("stage", k): job for k, job in stage_set.jobs().items()}
        pool.submit(jobs)
        return stage_set, list(jobs)

    pool.submit({STAGE_SET: lay_out})


def _time_stages(pool: workers.Pool, status: Status) -> dict:
    """{group label: its stage times}, once the stage programs are compiled."""
    stage_set, keys = pool.wait([STAGE_SET])[STAGE_SET]
    status.compiling("compiling Table II's stage programs", len(keys), pool.done(keys))
    compiled = pool.wait(keys, on_done=status.compiled, on_tick=status.tick)
    status.phase(
        f"timing Table II's stages of {', '.join(stage_set.planners)} "
        "(each program alone, 6 calls) ..."
    )
    return stage_set.time({k[1]: v for k, v in compiled.items()})


def trial_streams() -> int:
    """Trial streams a group's items run in side by side: on a CPU one a core, up to 4 (a
    trial's program keeps about one core busy, XLA's own threads not much more), else one
    (a device's slots are its batch; a multi-process run gathers one stream's results).
    Each stream has the same slots and the same compiled programs, so a trial's result
    does not depend on the stream it ran in."""
    if not backend.on_cpu() or jax.process_count() > 1:
        return 1
    cores = len(os.sched_getaffinity(0)) if hasattr(os, "sched_getaffinity") else os.cpu_count()
    return max(1, min(cores or 1, 4))


# BatchTiming counts that add up over a group's streams; its other fields are the same
# in every stream (run_s is the group's wall time, occupancy is recomputed).
_SUMMED = ("chunks", "trials", "busy_slot_steps", "offered_slot_steps", "advance_calls",
           "refill_calls")  # fmt: skip


def _merged(timings: list[dict], run_s: float) -> dict:
    out = dict(timings[0], run_s=run_s)
    for key in _SUMMED:
        if key in out:
            out[key] = sum(t[key] for t in timings)
    if out.get("offered_slot_steps"):
        out["occupancy"] = out["busy_slot_steps"] / out["offered_slot_steps"]
    return out


def _run_group(spec, scenes, stacked, group, out_dir, chunk_size, total, progress, compiled):
    """One group's trials through the runner in ``trial_streams()`` streams (item k in
    stream k mod S), each finished batch written to parts/; its session record."""
    fields = part_fields(spec)
    view_fields = ("item", *records.VIEW_FIELDS)
    single = jax.process_count() == 1
    lock = threading.Lock()

    def told(n: int) -> None:
        with lock:
            progress(n, total, group.label)

    def stream(idx: np.ndarray):
        def write_chunk(pos, result, vlog):
            chunk_items = [group.items[int(k)] for k in idx[pos]]
            trial_rows, view_rows = rows_of_chunk(spec, chunk_items, scenes, result, vlog)
            folder.write_part(out_dir, group.index, trial_rows, fields, view_rows, view_fields)

        result, vlog, timing_ = runner.run_trials(
            group.ctx,
            stacked,
            group.params,
            [group.batch[int(k)] for k in idx],
            chunk_size,
            progress=None if progress is None else told,
            on_chunk=write_chunk if single else None,
            compiled=compiled,
        )
        if not single and jax.process_index() == 0:  # one writer, from the gathered results
            write_chunk(np.arange(len(idx)), result, vlog)
        evaluations = int((np.asarray(vlog.candidates.status) != CAND_EMPTY).sum())
        return dataclasses.asdict(timing_), evaluations

    if progress is not None:
        told(0)  # the bar's clock starts with the first trial
    n = len(group.items)
    parts = [np.arange(k, n, trial_streams()) for k in range(min(trial_streams(), n))]
    t0 = time.perf_counter()
    if len(parts) == 1:
        done = [stream(parts[0])]
    else:  # daemon threads, waited for in short steps: Ctrl-C acts at once
        pool = workers.Pool(len(parts))
        try:
            pool.submit({k: (lambda idx=idx: stream(idx)) for k, idx in enumerate(parts)})
            done = list(pool.wait(range(len(parts))).values())
        finally:
            pool.abandon()
    timings = [t for t, _ in done]
    run_s = time.perf_counter() - t0 if len(parts) > 1 else timings[0]["run_s"]
    return {
        "label": group.label,
        "planner": group.planner,
        "static": group.static,
        **group.frame,  # the scenes' grid (voxel counts) and arm base
        "scenes": [scenes[i].loaded.name for i in group.scene_ids],
        "points": len(group.point_ids),
        **_merged(timings, run_s),
        "streams": len(parts),
        "candidate_evaluations": sum(e for _, e in done),
    }


def _finish_session(spec, out_dir, session: dict, t0: float) -> None:
    session["wall_s"] = time.perf_counter() - t0
    session["compile_cache"] = compile_cache.stats()  # hits: compiles that were disk loads
    session["compile_cache_state"] = compile_cache.state()
    session["processes"] = jax.process_count()
    session["device_peak_bytes"] = [
        (d.memory_stats() or {}).get("peak_bytes_in_use") for d in jax.local_devices()
    ]
    if jax.process_index() == 0:
        folder.append_session(out_dir, session)
        estimate.record(spec.preset, session["groups"])  # for a later --dry-run's estimate


def assemble(spec: SweepSpec, out_dir: pathlib.Path, items, scenes, command: str) -> dict:
    """trials.csv, views.csv, the tables and the manifest, from parts/ and sessions.json."""
    if jax.process_index() != 0:
        return {}
    rows, views = read_parts(spec, out_dir, items, scenes)
    missing = [it.id for it in items if it.id not in rows]
    if missing:
        raise RuntimeError(f"{len(missing)} trials missing after the run (first item {missing[0]})")
    trial_rows = [rows[it.id] for it in items]
    view_rows = [v for it in items for v in views.get(it.id, [])]
    output.atomic_write_text(
        out_dir / "trials.csv", records.csv_text(trial_rows, trial_fields(spec))
    )
    output.atomic_write_text(
        out_dir / "views.csv", records.csv_text(view_rows, records.VIEW_FIELDS)
    )
    record = manifest_record(spec, out_dir, scenes, len(trial_rows))
    manifest = write_manifest(out_dir, command, record)
    write_tables(spec, out_dir, trial_rows)
    folder.remove_parts(out_dir)
    return manifest


def write_tables(spec: SweepSpec, out_dir: pathlib.Path, trial_rows: list[dict]) -> None:
    if spec.kind == "study":
        tables.write_tables(out_dir)
    else:
        tables.write_sweep_tables(spec, out_dir, trial_rows)


CHUNKING_NOTE = (
    "points sharing static values run as one context with the traced values "
    "stacked on the batch axis; the runner's executor (batch[...].executor) is 'slots' "
    "(continuous batching: chunk_size trial slots advanced one planning iteration a "
    "call, a finished slot refilled from the queue) or 'chunks' (chunks of chunk_size "
    "trials, each as long as its slowest); finished trials go to parts/ as they come; "
    "the batch axis is sharded over all local devices; under jax.distributed process p "
    "runs items p, p + P, ...; occupancy: busy / offered slot-iterations"
)


@dataclasses.dataclass(frozen=True)
class RunManifest:
    """What a run's manifest.json records after the command and the environment, field
    by field in the file's order (``write_manifest``; ``records.MANIFEST`` documents them).

    ``git_commit`` is the code the trials ran (``run_commit``); None: the sessions did not
    record it, and the manifest keeps the commit the writing process runs."""

    git_commit: str | None
    # The run's definition: its spec and the static values of its first point.
    kind: str
    name: str
    spec_sha256: str
    preset: str
    image_size: int
    voxel_size: float
    max_iterations: int
    sensor: str
    detector: str
    noise: bool
    planners: list
    search: str
    axes: list
    fixed_params: dict
    fixed_static: dict
    points: int
    trials_per_point_and_scene: int
    seeds: list
    # The scenes it ran on and the trials it holds.
    scenes: list
    suite: dict | None
    scene_files: dict
    trials: int
    scene_groups: list
    # Its compiles and timings, summed over its sessions.
    static_groups: int
    compiles: int
    batch: dict
    occupancy: float | None
    compile_s: float
    compile_wall_s: float
    run_s: float
    wall_s: float
    stage_times: dict
    processes: int
    device_peak_bytes: list | None
    memory: dict
    compile_cache: dict | None
    compile_cache_state: str | None
    sessions: list
    figures: list = dataclasses.field(default_factory=list)
    chunking: str = CHUNKING_NOTE

    def fields(self) -> dict:
        """The manifest's fields, in order (no git_commit where none was recorded)."""
        values = {f.name: getattr(self, f.name) for f in dataclasses.fields(self)}
        if values["git_commit"] is None:
            del values["git_commit"]
        return values


def _definition_fields(spec: SweepSpec, static) -> dict:
    """The manifest's record of the run's definition (RunManifest's first group), with
    ``static`` its first point's static config."""
    return {
        "kind": spec.kind,
        "name": spec.name,
        "spec_sha256": spec.text_hash,
        "preset": spec.preset,
        "image_size": static.image_size,
        "voxel_size": static.voxel_size,
        "max_iterations": static.max_iterations,
        "sensor": static.sensor,
        "detector": static.detector,
        "noise": float(spec.fixed_params.get("noise_on", 1.0)) > 0,
        "planners": list(spec.planners),
        "search": spec.search,
        "axes": [
            {"name": a.name, "static": a.static, "kind": a.kind, "spec": a.spec} for a in spec.axes
        ],
        "fixed_params": spec.fixed_params,
        "fixed_static": spec.fixed_static,
        "points": len(spec.points),
        "trials_per_point_and_scene": spec.trials,
        "seeds": list(range(spec.first_seed, spec.first_seed + spec.trials)),
    }


def _scene_fields(spec: SweepSpec, scenes: list[RunScene], n_trials: int) -> dict:
    """The manifest's record of the scenes and the trials (RunManifest's second group)."""
    suite = None
    if spec.scenes.suite:
        suite = {
            "name": spec.scenes.suite,
            "strata": list(spec.scenes.strata_order),
            "tracks": list(spec.scenes.track_order),
            "oracle_preset": spec.scenes.oracle_preset,
        }
    return {
        "scenes": [s.loaded.name for s in scenes],
        "suite": suite,
        "scene_files": {
            s.loaded.name: {"path": str(s.path), "sha256": output.sha256_file(s.path)}
            for s in scenes
            if s.path is not None
        },
        "trials": n_trials,
        "scene_groups": scene_groups_of(spec, scenes),
    }


def _latest_groups(groups: list[dict]) -> tuple[dict, dict]:
    """(batch by group label, stage times by planner): the latest session's record of a
    group wins."""
    batch: dict[str, dict] = {}
    stage_times: dict[str, dict] = {}
    for g in groups:
        batch[g["label"]] = {k: g[k] for k in g if k != "stage_times"}
        if "stage_times" in g:
            stage_times[g["planner"]] = g["stage_times"]
    return batch, stage_times


def _session_fields(static, sessions: list[dict]) -> dict:
    """The manifest's record of the compiles and timings (RunManifest's third group)."""
    groups = [g for s in sessions for g in s["groups"]]
    batch, stage_times = _latest_groups(groups)
    last = sessions[-1] if sessions else None  # the latest session's device and cache
    return {
        "static_groups": len(
            {(g["planner"], json.dumps(g["static"], sort_keys=True)) for g in groups}
        ),
        "compiles": len(groups),
        "batch": batch,
        "occupancy": occupancy_of(batch.values()),
        "compile_s": sum(g["compile_s"] for g in groups),
        "compile_wall_s": sum(s.get("compile_wall_s", 0.0) for s in sessions),
        "run_s": sum(g["run_s"] for g in groups),
        "wall_s": sum(s.get("wall_s", 0.0) for s in sessions),
        "stage_times": stage_times,
        "processes": max([s.get("processes", 1) for s in sessions], default=1),
        "device_peak_bytes": last.get("device_peak_bytes") if last is not None else None,
        "memory": memory_of(static, batch, sessions),
        "compile_cache": last.get("compile_cache") if last is not None else None,
        "compile_cache_state": cache_state(last) if last is not None else None,
        "sessions": sessions,
    }


def manifest_record(spec: SweepSpec, out_dir, scenes: list[RunScene], n_trials: int) -> RunManifest:
    """The run's manifest record, from its spec, scenes and sessions.json."""
    sessions = folder.read_sessions(out_dir)
    static = spec.static_for(spec.points[0])
    return RunManifest(
        git_commit=run_commit(sessions).get("git_commit"),
        **_definition_fields(spec, static),
        **_scene_fields(spec, scenes, n_trials),
        **_session_fields(static, sessions),
    )


def write_manifest(out_dir: pathlib.Path, command: str, record: RunManifest) -> dict:
    """manifest.json: the command, the environment, then ``record``; returns it."""
    manifest = output.manifest(command, **record.fields())
    output.write_json(out_dir / "manifest.json", manifest)
    return manifest


def scene_groups_of(spec: SweepSpec, scenes: list[RunScene]) -> list[dict]:
    """How the scenes were grouped: per voxel size of the run, each group of scenes that
    share a grid shape and an arm base (one context and compile per planner group)."""
    statics: dict[float, object] = {}
    for point in spec.points:
        static = spec.static_for(point)
        statics.setdefault(static.voxel_size, static)
    out = []
    for voxel_size, static in statics.items():
        for frame, ids in frame_groups(static, scenes):
            names = [scenes[i].loaded.name for i in ids]
            out.append({"voxel_size": voxel_size, **frame, "scenes": names})
    return out


def run_commit(sessions: list[dict]) -> dict:
    """{"git_commit": the code the trials ran} where the sessions recorded it (all the
    same: that commit; several: the first, and each session names its own)."""
    commits = list(dict.fromkeys(s["git_commit"] for s in sessions if s.get("git_commit")))
    return {"git_commit": commits[0]} if commits else {}


def memory_of(static, batch: dict, sessions: list[dict]) -> dict:
    """The device memory a trial was budgeted (runner.bytes_per_trial, from a measured
    figure) and the peak this run reached per trial in flight, where the device says."""
    peaks = [b for s in sessions for b in (s.get("device_peak_bytes") or []) if b]
    slots = max((int(g.get("chunk_size", 0)) for g in batch.values()), default=0)
    return {
        "bytes_per_trial_budget": runner.bytes_per_trial(static),
        "budget_measured_on": "results/suite-hard-v2-realistic-gpu (one H100, runner.py)",
        "peak_bytes_per_trial": max(peaks) / slots if peaks and slots else None,
    }


def cache_state(session: dict) -> str:
    """A session's compile cache in a word (sessions from before it was recorded: from
    their hit and miss counts)."""
    recorded = session.get("compile_cache_state")
    return recorded or compile_cache.state_of(session.get("compile_cache") or {})


def occupancy_of(records) -> float | None:
    """The share of slot-iterations doing work over batch records (runner.BatchTiming);
    None where no record has the counts (folders from before the slots executor)."""
    counted = [r for r in records if r.get("offered_slot_steps")]
    if not counted:
        return None
    return sum(r["busy_slot_steps"] for r in counted) / sum(
        r["offered_slot_steps"] for r in counted
    )


def report(out_dir: pathlib.Path) -> dict:
    """Re-make a finished run folder's derived columns and tables from its files."""
    manifest = loader.load_json(out_dir / "manifest.json", records.MANIFEST)
    if manifest.get("kind", "sweep" if (out_dir / "sweep.toml").is_file() else "study") == "study":
        if (out_dir / "study.json").is_file():  # older study folders have none
            loader.load_json(out_dir / "study.json", records.STUDY)
        tables.write_tables(out_dir)
        return manifest
    spec = sweep_spec_of(out_dir, manifest)
    trial_rows = [metrics.derive_regret(r) for r in records.read_trials(out_dir / "trials.csv")]
    # Today's columns, less those an older file lacks (never written back empty).
    fields = tuple(f for f in trial_fields(spec) if not trial_rows or f in trial_rows[0])
    output.atomic_write_text(out_dir / "trials.csv", records.csv_text(trial_rows, fields))
    tables.write_sweep_tables(spec, out_dir, trial_rows)
    return manifest


def sweep_spec_of(out_dir: pathlib.Path, manifest: dict) -> SweepSpec:
    """The spec a sweep folder was run from (its copy of the sweep file and its preset)."""
    path = out_dir / "sweep.toml"
    text = loader.read_text(path, records.STORED_SWEEP_FIX)
    state = folder.read_state(out_dir) or {}
    preset = state.get("preset", manifest.get("preset"))
    try:
        return parse(text, str(path), preset)
    except SweepFileError as err:
        where = str(err).removeprefix(f"{path}: ")
        raise loader.ResultsFileError(path, "", where, records.STORED_SWEEP_FIX) from None
