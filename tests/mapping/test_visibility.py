"""G_sem and the GNBV gain against independent plain-numpy loops written from SPEC §5, §6."""

from __future__ import annotations

import dataclasses

import jax
import jax.numpy as jnp
import numpy as np
import pytest
from test_traversal import reference_grid_voxels

from gsnbv_jax import geometry
from gsnbv_jax.config import Params, StaticConfig
from gsnbv_jax.mapping import line_of_sight as vis
from gsnbv_jax.mapping import march, walks
from gsnbv_jax.mapping import voxel_map as vm
from gsnbv_jax.mapping.traversal import grid_spec, ray_voxels
from gsnbv_jax.planners.catalog import default_params
from gsnbv_jax.types import AVOCADO, BACKGROUND, PEDUNCLE, UNKNOWN

# The JAX walk runs in float32, the reference in float64 on the same float32 end
# points: two wall crossings closer than ~1e-7 m may swap (a corner cut), and a
# centre within ~1e-5 px of the image border may land on the other side. Either
# flips a target only if it changes an occupied voxel or the border side: rare.
MAX_TARGET_MISMATCH_FRACTION = 0.01
GAIN_RTOL = 1e-5  # float32 sums of < 1 k entropies
# GNBV: float32 march vs float64 loop over a few thousand samples.
GNBV_LOSS_RTOL = 1e-4
GNBV_GRAD_RTOL = 1e-2  # vs central differences of the float64 loop (brief: < 1e-2)
FD_STEP = 1e-5  # m; the loop is in float64, so the truncation error dominates, ~1e-10

STATIC = StaticConfig(image_size=320, voxel_size=0.01)
SAMPLES_PER_RAY = 48  # GNBV's march, fewer samples than its default 128
PARAMS = Params()
GRID = grid_spec((0.0, 0.0, 0.0), (0.2, 0.2, 0.2), 0.01)  # 20^3 voxels of 1 cm
# ROI faces fall on voxel faces, so float32 and float64 agree on membership.
ROI_CENTER = np.array([0.1, 0.1, 0.1])
ROI_SIZE = np.array([0.12, 0.14, 0.16])
CAPACITY = 1024

_targets = jax.jit(vis.semantic_targets, static_argnums=(1, 2, 3))
_gain = jax.jit(vis.semantic_gain_info, static_argnums=(2, 4))


def make_map(log_odds, cls, conf, roi_center=ROI_CENTER, roi_size=ROI_SIZE) -> vm.VoxelMap:
    return vm.VoxelMap(
        log_odds=jnp.asarray(log_odds, jnp.float32),
        semantic_class=jnp.asarray(cls, jnp.uint8),
        confidence=jnp.asarray(conf, jnp.float32),
        roi_center=jnp.asarray(roi_center, jnp.float32),
        roi_size=jnp.asarray(roi_size, jnp.float32),
    )


def entropy_bits(p):
    p = np.asarray(p, np.float64)
    with np.errstate(divide="ignore", invalid="ignore"):
        h = -(p * np.log2(p) + (1 - p) * np.log2(1 - p))
    return np.where((p > 0) & (p < 1), h, 0.0)


def voxel_center(grid, idx):
    return (np.array(grid.key_min) + np.array(idx) + 0.5) * grid.voxel_size


