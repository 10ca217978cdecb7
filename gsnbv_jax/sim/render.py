"""Depth and label images by ray casting a ``Scene`` (SPEC §2), one camera pose.

The intersections (``intersect``) follow MuJoCo's ``mj_ray`` for planes, spheres,
capsules, ellipsoids and boxes, over the scene's fixed-capacity geom arrays so scenes
of one family batch together (padding geoms never hit). ``backend.use_pallas`` picks
the GPU kernel (``render_pallas``) or the XLA path here. With
``StaticConfig.render_geom_capacity`` each view first culls its geoms and bins them to
screen tiles (``cull``), so a pixel tests only the geoms whose bounding sphere can
cover its tile, in ascending index: the same nearest hit and tie-break as testing
every geom.
"""

from __future__ import annotations

import jax
import jax.numpy as jnp
from jaxtyping import Array, Float, Int

from gsnbv_jax import backend, camera
from gsnbv_jax.backend import use_pallas
from gsnbv_jax.config import Params, StaticConfig
from gsnbv_jax.sim import cull, render_pallas
from gsnbv_jax.sim.intersect import ray_geom_distance
from gsnbv_jax.types import BACKGROUND, Pose, Scene


def cast_rays(
    scene: Scene, origin: Float[Array, 3], directions: Float[Array, "N 3"]
) -> tuple[Float[Array, " N"], Int[Array, " N"]]:
    """Nearest hit parameter and geom index per ray (inf / -1 on a miss)."""
    per_geom = jax.vmap(ray_geom_distance, in_axes=(None, None, 0, 0, 0, 0))
    per_ray = jax.vmap(per_geom, in_axes=(None, 0, None, None, None, None))
    t = per_ray(
        origin, directions, scene.geom_type, scene.geom_size, scene.geom_pos, scene.geom_mat
    )
    nearest = jnp.argmin(t, axis=1)
    dist = jnp.take_along_axis(t, nearest[:, None], axis=1)[:, 0]
    return dist, jnp.where(jnp.isfinite(dist), nearest, -1)


def _nearest_of_candidates(scene, origin, directions, ids, valid):
    """Per tile, nearest hit over its candidate slots (ascending geom ids), inf / -1.

    directions (B, P, 3), ids / valid (B, S) -> (B, P) twice."""
    per_slot = jax.vmap(ray_geom_distance, in_axes=(None, None, 0, 0, 0, 0))
    per_ray = jax.vmap(per_slot, in_axes=(None, 0, None, None, None, None))
    per_tile = jax.vmap(per_ray, in_axes=(None, 0, 0, 0, 0, 0))
    t = per_tile(
        origin,
        directions,
        scene.geom_type[ids],
        scene.geom_size[ids],
        scene.geom_pos[ids],
        scene.geom_mat[ids],
    )
    t = jnp.where(valid[:, None, :], t, jnp.inf)
    nearest = jnp.argmin(t, axis=2)
    dist = jnp.take_along_axis(t, nearest[..., None], axis=2)[..., 0]
    geom = jnp.take_along_axis(ids, nearest, axis=1)
    return dist, geom


