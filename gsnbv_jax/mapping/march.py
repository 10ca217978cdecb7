"""The ray-marched gain (SPEC §6, GNBV's): rays through trilinear occupancy and confidence.

``march_fields`` pads the occupancy probability and the semantic confidence with a
layer of zeros (the value outside the grid) and packs them, so one gather per
trilinear corner fetches both; ``march_loss`` marches the candidate image's rays
through them. Its derivative w.r.t. the camera position is computed in the same
single march (forward mode: the position is 3 numbers), with O(rays) state and no
reverse pass through a cumprod: on the 2-core CPU value + grad measured 3-4x the
value, against 6-8x for plain reverse-mode autodiff of the cumprod form
(benchmarks/bench_visibility.py). ``backend.use_pallas`` (``static.kernels``) swaps the
scan for ``march_kernel``'s one launch (a thread a ray, the same math): Pallas on a GPU,
this XLA scan elsewhere.
"""

from __future__ import annotations

import dataclasses
import functools

import jax
import jax.numpy as jnp
from jaxtyping import Array, Float

from gsnbv_jax import camera, geometry
from gsnbv_jax.backend import use_pallas
from gsnbv_jax.config import Params, StaticConfig
from gsnbv_jax.mapping import march_kernel
from gsnbv_jax.mapping import voxel_map as vm
from gsnbv_jax.mapping.traversal import Grid

_ENTROPY_EPS = 1e-7  # log2 arguments floor: H's slope is infinite at p_s = 0 and 1
_LOSS_EPS = 1e-7  # SPEC §6: loss = -log(mean gain + 1e-7)


@jax.tree_util.register_dataclass
@dataclasses.dataclass(frozen=True)
class MarchFields:
    """p_o = sigmoid(log-odds) and p_s, padded by one zero voxel on every side, packed."""

    values: Float[Array, "X2 Y2 Z2 2"]  # [..., 0] = p_o, [..., 1] = p_s; X2 = X + 2


def march_fields(vmap_: vm.VoxelMap) -> MarchFields:
    """Precompute the march's lookup fields once per map (zero outside the grid, SPEC §6)."""
    packed = jnp.stack([jax.nn.sigmoid(vmap_.log_odds), vmap_.confidence], axis=-1)
    return MarchFields(values=jnp.pad(packed.astype(jnp.float32), ((1, 1),) * 3 + ((0, 0),)))


def trilinear(
    fields: MarchFields, grid: Grid, x: Float[Array, "R 3"], with_gradient: bool
) -> tuple[Float[Array, "R 2"], Float[Array, "R 3 2"] | None]:
    """Trilinear (p_o, p_s) at world points and, optionally, their gradient (per metre).

    Padded index i has its centre at origin + (i - 0.5) r, so a point's continuous
    index is (x - origin) / r + 0.5; clipping both corners into the padding gives 0
    anywhere outside the grid.
    """
    return _trilinear(fields, jnp.asarray(grid.origin, x.dtype), grid.voxel_size, x, with_gradient)


def _trilinear(fields: MarchFields, origin, voxel_size: float, x, with_gradient: bool):
    dims = fields.values.shape[:3]
    flat = fields.values.reshape(-1, 2)
    u = (x - origin[None]) / voxel_size + 0.5
    base = jnp.floor(u)
    frac = u - base
    base = base.astype(jnp.int32)
    hi = jnp.asarray(dims, jnp.int32) - 1
    lo_i, hi_i = jnp.clip(base, 0, hi[None]), jnp.clip(base + 1, 0, hi[None])

    def corner(a, b, c):
        ix = (lo_i[:, 0], hi_i[:, 0])[a]
        iy = (lo_i[:, 1], hi_i[:, 1])[b]
        iz = (lo_i[:, 2], hi_i[:, 2])[c]
        # Indices are clipped in range: skipping the bounds check is ~4x faster on the CPU.
        return flat.at[(ix * dims[1] + iy) * dims[2] + iz].get(mode="promise_in_bounds")

    fx, fy, fz = (frac[:, i : i + 1] for i in range(3))
    c = {(a, b): corner(a, b, 0) for a in (0, 1) for b in (0, 1)}
    c1 = {(a, b): corner(a, b, 1) for a in (0, 1) for b in (0, 1)}
    # Lerp along z, then y, then x; the slopes ride along for the gradient.
    cz = {ab: c[ab] + fz * (c1[ab] - c[ab]) for ab in c}
    cy = {a: cz[a, 0] + fy * (cz[a, 1] - cz[a, 0]) for a in (0, 1)}
    value = cy[0] + fx * (cy[1] - cy[0])
    # The barriers end the gather fusion here: on the CPU XLA otherwise fuses the
    # transcendentals that follow into the (scalar) gather loop, ~1.5x slower.
    if not with_gradient:
        return jax.lax.optimization_barrier(value), None
    dz_ab = {ab: c1[ab] - c[ab] for ab in c}
    dz_a = {a: dz_ab[a, 0] + fy * (dz_ab[a, 1] - dz_ab[a, 0]) for a in (0, 1)}
    dy_a = {a: cz[a, 1] - cz[a, 0] for a in (0, 1)}
    grad = jnp.stack(
        [cy[1] - cy[0], dy_a[0] + fx * (dy_a[1] - dy_a[0]), dz_a[0] + fx * (dz_a[1] - dz_a[0])],
        axis=1,
    )
    return jax.lax.optimization_barrier((value, grad / voxel_size))