def reference_semantic_gain(vmap_, grid, position, rotation, static, params):
    """SPEC §5 as a loop: (G_sem, set of visible voxel indices)."""
    occ = np.asarray(vmap_.log_odds) > 0
    cls = np.asarray(vmap_.semantic_class)
    conf = np.asarray(vmap_.confidence, np.float64)
    roi_c = np.asarray(vmap_.roi_center, np.float64)
    roi_s = np.asarray(vmap_.roi_size, np.float64)
    position = np.asarray(position, np.float32).astype(np.float64)
    rotation = np.asarray(rotation, np.float64)
    focal = float(params.focal_640) * static.image_size / 640
    near, far = float(params.near), float(params.far)
    size = static.image_size
    total, visible = 0.0, set()
    for idx in zip(*np.nonzero((cls == AVOCADO) | (cls == PEDUNCLE)), strict=True):
        idx = tuple(int(i) for i in idx)
        c = voxel_center(grid, idx)
        if np.any(np.abs(c - roi_c) > roi_s / 2):
            continue
        p_cam = rotation.T @ (c - position)
        z = p_cam[2]
        if not near <= z <= far:
            continue
        u, v = focal * p_cam[0] / z + size / 2, focal * p_cam[1] / z + size / 2
        if not (0 <= u < size and 0 <= v < size):
            continue
        end = c.astype(np.float32).astype(np.float64)
        if any(occ[k] for k in reference_grid_voxels(grid, position, end)):
            continue
        total += float(entropy_bits(conf[idx]))
        visible.add(idx)
    return total, visible


def jax_visible_set(targets, info, grid):
    centers = np.asarray(targets.centers, np.float64)[np.asarray(info.visible)]
    keys = np.floor(centers / grid.voxel_size).astype(int) - np.array(grid.key_min)
    return {tuple(int(i) for i in k) for k in keys}


def gain_of(vmap_, pose, grid=GRID, static=STATIC, params=PARAMS):
    targets = _targets(vmap_, grid, static, CAPACITY)
    info = _gain(targets, vm.occupied(vmap_), grid, pose, static, params)
    return targets, info


def _empty_arrays(grid=GRID):
    """Free space everywhere (log-odds < 0), all background, confidence 0.5."""
    shape = grid.dims
    return np.full(shape, -1.0), np.full(shape, BACKGROUND), np.full(shape, 0.5)


def test_wall_hides_the_voxel_behind_it_and_own_voxel_does_not():
    log_odds, cls, conf = _empty_arrays()
    hidden, seen = (10, 14, 10), (4, 14, 10)
    for idx, p in ((hidden, 0.7), (seen, 0.8)):
        cls[idx], conf[idx], log_odds[idx] = AVOCADO, p, 2.0  # semantic voxels are occupied
    pose = geometry.look_at(jnp.array([0.105, -0.2, 0.105]), jnp.array([0.105, 0.1, 0.105]))
    _, open_info = gain_of(make_map(log_odds, cls, conf), pose)
    both = entropy_bits(0.7) + entropy_bits(0.8)
    np.testing.assert_allclose(float(open_info.gain), both, rtol=GAIN_RTOL)
    log_odds[8:13, 6, 8:13] = 1.0  # a wall between the camera and `hidden` only
    _, wall_info = gain_of(make_map(log_odds, cls, conf), pose)
    np.testing.assert_allclose(
        float(open_info.gain) - float(wall_info.gain), entropy_bits(0.7), rtol=GAIN_RTOL
    )
    assert int(wall_info.visible.sum()) == 1


def test_empty_grid_sees_every_semantic_roi_voxel_in_the_frustum():
    rng = np.random.default_rng(1)
    log_odds, cls, conf = _empty_arrays()
    semantic = rng.uniform(size=GRID.dims) < 0.2
    cls[semantic] = rng.choice([AVOCADO, PEDUNCLE], size=int(semantic.sum()))
    cls[rng.uniform(size=GRID.dims) < 0.05] = UNKNOWN
    conf[:] = rng.uniform(0.5, 1.0, size=GRID.dims)
    vmap_ = make_map(log_odds, cls, conf)
    # From inside the ROI, so the frustum cuts it.
    pose = geometry.look_at(jnp.array([0.101, 0.098, 0.103]), jnp.array([0.2, 0.15, 0.08]))
    targets, info = gain_of(vmap_, pose)
    ref_gain, ref_visible = reference_semantic_gain(
        vmap_, GRID, pose.position, pose.rotation, STATIC, PARAMS
    )
    assert 0 < int(info.in_view.sum()) < int(targets.valid.sum())
    assert bool(jnp.all(info.visible == info.in_view))
    assert jax_visible_set(targets, info, GRID) == ref_visible
    np.testing.assert_allclose(float(info.gain), ref_gain, rtol=GAIN_RTOL)


