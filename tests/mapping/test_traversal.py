"""The DDA traversal against an independent numpy loop and against OctoMap."""

from __future__ import annotations

import math

import jax
import jax.numpy as jnp
import numpy as np
import pytest

from gsnbv_jax.mapping.traversal import GridSpec, grid_spec, point_keys, ray_voxels

# In float64 the JAX walk and the loop below do the same arithmetic in the same
# order, so they must agree exactly (OctoMap, computing in double, also agrees
# exactly with the loop). In float32 two wall crossings closer than ~1e-7 m may
# swap, i.e. the ray cuts the other corner: at 3 mm, 0.2 % of random rays differed
# from the loop and 0.6 % from OctoMap, by one voxel (0.008 % / 0.02 % of voxels).
# The bounds are several times that.
F32_MAX_RAYS_DIFFERENT = 0.02  # fraction of rays whose voxel list differs
F32_MAX_VOXELS_DIFFERENT = 0.001  # fraction of voxels in one list but not the other


def reference_ray_keys(origin, end, resolution):
    """OctoMap's computeRayKeys, written as a plain loop: absolute integer keys, end excluded."""
    origin = np.asarray(origin, np.float64)
    end = np.asarray(end, np.float64)
    key_origin = [math.floor(c / resolution) for c in origin]
    key_end = [math.floor(c / resolution) for c in end]
    if key_origin == key_end:
        return []
    ray = [tuple(key_origin)]
    direction = end - origin
    length = float(np.sqrt(np.sum(direction * direction)))
    direction = direction / length
    step, t_max, t_delta = [0, 0, 0], [0.0] * 3, [0.0] * 3
    for i in range(3):
        if direction[i] > 0:
            step[i] = 1
        elif direction[i] < 0:
            step[i] = -1
        if step[i]:
            border = (key_origin[i] + 0.5) * resolution + step[i] * resolution * 0.5
            t_max[i] = (border - origin[i]) / direction[i]
            t_delta[i] = resolution / abs(direction[i])
        else:
            t_max[i] = math.inf
            t_delta[i] = math.inf
    key = list(key_origin)
    while True:
        if t_max[0] < t_max[1]:
            dim = 0 if t_max[0] < t_max[2] else 2
        else:
            dim = 1 if t_max[1] < t_max[2] else 2
        key[dim] += step[dim]
        t_max[dim] += t_delta[dim]
        if key == key_end:
            break
        if min(t_max) > length:
            break
        ray.append(tuple(key))
    return ray


def reference_grid_voxels(grid: GridSpec, start, end):
    """The reference walk restricted to the grid, as grid-relative index tuples."""
    k0 = grid.key_min
    out = []
    for key in reference_ray_keys(start, end, grid.voxel_size):
        rel = tuple(k - o for k, o in zip(key, k0, strict=True))
        if all(0 <= c < n for c, n in zip(rel, grid.dims, strict=True)):
            out.append(rel)
    return out


def random_segments(rng, grid: GridSpec, n: int):
    """Segments of every kind: inside, crossing the box, starting outside, axis-aligned,
    diagonal, fully outside, degenerate."""
    lo, hi = np.array(grid.origin), np.array(grid.upper)
    span = hi - lo
    pad = 0.3 * span
    start = rng.uniform(lo - pad, hi + pad, size=(n, 3))
    end = rng.uniform(lo - pad, hi + pad, size=(n, 3))
    kind = rng.integers(0, 5, size=n)
    # Axis-aligned: end differs from start along one axis only.
    axis = rng.integers(0, 3, size=n)
    aligned = start.copy()
    aligned[np.arange(n), axis] = end[np.arange(n), axis]
    end = np.where((kind == 1)[:, None], aligned, end)
    # Diagonal: equal steps on two or three axes.
    signs = rng.choice([-1.0, 1.0], size=(n, 3))
    signs[rng.random(n) < 0.5, rng.integers(0, 3)] = 0.0
    diag = start + signs * rng.uniform(0.2, 1.0, size=(n, 1)) * span.min()
    end = np.where((kind == 2)[:, None], diag, end)
    # Short segments inside: a few voxels long.
    short = start + rng.normal(size=(n, 3)) * 3 * grid.voxel_size
    end = np.where((kind == 3)[:, None], short, end)
    # Degenerate: start == end.
    end[kind == 4] = start[kind == 4]
    return start, end


def _walk_all(grid, start, end, max_steps, dtype):
    fn = jax.jit(jax.vmap(lambda s, e: ray_voxels(grid, s, e, max_steps)))
    keys, valid = fn(jnp.asarray(start, dtype), jnp.asarray(end, dtype))
    keys, valid = np.asarray(keys), np.asarray(valid)
    # Valid entries form a prefix.
    assert not np.any(~valid[:, :-1] & valid[:, 1:])
    return [[tuple(k) for k in keys[i][valid[i]]] for i in range(len(start))]


def _compare(lists_a, lists_b):
    rays_diff = sum(a != b for a, b in zip(lists_a, lists_b, strict=True))
    sym = sum(len(set(a) ^ set(b)) for a, b in zip(lists_a, lists_b, strict=True))
    total = max(1, sum(len(a) for a in lists_a))
    return rays_diff / len(lists_a), sym / total


# The paper's map box at 15 mm: small enough for Python loops, same snapping.
SMALL_GRID = grid_spec((-0.21, -0.61, 0.23), (0.21, -0.16, 1.07), 0.015)
FINE_GRID = grid_spec((-0.21, -0.61, 0.23), (0.21, -0.16, 1.07), 0.003)


