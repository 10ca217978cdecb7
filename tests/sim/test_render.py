"""The JAX renderer against MuJoCo's C ray casting (mj_multiRay), pixel for pixel."""

from __future__ import annotations

import jax.numpy as jnp
import numpy as np
import pytest
from mujoco_reference import c_depth_and_labels

from gsnbv_jax import geometry
from gsnbv_jax.sim import render

# float32 intersections against C's float64: grazing rays at thin leaf edges may
# flip; SPEC/issue tolerance is 99.9 % of labels and 1 mm of depth.
MIN_LABEL_AGREEMENT = 0.999
DEPTH_TOL_M = 1e-3
LAYOUT_FLOAT_TOL = 1e-5


def _poses(loaded):
    s = loaded.scene
    fruit = np.asarray(s.fruit_position)
    poses = [s.initial_pose]
    for theta_deg in (20.0, 75.0, 150.0, 250.0):
        eye = geometry.ring_points(
            jnp.asarray(fruit), s.fruit_axis, 0.21, jnp.radians(jnp.array([theta_deg]))
        )[0]
        poses.append(geometry.look_at(eye, fruit))
    poses.append(geometry.look_at(jnp.array([0.3, -0.2, 0.8]), jnp.array([0.0, -0.5, 0.45])))
    return poses


def _check(loaded, static, params, render_fn):
    for pose in _poses(loaded):
        depth, labels = (np.asarray(a) for a in render_fn(loaded.scene, pose, static, params))
        ref_depth, ref_labels = c_depth_and_labels(loaded, pose, static, params)
        # A pixel agrees when its label matches and both have no return or both have
        # returns within DEPTH_TOL_M. Grazing rays at a thin leaf's rim may hit the leaf
        # in one and what lies behind it in the other: such pixels spend the same
        # 0.1 % budget as label flips.
        both = np.isfinite(depth) & np.isfinite(ref_depth)
        gap = np.subtract(depth, ref_depth, out=np.zeros(depth.shape), where=both)
        close = np.where(
            both, np.abs(gap) <= DEPTH_TOL_M, np.isfinite(depth) == np.isfinite(ref_depth)
        )
        agree = (labels == ref_labels) & close
        assert agree.mean() >= MIN_LABEL_AGREEMENT
        assert (labels == 1).sum() > 0 or pose is not loaded.scene.initial_pose


@pytest.mark.parametrize("group", [1, 2])
def test_render_matches_c_quick(group, paper_scenes, quick, render_fn):
    _check(paper_scenes[group], quick.static, quick.params, render_fn)


@pytest.mark.slow
@pytest.mark.parametrize("group", [1, 2])
def test_render_matches_c_paper(group, paper_scenes, paper, render_fn):
    _check(paper_scenes[group], paper.static, paper.params, render_fn)


def test_padding_geoms_never_hit(paper_scenes, quick, render_fn):
    """A scene padded to a larger capacity renders identically (families batch)."""
    from gsnbv_jax.sim import scene as scene_mod

    loaded = paper_scenes[1]
    padded = scene_mod.load_model(loaded.model, "padded", capacity=loaded.model.ngeom + 7)
    pose = loaded.scene.initial_pose
    a = render_fn(loaded.scene, pose, quick.static, quick.params)
    b = render_fn(padded.scene, pose, quick.static, quick.params)
    assert np.array_equal(np.asarray(a[1]), np.asarray(b[1]))
    # Another geom count changes XLA's vectorisation, so float rounding may differ
    # (DESIGN: across batch layouts floats agree within 1e-5).
    np.testing.assert_allclose(np.asarray(a[0]), np.asarray(b[0]), atol=LAYOUT_FLOAT_TOL)


def test_depth_noise_is_seeded(quick):
    import jax

    depth = jnp.full((8, 8), 0.3).at[0, 0].set(jnp.inf)
    a = render.add_depth_noise(jax.random.key(0), depth, quick.params)
    b = render.add_depth_noise(jax.random.key(0), depth, quick.params)
    c = render.add_depth_noise(jax.random.key(1), depth, quick.params)
    off = render.add_depth_noise(jax.random.key(0), depth, quick.params.replace(noise_on=0.0))
    assert np.array_equal(np.asarray(a), np.asarray(b))
    assert not np.array_equal(np.asarray(a), np.asarray(c))
    assert np.array_equal(np.asarray(off), np.asarray(depth))
    assert np.isinf(np.asarray(a)[0, 0])
    assert 0.0003 < float(jnp.std(a[1:])) < 0.003  # sigma = 1 mm


def test_every_class_is_rendered(paper_scenes, quick, render_fn):
    loaded = paper_scenes[1]
    s = loaded.scene
    eye = geometry.ring_points(s.fruit_position, s.fruit_axis, 0.21, jnp.radians(jnp.array([20.0])))
    _, labels = render_fn(s, geometry.look_at(eye[0], s.fruit_position), quick.static, quick.params)
    assert set(np.unique(np.asarray(labels)).tolist()) == {0, 1, 2}


def test_pallas_kernel_matches_c_and_the_xla_path(paper_scenes, quick, render_fn):
    """render_kernel.py (interpreted here) against C, and against the XLA path: the same
    intersections in another op order, so labels agree and depths to float32 rounding."""
    import dataclasses

    from gsnbv_jax.sim import scene as scene_mod

    pallas = dataclasses.replace(quick.static, kernels="pallas")
    loaded = paper_scenes[2]
    _check(loaded, pallas, quick.params, render_fn)
    padded = scene_mod.load_model(
        loaded.model, "padded", capacity=loaded.model.ngeom + 5
    )  # padding: never hit
    for pose in _poses(loaded)[:3]:
        d_x, l_x = (
            np.asarray(a) for a in render_fn(loaded.scene, pose, quick.static, quick.params)
        )
        d_p, l_p = (np.asarray(a) for a in render_fn(padded.scene, pose, pallas, quick.params))
        assert (l_x == l_p).mean() >= 0.9999
        np.testing.assert_array_equal(np.isfinite(d_x), np.isfinite(d_p))
        hit = np.isfinite(d_x)
        np.testing.assert_allclose(d_p[hit], d_x[hit], rtol=1e-6)
