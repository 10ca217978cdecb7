"""The Pallas march kernel (interpreted on the CPU) against the XLA scan it replaces.

Both compute the same float32 math per sample in the same order, but not the same
bits: XLA fuses the scan's step differently from the interpreted kernel (and the
compiled Triton kernel contracts to FMAs), so per-ray sums agree to float32 rounding
over the samples. The gradient is checked, as ``march._march``'s is in
test_visibility, against central differences of the float64 loop written from SPEC §6
and against differences of the kernel's own value.
"""

from __future__ import annotations

import dataclasses
import functools

import jax
import jax.numpy as jnp
import numpy as np
import pytest
from test_visibility import (
    FD_STEP,
    GNBV_EYE,
    GNBV_GRAD_RTOL,
    GNBV_GRID,
    GNBV_STATIC,
    GNBV_TARGET,
    SAMPLES_PER_RAY,
    _gnbv_setup,
    make_map,
    reference_gnbv_loss,
)

from gsnbv_jax import geometry
from gsnbv_jax.mapping import march, march_kernel
from gsnbv_jax.types import BACKGROUND

# Per-ray sums of <= 48 float32 terms of size <= 1, summed in the same order but fused
# differently: a few ulps of the sum. Gradients carry beta-scaled terms (d log T) that
# cancel, so they get a looser relative bound.
VALUE_RTOL, VALUE_ATOL = 1e-5, 1e-6
GRAD_RTOL, GRAD_ATOL = 1e-4, 1e-4
# The kernel's own float32 value, differenced with a 0.1 mm step: the trilinear field is
# piecewise linear in space, and some of the 169 x 48 samples cross a voxel-centre plane
# (a kink) within any step (at 1 mm the float64 loop's own y difference is off by 2x),
# while float32 rounding costs ~1e-7 / 2e-4 m ~ 1e-3 of the ~8 /m gradient.
OWN_FD_STEP = 1e-4  # m
OWN_FD_RTOL = 2e-2
STRIDE = 24  # 13 x 13 = 169 rays of the 320 px image: a ragged last block of 41
TILED_STRIDE = 20  # 16 x 16 rays: march_loss hands the kernel two 8 x 16 pixel tiles


def _rays_and_rotation(params):
    rotation = geometry.look_at(jnp.asarray(GNBV_EYE), jnp.asarray(GNBV_TARGET)).rotation
    return march.strided_rays(GNBV_STATIC, params, STRIDE), rotation


def _loss(fields, params, rays, rotation, position, kernel):
    return march.march_loss_from_rays(
        fields, GNBV_GRID, position, rotation, rays, params, params.gnbv.beta,
        params.gnbv.opacity_threshold, SAMPLES_PER_RAY, kernel=kernel,
    )  # fmt: skip


# Compiled once for every test (the maps and knobs are arguments).
_value = jax.jit(_loss, static_argnames="kernel")
_value_and_grad = jax.jit(jax.value_and_grad(_loss, argnums=4), static_argnames="kernel")


def _wall_setup():
    """An opaque slab across every ray (y 4 to 10 cm, ~12 cm ahead): each block stops
    marching after a quarter of its samples."""
    log_odds, conf, _, params = _gnbv_setup(1e7)
    log_odds[:, 2:5, :] = 3.0
    vmap_ = make_map(log_odds, np.full(GNBV_GRID.dims, BACKGROUND), conf, GNBV_TARGET, (0.1,) * 3)
    return log_odds, conf, march.march_fields(vmap_), params


def _depths(params):
    s = SAMPLES_PER_RAY
    return params.near + (params.far - params.near) * jnp.arange(s, dtype=jnp.float32) / (s - 1)


@jax.jit
def _per_ray_scan(fields, params, rays_world, position):
    """``march._march`` on one ray at a time: per-ray gain sums and their gradients."""
    origin = jnp.asarray(GNBV_GRID.origin, jnp.float32)

    def one(ray):
        mean, d_mean = march._march(
            fields, origin, GNBV_GRID.voxel_size, position, ray[None], _depths(params),
            params.gnbv.beta, params.gnbv.opacity_threshold, True,
        )  # fmt: skip
        return mean * SAMPLES_PER_RAY, d_mean * SAMPLES_PER_RAY

    return jax.vmap(one)(rays_world)


