"""Pytree dataclasses shared by the stages: camera pose, scene, class ids.

Frames (SPEC): world metres, +z up; camera frame is computer-vision (x right,
y down, z forward). ``Pose.rotation`` is R_world_cam: its columns are the camera's
x, y, z axes written in world coordinates.
"""

from __future__ import annotations

import dataclasses

import jax
from jaxtyping import Array, Bool, Float, Int

# Semantic classes (SPEC §1).
BACKGROUND = 0
AVOCADO = 1
PEDUNCLE = 2
UNKNOWN = 3  # voxel class before any observation
CLASS_NAMES = ("background", "avocado", "peduncle", "unknown")

# MuJoCo mjtGeom ids of the supported geom types; padding geoms use NO_GEOM.
GEOM_PLANE, GEOM_SPHERE, GEOM_CAPSULE, GEOM_ELLIPSOID, GEOM_BOX = 0, 2, 3, 4, 6
NO_GEOM = -1


@jax.tree_util.register_dataclass
@dataclasses.dataclass(frozen=True)
class Pose:
    """A camera pose: position in world and R_world_cam (CV convention)."""

    position: Float[Array, 3]
    rotation: Float[Array, "3 3"]


@jax.tree_util.register_dataclass
@dataclasses.dataclass(frozen=True)
class MapFrame:
    """Where a scene's map grid lies at one voxel size: the absolute key of its min
    corner and the grid box's world corners, snapped on the host (SPEC §4,
    ``mapping.traversal.map_frame``). As data, not constants, so that scenes whose map
    boxes differ in position but not in voxel counts share one compiled program."""

    key_min: Int[Array, 3]  # int32
    origin: Float[Array, 3]  # float32 of key_min * voxel_size (float64 on the host)
    upper: Float[Array, 3]  # float32 of (key_min + dims) * voxel_size


@jax.tree_util.register_dataclass
@dataclasses.dataclass(frozen=True)
class Scene:
    """One scene as fixed-capacity arrays (padding geoms have type NO_GEOM)."""

    geom_type: Int[Array, " G"]
    geom_size: Float[Array, "G 3"]
    geom_pos: Float[Array, "G 3"]
    geom_mat: Float[Array, "G 3 3"]  # R_world_geom
    geom_class: Int[Array, " G"]
    geom_obstacle: Bool[Array, " G"]  # arm keep-out (`obstacle*` geoms)
    geom_radius: Float[Array, " G"]  # bounding-sphere radius, for culling
    fruit_position: Float[Array, 3]
    fruit_axis: Float[Array, 3]
    initial_pose: Pose
    map_min: Float[Array, 3]  # the map box as written in the scene
    map_max: Float[Array, 3]
    canopy_min: Float[Array, 3]
    canopy_max: Float[Array, 3]
    arm_base: Float[Array, 3]
    # The map grid's place at the context's voxel size (``trial.bind_scenes``); None: a
    # scene as loaded, mapped on its context's grid (``trial.make_context``'s scene).
    map_frame: MapFrame | None = None