def cast_binned(
    scene: Scene,
    origin: Float[Array, 3],
    tiles: Float[Array, "T P 3"],
    bins: cull.Bins,
    static: StaticConfig,
) -> tuple[Float[Array, "T P"], Int[Array, "T P"]]:
    """XLA path of the binned render: tiles in chunks of tile rows; each chunk takes
    passes of ``render_tile_capacity`` candidates until its fullest tile is done.
    Passes go in ascending geom index and a later one wins only when strictly
    nearer, so ties resolve as argmin over all geoms."""
    n_tiles, block, _ = tiles.shape
    side = static.image_size // cull.tile_px(static)
    slots = cull.tile_slots_per_pass(static, bins.geom_ids.shape[0])
    rows = max(1, backend.render_chunk(static) // cull.tile_px(static))
    while side % rows:
        rows -= 1
    per_chunk = rows * side
    chunk_tiles = jnp.arange(n_tiles, dtype=jnp.int32).reshape(-1, per_chunk)

    def cast_chunk(args):
        directions, tile_index = args
        most = jnp.max(bins.tile_count[tile_index])

        def one_pass(carry):
            first, best, best_g = carry
            ids, valid = cull.tile_slots(bins, tile_index, first, slots)
            dist, geom = _nearest_of_candidates(scene, origin, directions, ids, valid)
            closer = dist < best
            return first + slots, jnp.where(closer, dist, best), jnp.where(closer, geom, best_g)

        init = (
            jnp.int32(0),
            jnp.full((per_chunk, block), jnp.inf, jnp.float32),
            jnp.full((per_chunk, block), -1, jnp.int32),
        )
        _, best, best_g = jax.lax.while_loop(lambda c: c[0] < most, one_pass, init)
        return best, jnp.where(jnp.isfinite(best), best_g, -1)

    dist, geom = jax.lax.map(cast_chunk, (tiles.reshape(-1, per_chunk, block, 3), chunk_tiles))
    return dist.reshape(n_tiles, block), geom.reshape(n_tiles, block)


def _to_tiles(image: Array, tile: int) -> Array:
    """(H, W, ...) -> (T, P, ...) with T tiles row-major and P = tile^2 pixels each."""
    side = image.shape[0] // tile
    rest = image.shape[2:]
    blocks = image.reshape(side, tile, side, tile, *rest).swapaxes(1, 2)
    return blocks.reshape(side * side, tile * tile, *rest)


def _from_tiles(tiles: Array, size: int, tile: int) -> Array:
    side = size // tile
    return tiles.reshape(side, side, tile, tile).swapaxes(1, 2).reshape(size, size)


def _cast_all(scene, pose, rays, static):
    """Every pixel against every geom: (H*W,) depth and geom index."""
    size = static.image_size
    if use_pallas(static):
        return render_pallas.cast_rays(scene, pose.position, rays.reshape(-1, 3))
    chunk = backend.render_chunk(static)

    def cast_block(block):
        return cast_rays(scene, pose.position, block)

    depth, geom = jax.lax.map(cast_block, rays.reshape(size // chunk, chunk * size, 3))
    return depth.reshape(-1), geom.reshape(-1)


def _cast_culled(scene, pose, rays, static, bins):
    size, tile = static.image_size, cull.tile_px(static)
    tiles = _to_tiles(rays, tile)
    if use_pallas(static):
        slots = cull.tile_slots_per_pass(static, bins.geom_ids.shape[0])
        all_tiles = jnp.arange(tiles.shape[0], dtype=jnp.int32)
        ids, _ = cull.tile_slots(bins, all_tiles, jnp.int32(0), slots)
        depth, geom = render_pallas.cast_tiles(
            scene, pose.position, tiles, ids, bins.tile_count, bins.geom_ids, bins.geom_count
        )
    else:
        depth, geom = cast_binned(scene, pose.position, tiles, bins, static)
    return _from_tiles(depth, size, tile).reshape(-1), _from_tiles(geom, size, tile).reshape(-1)


def render(
    scene: Scene, pose: Pose, static: StaticConfig, params: Params
) -> tuple[Float[Array, "H W"], Int[Array, "H W"]]:
    """Noise-free z-depth (inf = no return before ``far``) and class labels for one pose.

    With ``static.render_geom_capacity`` the geoms are culled and binned to screen
    tiles first (``cull``); the images are the same bit for bit."""
    size = static.image_size
    rays = camera.pixel_rays_world(pose, static, params)
    n_geoms = scene.geom_type.shape[0]
    capacity = backend.cull_capacity(static, n_geoms)
    if capacity == 0:
        depth, geom = _cast_all(scene, pose, rays, static)
    else:
        bins = cull.bin_geoms(scene, pose, static, params, capacity)
        if capacity == n_geoms:  # every survivor fits: no fallback to compile
            depth, geom = _cast_culled(scene, pose, rays, static, bins)
        else:
            depth, geom = jax.lax.cond(
                bins.geom_count > capacity,
                lambda: _cast_all(scene, pose, rays, static),
                lambda: _cast_culled(scene, pose, rays, static, bins),
            )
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