def _march(
    fields: MarchFields,
    origin: Float[Array, " 3"],
    voxel_size: float,
    position: Float[Array, " 3"],
    rays_world: Float[Array, "R 3"],
    depths: Float[Array, " S"],
    beta: Float[Array, ""],
    threshold: Float[Array, ""],
    with_gradient: bool,
) -> tuple[Float[Array, ""], Float[Array, " 3"] | None]:
    """Mean over rays x samples of T_k H(p_s), and its gradient w.r.t. the position.

    A scan over the samples carries T_k = prod_{j<k} (1 - alpha_j) per ray (O(rays)
    memory, no cumprod to differentiate). A sample at p + d z moves with p, so its
    spatial gradient is its gradient w.r.t. p, and d log T_k / dp = -sum_{j<k} beta
    alpha_j grad p_o(x_j) rides along. Three transcendentals a sample: one exp gives
    both 1 - alpha = 1 / (1 + e^a) and alpha (finite for any beta: e^a = inf gives
    1 - alpha = 0), two log2 give H and its slope log2((1 - p) / p).
    """
    n_rays = rays_world.shape[0]

    def step(carry, depth):
        transmittance, gain, d_log_t, d_gain = carry
        x = position[None] + rays_world * depth
        value, grad = _trilinear(fields, origin, voxel_size, x, with_gradient)
        keep = 1.0 / (1.0 + jnp.exp(beta * (value[:, 0] - threshold)))  # 1 - alpha
        p_s = jnp.clip(value[:, 1], 0.0, 1.0)
        log_p = jnp.log2(jnp.maximum(p_s, _ENTROPY_EPS))
        log_q = jnp.log2(jnp.maximum(1.0 - p_s, _ENTROPY_EPS))
        entropy = -(p_s * log_p + (1.0 - p_s) * log_q)  # exactly 0 at p_s = 0 and 1
        gain = gain + transmittance * entropy
        if with_gradient:
            d_sample = entropy[:, None] * d_log_t + (log_q - log_p)[:, None] * grad[:, :, 1]
            d_gain = d_gain + transmittance[:, None] * d_sample
            d_log_t = d_log_t - (beta * (1.0 - keep))[:, None] * grad[:, :, 0]
        return (transmittance * keep, gain, d_log_t, d_gain), None

    ones = jnp.ones((n_rays,), jnp.float32)
    zeros3 = jnp.zeros((n_rays if with_gradient else 0, 3), jnp.float32)
    init = (ones, jnp.zeros_like(ones), zeros3, zeros3)
    (_, gain, _, d_gain), _ = jax.lax.scan(step, init, depths)
    count = n_rays * depths.shape[0]
    mean = jnp.sum(gain) / count
    return mean, (jnp.sum(d_gain, axis=0) / count if with_gradient else None)


def _march_by(kernel: bool, fields, origin, voxel_size, position, rays_world, depths, beta,
              threshold, with_gradient: bool):  # fmt: skip
    """``_march`` (the XLA scan) or, with ``kernel``, ``march_kernel``'s per-ray sums
    reduced the same way."""
    args = (origin, voxel_size, position, rays_world, depths, beta, threshold, with_gradient)
    if not kernel:
        return _march(fields, *args)
    gain, d_gain = march_kernel.march_rays(fields.values, *args)
    count = rays_world.shape[0] * depths.shape[0]
    return jnp.sum(gain) / count, (jnp.sum(d_gain, axis=0) / count if with_gradient else None)


# The grid's place (origin) is an argument, not part of the static one: it is a
# scene's data under jit (traversal.PlacedGrid), and only the voxel size (and the
# march's implementation, ``kernel``) is static.
@functools.partial(jax.custom_jvp, nondiff_argnums=(0, 1))
def _march_loss(voxel_size, kernel, origin, fields, position, rays_world, depths, beta,
                threshold):  # fmt: skip
    mean, _ = _march_by(kernel, fields, origin, voxel_size, position, rays_world, depths, beta,
                        threshold, False)  # fmt: skip
    return -jnp.log(mean + _LOSS_EPS)


