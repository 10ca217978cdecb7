"""The voxel map update against OctoMap, and semantic fusion against a numpy loop."""

from __future__ import annotations

import dataclasses
import math

import jax
import jax.numpy as jnp
import numpy as np
import pytest
from test_traversal import reference_grid_voxels

from gsnbv_jax import camera, geometry
from gsnbv_jax.config import Params, StaticConfig
from gsnbv_jax.mapping import voxel_map as vm
from gsnbv_jax.mapping.traversal import grid_spec
from gsnbv_jax.types import AVOCADO, BACKGROUND, PEDUNCLE, UNKNOWN

# Occupied / free / unknown must agree on this fraction of the voxels either map
# touches. They differ only where float32 (ours) and OctoMap's float/double cut a
# corner differently at a near-tie (≈ 0.5 % of rays, one voxel each; see
# test_traversal), and such a voxel is then seen by a neighbouring ray anyway.
STATE_AGREEMENT = 0.99
# Where states agree the log-odds are sums of the same float32 increments, clamped:
# they differ by float32 rounding of at most a few additions.
LOG_ODDS_ATOL = 1e-4
# Semantic confidence vs the float64 numpy loop: float32 rounding of a few averages.
CONFIDENCE_ATOL = 1e-6

# The test box: a 0.3 m cube. Every camera below is 0.35 m from its centre, so the
# whole box lies within 0.35 + 0.26 = 0.61 m of it and at least 0.09 m away: no voxel
# lies within our near limit, and OctoMap's range limit (below) clears all of it.
BOX_CENTER = np.array([0.0, -0.40, 0.55])
BOX_HALF = 0.15
CAMERA_DISTANCE = 0.35
# OctoMap's maxrange (Euclidean): beyond every grid voxel (0.61 m) but below the far
# z-depth (0.72 m, and a no-return point at far is at least that far), so no-return
# rays given to OctoMap as points at far are cleared, never hit; both maps then clear
# the same grid voxels.
OCTOMAP_MAX_RANGE = 0.70


def _scene():
    """Spheres (sphere centre, radius, class) and axis boxes (min, max, class)."""
    # Off the voxel lattice: a box face on a voxel wall would make the keying of
    # every point on it a float coin toss between the two maps.
    c = BOX_CENTER + [0.00123, 0.00257, 0.00191]
    spheres = [
        (c + [0.02, 0.03, 0.0], 0.035, AVOCADO),
        (c + [-0.07, -0.02, 0.06], 0.05, BACKGROUND),
        (c + [0.06, 0.05, -0.08], 0.04, BACKGROUND),
    ]
    boxes = [
        (c + [0.015, 0.025, 0.035], c + [0.021, 0.031, 0.11], PEDUNCLE),
        (c + [-0.12, 0.08, -0.14], c + [0.12, 0.10, 0.02], BACKGROUND),
    ]
    return spheres, boxes


def render(pose, static, params):
    """Analytic z-depth (+inf = no return) and labels by ray casting in numpy."""
    rays = np.asarray(camera.pixel_rays_world(pose, static, params), np.float64)
    origin = np.asarray(pose.position, np.float64)
    h = rays.shape[:2]
    t_best = np.full(h, np.inf)
    label = np.full(h, BACKGROUND, np.int32)
    spheres, boxes = _scene()
    for centre, radius, cls in spheres:
        oc = origin - centre
        a = np.sum(rays * rays, -1)
        b = 2 * np.sum(rays * oc, -1)
        disc = b * b - 4 * a * (oc @ oc - radius**2)
        t = np.where(disc >= 0, (-b - np.sqrt(np.maximum(disc, 0))) / (2 * a), np.inf)
        t = np.where(t > 0, t, np.inf)
        closer = t < t_best
        t_best, label = np.where(closer, t, t_best), np.where(closer, cls, label)
    for lo, hi, cls in boxes:
        with np.errstate(divide="ignore", invalid="ignore"):
            ta, tb = (lo - origin) / rays, (hi - origin) / rays
        t_near = np.max(np.minimum(ta, tb), -1)
        t_far = np.min(np.maximum(ta, tb), -1)
        t = np.where((t_near <= t_far) & (t_near > 0), t_near, np.inf)
        closer = t < t_best
        t_best, label = np.where(closer, t, t_best), np.where(closer, cls, label)
    # Rays have unit camera z, so t is the z-depth. Beyond far is no return.
    depth = np.where(t_best <= float(params.far), t_best, np.inf).astype(np.float32)
    label = np.where(np.isfinite(depth), label, BACKGROUND)
    rng = np.random.default_rng(int(1000 * float(origin[0] + 1)))
    conf = rng.uniform(0.80, 0.95, size=h).astype(np.float32)
    return depth, label.astype(np.int32), conf


