"""The depth sensor models: noise-free z-depth in, one view's measured z-depth out.

Each model is a ``SensorModel``; ``StaticConfig.sensor`` names one, and
``perception.components`` (the registry: these built-ins and plugins) resolves the name
(docs/scores.md "Sensing models"):

* ``"ideal"``: SPEC §2, Gaussian noise of sigma = depth_noise_sigma
  (``render.add_depth_noise``, unchanged).
* ``"realistic"``: a D435-like active stereo sensor, in this order:

  1. a band along depth discontinuities: a pixel within k = edge_band_px_640 * W/640
     px (Chebyshev) of a jump, i.e. whose (2k+1)^2 window spans more than edge_jump
     in depth (no return counted as ``far``), drops out with probability
     edge_dropout, or with probability edge_flying takes an in-between depth
     lo + u (hi - lo), u ~ U(0, 1), lo / hi the window's extreme depths;
  2. stereo noise, sigma_z = z^2 * stereo_subpixel / (focal_640 * stereo_baseline)
     (Intel's RMS depth error formula; the focal length is the 640 px sensor's, not
     the render width's, so every preset sees the same noise in metres);
  3. random dropout of a depth_dropout share of pixels;
  4. no depth below stereo_min_range.

A pixel without stereo data (the band's drop-outs, 3 and 4) reads ``INVALID_DEPTH`` (0,
as a D4xx writes it); a surface beyond far is no return (inf).

With noise off (noise_on = 0) each random outcome is its most probable one and each
random value its mean: no Gaussian noise; no random dropout (while its share is
below one half); a band pixel drops, flies (to the window's mid depth) or keeps,
whichever is likeliest. The range limits hold either way.

Also here: ``silhouette_scene``, the scene reduced to its fruit and peduncle geoms,
whose render gives the classes' unoccluded silhouettes (the realistic detector's
visible fraction).
"""

from __future__ import annotations

import dataclasses
from collections.abc import Callable

import jax
import jax.numpy as jnp
from jax import lax
from jaxtyping import Array, Float

from gsnbv_jax.config import Params, StaticConfig
from gsnbv_jax.sim import render
from gsnbv_jax.types import BACKGROUND, NO_GEOM, Scene

# A pixel the stereo matcher gave no depth (a D4xx writes 0). Perception reads it through
# the paper's clip to [near, far] (perception.scores); the map update skips it.
INVALID_DEPTH = 0.0


def stereo_sigma(depth: Float[Array, "*shape"], params: Params) -> Float[Array, "*shape"]:
    """RMS depth error of the stereo model at z-depth ``depth`` (m): z^2 s / (f b)."""
    return depth * depth * params.stereo_subpixel / (params.focal_640 * params.stereo_baseline)


def _window_extrema(
    depth: Float[Array, "H W"], radius: jax.Array
) -> tuple[Float[Array, "H W"], Float[Array, "H W"]]:
    """Min and max over each pixel's (2r+1)^2 window (r traced): r passes of 3 x 3.

    Pixels outside the image do not count (the reduce's neutral element pads).
    """

    def one_pass(_, extremes):
        lo, hi = extremes
        lo = lax.reduce_window(lo, jnp.inf, lax.min, (3, 3), (1, 1), "SAME")
        hi = lax.reduce_window(hi, -jnp.inf, lax.max, (3, 3), (1, 1), "SAME")
        return lo, hi

    return lax.fori_loop(0, radius, one_pass, (depth, depth))


def edge_band(
    depth: Float[Array, "H W"], static: StaticConfig, params: Params
) -> tuple[jax.Array, Float[Array, "H W"], Float[Array, "H W"]]:
    """(band mask, window min, window max) of the discontinuity band, (H, W) each.

    No-return pixels (inf) count as ``far``, so a silhouette against open space is
    an edge too.
    """
    finite = jnp.where(jnp.isfinite(depth), depth, params.far)
    radius = jnp.round(params.edge_band_px_640 * static.focal_scale).astype(jnp.int32)
    lo, hi = _window_extrema(finite, jnp.maximum(radius, 0))
    return (hi - lo) > params.edge_jump, lo, hi


