"""The ray-marched gain as one GPU kernel (Pallas, Triton): each thread marches one ray.

Under XLA (``march._march``) the march is a ``lax.scan`` over the samples, and on a GPU
every sample is a few kernel launches with the rays' state (transmittance, gain and
their position derivatives) through memory: one gradient step at 640² was ~780
launches (results/perf-gpu/profile.json). Here a program takes ``BLOCK`` rays and
marches all their samples in registers, with the same forward-mode derivative w.r.t.
the camera position as the scan (``march._march``'s docstring: d log T_k / dp rides
along), and writes per ray the gain sum_k T_k H(p_s(x_k)) and its three derivatives.
The mean over rays and samples, the log and its gradient are left to the caller.
``python benchmarks/bench_march.py`` times value + grad of one 640² step under both
(its JSON under results/perf-gpu/ once it has run there; the exploratory device runs
that chose the layout below left no results file, so no figure is quoted here).

A block stops marching once every ray in it has zero transmittance (with the default
hard opacity step, at the first surface; checked every ``CHECK_EVERY`` samples): each
later sample would add exactly ``0 * finite`` to every sum, so the early stop changes
no result. The trilinear lookup
gathers from the flattened packed field (``march.MarchFields``, p_o and p_s
interleaved) with computed indices; clipped corners read the zero padding, so no
gather leaves the array. (Masking the padding's loads off measured no faster.) A
block's rays are best a compact pixel tile (``tile_order``).
``interpret=True`` runs the kernel on the CPU for the tests.
"""

from __future__ import annotations

import math

import jax
import jax.numpy as jnp
from jax.experimental import pallas as pl
from jax.experimental.pallas import triton as plgpu
from jaxtyping import Array, Float

from gsnbv_jax.backend import interpret_default

BLOCK = 128  # rays per program: one per thread (BLOCK // 32 warps)
# Samples marched between checks for a block whose rays are all opaque (the check is a
# reduction across the block's warps; the samples between are unrolled). In exploratory
# device runs 1, 4 and 8 ran within noise of each other while the unrolled 8 compiled
# several times slower: so 1.
CHECK_EVERY = 1
# Rays a block in pixel tiles of 8 rows x 16 columns rather than a row's 128: neighbours
# gather neighbouring voxels and turn opaque together (faster in exploratory device
# runs). Only the order of the rays changes.
TILE = (8, 16)
ENTROPY_EPS = 1e-7  # log2 arguments floor, as march._ENTROPY_EPS

_CORNERS = tuple((a, b, c) for a in (0, 1) for b in (0, 1) for c in (0, 1))


def _any(mask) -> Array:
    # Triton lowers no reduce_or: count instead.
    return jnp.max(mask.astype(jnp.int32)) > 0


def _lerp3(corner, frac, voxel_size: float, with_gradient: bool):
    """Trilinear value of one channel from its 8 corners ({(a, b, c): (BLOCK,)}) and, if
    asked, its gradient per metre: ``march._trilinear``'s lerps in its order."""
    fx, fy, fz = frac
    c0 = {(a, b): corner[a, b, 0] for a in (0, 1) for b in (0, 1)}
    c1 = {(a, b): corner[a, b, 1] for a in (0, 1) for b in (0, 1)}
    cz = {ab: c0[ab] + fz * (c1[ab] - c0[ab]) for ab in c0}
    cy = {a: cz[a, 0] + fy * (cz[a, 1] - cz[a, 0]) for a in (0, 1)}
    value = cy[0] + fx * (cy[1] - cy[0])
    if not with_gradient:
        return value, None
    dz_ab = {ab: c1[ab] - c0[ab] for ab in c0}
    dz_a = {a: dz_ab[a, 0] + fy * (dz_ab[a, 1] - dz_ab[a, 0]) for a in (0, 1)}
    dy_a = {a: cz[a, 1] - cz[a, 0] for a in (0, 1)}
    grad = (
        cy[1] - cy[0],
        dy_a[0] + fx * (dy_a[1] - dy_a[0]),
        dz_a[0] + fx * (dz_a[1] - dz_a[0]),
    )
    return value, tuple(g / voxel_size for g in grad)


def _trilinear(field, dims, origin, voxel_size: float, x, with_gradient: bool):
    """(p_o, p_s) at a block of points (3-tuples of (BLOCK,)) and their gradients.

    The continuous index is clipped to [-1, dim] before the float -> int conversion
    (a far point's index would not fit an int32): both corners then land in the
    padding, as without the clip, so values and gradients are unchanged.
    """
    lo, hi, frac = [], [], []
    for k in range(3):
        u = (x[k] - origin[k]) / voxel_size + 0.5
        u = jnp.clip(u, -1.0, float(dims[k]))
        base = jnp.floor(u)
        frac.append(u - base)
        base = base.astype(jnp.int32)
        lo.append(jnp.clip(base, 0, dims[k] - 1))
        hi.append(jnp.clip(base + 1, 0, dims[k] - 1))
        corners = ({}, {})
    for a, b, c in _CORNERS:
        ix, iy, iz = (lo[0], hi[0])[a], (lo[1], hi[1])[b], (lo[2], hi[2])[c]
        index = 2 * ((ix * dims[1] + iy) * dims[2] + iz)
        corners[0][a, b, c] = field[index]  # p_o and p_s interleaved: one cache line
        corners[1][a, b, c] = field[index + 1]
    occ = _lerp3(corners[0], frac, voxel_size, with_gradient)
    sem = _lerp3(corners[1], frac, voxel_size, with_gradient)
    return (occ[0], sem[0]), (occ[1], sem[1])