def test_frustum_edges_and_far_limit():
    focal = float(PARAMS.focal_640) * STATIC.image_size / 640
    half = STATIC.image_size / 2
    pose = geometry.look_at(jnp.zeros(3), jnp.array([0.0, 1.0, 0.0]))  # camera x = world x
    z = 0.5
    # Camera (x right, y down, z = world +y): u = half + focal x / z; v = half - focal wz / z.
    points = np.array(
        [
            [(half - 0.5) / focal * z, z, 0.0],  # u = W - 0.5: inside
            [(half + 0.5) / focal * z, z, 0.0],  # u = W + 0.5: outside
            [(-half + 0.5) / focal * z, z, 0.0],  # u = 0.5: inside
            [(-half - 0.5) / focal * z, z, 0.0],  # u = -0.5: outside
            [0.0, z, (half + 0.5) / focal * z],  # v = -0.5: outside
            [0.0, 0.719, 0.0],
            [0.0, 0.721, 0.0],  # far = 0.72
            [0.0, 0.031, 0.0],
            [0.0, 0.029, 0.0],  # near = 0.03
            [0.0, -0.5, 0.0],  # behind
        ]
    )
    got = vis.in_frustum(pose, jnp.asarray(points, jnp.float32), STATIC, PARAMS)
    expected = [True, False, True, False, False, True, False, True, False, False]
    assert np.asarray(got).tolist() == expected

    # Through G_sem: on an empty map only the voxels within z-depth 0.72 count.
    log_odds, cls, conf = _empty_arrays()
    near_voxel, far_voxel = (10, 4, 10), (10, 16, 10)  # centres at y = 0.045, 0.165
    cls[near_voxel] = cls[far_voxel] = AVOCADO
    conf[near_voxel], conf[far_voxel] = 0.6, 0.9
    pose = geometry.look_at(jnp.array([0.105, -0.6, 0.105]), jnp.array([0.105, 0.0, 0.105]))
    _, info = gain_of(make_map(log_odds, cls, conf), pose)  # distances 0.645 and 0.765
    np.testing.assert_allclose(float(info.gain), entropy_bits(0.6), rtol=GAIN_RTOL)


def _random_map(rng, occupied_fraction=0.12, semantic_fraction=0.15):
    shape = GRID.dims
    log_odds = np.where(rng.uniform(size=shape) < occupied_fraction, 1.5, -0.8)
    cls = np.full(shape, BACKGROUND)
    semantic = rng.uniform(size=shape) < semantic_fraction
    cls[semantic] = rng.choice([AVOCADO, PEDUNCLE], size=int(semantic.sum()))
    log_odds[semantic & (rng.uniform(size=shape) < 0.5)] = 2.0
    conf = rng.uniform(0.5, 1.0, size=shape)
    return make_map(log_odds, cls, conf)


# (eye, target): outside the grid, inside it, above, grazing. The eyes are off the
# voxel lattice's symmetries: from an eye at round coordinates, segments to voxel
# centres cross x and z walls at exactly equal distances, and float32 rounding then
# breaks that tie either way.
POSES = [
    ((0.1013, -0.2487, 0.1209), (0.1, 0.1, 0.1)),
    ((0.3094, 0.0517, 0.0231), (0.08, 0.12, 0.12)),
    ((0.0521, 0.0733, 0.0614), (0.15, 0.15, 0.14)),
    ((0.1196, 0.1042, 0.4488), (0.1, 0.1, 0.1)),
    ((-0.0977, -0.1031, 0.3058), (0.2, 0.2, 0.05)),
]