def _is_symbolic_zero(tangent) -> bool:
    zero = jax.custom_derivatives.SymbolicZero
    return all(
        isinstance(leaf, zero)
        for leaf in jax.tree.leaves(tangent, is_leaf=lambda x: isinstance(x, zero))
    )


def _march_loss_jvp(voxel_size, kernel, primals, tangents):
    origin, fields, position, rays_world, depths, beta, threshold = primals
    names = ("grid origin", "fields", "rays", "depths", "beta", "threshold")
    for name, t in zip(names, (*tangents[:2], *tangents[3:]), strict=True):
        if not _is_symbolic_zero(t):
            raise NotImplementedError(
                f"march_loss is differentiable w.r.t. the camera position only, not {name}"
            )
    mean, d_mean = _march_by(kernel, fields, origin, voxel_size, position, rays_world, depths,
                             beta, threshold, True)  # fmt: skip
    loss = -jnp.log(mean + _LOSS_EPS)
    d_loss = -d_mean / (mean + _LOSS_EPS)
    t_pos = tangents[2]
    t_loss = jnp.zeros_like(loss) if _is_symbolic_zero(t_pos) else jnp.dot(d_loss, t_pos)
    return loss, t_loss


_march_loss.defjvp(_march_loss_jvp, symbolic_zeros=True)


def strided_ray_image(
    static: StaticConfig, params: Params, ray_stride: int
) -> Float[Array, "H W 3"]:
    """Camera-frame pixel rays (unit z) of every ``ray_stride``-th row and column, as an
    image; the kept pixels start at stride // 2 so the subsample is centred."""
    s = ray_stride
    return camera.pixel_rays_cam(static, params)[s // 2 :: s, s // 2 :: s]


def strided_rays(static: StaticConfig, params: Params, ray_stride: int) -> Float[Array, "R 3"]:
    """``strided_ray_image`` flattened row by row."""
    return strided_ray_image(static, params, ray_stride).reshape(-1, 3)


def march_loss_from_rays(
    fields: MarchFields,
    grid: Grid,
    position: Float[Array, " 3"],
    rotation: Float[Array, "3 3"],
    rays_cam: Float[Array, "R 3"],
    params: Params,
    beta: Float[Array, ""],
    opacity_threshold: Float[Array, ""],
    samples_per_ray: int,
    kernel: bool = False,
) -> Float[Array, ""]:
    """The march's loss for given camera-frame rays (unit z) and R_world_cam, held
    constant: ``samples_per_ray`` samples uniform in z-depth from near to far.
    ``kernel``: march in ``march_kernel`` (Pallas) rather than the XLA scan."""
    s = samples_per_ray
    depths = params.near + (params.far - params.near) * (
        jnp.arange(s, dtype=jnp.float32) / max(s - 1, 1)
    )
    rays_world = rays_cam @ jax.lax.stop_gradient(rotation).T
    origin = jnp.asarray(grid.origin, jnp.result_type(position, rays_world, jnp.float32))
    return _march_loss(
        grid.voxel_size, kernel, origin, fields, position, rays_world, depths, beta,
        opacity_threshold,
    )  # fmt: skip


def march_loss(
    fields: MarchFields,
    grid: Grid,
    position: Float[Array, " 3"],
    target: Float[Array, " 3"],
    static: StaticConfig,
    params: Params,
    beta: Float[Array, ""],
    opacity_threshold: Float[Array, ""],
    ray_stride: int,
    samples_per_ray: int,
) -> Float[Array, ""]:
    """The ray-marched loss (SPEC §6): -log(mean over rays x samples of T_k H(p_s) + 1e-7).

    The camera sits at ``position`` looking at ``target`` (``geometry.look_at``), the
    rotation under a stop-gradient; every ``ray_stride``-th pixel row and column casts a
    ray, sampled ``samples_per_ray`` times uniformly in z-depth from near to far; ``beta``
    and ``opacity_threshold`` shape the opacity sigmoid. The caller (a planner) owns the
    four. Differentiable w.r.t. ``position`` only (other tangents raise):
    ``jax.value_and_grad`` runs one march that carries d/dp along; ``static.kernels``
    picks the XLA scan or the Pallas kernel (``backend.use_pallas``).
    """
    pose = geometry.look_at(position, jax.lax.stop_gradient(target))
    kernel = use_pallas(static)
    if kernel:  # the same rays, in the kernel's pixel tiles (the mean is over all)
        rays_cam = march_kernel.tile_order(strided_ray_image(static, params, ray_stride))
    else:
        rays_cam = strided_rays(static, params, ray_stride)
    return march_loss_from_rays(
        fields, grid, position, pose.rotation, rays_cam, params, beta, opacity_threshold,
        samples_per_ray, kernel=kernel,
    )  # fmt: skip
