"""Per-view perception of SPEC §3: s_dis, s_occ, s_pick, fruit pose, obstacle points.

``perceive`` turns one view's detections and z-depth into a ``Perception``;
``update_fruit`` folds it into the running ``FruitEstimate`` and
``append_obstacles`` into the fixed-capacity ``ObstacleBuffer`` (P_occ).

Depth conventions: a pixel's depth is *valid* iff it is finite and in [near, far].
Anything else is excluded from d_fmin, the fruit points and the obstacles. For s_occ,
+inf (no return), NaN and beyond far are free; a finite depth below near (0: the
sensor's "no data") is clipped to near as the paper clips depth to [near, far], so it
occludes (``invalid_depth_occludes``; 0 reads it as free).
Ring pixels that fall outside the image count as occluded.

Defined results for the corner cases: with no fruit detected, or a fruit whose
opened mask is empty or has no valid depth ("not visible"), s_occ = 1, s_pick = 0,
not pickable and no obstacle pair; the fruit estimate is valid iff the fruit is
detected and at least one of its mask pixels has valid depth.
"""

from __future__ import annotations

import dataclasses

import jax
import jax.numpy as jnp
from jaxtyping import Array, Bool, Float, Int

from gsnbv_jax import camera
from gsnbv_jax.config import Params, StaticConfig
from gsnbv_jax.perception import morphology
from gsnbv_jax.perception.detector import Detections
from gsnbv_jax.types import Pose

_WORLD_UP = (0.0, 0.0, 1.0)
_AXIS_EPS = 1e-9  # below this the lowest and highest points coincide: keep +z
# Guard for floor(): a scaled length such as 5 px * 1.0 must not floor to 4 by rounding.
_PX_EPS = 1e-4


@jax.tree_util.register_dataclass
@dataclasses.dataclass(frozen=True)
class Perception:
    """What one view tells (scalars are 0-d arrays; masks are (H, W) bool)."""

    s_dis: Float[Array, ""]
    s_occ: Float[Array, ""]
    unoccluded: Float[Array, ""]
    s_pick: Float[Array, ""]
    pickable: Bool[Array, ""]
    d_fmin: Float[Array, ""]  # +inf when the fruit is not visible
    fruit_visible: Bool[Array, ""]  # detected, non-empty M_open with valid depth
    fruit_position_new: Float[Array, " 3"]
    fruit_axis_new: Float[Array, " 3"]
    fruit_valid: Bool[Array, ""]
    fruit_point_count: Int[Array, ""]
    obstacle_pair: Float[Array, "2 3"]  # (leftmost, rightmost) world points
    obstacle_valid: Bool[Array, ""]
    mask_open: Bool[Array, "H W"]  # M_open
    contour: Bool[Array, "H W"]  # C
    ring: Bool[Array, "H W"]  # R inside the image
    ring_outside_count: Int[Array, ""]  # R pixels beyond the image edge


@jax.tree_util.register_dataclass
@dataclasses.dataclass(frozen=True)
class FruitEstimate:
    """The running fruit pose estimate (world frame)."""

    position: Float[Array, " 3"]
    axis: Float[Array, " 3"]  # unit
    valid: Bool[Array, ""]  # False until the first estimate


@jax.tree_util.register_dataclass
@dataclasses.dataclass(frozen=True)
class ObstacleBuffer:
    """P_occ: obstacle point pairs accumulated over views, fixed capacity plus mask."""

    pairs: Float[Array, "P 2 3"]  # (leftmost, rightmost) per view
    valid: Bool[Array, " P"]
    count: Int[Array, ""]


def init_fruit_estimate() -> FruitEstimate:
    """An empty estimate (invalid; axis +z so it is a unit vector even unused)."""
    return FruitEstimate(
        position=jnp.zeros(3, jnp.float32),
        axis=jnp.asarray(_WORLD_UP, jnp.float32),
        valid=jnp.asarray(False),
    )


