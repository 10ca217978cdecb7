"""The Pallas walk kernel (interpreted on the CPU) against the XLA walks it replaces.

Both paths share ``traversal.ray_start`` / ``ray_advance``, so the reference here is
the traversal itself (``ray_linear_indices``, checked against OctoMap's
``computeRayKeys`` in test_traversal) and ``walk_ops.segment_clear`` (checked
against a numpy loop in test_visibility): results must be identical, not close.
"""

from __future__ import annotations

import dataclasses
import types

import jax
import jax.numpy as jnp
import numpy as np
import pytest

from gsnbv_jax import geometry
from gsnbv_jax.backend import use_pallas
from gsnbv_jax.config import Params, StaticConfig
from gsnbv_jax.mapping import line_of_sight as vis
from gsnbv_jax.mapping import traversal
from gsnbv_jax.mapping import voxel_map as vm
from gsnbv_jax.mapping import walks as walk_ops
from gsnbv_jax.mapping import walks_pallas as walk_kernel
from gsnbv_jax.sim import render_pallas as render_kernel
from gsnbv_jax.sim.scene import load_paper_scene

GRID = traversal.GridSpec(origin=(-0.06, -0.03, 0.0), dims=(20, 17, 23), voxel_size=0.006)
STEPS = walk_ops.los_max_steps(GRID)


def _segments(seed: int, n: int):
    """Random segments starting and ending inside, outside and across the grid box."""
    rng = np.random.default_rng(seed)
    lo, hi = np.array(GRID.origin) - 0.03, np.array(GRID.upper) + 0.03
    starts = rng.uniform(lo, hi, (n, 3)).astype(np.float32)
    ends = rng.uniform(lo, hi, (n, 3)).astype(np.float32)
    ends[:5] = starts[:5]  # empty segments walk nothing
    starts[n - 1] = np.array(GRID.origin) + 0.4 * GRID.voxel_size  # voxel 0 is walked
    return jnp.asarray(starts), jnp.asarray(ends)


@pytest.mark.parametrize("n", [1, 300])  # one ray (all padding but one), a ragged block
def test_mark_missed_equals_the_traversal(n):
    starts, ends = _segments(0, n)
    walks = traversal.start_walks(GRID, starts, ends)
    got = jax.jit(lambda w: walk_kernel.mark_missed(GRID, w, STEPS, interpret=True))(walks)
    index = jax.vmap(lambda s, e: traversal.ray_linear_indices(GRID, s, e, STEPS))(starts, ends)
    expected = np.zeros(GRID.num_voxels + 1, bool)
    expected[np.asarray(index).reshape(-1)] = True
    np.testing.assert_array_equal(np.asarray(got), expected[:-1])
    if n > 1:
        assert 500 < int(got.sum()) < GRID.num_voxels


def test_mark_missed_stops_at_max_steps():
    starts, ends = _segments(1, 64)
    walks = traversal.start_walks(GRID, starts, ends)
    got = jax.jit(lambda w: walk_kernel.mark_missed(GRID, w, 3, interpret=True))(walks)
    index = jax.vmap(lambda s, e: traversal.ray_linear_indices(GRID, s, e, 3))(starts, ends)
    expected = np.zeros(GRID.num_voxels + 1, bool)
    expected[np.asarray(index).reshape(-1)] = True
    np.testing.assert_array_equal(np.asarray(got), expected[:-1])


def test_segments_clear_equals_segment_clear_and_batches():
    starts, ends = _segments(2, 300)
    rng = np.random.default_rng(3)
    grids = jnp.asarray(rng.uniform(size=(2, GRID.num_voxels)) < [[0.01], [0.05]])
    walks = traversal.start_walks(GRID, starts, ends)
    one_by_one = jax.jit(
        jax.vmap(
            lambda o: jax.vmap(lambda s, e: walk_ops.segment_clear(o, GRID, s, e, STEPS))(
                starts, ends
            )
        )
    )(grids)
    # vmapped over occupancy grids, as the runner batches trials
    batched = jax.jit(
        jax.vmap(lambda o: walk_kernel.segments_clear(o, GRID, walks, STEPS, interpret=True))
    )(grids)
    np.testing.assert_array_equal(np.asarray(batched), np.asarray(one_by_one))
    counts = np.asarray(batched).sum(axis=1)
    assert counts[0] > counts[1] > 0  # the denser grid blocks more segments


