"""Scene statistics of generated canopies: initial view and the oracle's pickable fraction.

The numbers are those ``gsnbv scene`` reports (``viz.scene.write_scene_report``): the
same renderer, noise-free detector, perception, ``scene_stats.visible_fraction`` and
``oracle.ring_oracle``, composed here without the images so a seed search can call
them in a loop. Scene statistics decide, never a planner.

A canopy has hundreds of geoms and the CPU renderer's cost is geoms x pixels, so the
oracle runs on a *culled* scene (``cull_for_views``): only geoms that can touch a ray
that matters to s_pick from some ring view. Those rays are the ones through the fruit
and peduncle, the surrounding curve R a few pixels outside the fruit, and, for R, the
depths up to d_fmin + d_offset behind the fruit's front; every such ray lies in a
capsule from the camera to each fruit or peduncle geom's bounding sphere (widened by
``margin``, extended ``behind`` past it). A geom outside all of them changes no
label or depth that s_pick reads, so the culled oracle equals the full one
(``tests/sim/test_canopy.py`` checks views of both).
"""

from __future__ import annotations

import dataclasses
import hashlib

import jax
import jax.numpy as jnp
import numpy as np

from gsnbv_jax import config, geometry, presets
from gsnbv_jax.curation import oracle, scene_stats
from gsnbv_jax.perception import detector, scores
from gsnbv_jax.sim import canopy, render
from gsnbv_jax.sim.arm import load_arm
from gsnbv_jax.sim.scene import FAR_AWAY, LoadedScene, load_scene_xml
from gsnbv_jax.types import BACKGROUND, GEOM_PLANE, NO_GEOM, Scene

CULL_MARGIN_M = 0.03  # R lies ~4 px (640 px) outside the fruit: < 1 cm at the ring
CULL_BEHIND_M = 0.10  # d_offset 0.06 behind the fruit's front, with room
CAPACITY_STEP = 16  # culled scenes padded to a multiple of this (fewer recompiles)


