"""``gsnbv run``'s computation: one trial, recorded so that its figures need no kernel.

A run folder holds:

* ``trial.json``: the trial's row, ``views.csv``: one row per view taken (DESIGN.md's
  schema);
* ``run.json``: planner, scene name, the scene file and its sha256, seed, preset,
  noise, image size, focal length, the picking-ring parameters the figures draw,
  the static config, every traced parameter, command, commit and versions;
* ``views.npz`` (compressed): the trial's ``ViewLog`` (every slot, with each plan's
  candidates: positions, gains, utilities, status, and the arm's joints ``log_q``, which
  ``gsnbv replay`` poses the arm with) as ``log_*``, and per view taken
  (``view``, in order) what its figure shows: the label image, the fruit mask M, the
  peduncle mask P, M_open, contour C, ring R and the view's obstacle pair, re-sensed
  with the trial's own keys at the logged pose.

``read_run`` reads a folder back; ``viz.trial_figures`` draws from it alone.
"""

from __future__ import annotations

import dataclasses
import pathlib
from typing import Any, NamedTuple

import jax
import numpy as np

from gsnbv_jax import config as config_mod
from gsnbv_jax import geometry, runner, trial
from gsnbv_jax.camera import intrinsics
from gsnbv_jax.curation import oracle
from gsnbv_jax.files import output
from gsnbv_jax.perception.sense import sense
from gsnbv_jax.planners import base, catalog
from gsnbv_jax.sim import render
from gsnbv_jax.sim import scene as scene_mod
from gsnbv_jax.study import records, workers
from gsnbv_jax.types import Pose

TRIAL_FILE = "trial.json"
VIEWS_CSV = "views.csv"
RUN_FILE = "run.json"
VIEWS_NPZ = "views.npz"
LOG_FIELDS = tuple(f for f in trial.ViewLog._fields if f != "candidates")
MASK_FIELDS = ("fruit_mask", "peduncle_mask", "mask_open", "contour", "ring")


class RunRecord(NamedTuple):
    """A run folder read back (numpy arrays throughout)."""

    meta: dict[str, Any]  # run.json
    row: dict[str, Any]  # trial.json
    views: list[dict]  # views.csv rows
    log: trial.ViewLog  # every slot, candidates included
    images: dict[str, np.ndarray]  # "view" (K,), "labels" (K, H, W), masks, obstacle pairs


def run_one(loaded: scene_mod.LoadedScene, cfg: config_mod.Config, seed: int):
    """Run one trial (``runner.run_one``): (ctx, result, log, timing), the result and log
    as numpy arrays and timing {compile_s, run_s} (the compile may be a load from the
    persistent cache)."""
    ctx = trial.make_context(cfg.static, loaded.scene)
    item = runner.BatchItem(seed=seed, scene=0, stream=loaded.stream)

    def compile_and_run():
        return runner.run_one(ctx, loaded.scene, cfg.params, item)

    # In a pool thread, waited for in short steps: Ctrl-C acts during the compile too.
    pool = workers.Pool(1)
    pool.submit({"trial": compile_and_run})
    try:
        result, log, took = pool.wait(["trial"])["trial"]
    finally:
        pool.abandon()
    return ctx, result, log, {"compile_s": took.compile_s, "run_s": took.run_s}


def logged_pose(log: trial.ViewLog, k: int) -> Pose:
    """View k's camera pose as logged (position, R_world_cam from the logged quaternion)."""
    position = np.asarray(log.position[k], np.float32)
    rotation = np.asarray(geometry.quat_to_mat(np.asarray(log.quat[k], np.float32)))
    return Pose(position, rotation)


def replay_views(
    loaded: scene_mod.LoadedScene,
    ctx: trial.TrialContext,
    cfg: config_mod.Config,
    log: trial.ViewLog,
    seed: int,
) -> dict[str, np.ndarray]:
    """Each view taken, sensed again with its own key at its logged pose: labels, masks,
    obstacle pair. (K, ...) arrays, K the views taken, in view order."""
    static, params = cfg.static, cfg.params
    keys = trial.trial_keys(trial.trial_key(seed, loaded.stream), static.views)

    @jax.jit
    def replay(key, pose):
        _, labels = render.render(loaded.scene, pose, static, params)
        _, dets, seen = sense(key, static, ctx.detector, loaded.scene, pose, params)
        return labels, dets, seen

    taken = np.flatnonzero(np.asarray(log.taken))
    out: dict[str, list] = {name: [] for name in ("labels", *MASK_FIELDS)}
    out.update(obstacle_pair=[], obstacle_valid=[])
    for k in taken:
        labels, dets, seen = jax.device_get(replay(keys.sense[k], logged_pose(log, int(k))))
        out["labels"].append(np.asarray(labels, np.uint8))
        out["fruit_mask"].append(np.asarray(dets.fruit_mask, bool))
        out["peduncle_mask"].append(np.asarray(dets.peduncle_mask, bool))
        for name in ("mask_open", "contour", "ring"):
            out[name].append(np.asarray(getattr(seen, name), bool))
        out["obstacle_pair"].append(np.asarray(seen.obstacle_pair, np.float32))
        out["obstacle_valid"].append(bool(seen.obstacle_valid))
    arrays = {name: np.stack(values) for name, values in out.items()}
    arrays["view"] = taken.astype(np.int32)
    return arrays


