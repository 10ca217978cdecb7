"""Visibility: GS-NBV's line-of-sight semantic gain (SPEC §5) and GNBV's ray-marched gain (§6).

Both are written for one candidate and ``vmap`` over candidate poses; what depends on
the map only is computed once per map and shared by every candidate:

* ``semantic_targets`` gathers a fixed-capacity list of the ROI's semantic voxels
  (centre, entropy, validity); ``semantic_gain`` walks the segment from the camera
  to each of them with the one traversal (``traversal.ray_start`` /
  ``ray_advance``, the walk inside ``ray_voxels``), stopping a segment at its first
  occupied voxel and the whole walk once every segment has stopped.
* ``march_fields`` pads the occupancy probability and the semantic confidence with a
  layer of zeros (the value outside the grid) and packs them, so one gather per
  trilinear corner fetches both; ``march_loss`` marches the candidate image's rays
  through them. Its derivative w.r.t. the camera position is computed in the same
  single march (forward mode: the position is 3 numbers), with O(rays) state and
  no reverse pass through a cumprod: on the 2-core CPU value + grad measured 3-4x
  the value, against 6-8x for plain reverse-mode autodiff of the cumprod form
  (benchmarks/bench_visibility.py).
"""

from __future__ import annotations

import dataclasses
import math

import jax
import jax.numpy as jnp
from jaxtyping import Array, Bool, Float, Int

from gsnbv_jax import camera
from gsnbv_jax.config import Params, StaticConfig
from gsnbv_jax.mapping import voxel_map as vm
from gsnbv_jax.mapping import walks
from gsnbv_jax.mapping.traversal import Grid
from gsnbv_jax.types import AVOCADO, PEDUNCLE, Pose

# TODO(config): StaticConfig.semantic_target_capacity (0 = this default per voxel size).
# Measured on the paper scene (group 1) after 5 views, init + 4 ring views: 270
# semantic ROI voxels at 6 mm, ~1.1 k at 3 mm; a whole fruit's surface at 3 mm is
# ~1-2 k. 1024 at 6 mm scaled by (6 mm / r)^2 (a surface count) gives 4096 at 3 mm.
TARGETS_AT_6MM = 1024
# TODO(config): StaticConfig.gnbv_rays_per_chunk is not needed: the march scans over
# samples and keeps O(rays) state, so memory is ~100 bytes a ray.
_ENTROPY_EPS = 1e-7  # log2 arguments floor: H's slope is infinite at p_s = 0 and 1
_LOSS_EPS = 1e-7  # SPEC §6: loss = -log(mean gain + 1e-7)


def target_capacity(static: StaticConfig) -> int:
    """Static cap K on the semantic ROI voxels considered (a surface count: ~1 / r^2)."""
    k = TARGETS_AT_6MM * (0.006 / static.voxel_size) ** 2
    return int(2 ** math.ceil(math.log2(max(k, 64.0)) - 1e-9))


@jax.tree_util.register_dataclass
@dataclasses.dataclass(frozen=True)
class Targets:
    """The ROI's semantic voxels, highest entropy first (fixed capacity K, masked)."""

    centers: Float[Array, "K 3"]  # world voxel centres
    entropy: Float[Array, " K"]  # I_sem(x) in bits; 0 where not valid
    valid: Bool[Array, " K"]
    count: Int[Array, ""]  # semantic ROI voxels in the map; those past K are dropped


def semantic_targets(
    vmap_: vm.VoxelMap, grid: Grid, static: StaticConfig, capacity: int = 0
) -> Targets:
    """The K = ``capacity`` (0: ``target_capacity``) semantic ROI voxels of highest entropy.

    Semantic means class avocado or peduncle; ROI membership is ``voxel_map.in_roi``.
    If the map holds more than K of them, the lowest-entropy ones are dropped (ties
    broken by the lower linear index, so the choice is deterministic); ``count``
    says how many there were. Computed once per map, shared by all candidates.
    """
    k = capacity or target_capacity(static)
    k = min(k, grid.num_voxels)
    semantic = (vmap_.semantic_class == AVOCADO) | (vmap_.semantic_class == PEDUNCLE)
    member = (semantic & vm.in_roi(grid, vmap_)).reshape(-1)
    # Entropy >= 0, so -1 ranks every non-member below every member.
    score = jnp.where(member, vm.semantic_entropy(vmap_).reshape(-1), -1.0)
    top, index = jax.lax.top_k(score, k)
    valid = top >= 0
    yz = grid.dims[1] * grid.dims[2]
    keys = jnp.stack([index // yz, (index // grid.dims[2]) % grid.dims[1], index % grid.dims[2]])
    key_min = jnp.asarray(grid.key_min, jnp.int32)[:, None]
    centers = ((keys + key_min).astype(jnp.float32) + 0.5) * grid.voxel_size
    return Targets(
        centers=centers.T,
        entropy=jnp.where(valid, top, 0.0),
        valid=valid,
        count=jnp.sum(member, dtype=jnp.int32),
    )


def in_frustum(
    pose: Pose, points: Float[Array, "N 3"], static: StaticConfig, params: Params
) -> Bool[Array, " N"]:
    """Points that project into [0, W) x [0, H) with z-depth in [near, far]."""
    uv, z = camera.project(pose, points, static, params)
    size = static.image_size
    inside = jnp.all((uv >= 0) & (uv < size), axis=-1)
    return inside & (z >= params.near) & (z <= params.far)


@jax.tree_util.register_dataclass
@dataclasses.dataclass(frozen=True)
class SemanticGain:
    """G_sem of one candidate and what it counted."""

    gain: Float[Array, ""]  # bits
    visible: Bool[Array, " K"]  # valid, in the frustum and unoccluded
    in_view: Bool[Array, " K"]  # valid and in the frustum


def semantic_gain_info(
    targets: Targets,
    occupied: Bool[Array, "X Y Z"],
    grid: Grid,
    pose: Pose,
    static: StaticConfig,
    params: Params,
) -> SemanticGain:
    """G_sem(v) of SPEC §5 with the per-target masks behind it.

    ``occupied`` is ``voxel_map.occupied(map)``. A target counts if it is in the
    frustum and no occupied voxel lies on the segment from the camera position to
    its centre, its own voxel excluded (the traversal never visits the end voxel).
    """
    in_view = targets.valid & in_frustum(pose, targets.centers, static, params)
    # Out-of-view targets get an empty segment, so they never hold the walk open.
    ends = jnp.where(in_view[:, None], targets.centers, pose.position)
    visible = in_view & walks.segments_clear(
        occupied.reshape(-1), grid, pose.position, ends, static
    )
    gain = jnp.sum(jnp.where(visible, targets.entropy, 0.0))
    return SemanticGain(gain=gain, visible=visible, in_view=in_view)


def semantic_gain(
    targets: Targets,
    occupied: Bool[Array, "X Y Z"],
    grid: Grid,
    pose: Pose,
    static: StaticConfig,
    params: Params,
) -> Float[Array, ""]:
    """G_sem(v) in bits: entropy of the visible semantic ROI voxels (0 if none)."""
    return semantic_gain_info(targets, occupied, grid, pose, static, params).gain
