"""The one voxel traversal (3-D DDA) that the map update and line-of-sight tests use.

Voxels are keyed as OctoMap keys them: voxel k covers [k r, (k + 1) r) on each axis
in absolute world coordinates, and a grid is a box of whole voxels. The traversal
reproduces OctoMap's ``computeRayKeys``: from the start point's voxel up to, but
excluding, the end point's voxel, one axis step at a time, with OctoMap's tie rule
(on equal crossing distances the later axis steps first). Parts of a segment
outside the grid are skipped by clipping the segment to the grid box first, so the
fixed step budget is spent inside the grid only.

Everything is for one ray and written in jnp so it traces and vmaps; the float
dtype follows the inputs (float32 normally; float64 under ``jax_enable_x64``).

A grid is either a ``GridSpec`` (host side, static: its place folds into the program as
constants) or a ``PlacedGrid``: a ``GridSpec``'s shape, static, at a place given as data
(a scene's ``MapFrame``), so that scenes whose map boxes differ only in position share a
compiled program. Every function here reads the place through ``key_min``, ``origin``
and ``upper`` and the shape through ``dims``, ``voxel_size`` and ``num_voxels``, so
either will do; a ``MapFrame`` holds the same float32 numbers the constants would be,
so both give the same voxels and the same bits.
"""

from __future__ import annotations

import dataclasses
import math

import jax
import jax.numpy as jnp
import numpy as np
from jaxtyping import Array, Bool, Float, Int

from gsnbv_jax.types import MapFrame

# Snapping tolerance in voxels: a map-box coordinate within this of a voxel boundary
# is on it (-0.21 / 0.003 is -70.00000000000001 in binary floating point).
_SNAP_TOL = 1e-6
# About 9 bytes a voxel and a trial (voxel_map.VoxelMap) plus per-frame flags: 64 M
# voxels is ~0.6 GB a trial, 11x the paper's map at 3 mm. A bigger box is a mistake
# (a 10 m box is 4.6 G voxels), refused before anything compiles.
MAX_VOXELS = 64_000_000


@dataclasses.dataclass(frozen=True)
class GridSpec:
    """A dense voxel grid on OctoMap's keying (static and hashable).

    ``origin`` is the world min corner of voxel (0, 0, 0), a whole multiple of
    ``voxel_size``; ``key_min`` is that corner's absolute key (origin / voxel_size).
    """

    origin: tuple[float, float, float]
    dims: tuple[int, int, int]
    voxel_size: float

    @property
    def key_min(self) -> tuple[int, int, int]:
        return tuple(int(round(o / self.voxel_size)) for o in self.origin)

    @property
    def upper(self) -> tuple[float, float, float]:
        """World max corner of the grid box."""
        pairs = zip(self.key_min, self.dims, strict=True)
        return tuple((k + n) * self.voxel_size for k, n in pairs)

    @property
    def num_voxels(self) -> int:
        return self.dims[0] * self.dims[1] * self.dims[2]


def grid_spec(map_min, map_max, voxel_size: float) -> GridSpec:
    """The smallest grid of whole voxels covering the box [map_min, map_max] (host side).

    The min corner snaps down to a multiple of ``voxel_size`` and the dims round up,
    so the grid's voxels are OctoMap's voxels at this resolution.
    """
    r = float(voxel_size)
    lo = [math.floor(float(x) / r + _SNAP_TOL) for x in map_min]
    hi = [math.ceil(float(x) / r - _SNAP_TOL) for x in map_max]
    dims = tuple(max(1, h - k) for k, h in zip(lo, hi, strict=True))
    voxels = dims[0] * dims[1] * dims[2]
    if voxels > MAX_VOXELS:
        raise ValueError(
            f"map box: {voxels:,} voxels at voxel_size={r} m ({dims[0]} x {dims[1]} x {dims[2]}) "
            f"is more than the limit of {MAX_VOXELS:,}; shrink the scene's site 'map_box' or "
            "use a larger voxel_size"
        )
    return GridSpec(origin=tuple(k * r for k in lo), dims=dims, voxel_size=r)


@jax.tree_util.register_dataclass
@dataclasses.dataclass(frozen=True)
class PlacedGrid:
    """A grid's shape (static) at a place given as data: what a trial maps on.

    ``key_min``, ``origin`` and ``upper`` are a ``MapFrame``'s arrays (traced under jit);
    ``dims`` and ``voxel_size`` are static, as every array shape depends on them.
    """

    key_min: Int[Array, " 3"]
    origin: Float[Array, " 3"]
    upper: Float[Array, " 3"]
    dims: tuple[int, int, int] = dataclasses.field(metadata={"static": True})
    voxel_size: float = dataclasses.field(metadata={"static": True})

    @property
    def num_voxels(self) -> int:
        return self.dims[0] * self.dims[1] * self.dims[2]