def _poses():
    c = BOX_CENTER
    dirs = [np.array([0.0, 1.0, 0.05]), np.array([0.8, 0.6, 0.3]), np.array([-0.6, 0.7, -0.4])]
    out = []
    for d in dirs:
        d = d / np.linalg.norm(d)
        out.append(geometry.look_at(jnp.asarray(c + CAMERA_DISTANCE * d), jnp.asarray(c)))
    return out


def _box_grid(voxel_size):
    return grid_spec(BOX_CENTER - BOX_HALF, BOX_CENTER + BOX_HALF, voxel_size)


def _update_fn(static, grid):
    return jax.jit(
        lambda m, d, c, p, pose, params: vm.update_map(m, d, c, p, pose, static, params, grid)
    )


def _octomap_states(tree, grid):
    """OctoMap's state per grid voxel: 1 occupied, -1 free, 0 unknown; and log-odds."""
    cx, cy, cz = (np.asarray(a, np.float64) for a in vm.axis_centers(grid))
    state = np.zeros(grid.dims, np.int8)
    log_odds = np.zeros(grid.dims, np.float32)
    for i, x in enumerate(cx):
        for j, y in enumerate(cy):
            for k, z in enumerate(cz):
                node = tree.search(np.array([x, y, z]))
                if node is not None:
                    log_odds[i, j, k] = node.getLogOdds()
                    state[i, j, k] = 1 if tree.isNodeOccupied(node) else -1
    return state, log_odds


def _compare_with_octomap(octomap, image_size, voxel_size):
    static = StaticConfig(image_size=image_size, voxel_size=voxel_size)
    params = Params()
    grid = _box_grid(voxel_size)
    tree = octomap.OcTree(voxel_size)
    tree.setProbHit(1 / (1 + math.exp(-float(params.hit_logodds))))
    tree.setProbMiss(1 / (1 + math.exp(-float(params.miss_logodds))))
    tree.setClampingThresMin(float(params.clamp_min_prob))
    tree.setClampingThresMax(float(params.clamp_max_prob))

    update = _update_fn(static, grid)
    vmap_ = vm.init_map(grid, jnp.asarray(BOX_CENTER), params)
    for pose in _poses():
        depth, label, conf = render(pose, static, params)
        vmap_ = update(vmap_, depth, label, conf, pose, params)
        # The same rays for OctoMap: returns as points, no-returns as points at far.
        rays = np.asarray(camera.pixel_rays_world(pose, static, params), np.float32)
        origin = np.asarray(pose.position, np.float32)
        t = np.where(np.isfinite(depth), depth, np.float32(params.far))
        points = (origin + rays * t[..., None]).reshape(-1, 3)
        tree.insertPointCloud(
            points.astype(np.float64), origin.astype(np.float64), max_range=OCTOMAP_MAX_RANGE
        )

    ours_l = np.asarray(vmap_.log_odds)
    ours = np.sign(ours_l).astype(np.int8)
    theirs, theirs_l = _octomap_states(tree, grid)
    # Our rays start at z-depth near; OctoMap's at the camera: skip voxels that close.
    centres = np.asarray(vm.voxel_centers(grid))
    half_fov_tan = image_size / 2 / float(camera.intrinsics(static, params)[0])
    corner = math.sqrt(1 + 2 * half_fov_tan**2)  # |ray| of a corner pixel (unit z)
    reach = float(params.near) * corner + math.sqrt(3) * voxel_size
    near_any = np.zeros(grid.dims, bool)
    for pose in _poses():
        near_any |= np.linalg.norm(centres - np.asarray(pose.position), axis=-1) < reach
    touched = ((ours != 0) | (theirs != 0)) & ~near_any
    agree = (ours == theirs) & touched
    fraction = agree.sum() / touched.sum()
    print(f"touched {touched.sum()}, occupied {(theirs == 1).sum()}, agree {fraction:.5f}")
    assert touched.sum() > 0.3 * grid.num_voxels
    assert (theirs == 1).sum() > 50
    assert fraction >= STATE_AGREEMENT
    both = agree & (ours != 0)
    np.testing.assert_allclose(ours_l[both], theirs_l[both], atol=LOG_ODDS_ATOL)


