"""Perception on the rendered paper scene against MuJoCo's C ray casting (SPEC §3)."""

from __future__ import annotations

import jax
import jax.numpy as jnp
import numpy as np
from mujoco_reference import c_depth_and_labels

from gsnbv_jax import camera, geometry
from gsnbv_jax.curation import scene_stats
from gsnbv_jax.perception import detector, scores
from gsnbv_jax.types import AVOCADO

POSITION_TOL_M = 1e-3  # float32 JAX vs float64 C points; the bound
TRUTH_TOL_M = 0.025  # the estimator averages the visible surface (SPEC §3): 1-2 cm in front


def _numpy_position(points: np.ndarray) -> np.ndarray:
    """SPEC §3 written out in numpy: mean of the points within mu +- 1 sigma on all axes."""
    mu, sigma = points.mean(axis=0), points.std(axis=0)
    keep = np.all(np.abs(points - mu) <= sigma, axis=1)
    return points[keep].mean(axis=0)


def _perceive(loaded, pose, cfg, scene=None):
    s = scene if scene is not None else loaded.scene
    params = cfg.params.replace(noise_on=0.0)
    from gsnbv_jax.sim import render

    depth, labels = render.render(s, pose, cfg.static, params)
    dets = detector.detect_from_labels(jax.random.key(0), labels, cfg.static, params)
    return scores.perceive(dets, depth, pose, cfg.static, params), params


def test_fruit_position_equals_numpy_mean_of_c_points(paper_scenes, quick):
    loaded = paper_scenes[1]
    s = loaded.scene
    eye = geometry.ring_points(s.fruit_position, s.fruit_axis, 0.21, jnp.radians(jnp.array([20.0])))
    for pose in (s.initial_pose, geometry.look_at(eye[0], s.fruit_position)):
        seen, params = _perceive(loaded, pose, quick)
        depth, labels = c_depth_and_labels(loaded, pose, quick.static, params)
        mask = (labels == AVOCADO) & np.isfinite(depth)
        rays = np.asarray(camera.pixel_rays_world(pose, quick.static, params), np.float64)
        points = np.asarray(pose.position, np.float64) + rays[mask] * depth[mask][:, None]
        expected = _numpy_position(points)
        assert bool(seen.fruit_valid)
        np.testing.assert_allclose(
            np.asarray(seen.fruit_position_new), expected, atol=POSITION_TOL_M
        )


def test_fruit_position_near_truth_without_occluders(paper_scenes, quick):
    loaded = paper_scenes[1]
    clear = scene_stats.without_occluders(loaded.scene)
    seen, _ = _perceive(loaded, loaded.scene.initial_pose, quick, scene=clear)
    error = np.linalg.norm(
        np.asarray(seen.fruit_position_new) - np.asarray(loaded.scene.fruit_position)
    )
    assert error <= TRUTH_TOL_M
    assert bool(seen.pickable)  # nothing occludes the fruit