def test_semantic_gain_is_the_same_with_either_walk():
    static = StaticConfig(image_size=320, voxel_size=0.006)
    rng = np.random.default_rng(4)
    dims = GRID.dims
    vmap_ = vm.VoxelMap(
        log_odds=jnp.asarray(np.where(rng.uniform(size=dims) < 0.04, 2.0, -1.0), jnp.float32),
        semantic_class=jnp.asarray(rng.integers(0, 4, dims), jnp.uint8),
        confidence=jnp.asarray(rng.uniform(0.05, 0.95, dims), jnp.float32),
        roi_center=jnp.asarray([0.0, 0.02, 0.07], jnp.float32),
        roi_size=jnp.asarray([0.1, 0.08, 0.1], jnp.float32),
    )
    targets = vis.semantic_targets(vmap_, GRID, static, 512)
    occupied = vm.occupied(vmap_)
    eyes = jnp.asarray([[0.0, -0.3, 0.1], [0.25, 0.05, 0.2], [-0.2, 0.2, -0.1]], jnp.float32)
    poses = jax.vmap(lambda e: geometry.look_at(e, jnp.asarray([0.0, 0.02, 0.07])))(eyes)

    def gains(walk):
        cfg = dataclasses.replace(static, kernels=walk)
        return jax.jit(
            jax.vmap(lambda p: vis.semantic_gain_info(targets, occupied, GRID, p, cfg, Params()))
        )(poses)

    xla, pallas = gains("xla"), gains("pallas")
    assert 0 < int(pallas.visible.sum()) < int(pallas.in_view.sum())  # occlusion happens
    for a, b in zip(jax.tree.leaves(xla), jax.tree.leaves(pallas), strict=True):
        np.testing.assert_array_equal(np.asarray(a), np.asarray(b))


def test_walk_kernel_field_is_checked():
    with pytest.raises(ValueError, match="kernels must be one of"):
        StaticConfig(kernels="cuda")
    assert not use_pallas(StaticConfig()) or jax.default_backend() == "gpu"
    assert use_pallas(StaticConfig(kernels="pallas"))


def test_kernels_lower_to_triton():
    """The GPU lowering (Pallas -> Triton IR) runs here without a GPU: it catches a
    primitive Triton does not lower before any device run. Private API, so skipped
    if it moves."""
    try:
        from jax._src.pallas.triton import pallas_call_registration as registration
    except ImportError:
        pytest.skip("jax moved its Pallas Triton registration")
    saved = registration.gpu_info_lib.get_gpu_info
    registration.gpu_info_lib.get_gpu_info = lambda: types.SimpleNamespace(compute_capability=90)
    try:
        starts, ends = _segments(5, 256)
        walks = traversal.start_walks(GRID, starts, ends)
        occ = jnp.zeros((3, GRID.num_voxels), bool)
        # interpret=False: the GPU lowering, whatever backend runs the test.
        clear = jax.vmap(
            lambda o, w: walk_kernel.segments_clear(o, GRID, w, STEPS, interpret=False),
            in_axes=(0, None),
        )
        scene = load_paper_scene(1).scene
        directions = geometry.normalize(ends - starts)
        n_geoms = scene.geom_type.shape[0]
        tiles = jnp.tile(directions[None, None], (2, 2, 1, 1))  # (poses, tiles, 256 rays, 3)
        tile_ids = jnp.tile(jnp.arange(8, dtype=jnp.int32)[None], (2, 1))
        tile_count = jnp.asarray([3, 9], jnp.int32)  # the second tile overflows its list

        def binned(d):  # vmapped over poses, as the runner batches views
            return jax.vmap(
                lambda dt: render_kernel.cast_tiles(
                    scene,
                    starts[0],
                    dt,
                    tile_ids,
                    tile_count,
                    jnp.arange(n_geoms, dtype=jnp.int32),
                    jnp.int32(n_geoms),
                    interpret=False,
                )
            )(d)

        for fn, arg in (
            (lambda w: walk_kernel.mark_missed(GRID, w, STEPS, interpret=False), walks),
            (lambda w: clear(occ, w), walks),
            (lambda d: render_kernel.cast_rays(scene, starts[0], d, interpret=False), directions),
            (binned, tiles),
        ):
            text = jax.jit(fn).trace(arg).lower(lowering_platforms=("cuda",)).as_text()
            assert "xla.gpu.triton" in text
    finally:
        registration.gpu_info_lib.get_gpu_info = saved