@pytest.mark.parametrize("seed", [0, 1])
def test_semantic_gain_matches_numpy_loop_on_random_maps(seed):
    rng = np.random.default_rng(seed)
    vmap_ = _random_map(rng)
    seen = []
    for eye, target in POSES:
        pose = geometry.look_at(jnp.array(eye), jnp.array(target))
        targets, info = gain_of(vmap_, pose)
        ref_gain, ref_visible = reference_semantic_gain(
            vmap_, GRID, pose.position, pose.rotation, STATIC, PARAMS
        )
        mismatch = len(jax_visible_set(targets, info, GRID) ^ ref_visible)
        assert mismatch <= MAX_TARGET_MISMATCH_FRACTION * int(targets.valid.sum())
        seen.append(len(ref_visible))
        if mismatch == 0:
            np.testing.assert_allclose(float(info.gain), ref_gain, rtol=GAIN_RTOL)
    assert sum(n > 0 for n in seen) >= 3, seen  # occlusion is tested, not only emptiness


def test_targets_keep_the_highest_entropy_when_over_capacity():
    rng = np.random.default_rng(2)
    vmap_ = _random_map(rng)
    full = _targets(vmap_, GRID, STATIC, CAPACITY)
    count = int(full.count)
    assert count == int(full.valid.sum()) < CAPACITY
    small = _targets(vmap_, GRID, STATIC, 64)
    assert int(small.count) == count and bool(small.valid.all())
    entropy = np.sort(np.asarray(full.entropy)[np.asarray(full.valid)])[::-1]
    np.testing.assert_array_equal(np.asarray(small.entropy), entropy[:64])
    assert vis.target_capacity(StaticConfig(voxel_size=0.003)) == 4096
    assert vis.target_capacity(StaticConfig(voxel_size=0.006)) == 1024


def test_segment_walk_equals_the_traversal():
    rng = np.random.default_rng(3)
    occupied = jnp.asarray(rng.uniform(size=GRID.dims) < 0.03)
    starts = rng.uniform(-0.1, 0.3, size=(200, 3)).astype(np.float32)
    ends = rng.uniform(-0.05, 0.25, size=(200, 3)).astype(np.float32)
    steps = walks.los_max_steps(GRID)

    def by_traversal(s, e):
        keys, valid = ray_voxels(GRID, s, e, steps)
        inside = jnp.clip(keys, 0, jnp.array(GRID.dims)[None] - 1)
        return ~jnp.any(valid & occupied[inside[:, 0], inside[:, 1], inside[:, 2]])

    flat = occupied.reshape(-1)
    walk = jax.jit(jax.vmap(lambda s, e: walks.segment_clear(flat, GRID, s, e, steps, 7)))
    expected = jax.jit(jax.vmap(by_traversal))(starts, ends)
    got = walk(starts, ends)
    assert 0 < int(got.sum()) < len(got)
    np.testing.assert_array_equal(np.asarray(got), np.asarray(expected))
    unrolled = jax.jit(
        jax.vmap(lambda s, e: walks.segment_clear(flat, GRID, s, e, steps, 8, unroll=8))
    )
    np.testing.assert_array_equal(np.asarray(unrolled(starts, ends)), np.asarray(expected))


def test_vmap_over_candidates_equals_one_by_one():
    vmap_ = _random_map(np.random.default_rng(4))
    targets = _targets(vmap_, GRID, STATIC, CAPACITY)
    occupied = vm.occupied(vmap_)
    poses = [geometry.look_at(jnp.array(e), jnp.array(t)) for e, t in POSES]
    batch = jax.tree.map(lambda *x: jnp.stack(x), *poses)
    batched = jax.jit(
        jax.vmap(lambda p: vis.semantic_gain(targets, occupied, GRID, p, STATIC, PARAMS))
    )(batch)
    single = [float(_gain(targets, occupied, GRID, p, STATIC, PARAMS).gain) for p in poses]
    np.testing.assert_allclose(np.asarray(batched), single, rtol=GAIN_RTOL)


# ----------------------------------------------------------------------------- GNBV