@functools.partial(jax.jit, static_argnames=("block", "check_every"))
def _per_ray_kernel(fields, params, rays_world, position, block=None, check_every=None):
    return march_kernel.march_rays(
        fields.values, jnp.asarray(GNBV_GRID.origin, jnp.float32), GNBV_GRID.voxel_size,
        position, rays_world, _depths(params), params.gnbv.beta,
        params.gnbv.opacity_threshold, True, interpret=True,
        block=block or march_kernel.BLOCK, check_every=check_every,
    )  # fmt: skip


# "wall-chunked": the compiled kernel's layout (the opacity check every few samples; 64
# rays a block here), which the interpreter otherwise checks every sample.
@pytest.mark.parametrize("case", ["smooth", "hard", "wall", "wall-chunked"])
def test_kernel_matches_the_scan_per_ray(case):
    setup = {"smooth": lambda: _gnbv_setup(20.0), "hard": lambda: _gnbv_setup(1e7)}
    _, _, fields, params = setup.get(case, _wall_setup)()
    rays, rotation = _rays_and_rotation(params)
    rays_world = rays @ rotation.T
    eye = jnp.asarray(GNBV_EYE)
    gain_ref, d_ref = _per_ray_scan(fields, params, rays_world, eye)
    layout = {"block": 64, "check_every": 2} if case == "wall-chunked" else {}
    gain, d_gain = _per_ray_kernel(fields, params, rays_world, eye, **layout)
    assert gain.shape == (rays.shape[0],) and d_gain.shape == (rays.shape[0], 3)
    assert float(jnp.max(gain_ref)) > 0.5  # the rays see semantic entropy
    np.testing.assert_allclose(gain, gain_ref, rtol=VALUE_RTOL, atol=VALUE_ATOL)
    np.testing.assert_allclose(d_gain, d_ref, rtol=GRAD_RTOL, atol=GRAD_ATOL)
    if case.startswith("wall"):  # every ray ends at the slab: nothing is seen past it
        assert float(jnp.max(gain_ref)) < 0.25 * SAMPLES_PER_RAY


@pytest.mark.parametrize("beta", [20.0, 1e7])
def test_kernel_loss_and_gradient_match_the_scan(beta):
    _, _, fields, params = _gnbv_setup(beta)
    rays, rotation = _rays_and_rotation(params)
    args = (fields, params, rays, rotation, jnp.asarray(GNBV_EYE))
    scan = _value_and_grad(*args, kernel=False)
    kernel = _value_and_grad(*args, kernel=True)
    np.testing.assert_allclose(kernel[0], scan[0], rtol=VALUE_RTOL)
    np.testing.assert_allclose(kernel[1], scan[1], rtol=GRAD_RTOL, atol=GRAD_ATOL)
    np.testing.assert_allclose(_value(*args, kernel=True), kernel[0], rtol=VALUE_RTOL)


def test_kernel_gradient_matches_finite_differences():
    log_odds, conf, fields, params = _gnbv_setup(20.0)
    rays, rotation = _rays_and_rotation(params)
    args = (fields, params, rays, rotation)
    _, grad = _value_and_grad(*args, jnp.asarray(GNBV_EYE), kernel=True)
    grad = np.asarray(grad, np.float64)

    def ref(p):
        return reference_gnbv_loss(
            log_odds, conf, GNBV_GRID, p, rotation, rays, SAMPLES_PER_RAY, params
        )

    p0 = GNBV_EYE.astype(np.float64)
    fd = np.array(
        [(ref(p0 + FD_STEP * e) - ref(p0 - FD_STEP * e)) / (2 * FD_STEP) for e in np.eye(3)]
    )
    assert np.linalg.norm(fd) > 0.1  # the test field has a real slope here
    assert np.linalg.norm(grad - fd) / np.linalg.norm(fd) < GNBV_GRAD_RTOL, (grad, fd)

    shifted = [
        float(_value(*args, jnp.asarray(GNBV_EYE + sign * OWN_FD_STEP * e), kernel=True))
        for sign in (1, -1)
        for e in np.eye(3, dtype=np.float32)
    ]
    own = (np.array(shifted[:3]) - np.array(shifted[3:])) / (2 * OWN_FD_STEP)
    assert np.linalg.norm(grad - own) / np.linalg.norm(own) < OWN_FD_RTOL, (grad, own)