def init_obstacles(static: StaticConfig) -> ObstacleBuffer:
    """An empty P_occ with obstacle_capacity points, i.e. obstacle_capacity // 2 pairs."""
    pairs = max(1, static.obstacle_capacity // 2)
    return ObstacleBuffer(
        pairs=jnp.zeros((pairs, 2, 3), jnp.float32),
        valid=jnp.zeros(pairs, bool),
        count=jnp.asarray(0, jnp.int32),
    )


def valid_depth(depth: Float[Array, "H W"], params: Params) -> Bool[Array, "H W"]:
    """Pixels whose depth is a return inside [near, far] (NaN and inf are not)."""
    return jnp.isfinite(depth) & (depth >= params.near) & (depth <= params.far)


def clamp_tilt(axis: Float[Array, " 3"], max_tilt_deg: Float[Array, ""]) -> Float[Array, " 3"]:
    """Rotate a unit axis tilted more than max_tilt from +z to exactly that tilt.

    The rotation stays in the axis's vertical plane (its horizontal direction is
    kept); axes already within the limit are returned unchanged.
    """
    max_tilt = jnp.deg2rad(max_tilt_deg)
    horizontal = axis.at[2].set(0.0)
    h_norm = jnp.linalg.norm(horizontal)
    direction = horizontal / jnp.maximum(h_norm, _AXIS_EPS)
    clamped = jnp.cos(max_tilt) * jnp.asarray(_WORLD_UP, axis.dtype) + jnp.sin(max_tilt) * direction
    tilt = jnp.arctan2(h_norm, axis[2])
    return jnp.where((tilt > max_tilt) & (h_norm > _AXIS_EPS), clamped, axis)


def estimate_fruit_pose(
    points: Float[Array, "N 3"],
    weights: Bool[Array, " N"],
    params: Params,
    method: str = "extremes",
) -> tuple[Float[Array, " 3"], Float[Array, " 3"], Int[Array, ""]]:
    """Filtered mean position and axis of the fruit's surface points.

    μ and per-axis σ (population) of the valid points; the points within
    μ ± k σ on all three axes are kept (k = position_filter_sigmas); the position
    is their mean. The axis (``method``, static): "extremes", the unit vector from
    the lowest to the highest kept point (world z; ties go to the first in order),
    as the paper; "pca", the principal axis of the kept points (the eigenvector of
    their covariance with the largest eigenvalue), oriented so that it points up.
    Either is then tilt-clamped. Returns position (3,), axis (3,), and the number
    of valid points (0: position 0, axis +z; a degenerate spread also gives +z).
    """
    points = jnp.where(weights[:, None], points, 0.0)  # masked garbage (NaN) must not leak
    count = jnp.sum(weights, dtype=jnp.int32)
    n = jnp.maximum(count, 1).astype(points.dtype)
    mean = jnp.sum(points, axis=0) / n
    deviation = jnp.where(weights[:, None], points - mean[None], 0.0)
    sigma = jnp.sqrt(jnp.sum(deviation * deviation, axis=0) / n)
    kept = weights & jnp.all(
        jnp.abs(deviation) <= params.position_filter_sigmas * sigma[None], axis=1
    )
    kept_n = jnp.sum(kept, dtype=jnp.int32)
    position = jnp.sum(jnp.where(kept[:, None], points, 0.0), axis=0) / jnp.maximum(kept_n, 1)
    position = jnp.where(kept_n > 0, position, mean)
    up = jnp.asarray(_WORLD_UP, points.dtype)
    if method == "extremes":
        z = points[:, 2]
        lowest = points[jnp.argmin(jnp.where(kept, z, jnp.inf))]
        highest = points[jnp.argmax(jnp.where(kept, z, -jnp.inf))]
        span = highest - lowest
        span_norm = jnp.linalg.norm(span)
        axis = jnp.where(span_norm > _AXIS_EPS, span / jnp.maximum(span_norm, _AXIS_EPS), up)
    elif method == "pca":
        centred = jnp.where(kept[:, None], points - position[None], 0.0)
        # HIGHEST: a GPU's default float32 matmul rounds its inputs to TF32.
        second = jnp.matmul(centred.T, centred, precision=jax.lax.Precision.HIGHEST)
        cov = second / jnp.maximum(kept_n, 1).astype(points.dtype)
        eigenvalues, eigenvectors = jnp.linalg.eigh(cov)  # ascending
        principal = eigenvectors[:, -1]
        principal = jnp.where(principal[2] < 0, -principal, principal)
        axis = jnp.where(eigenvalues[-1] > _AXIS_EPS * _AXIS_EPS, principal, up)  # unit
    else:
        raise ValueError(f"fruit axis method must be 'extremes' or 'pca', got {method!r}")
    return position, clamp_tilt(axis, params.axis_max_tilt_deg), count


def _extreme_pixels(
    mask: Bool[Array, "H W"],
) -> tuple[Int[Array, " 2"], Int[Array, " 2"], Bool[Array, ""]]:
    """(row, col) of the leftmost and rightmost set pixels; ties go to the top row."""
    height, width = mask.shape
    rows = jnp.arange(height, dtype=jnp.int32)[:, None]
    cols = jnp.arange(width, dtype=jnp.int32)[None, :]
    big = jnp.int32(height * width)
    left_key = jnp.where(mask, cols * height + rows, big)
    right_key = jnp.where(mask, cols * height + (height - 1 - rows), -1)
    left = jnp.min(left_key)  # key = col * H + row: min col first, then min row
    right = jnp.max(right_key)
    right = jnp.maximum(right, 0)  # an empty mask: any in-range pixel, masked by the caller
    left_rc = jnp.stack([left % height, jnp.minimum(left // height, width - 1)])
    right_rc = jnp.stack([height - 1 - right % height, right // height])
    return left_rc, right_rc, jnp.any(mask)


def _discoverability(fruit, peduncle, detections: Detections, static: StaticConfig, params):
    """s_dis: both detected and a fruit pixel within ``proximity`` of a peduncle pixel
    (Chebyshev distance, as a square dilation); the authors' code compares rows only (a
    (H, 1) column image dilated the same way)."""
    scale = static.focal_scale
    if static.proximity_rows_only:
        proximity = jnp.floor(params.proximity_rows_px_640 * scale + _PX_EPS).astype(jnp.int32)
        rows_near = morphology.dilate_radius(jnp.any(peduncle, axis=1, keepdims=True), proximity)
        close = jnp.any(jnp.any(fruit, axis=1, keepdims=True) & rows_near)
    else:
        proximity = jnp.floor(params.proximity_px_640 * scale + _PX_EPS).astype(jnp.int32)
        close = jnp.any(fruit & morphology.dilate_radius(peduncle, proximity))
    return (detections.fruit_detected & detections.peduncle_detected & close).astype(jnp.float32)


def _occlusion(depth, valid, safe_depth, front_of, ring, ring_outside, fruit_detected, params):
    """(d_fmin, fruit visible, s_occ) over the ring R: a ring pixel occludes where it is
    nearer than the fruit front + offset; ring pixels beyond the edge always do."""
    d_fmin = jnp.min(jnp.where(front_of & valid, depth, jnp.inf))
    fruit_visible = fruit_detected & jnp.isfinite(d_fmin)
    ring_total = jnp.sum(ring, dtype=jnp.int32) + ring_outside
    # A pixel without depth data (0, below near) is clipped to near by the paper's
    # [near, far] clip, so it occludes; invalid_depth_occludes = 0 reads it as free.
    no_data = jnp.isfinite(depth) & (depth < params.near) & (params.invalid_depth_occludes > 0.5)
    occluding = ring & ((valid & (safe_depth < d_fmin + params.occlusion_offset)) | no_data)
    occluded = jnp.sum(occluding, dtype=jnp.int32) + ring_outside
    s_occ = occluded.astype(jnp.float32) / jnp.maximum(ring_total, 1).astype(jnp.float32)
    s_occ = jnp.where(fruit_visible & (ring_total > 0), s_occ, 1.0)
    return d_fmin, fruit_visible, s_occ


def _obstacle_pair(ring, valid, safe_depth, d_fmin, fruit_visible, points):
    """(the leftmost and rightmost ring pixels in front of the fruit's nearest point as
    world points (2, 3), whether there is any)."""
    obstacle_mask = ring & valid & (safe_depth < d_fmin) & fruit_visible
    left_rc, right_rc, any_obstacle = _extreme_pixels(obstacle_mask)
    obstacle_pair = jnp.stack([points[left_rc[0], left_rc[1]], points[right_rc[0], right_rc[1]]])
    return obstacle_pair, any_obstacle


def perceive(
    detections: Detections,
    depth: Float[Array, "H W"],
    pose: Pose,
    static: StaticConfig,
    params: Params,
) -> Perception:
    """SPEC §3 for one view: masks, s_dis, s_occ, s_pick, fruit pose, obstacle pair.

    ``depth`` is the (H, W) z-depth of the view (+inf for no return), ``pose`` its
    camera pose (R_world_cam). Kernel sizes come from ``static`` (scaled to W).
    """
    size = static.image_size
    if depth.shape != (size, size) or detections.fruit_mask.shape != (size, size):
        raise ValueError(f"depth and masks must be {size}^2, got {depth.shape}")
    fruit = detections.fruit_mask & detections.fruit_detected
    peduncle = detections.peduncle_mask & detections.peduncle_detected
    valid = valid_depth(depth, params)
    safe_depth = jnp.where(valid, depth, 0.0)
    s_dis = _discoverability(fruit, peduncle, detections, static, params)
    # Contour and ring of the opened mask.
    mask_open = morphology.opening(fruit, static.kernel("open"))
    contour = morphology.contour(mask_open, static.kernel("contour_erode"))
    ring, ring_outside = morphology.ring(
        mask_open, static.kernel("ring_outer"), static.kernel("ring_inner")
    )
    front_of = contour if static.dfmin_contour_only else mask_open
    d_fmin, fruit_visible, s_occ = _occlusion(
        depth, valid, safe_depth, front_of, ring, ring_outside, detections.fruit_detected, params
    )
    s_pick = s_dis * (1.0 - s_occ)
    # Fruit pose from the valid-depth pixels of M (the detected mask, not M_open).
    points = camera.backproject(pose, safe_depth, static, params)
    fruit_points = fruit & valid
    position, axis, count = estimate_fruit_pose(
        points.reshape(-1, 3), fruit_points.reshape(-1), params, static.fruit_axis
    )
    obstacle_pair, any_obstacle = _obstacle_pair(
        ring, valid, safe_depth, d_fmin, fruit_visible, points
    )
    return Perception(
        s_dis=s_dis,
        s_occ=s_occ,
        unoccluded=1.0 - s_occ,
        s_pick=s_pick,
        pickable=(s_pick > params.pick_threshold)
        | (static.undiscovered_pickable & (s_dis == 0.0) & (s_occ >= 1.0)),
        d_fmin=d_fmin,
        fruit_visible=fruit_visible,
        fruit_position_new=position,
        fruit_axis_new=axis,
        fruit_valid=detections.fruit_detected & (count > 0),
        fruit_point_count=count,
        obstacle_pair=jnp.where(any_obstacle, obstacle_pair, 0.0),
        obstacle_valid=any_obstacle,
        mask_open=mask_open,
        contour=contour,
        ring=ring,
        ring_outside_count=ring_outside,
    )


def update_fruit(prev: FruitEstimate, perception: Perception, params: Params) -> FruitEstimate:
    """f <- f_prev + k (f_new - f_prev) for position and axis (re-normalised).

    The first valid estimate is taken as is; a view without a valid estimate
    leaves ``prev`` unchanged.
    """
    gain = params.fruit_update_gain
    new_position = perception.fruit_position_new
    new_axis = perception.fruit_axis_new
    blended_position = prev.position + gain * (new_position - prev.position)
    blended_axis = prev.axis + gain * (new_axis - prev.axis)
    norm = jnp.linalg.norm(blended_axis)
    # Opposite axes blended at k = 0.5 cancel; keep the new one rather than divide by 0.
    blended_axis = jnp.where(
        norm > _AXIS_EPS, blended_axis / jnp.maximum(norm, _AXIS_EPS), new_axis
    )
    position = jnp.where(prev.valid, blended_position, new_position)
    axis = jnp.where(prev.valid, blended_axis, new_axis)
    take = perception.fruit_valid
    return FruitEstimate(
        position=jnp.where(take, position, prev.position),
        axis=jnp.where(take, axis, prev.axis),
        valid=prev.valid | take,
    )


def append_obstacles(buffer: ObstacleBuffer, perception: Perception) -> ObstacleBuffer:
    """Append the view's obstacle pair if it has one; a full buffer drops new pairs."""
    capacity = buffer.valid.shape[0]
    take = perception.obstacle_valid & (buffer.count < capacity)
    slot = jnp.minimum(buffer.count, capacity - 1)
    pairs = buffer.pairs.at[slot].set(jnp.where(take, perception.obstacle_pair, buffer.pairs[slot]))
    valid = buffer.valid.at[slot].set(buffer.valid[slot] | take)
    return ObstacleBuffer(pairs=pairs, valid=valid, count=buffer.count + take.astype(jnp.int32))