GNBV_GRID = grid_spec((0.0, 0.0, 0.0), (0.4, 0.4, 0.4), 0.02)  # 20^3 voxels of 2 cm
GNBV_STATIC = dataclasses.replace(STATIC, voxel_size=0.02)
GNBV_STRIDE = 20  # 16 x 16 rays of the 320 px image
GNBV_EYE = np.array([0.2, -0.08, 0.22], np.float32)
GNBV_TARGET = np.array([0.2, 0.2, 0.2], np.float32)


def _smooth_map(seed):
    """Low-frequency random fields: occupancy crossing 0.51 in places, p_s in (0, 1)."""
    rng = np.random.default_rng(seed)
    cx, cy, cz = (np.asarray(c, np.float64) for c in vm.axis_centers(GNBV_GRID))
    x, y, z = np.meshgrid(cx, cy, cz, indexing="ij")
    log_odds, conf = np.zeros(GNBV_GRID.dims), np.zeros(GNBV_GRID.dims)
    for _ in range(4):
        k, phase = rng.uniform(5, 15, size=3), rng.uniform(0, 2 * np.pi, size=2)
        log_odds += 0.6 * np.sin(k[0] * x + k[1] * y + k[2] * z + phase[0])
        conf += 0.1 * np.cos(k[2] * x - k[0] * y + k[1] * z + phase[1])
    return log_odds - 0.3, np.clip(0.5 + conf, 0.02, 0.98)


def reference_gnbv_loss(log_odds, conf, grid, position, rotation, rays_cam, samples, params):
    """SPEC §6 as plain float64 numpy: trilinear (0 outside), cumprod, entropy."""
    p_o = 1 / (1 + np.exp(-np.asarray(log_odds, np.float64)))
    p_s = np.asarray(conf, np.float64)
    near, far = float(params.near), float(params.far)
    beta, threshold = float(params.gnbv.beta), float(params.gnbv.opacity_threshold)
    depths = np.linspace(near, far, samples)
    rays = np.asarray(rays_cam, np.float64) @ np.asarray(rotation, np.float64).T
    x = np.asarray(position, np.float64) + rays[:, None, :] * depths[None, :, None]
    u = (x - np.array(grid.origin)) / grid.voxel_size - 0.5  # voxel k's centre at u = k
    base = np.floor(u).astype(int)
    frac = u - base
    values = [np.zeros(x.shape[:2]), np.zeros(x.shape[:2])]
    for corner in np.ndindex(2, 2, 2):
        idx = base + np.array(corner)
        weight = np.prod(np.where(np.array(corner) == 1, frac, 1 - frac), axis=-1)
        inside = np.all((idx >= 0) & (idx < np.array(grid.dims)), axis=-1)
        safe = np.clip(idx, 0, np.array(grid.dims) - 1)
        for field, out in zip((p_o, p_s), values, strict=True):
            out += weight * np.where(inside, field[safe[..., 0], safe[..., 1], safe[..., 2]], 0.0)
    a = beta * (values[0] - threshold)
    with np.errstate(over="ignore"):
        one_minus_alpha = 1 / (1 + np.exp(a))
    transmittance = np.cumprod(one_minus_alpha, axis=1)
    transmittance = np.concatenate([np.ones_like(transmittance[:, :1]), transmittance[:, :-1]], 1)
    return -np.log(np.mean(transmittance * entropy_bits(values[1])) + 1e-7)


def _opacity_knobs(params):
    """GNBV's opacity sigmoid: its sharpness and threshold (the gnbv group)."""
    return params.gnbv.beta, params.gnbv.opacity_threshold


def _gnbv_setup(beta):
    log_odds, conf = _smooth_map(5)
    vmap_ = make_map(
        log_odds,
        np.full(GNBV_GRID.dims, BACKGROUND),
        conf,
        roi_center=GNBV_TARGET,
        roi_size=(0.1, 0.1, 0.1),
    )
    params = default_params().replace_dotted({"gnbv.beta": beta})
    return log_odds, conf, march.march_fields(vmap_), params