def test_update_matches_octomap_1cm(octomap):
    _compare_with_octomap(octomap, 320, 0.01)


@pytest.mark.slow
def test_update_matches_octomap_3mm(octomap):
    _compare_with_octomap(octomap, 640, 0.003)


# ---------------------------------------------------------------------------------
# Semantics: an independent loop straight from SPEC §4 on a few hand-picked pixels.


def reference_update(state, grid, rays, origin, depth, cls, conf, params):
    """One frame of SPEC §4 as a plain loop over pixels, then over voxels.

    state: dict of float64/int arrays (log_odds, cls, p). Pixels with NaN depth are
    not given. Returns the new state and the per-voxel observations it used.
    """
    near, far = float(params.near), float(params.far)
    observations: dict[tuple, list] = {}
    for ray, d, c, p in zip(rays, depth, cls, conf, strict=True):
        if not d >= near:  # NaN or too close: the pixel says nothing
            continue
        valid = d <= far
        end_t = d if valid else far
        start = (origin + ray * np.float32(near)).astype(np.float32)
        end = (origin + ray * np.float32(end_t)).astype(np.float32)
        for v in reference_grid_voxels(grid, start, end):
            observations.setdefault(v, []).append(("miss", BACKGROUND, 0.0))
        if valid:
            k = tuple(
                int(math.floor(x / grid.voxel_size)) - k0
                for x, k0 in zip(end, grid.key_min, strict=True)
            )
            if all(0 <= a < n for a, n in zip(k, grid.dims, strict=True)):
                p_obs = float(params.background_confidence) if c == BACKGROUND else float(p)
                observations.setdefault(k, []).append(("hit", int(c), p_obs))
    l_min = math.log(float(params.clamp_min_prob) / (1 - float(params.clamp_min_prob)))
    l_max = math.log(float(params.clamp_max_prob) / (1 - float(params.clamp_max_prob)))
    kappa = float(params.semantic_kappa)
    for v, obs in observations.items():
        hits = [o for o in obs if o[0] == "hit"]
        if hits:
            # Most confident hit; on equal confidence the larger class id.
            _, o_cls, o_p = max(hits, key=lambda o: (o[2], o[1]))
            inc = float(params.hit_logodds)
        else:
            o_cls, o_p = BACKGROUND, float(params.background_confidence)
            inc = float(params.miss_logodds)
        state["log_odds"][v] = min(max(state["log_odds"][v] + inc, l_min), l_max)
        if o_cls == state["cls"][v]:
            state["p"][v] = (state["p"][v] + o_p) / 2
        elif o_p >= state["p"][v]:
            state["cls"][v] = o_cls
            state["p"][v] = kappa * o_p
    return state, observations


def reference_entropy(cls, p):
    out = np.zeros(p.shape)
    for idx in np.ndindex(p.shape):
        if cls[idx] in (AVOCADO, PEDUNCLE):
            q = p[idx]
            out[idx] = -sum(x * math.log2(x) for x in (q, 1 - q) if x > 0)
    return out


SEM_STATIC = StaticConfig(image_size=320, voxel_size=0.02)
SEM_GRID = grid_spec(BOX_CENTER - BOX_HALF, BOX_CENTER + BOX_HALF, 0.02)
SEM_POSE = geometry.look_at(jnp.asarray(BOX_CENTER + [0.0, -0.35, 0.0]), jnp.asarray(BOX_CENTER))
# A few pixels near the image centre; every other pixel is NaN (ignored).
PIXELS = [(160, 160), (160, 161), (161, 160), (150, 170), (170, 150)]


def _frame(entries):
    """entries: per PIXELS index, (depth, class, confidence) or None."""
    n = SEM_STATIC.image_size
    depth = np.full((n, n), np.nan, np.float32)
    cls = np.zeros((n, n), np.int32)
    conf = np.zeros((n, n), np.float32)
    for (r, c), e in zip(PIXELS, entries, strict=True):
        if e is not None:
            depth[r, c], cls[r, c], conf[r, c] = e
    return depth, cls, conf


