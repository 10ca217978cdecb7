"""Procedural canopies (sim/canopy.py), their culled statistics and the dense paper scenes."""

from __future__ import annotations

import hashlib
import json
import math

import jax
import jax.numpy as jnp
import numpy as np
import pytest
from mujoco_reference import c_depth_and_labels

from gsnbv_jax import config, geometry
from gsnbv_jax.curation import canopy_stats, oracle, scene_stats
from gsnbv_jax.perception import detector
from gsnbv_jax.sim import canopy, scene
from gsnbv_jax.sim.builder import fruit_axis_vector, layout_to_mjcf, peduncle_tip_world

SEEDS = (0, 1, 2, 3)
CFG = canopy.CanopyConfig()


@pytest.fixture(scope="module")
def canopies():
    return {s: canopy.generate_canopy(s) for s in SEEDS}


@pytest.fixture(scope="module")
def loaded(canopies):
    return {
        s: scene.load_scene_xml(layout_to_mjcf(c.layout, f"canopy{s}"), f"canopy{s}")
        for s, c in canopies.items()
    }


def test_deterministic_for_a_seed():
    assert canopy.canopy_xml(7) == canopy.canopy_xml(7)
    rng_a, rng_b = np.random.default_rng(7), np.random.default_rng(7)
    assert canopy.generate_canopy(rng_a).layout == canopy.generate_canopy(rng_b).layout


def test_different_seeds_differ():
    texts = {canopy.canopy_xml(s) for s in range(5)}
    assert len(texts) == 5


def test_leaf_count_and_sizes_in_range(canopies):
    for c in canopies.values():
        leaves = c.layout.leaves
        assert CFG.leaf_count[0] <= len(leaves) <= min(CFG.leaf_count[1], CFG.max_leaves)
        length = np.array([2 * lf.half_length for lf in leaves])
        width = np.array([2 * lf.half_width for lf in leaves])
        assert length.min() >= 0.08 and length.max() <= 0.25
        assert width.min() >= 0.03 - 1e-12 and width.max() <= 0.10 + 1e-12
        assert np.all(width < length)
        assert 1.0 <= c.achieved_lad <= 4.0  # m^2/m^3, near the drawn 2-3 (count clip)


def test_fruit_tilt_at_most_20_degrees(loaded):
    for s in range(20):
        axis = fruit_axis_vector(canopy.generate_canopy(s).layout)
        assert math.degrees(math.acos(axis[2])) <= 20.0 + 1e-9
    for ls in loaded.values():
        axis = np.asarray(ls.scene.fruit_axis)
        assert math.degrees(math.acos(min(float(axis[2]), 1.0))) <= 20.0 + 1e-3


def test_every_file_loads_and_shares_the_capacity(loaded):
    ngeoms = {ls.model.ngeom for ls in loaded.values()}
    assert ngeoms == {CFG.capacity}
    boxes = {
        (tuple(np.asarray(ls.scene.map_min)), tuple(np.asarray(ls.scene.map_max)))
        for ls in loaded.values()
    }
    assert len(boxes) == 1
    assert all(np.allclose(ls.scene.arm_base, 0.0) for ls in loaded.values())
    for ls in loaded.values():  # the fruit lies in the map box; the camera 0.26-0.40 away
        s = ls.scene
        assert np.all(s.fruit_position > s.map_min) and np.all(s.fruit_position < s.map_max)
        dist = float(jnp.linalg.norm(s.initial_pose.position - s.fruit_position))
        assert 0.26 - 1e-4 <= dist <= 0.40 + 1e-4
        assert ls.geom_names.count("leaf_0") == 1


def test_boards_are_obstacles():
    with_board = [s for s in range(30) if canopy.generate_canopy(s).layout.boards]
    assert with_board, "board_probability 0.3 gives a board within 30 seeds"
    ls = scene.load_scene_xml(canopy.canopy_xml(with_board[0]), "board")
    assert "obstacle_board" in ls.geom_names
    assert int(np.asarray(ls.scene.geom_obstacle).sum()) == 1


def _tip_distance(points, tips):
    return np.min(np.linalg.norm(points[:, None] - tips[None], axis=2), axis=1)


def test_leaves_cluster_toward_branch_tips(canopies):
    """Leaf centres lie nearer the twig tips than points spread over the crown do."""
    rng = np.random.default_rng(0)
    for c in canopies.values():
        leaves = np.array([lf.center for lf in c.layout.leaves])
        centre, half = np.asarray(c.crown_center), np.asarray(c.crown_half)
        pts = rng.uniform(-1, 1, (4000, 3))
        pts = centre + half * pts[np.sum(pts**2, axis=1) < 1][: len(leaves)]

        near_leaf = _tip_distance(leaves, c.tips)
        assert np.median(near_leaf) < 0.6 * np.median(_tip_distance(pts, c.tips))