@pytest.mark.parametrize("beta", [20.0, 1e7])
def test_gnbv_loss_matches_numpy(beta):
    log_odds, conf, fields, params = _gnbv_setup(beta)
    loss = jax.jit(
        lambda p: march.march_loss(
            fields,
            GNBV_GRID,
            p,
            GNBV_TARGET,
            GNBV_STATIC,
            params,
            *_opacity_knobs(params),
            GNBV_STRIDE,
            SAMPLES_PER_RAY,
        )
    )(jnp.asarray(GNBV_EYE))
    pose = geometry.look_at(jnp.asarray(GNBV_EYE), jnp.asarray(GNBV_TARGET))
    rays = march.strided_rays(GNBV_STATIC, params, GNBV_STRIDE)
    ref = reference_gnbv_loss(
        log_odds,
        conf,
        GNBV_GRID,
        GNBV_EYE,
        pose.rotation,
        rays,
        SAMPLES_PER_RAY,
        params,
    )
    assert np.isfinite(ref) and 0.5 < ref < 10
    np.testing.assert_allclose(float(loss), ref, rtol=GNBV_LOSS_RTOL)


def test_gnbv_gradient_matches_finite_differences_and_stops_at_the_rotation():
    log_odds, conf, fields, params = _gnbv_setup(20.0)
    eye = jnp.asarray(GNBV_EYE)
    value, grad = jax.jit(
        jax.value_and_grad(
            lambda p: march.march_loss(
                fields,
                GNBV_GRID,
                p,
                GNBV_TARGET,
                GNBV_STATIC,
                params,
                *_opacity_knobs(params),
                GNBV_STRIDE,
                SAMPLES_PER_RAY,
            )
        )
    )(eye)
    rotation = geometry.look_at(eye, jnp.asarray(GNBV_TARGET)).rotation
    rays = march.strided_rays(GNBV_STATIC, params, GNBV_STRIDE)

    def ref(p):
        return reference_gnbv_loss(
            log_odds, conf, GNBV_GRID, p, rotation, rays, SAMPLES_PER_RAY, params
        )

    p0 = GNBV_EYE.astype(np.float64)
    fd = np.array(
        [(ref(p0 + FD_STEP * e) - ref(p0 - FD_STEP * e)) / (2 * FD_STEP) for e in np.eye(3)]
    )
    assert np.linalg.norm(fd) > 0.1  # the test field has a real slope here
    err = np.linalg.norm(np.asarray(grad, np.float64) - fd) / np.linalg.norm(fd)
    assert err < GNBV_GRAD_RTOL, (np.asarray(grad), fd)

    # Stop-gradient: the same gradient as with the rotation held constant.
    fixed = jax.jit(
        jax.value_and_grad(
            lambda p: march.march_loss_from_rays(
                fields,
                GNBV_GRID,
                p,
                rotation,
                rays,
                params,
                *_opacity_knobs(params),
                SAMPLES_PER_RAY,
            )  # fmt: skip
        )
    )(eye)
    np.testing.assert_allclose(float(fixed[0]), float(value), rtol=1e-6)
    np.testing.assert_allclose(np.asarray(fixed[1]), np.asarray(grad), rtol=1e-5, atol=1e-6)


def test_gnbv_refuses_gradients_it_does_not_compute():
    _, _, fields, params = _gnbv_setup(20.0)

    def loss(beta):
        return march.march_loss(
            fields,
            GNBV_GRID,
            jnp.asarray(GNBV_EYE),
            GNBV_TARGET,
            GNBV_STATIC,
            params,
            beta,
            params.gnbv.opacity_threshold,
            GNBV_STRIDE,
            SAMPLES_PER_RAY,
        )

    with pytest.raises(NotImplementedError, match="position only"):
        jax.grad(loss)(jnp.float32(20.0))