def _run_both(frames, params=None):
    params = Params() if params is None else params
    update = _update_fn(SEM_STATIC, SEM_GRID)
    vmap_ = vm.init_map(SEM_GRID, jnp.asarray(BOX_CENTER), params)
    state = {
        "log_odds": np.zeros(SEM_GRID.dims),
        "cls": np.full(SEM_GRID.dims, UNKNOWN, np.int64),
        "p": np.asarray(vmap_.confidence, np.float64).copy(),
    }
    rays_img = np.asarray(camera.pixel_rays_world(SEM_POSE, SEM_STATIC, params), np.float32)
    origin = np.asarray(SEM_POSE.position, np.float32)
    all_obs = []
    for depth, cls, conf in frames:
        vmap_ = update(vmap_, depth, cls, conf, SEM_POSE, params)
        rr, cc = np.nonzero(~np.isnan(depth))
        state, obs = reference_update(
            state,
            SEM_GRID,
            rays_img[rr, cc],
            origin,
            depth[rr, cc],
            cls[rr, cc],
            conf[rr, cc],
            params,
        )
        all_obs.append(obs)
    np.testing.assert_array_equal(np.asarray(vmap_.semantic_class), state["cls"])
    np.testing.assert_allclose(np.asarray(vmap_.confidence), state["p"], atol=CONFIDENCE_ATOL)
    np.testing.assert_allclose(np.asarray(vmap_.log_odds), state["log_odds"], atol=LOG_ODDS_ATOL)
    return vmap_, state, all_obs


def _voxel_of(pixel_index, depth):
    rays = np.asarray(camera.pixel_rays_world(SEM_POSE, SEM_STATIC, Params()), np.float32)
    r, c = PIXELS[pixel_index]
    p = np.asarray(SEM_POSE.position, np.float32) + rays[r, c] * np.float32(depth)
    return tuple(
        int(math.floor(x / SEM_GRID.voxel_size)) - k
        for x, k in zip(p, SEM_GRID.key_min, strict=True)
    )


def test_same_class_averages_then_takeover_then_ignored():
    d = 0.345  # near the box centre, clear of voxel walls
    frames = [
        _frame([(d, AVOCADO, 0.8), None, None, None, None]),  # unknown -> avocado 0.9*0.8
        _frame([(d, AVOCADO, 0.9), None, None, None, None]),  # same class: average
        _frame([(d, PEDUNCLE, 0.85), None, None, None, None]),  # 0.85 >= 0.81: takeover
        _frame([(d, AVOCADO, 0.7), None, None, None, None]),  # 0.7 < 0.765: ignored
    ]
    vmap_, _, _ = _run_both(frames)
    v = _voxel_of(0, d)
    assert int(vmap_.semantic_class[v]) == PEDUNCLE
    assert float(vmap_.confidence[v]) == pytest.approx(0.9 * 0.85, abs=CONFIDENCE_ATOL)
    # The voxels in front are free background at kappa * 0.5 then averaged.
    assert float(vmap_.log_odds[v]) > 0


def test_two_rays_disagree_most_confident_wins_and_hit_beats_miss():
    d = 0.345
    frames = [
        # Pixels 0-2 are neighbours ending in one voxel: the 0.9 peduncle wins.
        _frame([(d, AVOCADO, 0.8), (d, PEDUNCLE, 0.9), (d, AVOCADO, 0.85), None, None]),
        # A ray passing through that voxel (miss) and one ending in it (hit).
        _frame([(d + 0.1, AVOCADO, 0.9), (d, AVOCADO, 0.95), None, None, None]),
        # Equal confidence, different class: the larger class id wins (deterministic).
        _frame([(d, AVOCADO, 0.875), (d, PEDUNCLE, 0.875), None, (np.inf, 0, 0), None]),
    ]
    vmap_, state, obs = _run_both(frames)
    v = _voxel_of(0, d)
    assert _voxel_of(1, d) == v == _voxel_of(2, d)
    kinds = [o[0] for o in obs[1][v]]
    assert "hit" in kinds and "miss" in kinds  # the case really happened
    # Frame 1: peduncle 0.81. Frame 2: avocado 0.95 beats 0.81 -> 0.855 (the miss lost).
    # Frame 3: tie at 0.875 -> peduncle, 0.875 >= 0.855 -> 0.7875.
    assert int(vmap_.semantic_class[v]) == PEDUNCLE
    assert float(vmap_.confidence[v]) == pytest.approx(0.9 * 0.875, abs=CONFIDENCE_ATOL)


def test_random_frames_match_loop():
    rng = np.random.default_rng(7)
    frames = []
    for _ in range(4):
        entries = []
        for _ in PIXELS:
            kind = rng.integers(0, 4)
            if kind == 0:
                entries.append(None)
            elif kind == 1:
                entries.append((np.inf, BACKGROUND, 0.0))
            else:
                entries.append((rng.uniform(0.2, 0.5), rng.integers(0, 3), rng.uniform(0.6, 1.0)))
        frames.append(_frame(entries))
    _run_both(frames, Params().replace(semantic_kappa=0.8))


