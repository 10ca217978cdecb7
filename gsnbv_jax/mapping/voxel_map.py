"""The semantic voxel map of SPEC §4: init, the per-frame update, entropy, ROI.

A dense grid on OctoMap's keying (``traversal.GridSpec`` or, placed by a scene's
``MapFrame``, ``traversal.PlacedGrid``), stored as a struct of
arrays: occupancy log-odds (float32), semantic class (uint8) and semantic
confidence (float32) per voxel; ≈ 9 bytes a voxel, 54 MB at 3 mm. The ROI is kept
as its box, and membership is derived from the voxel centres.

The update is deterministic, one update per voxel per frame, with no float
scatter-add: rays are walked in chunks and their traversed voxels marked with a
boolean scatter (every write stores True, so the order of duplicates cannot
matter); each valid return's end voxel gets an int32 scatter-max of its encoded
(confidence, class) observation, so a voxel hit by several rays keeps the most
confident one. One dense pass then applies occupancy and semantic fusion.
"""

from __future__ import annotations

import dataclasses

import jax
import jax.numpy as jnp
from jaxtyping import Array, Bool, Float, Int, UInt8

from gsnbv_jax import camera
from gsnbv_jax.config import Params, StaticConfig
from gsnbv_jax.mapping import walks
from gsnbv_jax.mapping.traversal import Grid, linear_index, point_keys
from gsnbv_jax.types import AVOCADO, BACKGROUND, PEDUNCLE, UNKNOWN, Pose

# Observation code of a hit: (quantised confidence << CLASS_BITS) | class, compared
# with integer max. Confidence is quantised to multiples of 2**-24, which is exact
# for every float32 in [0.5, 1] (their spacing is 2**-24 or coarser), so detector
# confidences (>= 0.62) and the background's 0.5 pass through unchanged. The most
# confident observation wins; on equal confidence the larger class id (peduncle >
# avocado > background) wins, so ties are deterministic too.
CLASS_BITS = 2
CONFIDENCE_SCALE = 2**24
NO_HIT = -1


@jax.tree_util.register_dataclass
@dataclasses.dataclass(frozen=True)
class VoxelMap:
    """Per-voxel occupancy and semantics on a ``GridSpec`` of dims (X, Y, Z)."""

    log_odds: Float[Array, "X Y Z"]  # occupancy log-odds, 0 = unknown (p 0.5)
    semantic_class: UInt8[Array, "X Y Z"]  # types.BACKGROUND / AVOCADO / PEDUNCLE / UNKNOWN
    confidence: Float[Array, "X Y Z"]  # semantic confidence p of that class
    roi_center: Float[Array, " 3"]
    roi_size: Float[Array, " 3"]


def axis_centers(
    grid: Grid,
) -> tuple[Float[Array, " X"], Float[Array, " Y"], Float[Array, " Z"]]:
    """World coordinate of the voxel centres along each axis."""
    r = grid.voxel_size
    # float32(k) + 0.5 is exact for |k| < 2**22, as float32(k + 0.5) is: the same
    # numbers whether the key is a constant (GridSpec) or data (PlacedGrid).
    first = jnp.asarray(grid.key_min, jnp.int32).astype(jnp.float32) + 0.5
    return tuple((jnp.arange(n, dtype=jnp.float32) + first[i]) * r for i, n in enumerate(grid.dims))


def voxel_centers(grid: Grid) -> Float[Array, "X Y Z 3"]:
    """World centre of every voxel (12 bytes a voxel: for small grids and tests)."""
    cx, cy, cz = axis_centers(grid)
    return jnp.stack(jnp.meshgrid(cx, cy, cz, indexing="ij"), axis=-1)


def _roi_mask(
    grid: Grid, center: Float[Array, " 3"], size: Float[Array, " 3"]
) -> Bool[Array, "X Y Z"]:
    # Per axis, then an outer AND: no (X, Y, Z, 3) temporary.
    inside = [jnp.abs(c - center[i]) <= 0.5 * size[i] for i, c in enumerate(axis_centers(grid))]
    return inside[0][:, None, None] & inside[1][None, :, None] & inside[2][None, None, :]


