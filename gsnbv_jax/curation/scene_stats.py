"""What ``gsnbv scene`` reports about a scene's initial view (SPEC §1 targets).

``write_scene_record`` computes and writes a scene folder: ``stats.json`` (the
statistics, each described in its ``"fields"``, and the ring oracle's pickable arcs),
``oracle_views.csv`` (every oracle view on the true ring), ``scene.npz`` (the initial
view's z-depth, labels, per-pixel geom id, and the masks the overlay draws: contour C,
ring R, the occluding ring pixels) and ``scene.json`` (scene file, sha256, camera);
``viz.scene`` draws its PNGs from those files.
"""

from __future__ import annotations

import dataclasses
import pathlib

import jax
import jax.numpy as jnp
import numpy as np
from jaxtyping import Array, Float, Int

from gsnbv_jax import backend, camera, config, presets
from gsnbv_jax.camera import intrinsics
from gsnbv_jax.curation import oracle
from gsnbv_jax.files import output
from gsnbv_jax.perception import scores
from gsnbv_jax.perception.sense import sense
from gsnbv_jax.sim import render
from gsnbv_jax.sim.arm import load_arm
from gsnbv_jax.sim.scene import LoadedScene
from gsnbv_jax.types import AVOCADO, BACKGROUND, NO_GEOM, PEDUNCLE, Scene

STATS_FILE = "stats.json"
SCENE_FILE = "scene.json"
ARRAYS_FILE = "scene.npz"
ORACLE_FILE = "oracle_views.csv"
ORACLE_FIELDS = ("theta_deg", "reachable", "s_pick", "unoccluded", "pickable")

# What each stats.json entry is (written into the file as its "fields").
FIELDS = {
    "scene": "the scene's name",
    "preset": "the config preset it was rendered at (paper: 640 px, quick: 320 px)",
    "image_size": "image width = height, px",
    "visible_fraction": "share of the fruit's unoccluded silhouette that is visible: "
    "fruit_pixels_visible / fruit_pixels_unoccluded",
    "fruit_pixels_visible": "fruit (avocado) pixels in the initial view, occluders in place",
    "fruit_pixels_unoccluded": "fruit pixels in the same view with every background geom "
    "removed (the whole silhouette)",
    "peduncle_pixels_visible": "peduncle pixels in the initial view",
    "s_dis": "discoverability s_dis (docs/scores.md): 1 when fruit and peduncle are both "
    "detected and touch within the proximity radius, else 0",
    "unoccluded_rate": "1 - s_occ: share of the ring R around the fruit contour that is not "
    "nearer than the fruit's front (the rate a trial logs)",
    "s_pick": "picking score s_dis * unoccluded_rate",
    "pickable": "s_pick above the pick threshold (0.9): the initial view already suffices",
    "fruit_position_m": "the fruit position estimated from this view (world, m)",
    "fruit_axis": "the fruit axis estimated from this view (world, unit)",
    "oracle": "whether the ring oracle was computed (gsnbv scene: at the quick preset, or "
    "with --oracle); without it the oracle_* entries are null and oracle_views.csv is not "
    "written",
    "oracle_reachable_views": "views on the true picking ring (around the true fruit) the "
    "arm reaches, of the ring's samples",
    "oracle_reachable_theta_deg_range": "[min, max] ring azimuth of those reachable views, deg",
    "oracle_pickable_views": "reachable ring views whose s_pick passes the threshold",
    "oracle_pickable_arcs_deg": "those views as arcs [start, end] of ring azimuth, deg, "
    "counter-clockwise (end < start: the arc wraps through 0); every view is in "
    "oracle_views.csv",
    "oracle_best_theta_deg": "azimuth of the best pickable ring view, deg (null: none)",
    "oracle_best_s_pick": "its s_pick (null: none)",
}


ORACLE_KEYS = (
    "oracle_reachable_views",
    "oracle_reachable_theta_deg_range",
    "oracle_pickable_views",
    "oracle_pickable_arcs_deg",
    "oracle_best_theta_deg",
    "oracle_best_s_pick",
)


def without_occluders(scene: Scene) -> Scene:
    """The scene with every background geom removed (only fruit and peduncle remain)."""
    gone = scene.geom_class == BACKGROUND
    return dataclasses.replace(scene, geom_type=jnp.where(gone, NO_GEOM, scene.geom_type))


def visible_fraction(
    labels: Int[Array, "H W"], unoccluded_labels: Int[Array, "H W"]
) -> Float[Array, ""]:
    """Visible fruit pixels over the fruit's pixels with every occluder removed."""
    return jnp.sum(labels == AVOCADO) / jnp.maximum(jnp.sum(unoccluded_labels == AVOCADO), 1)


