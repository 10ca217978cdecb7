"""Culled and binned ray casting (sim/cull.py) against the render that tests every geom.

Culling only removes geoms that cannot be the nearest hit and keeps the rest in
ascending index, so the images must be the ones of the unculled render: labels
and depths identical, bit for bit, on both paths.
"""

from __future__ import annotations

import dataclasses

import jax
import jax.numpy as jnp
import numpy as np
import pytest
from test_render import _check, _poses

from gsnbv_jax import camera, geometry, runner, trial
from gsnbv_jax.config import StaticConfig
from gsnbv_jax.sim import clutter, cull, render
from gsnbv_jax.sim.scene import load_scene_xml

# Both paths compute the same float ops per ray-geom pair as the unculled render,
# and here the results are identical. XLA:CPU's code for the fused intersections
# depends on the table's shape, though: with passes of >= ~27 candidates (not the
# default 4) some capsule depths came out 1-2 ulp apart, and folding a scene into
# the program as constants moved thin-leaf rims. Labels never differed.
# Pallas against XLA: another op order. Thin leaves hit near grazing amplify float32
# rounding in the closest-approach root: up to 1.7e-6 relative seen on this scene
# (the paper scene stays within test_render's 1e-6).
PALLAS_VS_XLA_RTOL = 1e-5
SYNTHETIC_GEOMS = 240


@pytest.fixture(scope="module")
def synthetic():
    """A few hundred random ellipsoids, capsules and boxes around the fruit."""
    return load_scene_xml(clutter.clutter_xml(SYNTHETIC_GEOMS, seed=1, mixed=True), "clutter")


def _synthetic_poses(loaded):
    s = loaded.scene
    poses = _poses(loaded)[:1]
    # Inside some leaves' bounding spheres, with others behind the camera.
    leaf = np.asarray(s.geom_pos)[5]
    poses.append(geometry.look_at(jnp.asarray(leaf) + 0.004, s.fruit_position))
    return poses


def _culled(static, **changes):
    return dataclasses.replace(static, render_geom_capacity=1024, **changes)


def _assert_same(a, b):
    (d_a, l_a), (d_b, l_b) = ((np.asarray(x) for x in img) for img in (a, b))
    np.testing.assert_array_equal(l_a, l_b)
    np.testing.assert_array_equal(d_a, d_b)


@pytest.mark.parametrize("kernels", ["xla", "pallas"])
def test_culled_render_equals_unculled_on_the_paper_scene(kernels, paper_scenes, quick, render_fn):
    static = dataclasses.replace(quick.static, kernels=kernels)
    for group in (1, 2):
        loaded = paper_scenes[group]
        for pose in _poses(loaded):
            full = render_fn(loaded.scene, pose, static, quick.params)
            culled = render_fn(loaded.scene, pose, _culled(static), quick.params)
            _assert_same(full, culled)


@pytest.mark.parametrize("kernels", ["xla", "pallas"])
def test_culled_render_equals_unculled_at_hundreds_of_geoms(kernels, synthetic, quick, render_fn):
    """Default capacities; tiles whose candidates overflow their list (capacity 3:
    XLA takes more passes, Pallas walks the whole culled list); and a view list too
    small for the survivors (falls back to every geom)."""
    static = dataclasses.replace(quick.static, kernels=kernels)
    s = synthetic.scene
    variants = (
        _culled(static),
        _culled(static, render_tile_capacity=3, render_tile_px=16),
        dataclasses.replace(static, render_geom_capacity=40),
    )
    for pose in _synthetic_poses(synthetic):
        full = render_fn(s, pose, static, quick.params)
        assert (np.asarray(full[1]) > 0).any() or pose is not s.initial_pose
        for variant in variants:
            _assert_same(full, render_fn(s, pose, variant, quick.params))


def test_culling_keeps_every_geom_that_is_hit(synthetic, quick):
    """The bins are conservative: each pixel's hit geom (unculled) is among its tile's
    candidates, and tiles do overflow the default Pallas list here."""
    static = _culled(quick.static)
    s = synthetic.scene
    n = s.geom_type.shape[0]
    for pose in _synthetic_poses(synthetic):
        rays = camera.pixel_rays_world(pose, static, quick.params).reshape(-1, 3)
        _, geom = jax.jit(render.cast_rays)(s, pose.position, rays)
        bins = cull.bin_geoms(s, pose, static, quick.params, n)
        tile = cull.tile_px(static)
        side = static.image_size // tile
        geom = np.asarray(geom).reshape(side, tile, side, tile).swapaxes(1, 2).reshape(side**2, -1)
        ids, valid = cull.tile_slots(bins, jnp.arange(side**2), jnp.int32(0), n)
        ids, valid = np.asarray(ids), np.asarray(valid)
        for t in range(side**2):
            hit = set(geom[t][geom[t] >= 0].tolist())
            assert hit <= set(ids[t][valid[t]].tolist()), t
        assert int(bins.geom_count) < n  # something was culled
        assert int(np.max(bins.tile_count)) > 3


def test_culled_render_matches_c_at_hundreds_of_geoms(synthetic, quick, render_fn):
    for kernels in ("xla", "pallas"):
        static = _culled(dataclasses.replace(quick.static, kernels=kernels))
        _check(synthetic, static, quick.params, render_fn)


def test_culled_pallas_matches_culled_xla(synthetic, quick, render_fn):
    """The interpreted kernel against the XLA path, both culled: another op order, so
    labels agree and depths to float32 rounding (as test_render's Pallas check)."""
    s = synthetic.scene
    for pose in _synthetic_poses(synthetic):
        d_x, l_x = (np.asarray(a) for a in render_fn(s, pose, _culled(quick.static), quick.params))
        pallas = _culled(dataclasses.replace(quick.static, kernels="pallas"))
        d_p, l_p = (np.asarray(a) for a in render_fn(s, pose, pallas, quick.params))
        assert (l_x == l_p).mean() >= 0.9999
        np.testing.assert_array_equal(np.isfinite(d_x), np.isfinite(d_p))
        hit = np.isfinite(d_x)
        np.testing.assert_allclose(d_p[hit], d_x[hit], rtol=PALLAS_VS_XLA_RTOL)


def test_render_capacity_fields_are_checked():
    with pytest.raises(ValueError, match="render_geom_capacity"):
        StaticConfig(render_geom_capacity=-2)
    assert cull.tile_px(StaticConfig(image_size=320, render_tile_px=24)) == 20


@pytest.mark.slow
def test_trials_are_identical_with_culling(paper_scenes, quick):
    """End to end: two vmapped quick trials give the same results and view logs."""
    loaded = paper_scenes[1]
    scenes, params = runner.stack([loaded.scene]), runner.stack([quick.params])
    items = [runner.BatchItem(seed=i, scene=0) for i in range(2)]
    outs = []
    for capacity in (0, 1024):
        static = dataclasses.replace(quick.static, render_geom_capacity=capacity)
        ctx = trial.make_context(static, loaded.scene)
        result, log, _ = runner.run_trials(ctx, scenes, params, items, chunk_size=2)
        outs.append(jax.tree.leaves((result, log)))
    for a, b in zip(*outs, strict=True):
        np.testing.assert_array_equal(np.asarray(a), np.asarray(b))