def test_entropy_matches_loop():
    grid = grid_spec((0, 0, 0), (0.04, 0.04, 0.04), 0.01)
    rng = np.random.default_rng(0)
    p = rng.uniform(0, 1, grid.dims).astype(np.float32)
    p[0, 0, :] = [0.0, 1.0, 0.5, 1e-7]
    cls = rng.integers(0, 4, grid.dims).astype(np.uint8)
    cls[0, 0, :] = AVOCADO
    vmap_ = vm.VoxelMap(
        log_odds=jnp.zeros(grid.dims),
        semantic_class=jnp.asarray(cls),
        confidence=jnp.asarray(p),
        roi_center=jnp.zeros(3),
        roi_size=jnp.ones(3),
    )
    got = np.asarray(jax.jit(vm.semantic_entropy)(vmap_))
    np.testing.assert_allclose(got, reference_entropy(cls, p.astype(np.float64)), atol=1e-6)
    assert got[0, 0, 2] == pytest.approx(1.0)


def test_init_map_roi_and_helpers():
    params = Params()
    grid = _box_grid(0.01)
    centre = jnp.asarray(BOX_CENTER)
    vmap_ = vm.init_map(grid, centre, params)
    roi = np.asarray(vm.in_roi(grid, vmap_))
    centres = np.asarray(vm.voxel_centers(grid))
    size = np.asarray(params.roi_size)
    expect = np.all(np.abs(centres - BOX_CENTER) <= size / 2 + 1e-7, axis=-1)
    np.testing.assert_array_equal(roi, expect)
    conf = np.asarray(vmap_.confidence)
    assert np.all(conf[roi] == np.float32(params.roi_confidence_init))
    assert np.all(conf[~roi] == np.float32(params.outside_confidence_init))
    assert np.all(np.asarray(vmap_.semantic_class) == UNKNOWN)
    assert not np.any(np.asarray(vm.occupied(vmap_)))
    assert vmap_.log_odds.dtype == jnp.float32 and vmap_.semantic_class.dtype == jnp.uint8


def test_bit_identical_and_chunking_independent():
    static = StaticConfig(image_size=320, voxel_size=0.01)
    params = Params()
    grid = _box_grid(0.01)
    pose = _poses()[1]
    depth, label, conf = render(pose, static, params)
    vmap0 = vm.init_map(grid, jnp.asarray(BOX_CENTER), params)
    first = _update_fn(static, grid)(vmap0, depth, label, conf, pose, params)
    second = _update_fn(static, grid)(vmap0, depth, label, conf, pose, params)
    # A ragged last chunk, and the walk's steps unrolled (fused launches on a GPU).
    ragged = dataclasses.replace(static, map_rays_per_chunk=3000, loop_unroll=8)
    third = _update_fn(ragged, grid)(vmap0, depth, label, conf, pose, params)
    # The walk as one Pallas kernel (interpreted here): the same voxels, bit for bit.
    pallas = dataclasses.replace(static, kernels="pallas")
    fourth = _update_fn(pallas, grid)(vmap0, depth, label, conf, pose, params)
    for a, b, c, d in zip(
        jax.tree.leaves(first),
        jax.tree.leaves(second),
        jax.tree.leaves(third),
        jax.tree.leaves(fourth),
        strict=True,
    ):
        a, b, c, d = np.asarray(a), np.asarray(b), np.asarray(c), np.asarray(d)
        assert a.tobytes() == b.tobytes() == c.tobytes() == d.tobytes()


def test_observation_code_orders_by_confidence_then_class():
    conf = jnp.array([0.5, 0.62, 0.62, 0.95, 1.0, 0.8000001])
    cls = jnp.array([BACKGROUND, PEDUNCLE, AVOCADO, AVOCADO, BACKGROUND, AVOCADO])
    code = vm.encode_observation(cls, conf)
    back_cls, back_conf = vm.decode_observation(code)
    np.testing.assert_array_equal(np.asarray(back_cls), np.asarray(cls))
    np.testing.assert_array_equal(np.asarray(back_conf), np.asarray(conf))  # exact >= 0.5
    assert int(code[1]) > int(code[2]) and int(code[3]) > int(code[1])