def stereo_depth(
    key: jax.Array, depth: Float[Array, "H W"], static: StaticConfig, params: Params
) -> Float[Array, "H W"]:
    """The realistic model (module docstring) on noise-free z-depth (inf = no return);
    out: z-depth, inf beyond far, INVALID_DEPTH where the stereo matcher fails."""
    band_key, fly_key, noise_key, drop_key = jax.random.split(key, 4)
    noisy = params.noise_on > 0.5
    shape = depth.shape
    band, lo, hi = edge_band(depth, static, params)
    p_drop = params.edge_dropout
    p_fly = jnp.minimum(params.edge_flying, 1.0 - p_drop)
    p_keep = 1.0 - p_drop - p_fly
    u = jax.random.uniform(band_key, shape)
    drop_drawn = u < p_drop
    fly_drawn = (u >= p_drop) & (u < p_drop + p_fly)
    drop_likeliest = (p_drop >= p_fly) & (p_drop >= p_keep)
    fly_likeliest = ~drop_likeliest & (p_fly >= p_keep)
    band_drop = band & jnp.where(noisy, drop_drawn, drop_likeliest)
    band_fly = band & jnp.where(noisy, fly_drawn, fly_likeliest)
    t = jnp.where(noisy, jax.random.uniform(fly_key, shape), 0.5)
    z = jnp.where(band_fly, lo + t * (hi - lo), depth)
    finite = jnp.isfinite(z)
    sigma = stereo_sigma(jnp.where(finite, z, 0.0), params)
    z = jnp.where(finite, z + jax.random.normal(noise_key, shape) * sigma * params.noise_on, z)
    drawn = jax.random.uniform(drop_key, shape) < params.depth_dropout
    dropped = jnp.where(noisy, drawn, params.depth_dropout > 0.5)
    # No stereo match reads 0 (INVALID_DEPTH), as a D4xx reports it; a surface beyond the
    # range is no return (inf), free space up to far.
    invalid = band_drop | dropped | (z < params.stereo_min_range)
    return jnp.where(invalid, INVALID_DEPTH, jnp.where(z > params.far, jnp.inf, z))


@dataclasses.dataclass(frozen=True)
class SensorModel:
    """A depth sensor model as registered (``perception.components``, by ``name``).

    ``measure(key, depth, static, params)`` takes one view's noise-free (H, W) z-depth
    (inf = no return) and returns the measured one (inf = no return, ``INVALID_DEPTH`` =
    no stereo data); all its randomness comes from ``key``."""

    name: str  # StaticConfig.sensor, --sensor, a sweep's [static] sensor
    measure: Callable[[jax.Array, Array, StaticConfig, Params], Array]
    description: str = ""  # one line, for listings


def ideal_depth(key, depth, static: StaticConfig, params: Params):
    """SPEC §2: Gaussian noise of sigma = depth_noise_sigma (``render.add_depth_noise``)."""
    del static
    return render.add_depth_noise(key, depth, params)


IDEAL = SensorModel("ideal", ideal_depth, "SPEC §2: Gaussian noise of sigma = depth_noise_sigma")
REALISTIC = SensorModel("realistic", stereo_depth, "a D435-like active stereo sensor")


def silhouette_scene(scene: Scene, static: StaticConfig) -> Scene:
    """The scene's first ``static.silhouette_geoms`` fruit and peduncle geoms only.

    Every ``geom_*`` array is gathered, so a render of it costs that many geoms;
    unused slots are padding (NO_GEOM). Traceable (the scene may be a batch element).
    """
    keep = (scene.geom_class != BACKGROUND) & (scene.geom_type != NO_GEOM)
    order = jnp.argsort(~keep, stable=True)[: static.silhouette_geoms]
    fields = {
        f.name: getattr(scene, f.name)[order]
        for f in dataclasses.fields(scene)
        if f.name.startswith("geom_")
    }
    fields["geom_type"] = jnp.where(keep[order], fields["geom_type"], NO_GEOM)
    return dataclasses.replace(scene, **fields)


def fruit_geom_count(scene: Scene) -> int:
    """Fruit and peduncle geoms in one (host) scene, for the capacity check."""
    keep = (jnp.asarray(scene.geom_class) != BACKGROUND) & (jnp.asarray(scene.geom_type) != NO_GEOM)
    return int(jnp.sum(keep))
