"""Depth and label images by ray casting a ``Scene`` (SPEC §2), one camera pose.

Intersections follow MuJoCo's ``mj_ray`` geometry for planes, spheres, capsules,
ellipsoids and boxes, written over the scene's fixed-capacity geom arrays so
scenes of one family batch together (padding geoms never hit). Rays have unit
camera-z, so the hit parameter is the z-depth.
"""

from __future__ import annotations

import jax
import jax.numpy as jnp
from jaxtyping import Array, Float, Int

from gsnbv_jax import camera
from gsnbv_jax.config import Params, StaticConfig
from gsnbv_jax.types import (
    BACKGROUND,
    GEOM_BOX,
    GEOM_CAPSULE,
    GEOM_ELLIPSOID,
    GEOM_PLANE,
    GEOM_SPHERE,
    Pose,
    Scene,
)

_MIN_VAL = 1e-12  # MuJoCo's mjMINVAL: directions closer to parallel than this never hit


def _closest_approach_root(o, d, radius_sq, dims):
    """Smallest t >= 0 where |(o + t d)[dims]| = radius, else inf (entry, or exit from inside).

    Solved around the point of closest approach q = o + t0 d rather than from the
    expanded quadratic: for thin leaves (scaled by 1/thickness) the expanded
    discriminant loses everything to float32 cancellation at grazing incidence.
    """
    o, d = o[jnp.array(dims)], d[jnp.array(dims)]
    a = d @ d
    safe_a = jnp.where(a < _MIN_VAL, 1.0, a)
    t0 = -(o @ d) / safe_a
    q = o + t0 * d
    half_sq = (radius_sq - q @ q) / safe_a
    half = jnp.sqrt(jnp.maximum(half_sq, 0.0))
    t1, t2 = t0 - half, t0 + half
    t = jnp.where(t1 >= 0, t1, jnp.where(t2 >= 0, t2, jnp.inf))
    return jnp.where((half_sq < 0) | (a < _MIN_VAL), jnp.inf, t)


_XYZ, _XY = (0, 1, 2), (0, 1)


def _sphere_t(o, d, radius):
    return _closest_approach_root(o, d, radius * radius, _XYZ)


def _ellipsoid_t(o, d, size):
    return _sphere_t(o / size, d / size, 1.0)


def _capsule_t(o, d, size):
    radius, half = size[0], size[1]
    t_side = _closest_approach_root(o, d, radius * radius, _XY)
    z_side = o[2] + t_side * d[2]
    t_side = jnp.where(jnp.abs(z_side) <= half, t_side, jnp.inf)
    offset = jnp.array([0.0, 0.0, 1.0]) * half
    return jnp.minimum(t_side, jnp.minimum(_sphere_t(o - offset, d, radius),
                                           _sphere_t(o + offset, d, radius)))


def _box_t(o, d, size):
    safe_d = jnp.where(jnp.abs(d) < _MIN_VAL, _MIN_VAL, d)
    t_lo, t_hi = (-size - o) / safe_d, (size - o) / safe_d
    t_near = jnp.max(jnp.minimum(t_lo, t_hi))
    t_far = jnp.min(jnp.maximum(t_lo, t_hi))
    # Axes the ray is parallel to: it must lie within that slab.
    inside_slab = jnp.all((jnp.abs(d) >= _MIN_VAL) | (jnp.abs(o) <= size))
    t = jnp.where(t_near >= 0, t_near, t_far)
    return jnp.where(inside_slab & (t_near <= t_far) & (t_far >= 0), t, jnp.inf)


def _plane_t(o, d, size):
    # MuJoCo: only the front (+z) face is hit, within the rendered rectangle if sized.
    safe_dz = jnp.where(d[2] > -_MIN_VAL, -1.0, d[2])
    t = -o[2] / safe_dz
    p = o + t * d
    inside = ((size[0] <= 0) | (jnp.abs(p[0]) <= size[0])) & (
        (size[1] <= 0) | (jnp.abs(p[1]) <= size[1]))
    return jnp.where((d[2] > -_MIN_VAL) | (t < 0) | ~inside, jnp.inf, t)


def ray_geom_distance(
    origin: Float[Array, 3], direction: Float[Array, 3], gtype: Int[Array, ""],
    size: Float[Array, 3], pos: Float[Array, 3], mat: Float[Array, "3 3"],
) -> Float[Array, ""]:
    """Ray parameter of the first hit of one geom (in units of |direction|), inf on a miss."""
    o = (origin - pos) @ mat  # world -> geom frame: R^T (o - p)
    d = direction @ mat
    sphere_size = jnp.where(gtype == GEOM_SPHERE, size[0], 1.0)
    ellipsoid_size = jnp.where(gtype == GEOM_SPHERE, jnp.full(3, sphere_size), size)
    safe_size = jnp.where(ellipsoid_size > 0, ellipsoid_size, 1.0)
    t = jnp.select(
        [(gtype == GEOM_SPHERE) | (gtype == GEOM_ELLIPSOID), gtype == GEOM_CAPSULE,
         gtype == GEOM_BOX, gtype == GEOM_PLANE],
        [_ellipsoid_t(o, d, safe_size), _capsule_t(o, d, size), _box_t(o, d, size),
         _plane_t(o, d, size)],
        jnp.inf,
    )
    return t


def cast_rays(
    scene: Scene, origin: Float[Array, 3], directions: Float[Array, "N 3"]
) -> tuple[Float[Array, " N"], Int[Array, " N"]]:
    """Nearest hit parameter and geom index per ray (inf / -1 on a miss)."""
    per_geom = jax.vmap(ray_geom_distance, in_axes=(None, None, 0, 0, 0, 0))
    per_ray = jax.vmap(per_geom, in_axes=(None, 0, None, None, None, None))
    t = per_ray(origin, directions, scene.geom_type, scene.geom_size, scene.geom_pos,
                scene.geom_mat)
    nearest = jnp.argmin(t, axis=1)
    dist = jnp.take_along_axis(t, nearest[:, None], axis=1)[:, 0]
    return dist, jnp.where(jnp.isfinite(dist), nearest, -1)


def render(
    scene: Scene, pose: Pose, static: StaticConfig, params: Params
) -> tuple[Float[Array, "H W"], Int[Array, "H W"]]:
    """Noise-free z-depth (inf = no return before ``far``) and class labels for one pose."""
    size = static.image_size
    rays = camera.pixel_rays_world(pose, static, params)
    chunk = static.render_chunk()
    rays = rays.reshape(size // chunk, chunk * size, 3)

    def cast_block(block):
        return cast_rays(scene, pose.position, block)

    depth, geom = jax.lax.map(cast_block, rays)
    depth, geom = depth.reshape(size, size), geom.reshape(size, size)
    no_return = (geom < 0) | (depth > params.far)
    labels = jnp.where(no_return, BACKGROUND, scene.geom_class[jnp.maximum(geom, 0)])
    return jnp.where(no_return, jnp.inf, depth), labels.astype(jnp.int32)


def add_depth_noise(
    key: jax.Array, depth: Float[Array, "H W"], params: Params
) -> Float[Array, "H W"]:
    """Seeded Gaussian depth noise (sigma = depth_noise_sigma, off when noise_on = 0)."""
    noise = jax.random.normal(key, depth.shape) * params.depth_noise_sigma * params.noise_on
    return jnp.where(jnp.isfinite(depth), depth + noise, depth)
