"""The voxel walks, by either backend: the map update's misses and the line-of-sight test.

Both walk rays voxel by voxel with the one traversal (``traversal.ray_start`` /
``ray_advance``, OctoMap's ``computeRayKeys``). ``backend.use_pallas`` picks the GPU
kernels of ``walks_pallas`` (one thread a ray) or the XLA loops here (rays in chunks,
walked a block of steps at a time); both visit exactly the same voxels.
"""

from __future__ import annotations

import dataclasses

import jax
import jax.numpy as jnp
from jaxtyping import Array, Bool, Float

from gsnbv_jax import backend
from gsnbv_jax.backend import use_pallas
from gsnbv_jax.config import StaticConfig
from gsnbv_jax.mapping import walks_pallas
from gsnbv_jax.mapping.traversal import Grid, ray_advance, ray_start, start_walks

STEP_BLOCK = 32  # voxels walked between checks for rays still running (speed only)
# TODO(config): StaticConfig.los_steps_per_chunk. The line-of-sight walk checks after
# every chunk whether any segment still runs; 32 steps is ~10 cm at 3 mm.
LOS_STEPS_PER_CHUNK = 32


def los_max_steps(grid: Grid) -> int:
    """Voxels a segment can visit inside the grid: a staircase visits <= X + Y + Z - 2.

    The traversal clips segments to the grid, so this bound holds for any camera and
    any far limit (at 3 mm it is 570, below the frustum bound of sqrt(3) 1.01 m / r).
    """
    return max(1, sum(grid.dims) - 2)


def mark_missed(
    grid: Grid,
    starts: Float[Array, "R 3"],
    ends: Float[Array, "R 3"],
    static: StaticConfig,
) -> Bool[Array, " N"]:
    """Voxels any ray start -> end passes through, as a flat mask (N = X Y Z).

    A ray with start == end walks nothing; each walks at most
    ``static.derived_dda_steps()`` voxels.
    """
    max_steps = static.derived_dda_steps()
    if use_pallas(static):
        return walks_pallas.mark_missed(grid, start_walks(grid, starts, ends), max_steps)
    # Under XLA: rays in chunks.
    n = grid.num_voxels
    chunk = backend.map_chunk(static, starts.shape[0])
    pad = (-starts.shape[0]) % chunk
    starts = jnp.concatenate([starts, jnp.zeros((pad, 3), starts.dtype)]).reshape(-1, chunk, 3)
    ends = jnp.concatenate([ends, jnp.zeros((pad, 3), ends.dtype)]).reshape(-1, chunk, 3)
    strides = (grid.dims[1] * grid.dims[2], grid.dims[2], 1)
    advance = jax.vmap(lambda w: ray_advance(grid, w))

    def mark_chunk(missed, chunk_rays):
        # Walk the chunk's rays STEP_BLOCK voxels at a time and stop once none is
        # active: most rays end long before the worst-case bound max_steps.
        def block(carry):
            missed, walks, done = carry

            def body(inner, _):
                w, i = inner
                live = w.active & (i < max_steps)
                index = sum(k * st for k, st in zip(w.key, strides, strict=True))
                return (advance(w), i + 1), jnp.where(live, index, n)

            (walks, done), index = jax.lax.scan(
                body, (walks, done), None, length=STEP_BLOCK, unroll=static.unroll(STEP_BLOCK)
            )
            return missed.at[index.reshape(-1)].set(True, mode="drop"), walks, done

        def more(carry):
            return jnp.any(carry[1].active) & (carry[2] < max_steps)

        init = (missed, start_walks(grid, *chunk_rays), jnp.asarray(0, jnp.int32))
        missed, _, _ = jax.lax.while_loop(more, block, init)
        return missed, None

    missed, _ = jax.lax.scan(mark_chunk, jnp.zeros((n,), jnp.bool_), (starts, ends))
    return missed


def segment_clear(
    occupied_flat: Bool[Array, " N"],
    grid: Grid,
    start: Float[Array, " 3"],
    end: Float[Array, " 3"],
    max_steps: int,
    steps_per_chunk: int = LOS_STEPS_PER_CHUNK,
    unroll: int = 1,
) -> Bool[Array, ""]:
    """True iff no occupied voxel lies on start -> end, the end point's voxel excluded.

    The voxels are exactly ``traversal.ray_voxels(grid, start, end, max_steps)``'s;
    the walk stops at the first occupied one, and the chunked ``while_loop`` ends
    once no segment (of the whole vmapped batch) still runs.
    """
    strides = (grid.dims[1] * grid.dims[2], grid.dims[2], 1)

    def step(carry, _):
        walk, blocked, i = carry
        live = walk.active & (i < max_steps)
        index = sum(jnp.where(live, k, 0) * s for k, s in zip(walk.key, strides, strict=True))
        # `index` is in range (a live walk is inside the grid): no bounds check.
        hit = occupied_flat.at[index].get(mode="promise_in_bounds")
        blocked = blocked | (live & hit)
        walk = ray_advance(grid, walk)
        walk = dataclasses.replace(walk, active=walk.active & ~blocked)
        return (walk, blocked, i + 1), None

    def chunk(carry):
        carry, _ = jax.lax.scan(step, carry[:3], None, length=steps_per_chunk, unroll=unroll)
        return (*carry, carry[2] < max_steps)

    def running(carry):
        walk, blocked, _, more = carry
        return walk.active & ~blocked & more

    init = (ray_start(grid, start, end), jnp.asarray(False), jnp.asarray(0, jnp.int32))
    _, blocked, _, _ = jax.lax.while_loop(running, chunk, (*init, jnp.asarray(True)))
    return ~blocked


def segments_clear(
    occupied_flat: Bool[Array, " N"],
    grid: Grid,
    start: Float[Array, " 3"],
    ends: Float[Array, "R 3"],
    static: StaticConfig,
) -> Bool[Array, " R"]:
    """``segment_clear`` from one start to each end, by ``static.kernels``'s walk."""
    max_steps = los_max_steps(grid)
    if use_pallas(static):
        walks = start_walks(grid, jnp.broadcast_to(start, ends.shape), ends)
        return walks_pallas.segments_clear(occupied_flat, grid, walks, max_steps)
    unroll = static.unroll(LOS_STEPS_PER_CHUNK)
    return jax.vmap(
        lambda end: segment_clear(occupied_flat, grid, start, end, max_steps, unroll=unroll)
    )(ends)