def map_frame(grid: GridSpec) -> MapFrame:
    """A host grid's place as data (numpy): the float32 numbers its constants become.

    ``jnp.asarray(grid.origin, float32)`` rounds the float64 ``k * r`` once; so does
    ``np.float32`` here. ``float32(k) * float32(r)`` would round twice and can differ in
    the last bit, which is why the place is computed here, not from the key in a trace.
    """
    return MapFrame(
        key_min=np.asarray(grid.key_min, np.int32),
        origin=np.asarray(grid.origin, np.float32),
        upper=np.asarray(grid.upper, np.float32),
    )


def place(grid: GridSpec, frame: MapFrame) -> PlacedGrid:
    """``grid``'s shape at ``frame``'s place (arrays as given: traced inside a trace)."""
    return PlacedGrid(
        key_min=frame.key_min,
        origin=frame.origin,
        upper=frame.upper,
        dims=grid.dims,
        voxel_size=grid.voxel_size,
    )


Grid = GridSpec | PlacedGrid  # what the functions below take


def _trailing(vector: Array, ndim: int) -> Array:
    """A per-axis vector shaped to broadcast against (..., 3) of rank ``ndim``."""
    return vector.reshape((1,) * (ndim - 1) + vector.shape)


def point_keys(grid: Grid, points: Float[Array, "... 3"]) -> Int[Array, "... 3"]:
    """Grid-relative voxel index of world points (may lie outside [0, dims))."""
    inv_r = 1.0 / grid.voxel_size
    absolute = jnp.floor(points * jnp.asarray(inv_r, points.dtype)).astype(jnp.int32)
    return absolute - _trailing(jnp.asarray(grid.key_min, jnp.int32), absolute.ndim)


def in_grid(grid: Grid, keys: Int[Array, "... 3"]) -> Bool[Array, " ..."]:
    dims = _trailing(jnp.asarray(grid.dims, jnp.int32), keys.ndim)
    return jnp.all((keys >= 0) & (keys < dims), axis=-1)


def linear_index(grid: Grid, keys: Int[Array, "... 3"]) -> Int[Array, " ..."]:
    """Row-major (x, y, z) linear index; ``grid.num_voxels`` (out of bounds) outside."""
    x, y, z = keys[..., 0], keys[..., 1], keys[..., 2]
    lin = (x * grid.dims[1] + y) * grid.dims[2] + z
    return jnp.where(in_grid(grid, keys), lin, grid.num_voxels)


@jax.tree_util.register_dataclass
@dataclasses.dataclass(frozen=True)
class RayWalk:
    """The state of one ray's DDA: the current voxel and the distances to its walls.

    Distances are measured along the unit direction from the segment's start, as
    OctoMap measures them, so clipping to the grid does not change the voxel order.
    Per-axis values are tuples of scalars, so that under ``vmap`` each is a
    contiguous (rays,) vector rather than a (rays, 3) array (≈ 2x faster on the CPU).
    """

    key: tuple[Int[Array, ""], ...]  # grid-relative voxel index of the current voxel
    t_max: tuple[Float[Array, ""], ...]  # distance at which the ray leaves it, per axis
    t_delta: tuple[Float[Array, ""], ...]  # distance across one voxel (inf if parallel)
    step: tuple[Int[Array, ""], ...]  # -1, 0 or +1 per axis
    key_end: tuple[Int[Array, ""], ...]  # the end point's voxel, never visited
    length: Float[Array, ""]
    active: Bool[Array, ""]  # the current voxel belongs to the ray