def log_arrays(log: trial.ViewLog) -> dict[str, np.ndarray]:
    """The ViewLog as named arrays: ``log_<field>`` and ``log_candidates_<field>``."""
    arrays = {f"log_{name}": np.asarray(getattr(log, name)) for name in LOG_FIELDS}
    for name in base.PlanInfo._fields:
        arrays[f"log_candidates_{name}"] = np.asarray(getattr(log.candidates, name))
    return arrays


def params_record(params: config_mod.Params) -> dict[str, Any]:
    """Every traced parameter by its path (``ring_radius``, ``gsnbv.ring_radius``, ...)."""
    leaves = jax.tree_util.tree_flatten_with_path(params)[0]
    return {jax.tree_util.keystr(path).lstrip("."): np.asarray(v).tolist() for path, v in leaves}


def write_run(
    loaded: scene_mod.LoadedScene,
    scene_file: pathlib.Path,
    cfg: config_mod.Config,
    seed: int,
    out_dir: pathlib.Path,
    command: str,
    preset: str,
) -> tuple[dict, dict]:
    """Run one trial and record it in ``out_dir``; returns the trial row and the compile
    and run seconds (also in run.json under ``timing``)."""
    ctx, result, log, took = run_one(loaded, cfg, seed)
    static, params = cfg.static, cfg.params
    planner = static.planner
    ring = catalog.ring_of(planner, params)
    row = records.trial_row(result, planner, loaded.name, seed)
    views = records.view_rows(log, planner, loaded.name, seed)
    arrays = {**log_arrays(log), **replay_views(loaded, ctx, cfg, log, seed)}
    scene_file = pathlib.Path(scene_file).resolve()
    meta = output.manifest(
        command,
        planner=planner,
        scene=loaded.name,
        scene_file=str(scene_file),
        scene_sha256=output.sha256_file(scene_file),
        seed=int(seed),
        preset=preset,
        noise=bool(float(params.noise_on) > 0.5),
        image_size=static.image_size,
        focal_px=float(intrinsics(static, params)[0]),
        # What the figures draw: the ring the planner samples about its estimate and its
        # rear arc (a planner that samples none: the true picking ring, no arc).
        ring_radius_m=ring[0] if ring else oracle.TRUE_RING.radius_m,
        rear_arc_deg=ring[1] if ring else 0.0,
        static=dataclasses.asdict(static),
        params=params_record(params),
        timing=took,
    )
    output.write_json(out_dir / TRIAL_FILE, row)
    output.atomic_write_text(out_dir / VIEWS_CSV, records.csv_text(views, records.VIEW_FIELDS))
    output.write_npz(out_dir / VIEWS_NPZ, arrays)
    output.write_json(out_dir / RUN_FILE, meta)
    return row, took


def read_run(run_dir: pathlib.Path) -> RunRecord:
    """A run folder's files, read back (no kernel runs)."""
    run_dir = pathlib.Path(run_dir)
    for name in (TRIAL_FILE, RUN_FILE, VIEWS_CSV, VIEWS_NPZ):
        if not (run_dir / name).is_file():
            raise output.OutputError(f"{run_dir}: no {name} (not a `gsnbv run` folder?)")
    meta = output.read_json(run_dir / RUN_FILE)
    row = output.read_json(run_dir / TRIAL_FILE)
    with np.load(run_dir / VIEWS_NPZ) as npz:
        arrays = {name: npz[name] for name in npz.files}
    if "log_q" not in arrays:  # recorded before the log kept q: NaN, "not recorded"
        arrays["log_q"] = np.full((len(arrays["log_taken"]), 6), np.nan, np.float32)
    candidates = base.PlanInfo(
        *(arrays.pop(f"log_candidates_{name}") for name in base.PlanInfo._fields)
    )
    log = trial.ViewLog(*(arrays.pop(f"log_{name}") for name in LOG_FIELDS), candidates=candidates)
    return RunRecord(meta, row, records.read_views(run_dir / VIEWS_CSV), log, arrays)


def load_recorded_scene(meta: dict) -> scene_mod.LoadedScene:
    """The scene file a record names, checked against its recorded sha256."""
    path = pathlib.Path(meta["scene_file"])
    if not path.is_file():
        raise output.OutputError(f"the recorded scene file {path} is gone")
    digest = output.sha256_file(path)
    if digest != meta["scene_sha256"]:
        raise output.OutputError(
            f"{path} changed since it was recorded (sha256 {digest[:12]}..., "
            f"recorded {meta['scene_sha256'][:12]}...): re-run instead of redrawing"
        )
    return scene_mod.load_scene(path)
