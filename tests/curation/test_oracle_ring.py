"""The oracle's ring is a scene-level policy (``oracle.OracleRing``), not a planner's knob:
its default is SPEC's true picking ring, and the oracle on it gives what it gave when
the ring came from ``StaticConfig.ring_points`` and GS-NBV's ``ring_radius``."""

from __future__ import annotations

import json
import math

import jax.numpy as jnp
import numpy as np
import pytest

from gsnbv_jax.curation import canopy_stats, oracle
from gsnbv_jax.sim import scene
from gsnbv_jax.sim.arm import load_arm

RING = oracle.OracleRing(0.21, 440)


def numpy_ring(center, axis, radius: float, n: int) -> tuple[np.ndarray, np.ndarray]:
    """SPEC §5's ring, in plain float64 numpy: azimuth k 2 pi / n from the projection of
    world +x onto the plane normal to the fruit axis, toward axis x e0."""
    axis = np.asarray(axis, np.float64) / np.linalg.norm(axis)
    x = np.array([1.0, 0.0, 0.0])
    e0 = x - (x @ axis) * axis
    e0 /= np.linalg.norm(e0)
    e1 = np.cross(axis, e0)
    theta = np.arange(n) * (2 * np.pi / n)
    points = np.asarray(center, np.float64) + radius * (
        np.cos(theta)[:, None] * e0 + np.sin(theta)[:, None] * e1
    )
    return theta, points


def test_the_default_ring_is_the_true_picking_ring():
    assert oracle.OracleRing() == oracle.TRUE_RING == RING == (0.21, 440)
    assert RING.points == round(2 * math.pi * RING.radius_m / 0.003)  # one a 3 mm voxel


@pytest.mark.parametrize("name", ["paper_group1", "paper_dense_group2"])
def test_ring_points_are_spec_ring_in_plain_numpy(name):
    s = scene.load_scene(scene.SCENES_DIR / f"{name}.xml").scene
    theta, points = oracle.ring_targets(s, RING)
    want_theta, want_points = numpy_ring(s.fruit_position, s.fruit_axis, 0.21, 440)
    assert theta.shape == (440,) and points.shape == (440, 3)
    np.testing.assert_allclose(np.asarray(theta), want_theta, atol=1e-6, rtol=0)
    np.testing.assert_allclose(np.asarray(points), want_points, atol=1e-6, rtol=0)
    np.testing.assert_array_equal(canopy_stats.ring_eyes(s, RING), np.asarray(points))
    half = canopy_stats.ring_eyes(s, oracle.OracleRing(0.105, 220))
    np.testing.assert_allclose(
        half, numpy_ring(s.fruit_position, s.fruit_axis, 0.105, 220)[1], atol=1e-6, rtol=0
    )


def _dense_record(group: str) -> dict:
    record = json.loads((scene.SCENES_DIR / "paper_dense.json").read_text())
    assert record["preset"] == "quick"
    return record["groups"][group]["stats"]


def test_oracle_on_the_true_ring_reaches_the_recorded_views(monkeypatch):
    """The oracle's IK on OracleRing(0.21, 440) (views not rendered: a few seconds) reaches
    the views scenes/paper_dense.json recorded, at the numpy ring's points."""
    want = _dense_record("2")
    loaded = scene.load_scene(scene.SCENES_DIR / "paper_dense_group2.xml")
    scored = []

    def unrendered(s, positions, rotations, static, params):
        scored.append(len(positions))
        zero = jnp.zeros(len(positions))
        return zero, zero, zero > 0

    monkeypatch.setattr(oracle, "_scores", unrendered)
    static, params = canopy_stats.shared_preset("quick")
    result = oracle.ring_oracle(loaded.scene, load_arm(), static, params, RING)
    theta, points = numpy_ring(loaded.scene.fruit_position, loaded.scene.fruit_axis, 0.21, 440)
    np.testing.assert_allclose(result.theta_deg, np.degrees(theta), atol=1e-4, rtol=0)
    assert int(result.reachable.sum()) == want["oracle_reachable_views"] == 229
    assert sum(scored) >= 229  # every reachable view sent to be scored (a padded batch)
    reached = {round(float(t), 2) for t in result.theta_deg[result.reachable]}  # as recorded
    assert set(want["oracle_pickable_theta_deg"]) <= reached
    gap = np.linalg.norm(result.position[result.reachable] - points[result.reachable], axis=1)
    assert gap.max() < 1e-3  # achieved within 1 mm of the ring point


@pytest.mark.slow
def test_oracle_on_the_true_ring_gives_the_recorded_dense_paper_statistics():
    """scenes/paper_dense.json recorded each dense paper scene's culled ring oracle at the
    quick preset when the ring was StaticConfig's 440 points at GS-NBV's 0.21 m; the
    oracle on OracleRing(0.21, 440) gives the same views (about a minute on 2 CPU cores,
    so slow; the unrendered check above is the quick one)."""
    group = "2"  # the one with the board: fewer oracle views, the board's arc missing
    want = _dense_record(group)
    loaded = scene.load_scene(scene.SCENES_DIR / f"paper_dense_group{group}.xml")
    got = canopy_stats.canopy_scene_stats(loaded, "quick", ring=RING)
    for key in (
        "oracle_reachable_views",
        "oracle_pickable_views",
        "oracle_pickable_fraction",
        "oracle_pickable_theta_deg",
        "oracle_best_theta_deg",
    ):
        assert got[key] == want[key], key
    assert got["oracle_best_s_pick"] == pytest.approx(want["oracle_best_s_pick"], abs=1e-6)