def cull_for_views(
    scene: Scene,
    eyes: np.ndarray,
    margin: float = CULL_MARGIN_M,
    behind: float = CULL_BEHIND_M,
    capacity: int | None = None,
    min_capacity: int = 0,
) -> Scene:
    """``scene`` keeping only geoms that may change s_pick from a camera at any of
    ``eyes`` (N, 3) looking at the fruit; planes, fruit, peduncle and obstacles stay.
    Padded to ``capacity``, else to a multiple of CAPACITY_STEP of at least
    ``min_capacity`` (one padded shape: one compile for every scene, as a GPU wants)."""
    eyes = np.atleast_2d(np.asarray(eyes, np.float64))
    gtype = np.asarray(scene.geom_type)
    cls = np.asarray(scene.geom_class)
    pos = np.asarray(scene.geom_pos, np.float64)
    rad = np.asarray(scene.geom_radius, np.float64)
    real = gtype != NO_GEOM
    target = real & (cls != BACKGROUND)
    keep = target | (real & (gtype == GEOM_PLANE)) | np.asarray(scene.geom_obstacle)
    tc, tr = pos[target], rad[target]  # (T, 3), (T,)
    candidates = np.flatnonzero(real & ~keep)
    g, gr = pos[candidates], rad[candidates]  # (G, 3), (G,)
    for eye in eyes:
        axis = tc - eye  # (T, 3)
        length = np.linalg.norm(axis, axis=1)
        u = axis / np.maximum(length, 1e-9)[:, None]
        far = length + tr + behind
        rel = g[None, :, :] - eye[None, None, :]  # (1, G, 3)
        t = np.clip(np.einsum("tgk,tk->tg", rel, u), 0.0, far[:, None])
        closest = eye[None, None, :] + t[..., None] * u[:, None, :]
        dist = np.linalg.norm(g[None] - closest, axis=2)  # (T, G)
        hit = np.any(dist <= (gr[None, :] + tr[:, None] + margin), axis=0)
        keep[candidates[hit]] = True
    idx = np.flatnonzero(keep)
    n = len(idx)
    cap = capacity or max(int(-(-n // CAPACITY_STEP) * CAPACITY_STEP), min_capacity)
    if cap < n:
        raise ValueError(f"culled scene has {n} geoms, more than capacity {cap}")
    pad = cap - n

    def take(a, fill):
        a = np.asarray(a)
        tail = np.broadcast_to(np.asarray(fill, a.dtype), (pad, *a.shape[1:]))
        return jnp.asarray(np.concatenate([a[idx], tail]))

    return dataclasses.replace(
        scene,
        geom_type=take(scene.geom_type, NO_GEOM),
        geom_size=take(scene.geom_size, 0.0),
        geom_pos=take(scene.geom_pos, FAR_AWAY),
        geom_mat=take(scene.geom_mat, np.eye(3)),
        geom_class=take(scene.geom_class, 0),
        geom_obstacle=take(scene.geom_obstacle, False),
        geom_radius=take(scene.geom_radius, 0.0),
    )


_render = jax.jit(render.render, static_argnums=2)
_perceive = jax.jit(scores.perceive, static_argnums=3)


def initial_view_stats(scene: Scene, static, params, min_capacity: int = 0) -> dict:
    """Visible fraction, s_dis, unoccluded rate, s_pick and pickable of the initial view
    (noise off), as ``gsnbv scene`` computes them."""
    pose = scene.initial_pose
    view = cull_for_views(scene, np.asarray(pose.position)[None], min_capacity=min_capacity)
    depth, labels = _render(view, pose, static, params)
    _, clear = _render(scene_stats.without_occluders(view), pose, static, params)
    noise_free = params.replace(noise_on=0.0)
    dets = detector.detect_from_labels(jax.random.key(0), labels, static, noise_free)
    seen = _perceive(dets, depth, pose, static, noise_free)
    labels, clear = np.asarray(labels), np.asarray(clear)
    return {
        "visible_fraction": float(scene_stats.visible_fraction(labels, clear)),
        "fruit_pixels_visible": int((labels == 1).sum()),
        "fruit_pixels_unoccluded": int((clear == 1).sum()),
        "peduncle_pixels_visible": int((labels == 2).sum()),
        "s_dis": float(seen.s_dis),
        "unoccluded_rate": float(seen.unoccluded),
        "s_pick": float(seen.s_pick),
        "pickable": bool(seen.pickable),
        "culled_geoms": int(np.sum(np.asarray(view.geom_type) != NO_GEOM)),
    }


def ring_eyes(scene: Scene, ring: oracle.OracleRing) -> np.ndarray:
    """Every point of ``ring`` (the oracle's targets; achieved poses lie within 1 mm)."""
    return np.asarray(oracle.ring_targets(scene, ring)[1])


def culled_ring_oracle(
    scene: Scene,
    arm,
    static,
    params,
    ring: oracle.OracleRing,
    min_capacity: int = 0,
) -> oracle.OracleResult:
    """``oracle.ring_oracle`` on the scene culled to the ring views (same result)."""
    eyes = ring_eyes(scene, ring)
    culled = cull_for_views(scene, eyes, margin=CULL_MARGIN_M + 0.005, min_capacity=min_capacity)
    return oracle.ring_oracle(culled, arm, static, params, ring)


def shared_preset(preset_name: str):
    """(static, params) of a preset with the shared knobs only: scene statistics read no
    planner's knobs, so they need no planner (``presets.static``, ``config.Params``).
    The oracle's ring is no part of it (``oracle.OracleRing``, passed on its own)."""
    return presets.static(preset_name), config.Params()


def canopy_scene_stats(
    loaded: LoadedScene,
    preset_name: str = "quick",
    arm=None,
    *,
    ring: oracle.OracleRing,
    result_out: list | None = None,
    min_capacity: int = 0,
) -> dict:
    """Initial-view pickable, unoccluded rate and visible fraction, and the oracle's
    pickable fraction of the reachable ``ring`` (the hard suite's stratum).

    ``result_out``, when given, receives the ``OracleResult`` (for the best view's pose);
    ``min_capacity`` pads the culled scenes to one shape (``cull_for_views``)."""
    static, params = shared_preset(preset_name)
    scene = loaded.scene
    if arm is None:
        arm = load_arm(base=tuple(float(v) for v in np.asarray(scene.arm_base)))
    stats = {"scene": loaded.name, "preset": preset_name, "image_size": static.image_size}
    stats.update(initial_view_stats(scene, static, params, min_capacity))
    result = culled_ring_oracle(scene, arm, static, params, ring, min_capacity)
    if result_out is not None:
        result_out.append(result)
    stats.update(oracle_summary(result))
    return stats


def oracle_summary(result: oracle.OracleResult, with_pose: bool = False) -> dict:
    """The ring oracle's statistics as scene records keep them (``oracle_*`` keys); with
    ``with_pose`` the best view's achieved position and quaternion too."""
    theta = result.theta_deg
    reachable = int(result.reachable.sum())
    picks = int(result.pickable.sum())
    best = result.best
    out = {
        "oracle_reachable_views": reachable,
        "oracle_pickable_views": picks,
        "oracle_pickable_fraction": picks / reachable if reachable else 0.0,
        "oracle_pickable_theta_deg": [round(float(t), 2) for t in theta[result.pickable]],
        "oracle_best_theta_deg": round(float(theta[best]), 2) if best >= 0 else None,
        "oracle_best_s_pick": float(result.s_pick[best]) if best >= 0 else None,
    }
    if with_pose and best >= 0:
        out["oracle_best_position"] = [round(float(v), 6) for v in result.position[best]]
        quat = np.asarray(geometry.mat_to_quat(result.rotation[best]))
        out["oracle_best_quat"] = [round(float(v), 6) for v in quat]
    return out


# SPEC §1 targets of a paper-like scene, the brief's for the dense paper scenes.
DENSE_TARGETS = {
    "visible_fraction": (0.25, 0.31),
    "unoccluded_rate": (0.6, 0.8),
    "min_oracle_pickable": 5,
}


def _initial_ok(stats: dict, targets=DENSE_TARGETS) -> bool:
    lo, hi = targets["visible_fraction"]
    ulo, uhi = targets["unoccluded_rate"]
    return (
        lo <= stats["visible_fraction"] <= hi
        and ulo <= stats["unoccluded_rate"] <= uhi
        and not stats["pickable"]
    )


def dense_paper_stats(seed: int, preset_name: str = "quick", arm=None, initial_only=False):
    """Both groups' scene statistics for one dense-paper seed: {group: stats}, the oracle
    on the true picking ring (``oracle.TRUE_RING``); with ``initial_only`` just the
    initial view (the cheap first filter)."""
    static, params = shared_preset(preset_name)
    out = {}
    for group in (1, 2):
        xml = canopy.dense_paper_xml(group, seed)
        loaded = load_scene_xml(xml, f"paper_dense_group{group}")
        if initial_only:
            out[group] = initial_view_stats(loaded.scene, static, params)
            if not _initial_ok(out[group]):
                break  # Group 1 fails: Group 2 (the same canopy) need not be rendered
        else:
            out[group] = canopy_scene_stats(loaded, preset_name, arm, ring=oracle.TRUE_RING)
    return out


def find_dense_paper_seed(
    seeds, preset_name: str = "quick", log=print, targets=DENSE_TARGETS, also_initial=()
):
    """The first seed whose two dense paper scenes meet ``targets`` (initial view of
    both groups, at ``preset_name`` and at each preset of ``also_initial``, then the
    oracle of both at ``preset_name``): (seed, {group: stats}), or None."""
    arm = load_arm()
    for seed in seeds:
        first = dense_paper_stats(seed, preset_name, initial_only=True)
        brief = {
            g: (round(s["visible_fraction"], 3), round(s["unoccluded_rate"], 3))
            for g, s in first.items()
        }
        if len(first) < 2 or not all(_initial_ok(s, targets) for s in first.values()):
            log(f"seed {seed}: initial view (visible, unoccluded) {brief}: no")
            continue
        other = {name: dense_paper_stats(seed, name, initial_only=True) for name in also_initial}
        if not all(
            len(st) == 2 and all(_initial_ok(s, targets) for s in st.values())
            for st in other.values()
        ):
            got = {
                name: {
                    g: (round(s["visible_fraction"], 3), round(s["unoccluded_rate"], 3))
                    for g, s in st.items()
                }
                for name, st in other.items()
            }
            log(f"seed {seed}: initial view {brief} at {preset_name}, {got}: no")
            continue
        full = dense_paper_stats(seed, preset_name, arm)
        picks = {g: s["oracle_pickable_views"] for g, s in full.items()}
        log(f"seed {seed}: initial view {brief}, oracle pickable {picks}")
        if (
            all(_initial_ok(s, targets) for s in full.values())
            and min(picks.values()) >= targets["min_oracle_pickable"]
        ):
            return seed, full
    return None


def dense_paper_record(seed: int, stats: dict, preset_name: str = "quick") -> dict:
    """scenes/paper_dense.json: the seed, the generator config, each file's sha256 and
    its statistics (``dense_paper_stats`` at ``preset_name``)."""
    groups = {}
    for group in (1, 2):
        tree = canopy.dense_paper_canopy(group, seed)
        text = canopy.dense_paper_xml(group, seed)
        groups[str(group)] = {
            "file": f"paper_dense_group{group}.xml",
            "sha256": hashlib.sha256(text.encode()).hexdigest(),
            "leaves": len(tree.layout.leaves),
            "branches": len(tree.layout.branches),
            "boards": len(tree.layout.boards),
            "lad_target": round(tree.lad, 3),
            "lad_achieved": round(tree.achieved_lad, 3),
            "crown_center": [round(v, 4) for v in tree.crown_center],
            "crown_half": [round(v, 4) for v in tree.crown_half],
            "stats": stats[group],
        }
    return {
        "seed": seed,
        "preset": preset_name,
        # The committed scenes/paper_dense.json's words: the search ran when this module
        # was study.canopy_stats, and a rewritten record should match it byte for byte.
        "chosen_by": "scene statistics only (study.canopy_stats.find_dense_paper_seed): "
        "the first seed whose Group 1 and 2 initial views meet the targets (at the "
        "quick and the paper preset) and whose culled ring oracle (quick) finds enough "
        "pickable views",
        "targets": DENSE_TARGETS,
        "config": dataclasses.asdict(canopy.DENSE_PAPER_CONFIG),
        "capacity": canopy.DENSE_PAPER_CONFIG.capacity,
        "groups": groups,
    }