def in_roi(grid: Grid, vmap_: VoxelMap) -> Bool[Array, "X Y Z"]:
    """Voxels whose centre lies in the ROI box (closed box)."""
    return _roi_mask(grid, vmap_.roi_center, vmap_.roi_size)


def init_map(grid: Grid, roi_center: Float[Array, " 3"], params: Params) -> VoxelMap:
    """An unobserved map: log-odds 0, class unknown, ROI confidence 0.5, elsewhere 1e-7."""
    roi_center = jnp.asarray(roi_center, jnp.float32)
    roi_size = jnp.broadcast_to(jnp.asarray(params.roi_size, jnp.float32), (3,))
    roi = _roi_mask(grid, roi_center, roi_size)
    confidence = jnp.where(roi, params.roi_confidence_init, params.outside_confidence_init)
    return VoxelMap(
        log_odds=jnp.zeros(grid.dims, jnp.float32),
        semantic_class=jnp.full(grid.dims, UNKNOWN, jnp.uint8),
        confidence=confidence.astype(jnp.float32),
        roi_center=roi_center,
        roi_size=roi_size,
    )


def occupied(vmap_: VoxelMap) -> Bool[Array, "X Y Z"]:
    """Occupied iff p > 0.5, i.e. log-odds > 0."""
    return vmap_.log_odds > 0


def encode_observation(
    cls: Int[Array, " ..."], confidence: Float[Array, " ..."]
) -> Int[Array, " ..."]:
    """(class, confidence) as one non-negative int32 ordered by (confidence, class)."""
    q = jnp.round(jnp.clip(confidence, 0.0, 1.0) * CONFIDENCE_SCALE).astype(jnp.int32)
    return (q << CLASS_BITS) | cls.astype(jnp.int32)


def decode_observation(
    code: Int[Array, " ..."],
) -> tuple[Int[Array, " ..."], Float[Array, " ..."]]:
    """Inverse of ``encode_observation`` (confidence exact for multiples of 2**-24)."""
    cls = code & ((1 << CLASS_BITS) - 1)
    confidence = (code >> CLASS_BITS).astype(jnp.float32) / CONFIDENCE_SCALE
    return cls, confidence


def ray_segments(
    depth: Float[Array, "H W"], pose: Pose, static: StaticConfig, params: Params
) -> tuple[Float[Array, "R 3"], Float[Array, "R 3"], Bool[Array, " R"]]:
    """Each pixel ray's segment, from z-depth ``near`` to min(depth, far), and whether
    it ends in a return. A skipped ray (depth below ``near`` or NaN) has end = start."""
    rays = camera.pixel_rays_world(pose, static, params).reshape(-1, 3)
    depth = depth.reshape(-1)
    valid_return = (depth >= params.near) & (depth <= params.far)
    no_return = depth > params.far  # +inf included; NaN compares False everywhere
    walked = valid_return | no_return
    t_end = jnp.where(valid_return, depth, params.far)
    starts = pose.position[None] + rays * params.near
    ends = jnp.where(walked[:, None], pose.position[None] + rays * t_end[:, None], starts)
    return starts, ends, valid_return


def frame_observations(
    grid: Grid,
    depth: Float[Array, "H W"],
    pixel_class: Int[Array, "H W"],
    pixel_confidence: Float[Array, "H W"],
    pose: Pose,
    static: StaticConfig,
    params: Params,
) -> tuple[Bool[Array, " N"], Int[Array, " N"]]:
    """Per-voxel reduction of one frame (N = X Y Z, flat): (missed, hit code or NO_HIT).

    Every ray runs from z-depth ``near`` to min(depth, far). A return in [near, far]
    makes its end voxel a hit; +inf or beyond ``far`` is no return, free up to
    ``far``; depth below ``near`` or NaN says nothing about the ray, so it is
    skipped.
    """
    assert depth.shape == pixel_class.shape == pixel_confidence.shape == (static.image_size,) * 2
    n = grid.num_voxels
    starts, ends, valid_return = ray_segments(depth, pose, static, params)

    # Hits: one int32 scatter-max of the rays' end voxels.
    cls = pixel_class.reshape(-1).astype(jnp.int32)
    conf = jnp.where(cls == BACKGROUND, params.background_confidence, pixel_confidence.reshape(-1))
    hit_index = jnp.where(valid_return, linear_index(grid, point_keys(grid, ends)), n)
    hit_code = (
        jnp.full((n,), NO_HIT, jnp.int32)
        .at[hit_index]
        .max(encode_observation(cls, conf), mode="drop")
    )

    # Misses: a start == end ray (skipped or padding) walks nothing.
    return walks.mark_missed(grid, starts, ends, static), hit_code


