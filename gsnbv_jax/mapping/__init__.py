"""The semantic voxel map, the voxel walks, line of sight and GNBV"s march."""

from gsnbv_jax.mapping import (
    line_of_sight,
    march,
    march_kernel,
    traversal,
    voxel_map,
    walks,
    walks_pallas,
)

__all__ = [
    "line_of_sight",
    "march",
    "march_kernel",
    "traversal",
    "voxel_map",
    "walks",
    "walks_pallas",
]