def test_fruit_hangs_from_a_branch(canopies):
    for c in canopies.values():
        tip = peduncle_tip_world(c.layout)
        assert any(np.allclose(b.end, tip) for b in c.layout.branches)


def test_render_matches_c_at_the_initial_view(loaded):
    """The JAX render of a canopy's initial view agrees with MuJoCo C mj_multiRay."""
    cfg = config.Config(*canopy_stats.shared_preset("quick"))
    ls = loaded[SEEDS[0]]
    pose = ls.scene.initial_pose
    static = cfg.static
    depth, labels = (
        np.asarray(a) for a in canopy_stats._render(ls.scene, pose, static, cfg.params)
    )
    ref_depth, ref_labels = c_depth_and_labels(ls, pose, static, cfg.params)
    both = np.isfinite(depth) & np.isfinite(ref_depth)
    gap = np.subtract(depth, ref_depth, out=np.zeros(depth.shape), where=both)
    close = np.where(both, np.abs(gap) <= 1e-3, np.isfinite(depth) == np.isfinite(ref_depth))
    assert ((labels == ref_labels) & close).mean() >= 0.999
    assert (labels == 0).mean() < 0.99  # the canopy fills part of the view


def test_culled_views_equal_full_views(loaded):
    """The culled scene gives the same s_pick inputs (fruit, peduncle, R) as the full one."""
    cfg = config.Config(*canopy_stats.shared_preset("quick"))
    static, params = cfg.static, cfg.params.replace(noise_on=0.0)
    ls = loaded[SEEDS[1]]
    s = ls.scene
    eyes = canopy_stats.ring_eyes(s, oracle.TRUE_RING)
    culled = canopy_stats.cull_for_views(s, eyes)
    n_full = int(np.sum(np.asarray(s.geom_type) >= 0))
    n_culled = int(np.sum(np.asarray(culled.geom_type) >= 0))
    assert n_culled < n_full
    for k in (25, 135):  # about 20 and 110 degrees
        pose = geometry.look_at(jnp.asarray(eyes[k]), s.fruit_position)
        views = []
        for sc in (s, culled):
            depth, labels = canopy_stats._render(sc, pose, static, params)
            dets = detector.detect_from_labels(jax.random.key(0), labels, static, params)
            seen = canopy_stats._perceive(dets, depth, pose, static, params)
            views.append((np.asarray(labels), float(seen.s_pick), float(seen.unoccluded)))
        (l_full, sp_full, un_full), (l_cul, sp_cul, un_cul) = views
        fruit_zone = (l_full > 0) | (l_cul > 0)
        assert np.array_equal(l_full[fruit_zone], l_cul[fruit_zone])
        assert sp_full == sp_cul and un_full == un_cul


def test_dense_paper_scenes_match_the_generator():
    record = json.loads((scene.SCENES_DIR / "paper_dense.json").read_text())
    assert record["seed"] == canopy.DENSE_PAPER_SEED
    for group in (1, 2):
        path = scene.SCENES_DIR / f"paper_dense_group{group}.xml"
        text = canopy.dense_paper_xml(group)
        assert path.read_text() == text
        digest = hashlib.sha256(text.encode()).hexdigest()
        assert record["groups"][str(group)]["sha256"] == digest
        ls = scene.load_scene(path)
        assert np.allclose(ls.scene.fruit_position, (0.01, -0.36, 0.559), atol=1e-6)
        assert ("obstacle_board" in ls.geom_names) == (group == 2)


def test_dense_paper_record_meets_the_targets():
    record = json.loads((scene.SCENES_DIR / "paper_dense.json").read_text())
    for group in (1, 2):
        st = record["groups"][str(group)]["stats"]
        assert 0.25 <= st["visible_fraction"] <= 0.31
        assert 0.6 <= st["unoccluded_rate"] <= 0.8
        assert not st["pickable"]
        assert st["oracle_pickable_views"] >= 5


def test_initial_view_stats_equal_the_unculled_view(loaded):
    """curation.canopy_stats.initial_view_stats (culled) against the full scene's numbers."""
    cfg = config.Config(*canopy_stats.shared_preset("quick"))
    static, params = cfg.static, cfg.params.replace(noise_on=0.0)
    s = loaded[SEEDS[0]].scene
    stats = canopy_stats.initial_view_stats(s, static, params)
    pose = s.initial_pose
    depth, labels = canopy_stats._render(s, pose, static, params)
    _, clear = canopy_stats._render(scene_stats.without_occluders(s), pose, static, params)
    dets = detector.detect_from_labels(jax.random.key(0), labels, static, params)
    seen = canopy_stats._perceive(dets, depth, pose, static, params)
    assert stats["visible_fraction"] == float(scene_stats.visible_fraction(labels, clear))
    assert stats["unoccluded_rate"] == float(seen.unoccluded)
    assert stats["pickable"] == bool(seen.pickable)
    assert stats["culled_geoms"] < int(np.sum(np.asarray(s.geom_type) >= 0))