def ray_start(grid: Grid, start: Float[Array, " 3"], end: Float[Array, " 3"]) -> RayWalk:
    """Set up the DDA for the segment start -> end, positioned at its first grid voxel."""
    dtype = jnp.result_type(start, end, jnp.float32)
    start, end = jnp.asarray(start, dtype), jnp.asarray(end, dtype)
    r = jnp.asarray(grid.voxel_size, dtype)
    lo = jnp.asarray(grid.origin, dtype)
    hi = jnp.asarray(grid.upper, dtype)

    delta = end - start
    length = jnp.linalg.norm(delta)
    direction = delta / jnp.where(length > 0, length, 1)
    moving = direction != 0
    safe_dir = jnp.where(moving, direction, 1)

    # Slab clip to the grid box; an axis the ray is parallel to either always or
    # never contains it.
    t_a, t_b = (lo - start) / safe_dir, (hi - start) / safe_dir
    inside_slab = (start >= lo) & (start < hi)
    t_lo = jnp.where(moving, jnp.minimum(t_a, t_b), jnp.where(inside_slab, -jnp.inf, jnp.inf))
    t_hi = jnp.where(moving, jnp.maximum(t_a, t_b), jnp.where(inside_slab, jnp.inf, -jnp.inf))
    t_enter = jnp.maximum(jnp.max(t_lo), 0)
    t_exit = jnp.minimum(jnp.min(t_hi), length)
    # The entry point lies on a face of the box: rounding may put it one voxel out.
    dims = jnp.asarray(grid.dims, jnp.int32)
    key = jnp.clip(point_keys(grid, start + direction * t_enter), 0, dims - 1)

    step = jnp.sign(direction).astype(jnp.int32)
    # OctoMap's wall: the voxel centre plus half a voxel toward the step.
    key_abs = (key + jnp.asarray(grid.key_min, jnp.int32)).astype(dtype)
    wall = (key_abs + 0.5) * r + step.astype(dtype) * (0.5 * r)
    t_max = jnp.where(moving, (wall - start) / safe_dir, jnp.inf)
    t_delta = jnp.where(moving, r / jnp.abs(safe_dir), jnp.inf)

    key_end = point_keys(grid, end)
    # The start voxel needs no length check (OctoMap adds it unconditionally); a
    # voxel entered from outside the grid is checked as any stepped-into voxel is.
    starts_inside = t_enter == 0
    active = (
        (t_enter < t_exit) & jnp.any(key != key_end) & (starts_inside | (jnp.min(t_max) <= length))
    )
    return RayWalk(
        key=tuple(key),
        t_max=tuple(t_max),
        t_delta=tuple(t_delta),
        step=tuple(step),
        key_end=tuple(key_end),
        length=length,
        active=active,
    )


def start_walks(grid: Grid, starts: Float[Array, "R 3"], ends: Float[Array, "R 3"]) -> RayWalk:
    """``ray_start`` of every segment: a batch of walks, fields of shape (R,)."""
    return jax.vmap(lambda s, e: ray_start(grid, s, e))(starts, ends)


def ray_advance(grid: Grid, walk: RayWalk) -> RayWalk:
    """Step into the next voxel along the axis whose wall is nearest (OctoMap's order)."""
    tx, ty, tz = walk.t_max
    # OctoMap: tMax[0] < tMax[1] ? (tMax[0] < tMax[2] ? 0 : 2) : (tMax[1] < tMax[2] ? 1 : 2)
    x_first = tx < ty
    chosen = (x_first & (tx < tz), ~x_first & (ty < tz))
    chosen = (*chosen, ~(chosen[0] | chosen[1]))
    key = tuple(jnp.where(c, k + s, k) for c, k, s in zip(chosen, walk.key, walk.step, strict=True))
    t_max = tuple(
        jnp.where(c, t + d, t) for c, t, d in zip(chosen, walk.t_max, walk.t_delta, strict=True)
    )
    not_end = (
        (key[0] != walk.key_end[0]) | (key[1] != walk.key_end[1]) | (key[2] != walk.key_end[2])
    )
    inside = True
    for k, n in zip(key, grid.dims, strict=True):
        inside = inside & (k >= 0) & (k < n)
    exit_distance = jnp.minimum(jnp.minimum(t_max[0], t_max[1]), t_max[2])
    active = walk.active & not_end & (exit_distance <= walk.length) & inside
    return dataclasses.replace(walk, key=key, t_max=t_max, active=active)


def ray_voxels(
    grid: Grid, start: Float[Array, " 3"], end: Float[Array, " 3"], max_steps: int
) -> tuple[Int[Array, "S 3"], Bool[Array, " S"]]:
    """Grid voxels the segment start -> end passes through, in order (S = max_steps).

    Returns grid-relative indices and a validity mask; the valid entries form a
    prefix. The end point's voxel is excluded (OctoMap's ``computeRayKeys``); voxels
    beyond ``max_steps`` are dropped.
    """

    def body(walk: RayWalk, _):
        return ray_advance(grid, walk), (jnp.stack(walk.key), walk.active)

    _, (keys, valid) = jax.lax.scan(body, ray_start(grid, start, end), None, length=max_steps)
    return keys, valid


def ray_linear_indices(
    grid: Grid, start: Float[Array, " 3"], end: Float[Array, " 3"], max_steps: int
) -> Int[Array, " S"]:
    """``ray_voxels`` as linear indices, ``grid.num_voxels`` where invalid (for mode='drop')."""
    keys, valid = ray_voxels(grid, start, end, max_steps)
    return jnp.where(valid, linear_index(grid, keys), grid.num_voxels)
