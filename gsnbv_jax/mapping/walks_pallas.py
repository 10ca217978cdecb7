"""The voxel walk as one GPU kernel: each thread walks one ray to its end (Pallas, Triton).

Under XLA the walk is a ``while_loop`` over steps, and on a GPU every step is a few
kernel launches plus, per block of steps, a predicate copied to the host: the
profile (``benchmarks/profile_stages.py``) showed the map update spending 320
launches of the walk state through memory and G_sem waiting on hundreds of host
round trips for microseconds of work. Here a program walks ``BLOCK`` rays in
registers until all of them end, so a whole frame (or every line-of-sight segment of
a candidate) is one launch.

The step is ``traversal.ray_advance`` itself, applied to blocks of rays (its
per-axis tuples of scalars broadcast to tuples of ``(BLOCK,)`` vectors), and the
set-up is ``traversal.ray_start`` under ``vmap`` outside the kernel, so both paths
visit exactly the same voxels: the same float32 additions and comparisons, in the
same order. ``interpret=True`` runs the kernel on the CPU for the tests.

Upstream has deprecated the Pallas Triton backend in favour of Mosaic GPU; jax is
pinned (pyproject.toml), and ``StaticConfig(kernels="xla")`` is the fallback should
it go.
"""

from __future__ import annotations

import dataclasses

import jax
import jax.numpy as jnp
from jax.experimental import pallas as pl
from jax.experimental.pallas import triton as plgpu
from jaxtyping import Array, Bool

from gsnbv_jax.backend import interpret_default
from gsnbv_jax.mapping.traversal import Grid, RayWalk, ray_advance

BLOCK = 128  # rays per program: one per thread of 4 warps

_FIELDS = ("key", "t_max", "t_delta", "step", "key_end")  # 3-tuples; then length, active


def _flatten(walks: RayWalk) -> list[Array]:
    """The 17 per-ray vectors, padded with inactive rays to a multiple of BLOCK."""
    flat = [v for name in _FIELDS for v in getattr(walks, name)]
    flat += [walks.length, walks.active.astype(jnp.int32)]
    pad = (-flat[0].shape[0]) % BLOCK
    return [jnp.pad(v, (0, pad)) for v in flat]  # padding: active = 0


def _load_block(refs) -> RayWalk:
    rows = pl.ds(pl.program_id(0) * BLOCK, BLOCK)
    vals = [r[rows] for r in refs]
    triples = {name: tuple(vals[3 * i : 3 * i + 3]) for i, name in enumerate(_FIELDS)}
    return RayWalk(**triples, length=vals[15], active=vals[16] != 0)


def _any(mask) -> Array:
    # Triton lowers no reduce_or: count instead.
    return jnp.max(mask.astype(jnp.int32)) > 0


def _linear(grid: Grid, key) -> Array:
    return (key[0] * grid.dims[1] + key[1]) * grid.dims[2] + key[2]


def mark_missed(
    grid: Grid, walks: RayWalk, max_steps: int, interpret: bool | None = None
) -> Bool[Array, " N"]:
    """Voxels any walk passes through (at most ``max_steps`` each), as a flat mask.

    Every write stores 1, so threads racing on a voxel cannot change the result.
    """
    fields = _flatten(walks)

    def kernel(*refs):
        walk_refs, out = refs[:17], refs[-1]

        def more(carry):
            i, walk = carry
            return (i < max_steps) & _any(walk.active)

        def step(carry):
            i, walk = carry
            # A masked scatter store (a read-modify-write could undo another thread's
            # 1). Masked-off lanes aim at a spare last voxel: the interpreter emulates
            # the mask by storing the old value, which must not land on a real voxel.
            index = jnp.where(walk.active, _linear(grid, walk.key), grid.num_voxels)
            plgpu.store(out.at[index], jnp.ones(index.shape, jnp.uint8), mask=walk.active)
            return i + 1, ray_advance(grid, walk)

        jax.lax.while_loop(more, step, (jnp.int32(0), _load_block(walk_refs)))

    zeros = jnp.zeros((grid.num_voxels + 1,), jnp.uint8)  # + the spare voxel
    missed = pl.pallas_call(
        kernel,
        grid=(fields[0].shape[0] // BLOCK,),
        out_shape=jax.ShapeDtypeStruct(zeros.shape, jnp.uint8),
        input_output_aliases={17: 0},
        interpret=interpret_default(interpret),
        name="mark_missed",
    )(*fields, zeros)
    return missed[:-1].astype(jnp.bool_)


def segments_clear(
    occupied_flat: Bool[Array, " N"],
    grid: Grid,
    walks: RayWalk,
    max_steps: int,
    interpret: bool | None = None,
) -> Bool[Array, " R"]:
    """Per walk: True iff no occupied voxel lies on it (``walks.segment_clear``)."""
    n_rays = walks.length.shape[0]
    fields = _flatten(walks)
    occupied = occupied_flat.astype(jnp.uint8)

    def kernel(*refs):
        walk_refs, occ, out = refs[:17], refs[17], refs[18]

        def more(carry):
            i, walk, _ = carry
            return (i < max_steps) & _any(walk.active)

        def step(carry):
            i, walk, blocked = carry
            index = jnp.where(walk.active, _linear(grid, walk.key), 0)
            hit = walk.active & (occ[index] != 0)  # index 0 is in range: a safe gather
            blocked = blocked | hit
            walk = ray_advance(grid, walk)
            return i + 1, dataclasses.replace(walk, active=walk.active & ~blocked), blocked

        walk = _load_block(walk_refs)
        _, _, blocked = jax.lax.while_loop(
            more, step, (jnp.int32(0), walk, jnp.zeros(walk.active.shape, jnp.bool_))
        )
        out[pl.ds(pl.program_id(0) * BLOCK, BLOCK)] = (~blocked).astype(jnp.int32)

    clear = pl.pallas_call(
        kernel,
        grid=(fields[0].shape[0] // BLOCK,),
        out_shape=jax.ShapeDtypeStruct(fields[0].shape, jnp.int32),
        interpret=interpret_default(interpret),
        name="segments_clear",
    )(*fields, occupied)
    return clear[:n_rays] != 0