def update_map(
    vmap_: VoxelMap,
    depth: Float[Array, "H W"],
    pixel_class: Int[Array, "H W"],
    pixel_confidence: Float[Array, "H W"],
    pose: Pose,
    static: StaticConfig,
    params: Params,
    grid: Grid,
) -> VoxelMap:
    """Integrate one frame: occupancy log-odds and semantic max-fusion, once per voxel.

    ``depth`` is z-depth (+inf = no return); ``pixel_class`` holds types.BACKGROUND /
    AVOCADO / PEDUNCLE; ``pixel_confidence`` the detector confidence (background
    pixels observe ``params.background_confidence`` whatever it says). A voxel both
    hit and missed in the frame is a hit (OctoMap's rule) and observes its most
    confident hit; missed voxels observe (background, background_confidence).
    """
    assert abs(grid.voxel_size - static.voxel_size) < 1e-12, "grid and static disagree"
    missed, hit_code = frame_observations(
        grid, depth, pixel_class, pixel_confidence, pose, static, params
    )
    return fuse_observations(vmap_, missed.reshape(grid.dims), hit_code.reshape(grid.dims), params)


def fuse_observations(
    vmap_: VoxelMap, missed: Bool[Array, "X Y Z"], hit_code: Int[Array, "X Y Z"], params: Params
) -> VoxelMap:
    """The dense pass: apply one frame's per-voxel observations to every voxel."""
    hit = hit_code != NO_HIT
    missed = missed & ~hit
    observed = hit | missed

    # Occupancy: one log-odds increment, clamped as OctoMap clamps after each update.
    l_min = jnp.log(params.clamp_min_prob) - jnp.log1p(-params.clamp_min_prob)
    l_max = jnp.log(params.clamp_max_prob) - jnp.log1p(-params.clamp_max_prob)
    increment = jnp.where(hit, params.hit_logodds, params.miss_logodds)
    log_odds = jnp.where(
        observed, jnp.clip(vmap_.log_odds + increment, l_min, l_max), vmap_.log_odds
    )

    # Semantic max-fusion (SPEC §4).
    hit_cls, hit_conf = decode_observation(hit_code)
    obs_cls = jnp.where(hit, hit_cls, BACKGROUND).astype(jnp.uint8)
    obs_p = jnp.where(hit, hit_conf, params.background_confidence)
    p, cls = vmap_.confidence, vmap_.semantic_class
    same = obs_cls == cls
    take_over = ~same & (obs_p >= p)
    fused = jnp.where(same, (p + obs_p) / 2, jnp.where(take_over, params.semantic_kappa * obs_p, p))
    confidence = jnp.where(observed, fused, p).astype(jnp.float32)
    semantic_class = jnp.where(observed & take_over, obs_cls, cls)
    return dataclasses.replace(
        vmap_, log_odds=log_odds, semantic_class=semantic_class, confidence=confidence
    )


def _xlog2x(x: Float[Array, " ..."]) -> Float[Array, " ..."]:
    safe = jnp.where(x > 0, x, 1.0)
    return jnp.where(x > 0, x * jnp.log2(safe), 0.0)


def semantic_entropy(vmap_: VoxelMap) -> Float[Array, "X Y Z"]:
    """Binary entropy of the semantic confidence (bits) on avocado and peduncle voxels, else 0."""
    p = vmap_.confidence
    entropy = -(_xlog2x(p) + _xlog2x(1.0 - p))
    semantic = (vmap_.semantic_class == AVOCADO) | (vmap_.semantic_class == PEDUNCLE)
    return jnp.where(semantic, entropy, 0.0).astype(jnp.float32)