def value_range(values: np.ndarray) -> list[float] | None:
    """[min, max] rounded to 0.01, None for no values."""
    return [round(float(values.min()), 2), round(float(values.max()), 2)] if len(values) else None


def pickable_arcs(theta_deg: np.ndarray, pickable: np.ndarray) -> list[list[float]]:
    """Runs of pickable samples of an evenly sampled ring as [start, end] degrees; a run
    through the last sample and the first is one arc (its end below its start)."""
    flags = np.asarray(pickable, bool)
    n = len(flags)
    if not flags.any():
        return []
    if flags.all():
        return [[round(float(theta_deg[0]), 2), round(float(theta_deg[-1]), 2)]]
    start = int(np.flatnonzero(~flags)[0])  # begin the walk just after a gap
    arcs, run = [], []
    for i in range(start, start + n):
        if flags[i % n]:
            run.append(i % n)
        elif run:
            arcs.append(run)
            run = []
    if run:
        arcs.append(run)
    return [[round(float(theta_deg[r[0]]), 2), round(float(theta_deg[r[-1]]), 2)] for r in arcs]


def geom_ids(scene: Scene, pose, static, params) -> np.ndarray:
    """(H, W) int32: the geom each pixel's ray hits first (-1: no return before ``far``),
    cast as ``render.render`` casts (its XLA path)."""
    size = static.image_size
    chunk = backend.render_chunk(static)
    rays = camera.pixel_rays_world(pose, static, params).reshape(size // chunk, chunk * size, 3)
    depth, geom = jax.lax.map(lambda block: render.cast_rays(scene, pose.position, block), rays)
    depth, geom = depth.reshape(size, size), geom.reshape(size, size)
    return jnp.where((geom < 0) | (depth > params.far), -1, geom).astype(jnp.int32)


def oracle_stats(
    loaded: LoadedScene,
    static,
    params,
    ring: oracle.OracleRing,
    on_reachable=None,
    progress=None,
):
    """The oracle's entries of stats.json and its rows of oracle_views.csv, on ``ring``;
    ``on_reachable``/``progress``: ``oracle.ring_oracle``'s."""
    arm = load_arm(base=tuple(float(v) for v in np.asarray(loaded.scene.arm_base)))
    result = oracle.ring_oracle(
        loaded.scene, arm, static, params, ring, progress=progress, on_reachable=on_reachable
    )
    theta, best = result.theta_deg, result.best
    stats = {
        "oracle_reachable_views": int(result.reachable.sum()),
        "oracle_reachable_theta_deg_range": value_range(theta[result.reachable]),
        "oracle_pickable_views": int(result.pickable.sum()),
        "oracle_pickable_arcs_deg": pickable_arcs(theta, result.pickable),
        "oracle_best_theta_deg": round(float(theta[best]), 2) if best >= 0 else None,
        "oracle_best_s_pick": float(result.s_pick[best]) if best >= 0 else None,
    }
    views = [
        {
            "theta_deg": round(float(t), 3),
            "reachable": int(r),
            "s_pick": round(float(sp), 4),
            "unoccluded": round(float(u), 4),
            "pickable": int(pk),
        }
        for t, r, sp, u, pk in zip(
            theta, result.reachable, result.s_pick, result.unoccluded, result.pickable, strict=True
        )
    ]
    return stats, views


def scene_record(
    loaded: LoadedScene,
    preset_name: str,
    oracle_on: bool = True,
    on_reachable=None,
    progress=None,
    *,
    ring: oracle.OracleRing,
) -> tuple[dict, dict[str, np.ndarray]]:
    """The initial view's statistics and arrays, noise off, plus the oracle on ``ring``
    (SPEC §1, §8) where ``oracle_on``: (stats, arrays), arrays the (H, W) ``depth`` (float32),
    ``labels`` (uint8), ``geom`` (int32, -1 = no return) and bool ``contour``, ``ring``,
    ``occluding`` (the ring pixels nearer than the fruit front + occlusion offset), and
    stats["oracle_views"] every ring view (popped into oracle_views.csv by
    ``write_scene_record``; none without the oracle, whose entries are then null)."""
    static, params = presets.static(preset_name), config.Params()
    depth, labels, clear, seen, geom = _initial_view(loaded, static, params)
    valid = np.asarray(scores.valid_depth(depth, params))
    near = np.where(valid, depth, np.inf) < float(seen.d_fmin) + float(params.occlusion_offset)
    occluding = np.asarray(seen.ring) & valid & near
    if oracle_on:
        entries, views = oracle_stats(loaded, static, params, ring, on_reachable, progress)
    else:
        entries, views = dict.fromkeys(ORACLE_KEYS), []
    stats = {
        **_initial_stats(loaded, preset_name, static, labels, clear, seen),
        "oracle": oracle_on,
        **entries,
        "fields": FIELDS,
        "oracle_views": views,
    }
    arrays = {
        "depth": depth.astype(np.float32),
        "labels": labels.astype(np.uint8),
        "geom": geom.astype(np.int32),
        "contour": np.asarray(seen.contour, bool),
        "ring": np.asarray(seen.ring, bool),
        "occluding": occluding,
    }
    return stats, arrays


def _initial_view(loaded: LoadedScene, static, params):
    """The initial view, noise off: (depth, labels, the labels without occluders, the
    perception, the geom ids), the images as numpy."""
    pose = loaded.scene.initial_pose
    render_fn = jax.jit(render.render, static_argnums=2)
    depth, labels = render_fn(loaded.scene, pose, static, params)
    _, clear = render_fn(without_occluders(loaded.scene), pose, static, params)
    noise_free = params.replace(noise_on=0.0)
    sense_fn = jax.jit(sense, static_argnums=(1, 2))
    _, _, seen = sense_fn(
        jax.random.key(0), static, oracle.LABEL_DETECTOR, loaded.scene, pose, noise_free
    )
    geom = np.asarray(jax.jit(geom_ids, static_argnums=2)(loaded.scene, pose, static, params))
    depth, labels, clear = np.asarray(depth), np.asarray(labels), np.asarray(clear)
    return depth, labels, clear, seen, geom


def _initial_stats(loaded: LoadedScene, preset_name: str, static, labels, clear, seen) -> dict:
    """stats.json's entries of the initial view (those before the oracle's)."""
    return {
        "scene": loaded.name,
        "preset": preset_name,
        "image_size": static.image_size,
        "visible_fraction": float(visible_fraction(labels, clear)),
        "fruit_pixels_visible": int((labels == AVOCADO).sum()),
        "fruit_pixels_unoccluded": int((clear == AVOCADO).sum()),
        "peduncle_pixels_visible": int((labels == PEDUNCLE).sum()),
        "s_dis": float(seen.s_dis),
        "unoccluded_rate": float(seen.unoccluded),
        "s_pick": float(seen.s_pick),
        "pickable": bool(seen.pickable),
        "fruit_position_m": [round(float(v), 4) for v in np.asarray(seen.fruit_position_new)],
        "fruit_axis": [round(float(v), 4) for v in np.asarray(seen.fruit_axis_new)],
    }


def write_scene_record(
    loaded: LoadedScene,
    scene_file: pathlib.Path,
    out_dir: pathlib.Path,
    preset_name: str,
    command: str,
    oracle_on: bool = True,
    on_reachable=None,
    progress=None,
    *,
    ring: oracle.OracleRing,
) -> dict:
    """``gsnbv scene``'s computation: stats.json, scene.npz (the arrays) and scene.json
    (the scene file, its sha256, the camera; what ``viz.scene`` needs) and, with the
    oracle on ``ring`` (``oracle_on``), oracle_views.csv. Returns the stats."""
    stats, arrays = scene_record(loaded, preset_name, oracle_on, on_reachable, progress, ring=ring)
    oracle_views = stats.pop("oracle_views")
    static, params = presets.static(preset_name), config.Params()
    pose = loaded.scene.initial_pose
    scene_file = pathlib.Path(scene_file).resolve()
    meta = output.manifest(
        command,
        scene=loaded.name,
        scene_file=str(scene_file),
        scene_sha256=output.sha256_file(scene_file),
        preset=preset_name,
        image_size=static.image_size,
        focal_px=float(intrinsics(static, params)[0]),
        camera_position=np.asarray(pose.position).tolist(),
        camera_rotation=np.asarray(pose.rotation).tolist(),  # R_world_cam (SPEC §2)
        pick_threshold=float(params.pick_threshold),
    )
    output.write_npz(out_dir / ARRAYS_FILE, arrays)
    if oracle_on:
        output.atomic_write_text(
            out_dir / ORACLE_FILE, output.csv_text(oracle_views, ORACLE_FIELDS)
        )
    else:
        (out_dir / ORACLE_FILE).unlink(missing_ok=True)  # not this record's
    output.write_json(out_dir / STATS_FILE, stats)
    output.write_json(out_dir / SCENE_FILE, meta)
    return stats