def test_grid_spec_snaps_to_octomap_keys():
    g = grid_spec((-0.21, -0.61, 0.23), (-0.21 + 0.42, -0.61 + 0.45, 0.23 + 0.84), 0.003)
    assert g.dims == (140, 151, 281)
    assert g.key_min == (-70, -204, 76)
    np.testing.assert_allclose(g.origin, (-0.210, -0.612, 0.228), atol=1e-12)
    g6 = grid_spec((-0.21, -0.61, 0.23), (0.21, -0.16, 1.07), 0.006)
    assert g6.key_min == (-35, -102, 38)
    assert g6.dims == (70, 76, 141)
    assert g.num_voxels == 140 * 151 * 281


def test_point_keys_floor_like_octomap():
    g = grid_spec((-0.21, -0.61, 0.23), (0.21, -0.16, 1.07), 0.003)
    p = jnp.array([[-0.2095, -0.6119, 0.2281], [0.2099, -0.1601, 1.0699], [-0.211, 0.0, 0.0]])
    k = np.asarray(point_keys(g, p))
    np.testing.assert_array_equal(k[0], (0, 0, 0))
    np.testing.assert_array_equal(k[1], (139, 150, 280))
    assert k[2, 0] == -1


@pytest.mark.parametrize("seed", [0, 1])
def test_matches_numpy_loop_float64(seed):
    rng = np.random.default_rng(seed)
    start, end = random_segments(rng, SMALL_GRID, 1500)
    steps = sum(SMALL_GRID.dims) + 3
    ref = [reference_grid_voxels(SMALL_GRID, s, e) for s, e in zip(start, end, strict=True)]
    assert max(len(r) for r in ref) <= steps
    with jax.enable_x64(True):
        got = _walk_all(SMALL_GRID, start, end, steps, jnp.float64)
    bad = [i for i in range(len(ref)) if ref[i] != got[i]]
    assert not bad, f"{len(bad)} rays differ, first {bad[:5]}"
    assert sum(len(r) for r in ref) > 5 * len(ref)  # the rays really cross the grid


@pytest.mark.parametrize("grid", [SMALL_GRID, FINE_GRID], ids=["15mm", "3mm"])
def test_matches_numpy_loop_float32(grid):
    rng = np.random.default_rng(2)
    start, end = random_segments(rng, grid, 1500)
    start, end = start.astype(np.float32), end.astype(np.float32)
    steps = sum(grid.dims) + 3
    ref = [reference_grid_voxels(grid, s, e) for s, e in zip(start, end, strict=True)]
    got = _walk_all(grid, start.astype(np.float32), end.astype(np.float32), steps, jnp.float32)
    rays_frac, voxel_frac = _compare(ref, got)
    print(f"differ: {rays_frac:.4f} of rays, {voxel_frac:.5f} of voxels")
    assert rays_frac <= F32_MAX_RAYS_DIFFERENT, rays_frac
    assert voxel_frac <= F32_MAX_VOXELS_DIFFERENT, voxel_frac


def test_step_budget_truncates_prefix():
    g = SMALL_GRID
    start = jnp.array([-0.2, -0.6, 0.24])
    end = jnp.array([0.2, -0.17, 1.0])
    full = _walk_all(g, start[None], end[None], 200, jnp.float32)[0]
    short = _walk_all(g, start[None], end[None], 10, jnp.float32)[0]
    assert len(full) > 10 and short == full[:10]


def _octomap_ray(tree, start, end):
    """OctoMap's own traversal, read back from an empty tree after one inserted ray.

    insertPointCloud marks computeRayKeys(origin, end) free and the end voxel
    occupied, so the free leaves are exactly the ray keys.
    """
    tree.clear()
    tree.insertPointCloud(np.asarray([end], np.float64), np.asarray(start, np.float64))
    keys = []
    for leaf in tree.begin_leafs():
        if not tree.isNodeOccupied(leaf):
            c = leaf.getCoordinate()
            keys.append(tuple(int(math.floor(x / tree.getResolution())) for x in c))
    return keys


@pytest.mark.parametrize("grid", [SMALL_GRID, FINE_GRID], ids=["15mm", "3mm"])
def test_matches_octomap_compute_ray_keys(grid, octomap):
    g = grid
    rng = np.random.default_rng(3)
    start, end = random_segments(rng, g, 400)
    start, end = start.astype(np.float32), end.astype(np.float32)
    tree = octomap.OcTree(g.voxel_size)
    k0 = g.key_min
    ref = []
    for s, e in zip(start, end, strict=True):
        keys = _octomap_ray(tree, s.astype(np.float64), e.astype(np.float64))
        rel = [tuple(k - o for k, o in zip(key, k0, strict=True)) for key in keys]
        inside = {c for c in rel if all(0 <= x < n for x, n in zip(c, g.dims, strict=True))}
        ref.append(inside)
    got = _walk_all(g, start, end, sum(g.dims) + 3, jnp.float32)
    got = [set(x) for x in got]
    rays_frac, voxel_frac = _compare(ref, got)
    print(f"differ: {rays_frac:.4f} of rays, {voxel_frac:.5f} of voxels")
    assert rays_frac <= F32_MAX_RAYS_DIFFERENT, rays_frac
    assert voxel_frac <= F32_MAX_VOXELS_DIFFERENT, voxel_frac
    assert sum(len(r) for r in ref) > 5 * len(ref)