def test_kernel_batches_under_vmap():
    """The runner vmaps trials: a batch of positions is one launch, as one-by-one."""
    _, _, fields, params = _gnbv_setup(20.0)
    rays, rotation = _rays_and_rotation(params)

    def step(p):
        return _value_and_grad(fields, params, rays, rotation, p, kernel=True)

    positions = jnp.asarray(GNBV_EYE)[None] + jnp.asarray(
        [[0.0, 0.0, 0.0], [0.01, -0.02, 0.0], [-0.015, 0.01, 0.02]], jnp.float32
    )
    values, grads = jax.jit(jax.vmap(step))(positions)
    for i in range(positions.shape[0]):
        value, grad = step(positions[i])
        np.testing.assert_allclose(values[i], value, rtol=VALUE_RTOL)
        np.testing.assert_allclose(grads[i], grad, rtol=GRAD_RTOL, atol=GRAD_ATOL)


@pytest.mark.parametrize("kernels", ["auto", "xla", "pallas"])
def test_static_kernels_picks_the_march(kernels):
    """On the CPU "auto" is the XLA scan, bit for bit; "pallas" is the kernel, its rays
    in pixel tiles (16 x 16 rays: two 8 x 16 tiles), to float32 rounding."""
    _, _, fields, params = _gnbv_setup(20.0)
    static = dataclasses.replace(GNBV_STATIC, kernels=kernels)

    def step(s):
        return jax.value_and_grad(
            lambda p: march.march_loss(
                fields,
                GNBV_GRID,
                p,
                jnp.asarray(GNBV_TARGET),
                s,
                params,
                params.gnbv.beta,
                params.gnbv.opacity_threshold,
                TILED_STRIDE,
                SAMPLES_PER_RAY,
            )  # fmt: skip
        )

    eye = jnp.asarray(GNBV_EYE)
    uses_kernel = "pallas_call" in str(jax.make_jaxpr(step(static))(eye))
    assert uses_kernel == (kernels == "pallas")
    if kernels == "xla":
        return
    got = jax.jit(step(static))(eye)
    xla = jax.jit(step(dataclasses.replace(static, kernels="xla")))(eye)
    if kernels == "auto":
        for a, b in zip(got, xla, strict=True):
            np.testing.assert_array_equal(np.asarray(a), np.asarray(b))
    else:
        np.testing.assert_allclose(got[0], xla[0], rtol=VALUE_RTOL)
        np.testing.assert_allclose(got[1], xla[1], rtol=GRAD_RTOL, atol=GRAD_ATOL)


def test_tile_order_is_a_permutation_into_tiles():
    th, tw = march_kernel.TILE
    rays = jnp.arange(2 * th * 3 * tw * 3, dtype=jnp.float32).reshape(2 * th, 3 * tw, 3)
    tiled = np.asarray(march_kernel.tile_order(rays))
    first = np.asarray(rays[:th, :tw].reshape(-1, 3))  # the first block: the first tile
    np.testing.assert_array_equal(tiled[: th * tw], first)
    np.testing.assert_array_equal(np.sort(tiled[:, 0]), np.asarray(rays[..., 0]).reshape(-1))
    ragged = rays[:, :-1]  # does not tile: row-major
    np.testing.assert_array_equal(march_kernel.tile_order(ragged), ragged.reshape(-1, 3))