def _sample(carry, value, grad, beta, threshold, with_gradient: bool):
    """One sample's contribution (``march._march``'s step, on 3-tuples of rays)."""
    transmittance, gain, d_log_t, d_gain = carry
    keep = 1.0 / (1.0 + jnp.exp(beta * (value[0] - threshold)))  # 1 - alpha
    p_s = jnp.clip(value[1], 0.0, 1.0)
    log_p = jnp.log2(jnp.maximum(p_s, ENTROPY_EPS))
    log_q = jnp.log2(jnp.maximum(1.0 - p_s, ENTROPY_EPS))
    entropy = -(p_s * log_p + (1.0 - p_s) * log_q)
    gain = gain + transmittance * entropy
    if with_gradient:
        slope = log_q - log_p
        d_gain = tuple(
            dg + transmittance * (entropy * dl + slope * gs)
            for dg, dl, gs in zip(d_gain, d_log_t, grad[1], strict=True)
        )
        fall = beta * (1.0 - keep)
        d_log_t = tuple(dl - fall * go for dl, go in zip(d_log_t, grad[0], strict=True))
    return transmittance * keep, gain, d_log_t, d_gain


def _kernel(dims, voxel_size: float, n_samples: int, with_gradient: bool, block: int, chunk: int):
    """The program: ``block`` rays, their samples in chunks of ``chunk`` (a divisor of
    ``n_samples``) until all are marched or every ray is opaque."""

    def kernel(field, org, pos, dep, sig, dx, dy, dz, *outs):
        rows = pl.ds(pl.program_id(0) * block, block)
        direction = (dx[rows], dy[rows], dz[rows])
        origin = (org[0], org[1], org[2])
        position = (pos[0], pos[1], pos[2])
        beta, threshold = sig[0], sig[1]

        def more(state):
            c, (transmittance, *_) = state
            return (c < n_samples // chunk) & _any(transmittance > 0.0)

        def samples(state):
            c, carry = state
            for j in range(chunk):  # unrolled
                depth = dep[c * chunk + j]
                x = tuple(position[i] + direction[i] * depth for i in range(3))
                value, grad = _trilinear(field, dims, origin, voxel_size, x, with_gradient)
                carry = _sample(carry, value, grad, beta, threshold, with_gradient)
            return c + 1, carry

        ones = jnp.ones((block,), jnp.float32)
        zeros = jnp.zeros((block,), jnp.float32)
        d0 = (zeros, zeros, zeros) if with_gradient else ()
        init = (jnp.int32(0), (ones, zeros, d0, d0))
        _, (_, gain, _, d_gain) = jax.lax.while_loop(more, samples, init)
        outs[0][rows] = gain
        for out, d in zip(outs[1:], d_gain, strict=True):
            out[rows] = d

    return kernel


def tile_order(rays: Float[Array, "H W 3"]) -> Float[Array, "R 3"]:
    """An image's rays flattened tile by tile (``TILE``, row-major within a tile), so a
    block marches a compact patch; row-major where the image does not tile."""
    (h, w, _), (th, tw) = rays.shape, TILE
    if h % th or w % tw:
        return rays.reshape(-1, 3)
    return rays.reshape(h // th, th, w // tw, tw, 3).transpose(0, 2, 1, 3, 4).reshape(-1, 3)


def march_rays(
    values: Float[Array, "X2 Y2 Z2 2"],
    origin: Float[Array, " 3"],
    voxel_size: float,
    position: Float[Array, " 3"],
    rays_world: Float[Array, "R 3"],
    depths: Float[Array, " S"],
    beta: Float[Array, ""],
    threshold: Float[Array, ""],
    with_gradient: bool,
    interpret: bool | None = None,
    block: int = BLOCK,
    check_every: int | None = None,
) -> tuple[Float[Array, " R"], Float[Array, "R 3"] | None]:
    """Per ray, sum_k T_k H(p_s(p + d z_k)) and (``with_gradient``) its gradient w.r.t.
    the position p; ``values`` is ``march.MarchFields.values`` (padded, packed).

    ``origin`` is the grid's (unpadded): padded index i has its centre at
    origin + (i - 0.5) r, as in ``march.trilinear``.
    ``interpret`` None: compiled on a GPU, interpreted elsewhere. ``block`` (rays a
    program, a multiple of 32) and ``check_every`` (None: ``CHECK_EVERY`` compiled, 1
    interpreted, where an unrolled chunk only compiles longer) change the speed only."""
    n = rays_world.shape[0]
    padded = n + (-n) % block
    # Padding rays (direction 0) march in place; their sums are cut off below.
    dirs = [jnp.pad(rays_world[:, k].astype(jnp.float32), (0, padded - n)) for k in range(3)]
    dims = tuple(int(d) for d in values.shape[:3])
    n_outs = 4 if with_gradient else 1
    n_samples = int(depths.shape[0])
    interpret = interpret_default(interpret)
    chunk = math.gcd(n_samples, check_every or (1 if interpret else CHECK_EVERY))
    outs = pl.pallas_call(
        _kernel(dims, float(voxel_size), n_samples, with_gradient, block, chunk),
        grid=(padded // block,),
        out_shape=tuple(jax.ShapeDtypeStruct((padded,), jnp.float32) for _ in range(n_outs)),
        interpret=interpret,
        compiler_params=plgpu.CompilerParams(num_warps=max(1, block // 32)),
        name="march_rays",
    )(
        values.astype(jnp.float32).reshape(-1),
        origin.astype(jnp.float32),
        position.astype(jnp.float32),
        depths.astype(jnp.float32),
        jnp.stack([beta, threshold]).astype(jnp.float32),
        *dirs,
    )
    gain = outs[0][:n]
    return gain, (jnp.stack([d[:n] for d in outs[1:]], axis=1) if with_gradient else None)
