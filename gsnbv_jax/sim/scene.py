"""Load any MJCF that follows the scene file conventions (SPEC §1) into a ``Scene``.

The loader checks the conventions first and raises ``SceneError`` with one line
naming what is missing, so the CLI can print it without a traceback.
"""

from __future__ import annotations

import dataclasses
import hashlib
import importlib.resources
import pathlib

import jax.numpy as jnp
import mujoco
import numpy as np

from gsnbv_jax import geometry
from gsnbv_jax.types import (
    AVOCADO,
    BACKGROUND,
    GEOM_BOX,
    GEOM_CAPSULE,
    GEOM_ELLIPSOID,
    GEOM_PLANE,
    GEOM_SPHERE,
    NO_GEOM,
    PEDUNCLE,
    Scene,
)

# The shipped scenes are package data (a wheel carries them); the checkout's top-level
# scenes/ is a link to this folder, so `gsnbv build-scenes` writes where the loader reads.
SCENES_DIR = pathlib.Path(str(importlib.resources.files("gsnbv_jax") / "scenes"))
SUPPORTED_GEOMS = {
    int(mujoco.mjtGeom.mjGEOM_PLANE): "plane",
    int(mujoco.mjtGeom.mjGEOM_SPHERE): "sphere",
    int(mujoco.mjtGeom.mjGEOM_CAPSULE): "capsule",
    int(mujoco.mjtGeom.mjGEOM_ELLIPSOID): "ellipsoid",
    int(mujoco.mjtGeom.mjGEOM_BOX): "box",
}
assert set(SUPPORTED_GEOMS) == {GEOM_PLANE, GEOM_SPHERE, GEOM_CAPSULE, GEOM_ELLIPSOID, GEOM_BOX}
REJECTED_GEOMS = {
    int(mujoco.mjtGeom.mjGEOM_CYLINDER): "cylinder",
    int(mujoco.mjtGeom.mjGEOM_HFIELD): "height field",
    int(mujoco.mjtGeom.mjGEOM_SDF): "SDF",
    int(mujoco.mjtGeom.mjGEOM_MESH): "mesh (not yet supported by the JAX renderer)",
}
FAR_AWAY = 1e3  # where padding geoms are parked: never inside any camera's range


class SceneError(ValueError):
    """A scene file that breaks the conventions of SPEC §1."""


@dataclasses.dataclass(frozen=True)
class LoadedScene:
    """A scene on the host: the MuJoCo model (C references, RGB) and its JAX arrays."""

    name: str
    model: mujoco.MjModel
    scene: Scene
    geom_names: tuple[str, ...]
    stream: int = 0  # the scene's own random stream (``scene_stream`` of its file's bytes)


def scene_stream(source: bytes) -> int:
    """A scene's number for its trials' keys (``trial.trial_key``): the first 4 bytes of
    its file's sha256, so a scene draws the same in any batch, subset or order."""
    return int.from_bytes(hashlib.sha256(source).digest()[:4], "little")


def _geom_class(name: str) -> int:
    if name.startswith("avocado"):
        return AVOCADO
    if name.startswith("peduncle"):
        return PEDUNCLE
    return BACKGROUND


def _bounding_radius(gtype: int, size: np.ndarray) -> float:
    if gtype == GEOM_PLANE:
        return float("inf") if size[0] <= 0 else float(np.hypot(size[0], size[1]))
    if gtype == GEOM_SPHERE:
        return float(size[0])
    if gtype == GEOM_CAPSULE:
        return float(size[0] + size[1])
    return float(np.linalg.norm(size))  # ellipsoid, box


def _site_box(model: mujoco.MjModel, data: mujoco.MjData, name: str, path: str):
    sid = mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_SITE, name)
    if sid < 0:
        raise SceneError(f"{path}: no site named '{name}' (an axis-aligned box site is required)")
    if model.site_type[sid] != mujoco.mjtGeom.mjGEOM_BOX:
        raise SceneError(f"{path}: site '{name}' must have type=\"box\"")
    if not np.allclose(data.site_xmat[sid].reshape(3, 3), np.eye(3), atol=1e-6):
        raise SceneError(f"{path}: site '{name}' must be axis-aligned (no rotation)")
    centre, half = data.site_xpos[sid].copy(), model.site_size[sid].copy()
    return centre - half, centre + half


def _in_body(model: mujoco.MjModel, body: int, root: int) -> bool:
    while body != root and body != 0:  # 0: the world body
        body = int(model.body_parentid[body])
    return body == root


def _check_one_fruit(model, names, classes, fruit_body: int, path: str) -> None:
    """Every fruit geom must hang from body 'avocado': one fruit body. A second one
    would count as fruit too (merged into one mask and contour) while the truth, the
    axis and the errors come from body 'avocado' alone."""
    for i in np.flatnonzero(classes == AVOCADO):
        body = int(model.geom_bodyid[i])
        if not _in_body(model, body, fruit_body):
            owner = mujoco.mj_id2name(model, mujoco.mjtObj.mjOBJ_BODY, body) or f"body{body}"
            raise SceneError(
                f"{path}: geom '{names[i]}' (in body '{owner}') is a second fruit: a scene "
                "has exactly one fruit body, 'avocado', and only its geoms may be named "
                "'avocado...' (rename the others)"
            )


def _check_finite(model: mujoco.MjModel, data: mujoco.MjData, path: str) -> None:
    """Every geom, site, camera and body placed at finite coordinates with finite sizes:
    MuJoCo accepts a NaN or an inf in a scene file (with a warning), the loader does not."""
    for kind, obj, arrays in (
        ("geom", mujoco.mjtObj.mjOBJ_GEOM, (model.geom_size, data.geom_xpos, data.geom_xmat)),
        ("site", mujoco.mjtObj.mjOBJ_SITE, (model.site_size, data.site_xpos, data.site_xmat)),
        ("camera", mujoco.mjtObj.mjOBJ_CAMERA, (data.cam_xpos, data.cam_xmat)),
        ("body", mujoco.mjtObj.mjOBJ_BODY, (data.xpos, data.xmat)),
    ):
        # Per object, over its other axes (a scene may have none of a kind: no reshape).
        finite = [np.isfinite(a).all(axis=tuple(range(1, a.ndim))) for a in arrays]
        bad = np.flatnonzero(~np.all(finite, axis=0))
        if bad.size:
            name = mujoco.mj_id2name(model, obj, int(bad[0])) or f"{kind} {int(bad[0])}"
            raise SceneError(
                f"{path}: {kind} '{name}' has a size, position or orientation that is not "
                "finite (NaN or inf)"
            )


def _checked_geom_names(model: mujoco.MjModel, path: str) -> tuple[str, ...]:
    """Every geom's name (``geom<i>`` where it has none), each geom of an allowed type and
    out of collisions."""
    names = tuple(
        mujoco.mj_id2name(model, mujoco.mjtObj.mjOBJ_GEOM, i) or f"geom{i}"
        for i in range(model.ngeom)
    )
    for i, gtype in enumerate(model.geom_type):
        if int(gtype) in REJECTED_GEOMS:
            raise SceneError(
                f"{path}: geom '{names[i]}' is a {REJECTED_GEOMS[int(gtype)]}; "
                "allowed types are plane, sphere, capsule, ellipsoid, box"
            )
        if model.geom_contype[i] or model.geom_conaffinity[i]:
            raise SceneError(
                f"{path}: geom '{names[i]}' must carry contype=\"0\" "
                'conaffinity="0" (scene geoms are for rendering only)'
            )
    return names


def _fruit_body(model: mujoco.MjModel, names, classes, path: str) -> int:
    """Body 'avocado', the one fruit body, with fruit and peduncle geoms in the scene."""
    if not np.any(classes == AVOCADO):
        raise SceneError(f"{path}: no fruit: no geom whose name starts with 'avocado'")
    if not np.any(classes == PEDUNCLE):
        raise SceneError(f"{path}: no peduncle: no geom whose name starts with 'peduncle'")
    fruit_body = mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_BODY, "avocado")
    if fruit_body < 0:
        raise SceneError(f"{path}: no body named 'avocado' (its frame is the fruit truth)")
    _check_one_fruit(model, names, classes, fruit_body, path)
    return fruit_body


def _check_fruit_in_map(fruit: np.ndarray, map_min, map_max, path: str) -> None:
    if np.any(fruit < map_min) or np.any(fruit > map_max):
        raise SceneError(
            f"{path}: the fruit (body 'avocado' at {np.round(fruit, 3).tolist()}) lies outside "
            f"the map box (site 'map_box', {np.round(map_min, 3).tolist()} to "
            f"{np.round(map_max, 3).tolist()}); the map must hold the fruit"
        )


def _padded_geoms(model: mujoco.MjModel, data: mujoco.MjData, names, classes, capacity: int):
    """The geoms' arrays padded to ``capacity`` (at least the model's count) with NO_GEOM
    spheres far away: (type, size, pos, mat, class, obstacle, radius), numpy."""
    n = model.ngeom
    capacity = max(capacity, n)
    pad = capacity - n
    gtype = np.concatenate([model.geom_type.astype(np.int32), np.full(pad, NO_GEOM, np.int32)])
    size = np.concatenate([model.geom_size, np.zeros((pad, 3))])
    pos = np.concatenate([data.geom_xpos, np.full((pad, 3), FAR_AWAY)])
    mat = np.concatenate([data.geom_xmat.reshape(n, 3, 3), np.tile(np.eye(3), (pad, 1, 1))])
    obstacle = np.array([nm.startswith("obstacle") for nm in names] + [False] * pad)
    radius = np.array(
        [_bounding_radius(int(t), s) for t, s in zip(model.geom_type, model.geom_size, strict=True)]
        + [0.0] * pad
    )
    geom_class = np.concatenate([classes, np.zeros(pad, np.int32)])
    return gtype, size, pos, mat, geom_class, obstacle, radius


def load_model(model: mujoco.MjModel, path: str = "<model>", capacity: int = 0) -> LoadedScene:
    """Check a compiled scene model against SPEC §1 and build its ``Scene`` arrays."""
    data = mujoco.MjData(model)
    mujoco.mj_forward(model, data)
    _check_finite(model, data, path)
    names = _checked_geom_names(model, path)
    classes = np.array([_geom_class(n) for n in names], np.int32)
    fruit_body = _fruit_body(model, names, classes, path)
    cam = mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_CAMERA, "initial")
    if cam < 0:
        raise SceneError(f"{path}: no camera named 'initial'")
    map_min, map_max = _site_box(model, data, "map_box", path)
    canopy_min, canopy_max = _site_box(model, data, "canopy_box", path)
    _check_fruit_in_map(data.xpos[fruit_body], map_min, map_max, path)
    base_site = mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_SITE, "arm_base")
    arm_base = data.site_xpos[base_site].copy() if base_site >= 0 else np.zeros(3)
    gtype, size, pos, mat, geom_class, obstacle, radius = _padded_geoms(
        model, data, names, classes, capacity
    )
    pose = geometry.mujoco_camera_to_pose(data.cam_xpos[cam], data.cam_xmat[cam].reshape(3, 3))
    f32 = lambda x: jnp.asarray(x, jnp.float32)  # noqa: E731
    scene = Scene(
        geom_type=jnp.asarray(gtype),
        geom_size=f32(size),
        geom_pos=f32(pos),
        geom_mat=f32(mat),
        geom_class=jnp.asarray(geom_class),
        geom_obstacle=jnp.asarray(obstacle),
        geom_radius=f32(radius),
        fruit_position=f32(data.xpos[fruit_body]),
        fruit_axis=f32(data.xmat[fruit_body].reshape(3, 3)[:, 2]),
        initial_pose=pose,
        map_min=f32(map_min),
        map_max=f32(map_max),
        canopy_min=f32(canopy_min),
        canopy_max=f32(canopy_max),
        arm_base=f32(arm_base),
    )
    return LoadedScene(name=pathlib.Path(path).stem, model=model, scene=scene, geom_names=names)


def _one_line(err: Exception) -> str:
    """MuJoCo's multi-line XML error (reason, element, line number) as one line."""
    lines = [line.strip() for line in str(err).splitlines() if line.strip()]
    return "; ".join(lines) if lines else "parse error"


def load_scene(path: str | pathlib.Path, capacity: int = 0) -> LoadedScene:
    """Load and check an MJCF scene file (SPEC §1 conventions)."""
    path = pathlib.Path(path)
    if not path.is_file():
        raise SceneError(f"scene file not found: {path}")
    try:
        model = mujoco.MjModel.from_xml_path(str(path))
    except ValueError as err:  # MuJoCo's XML errors: the reason, then where (line, column)
        raise SceneError(f"{path}: not a valid MJCF file: {_one_line(err)}") from None
    loaded = load_model(model, str(path), capacity)
    return dataclasses.replace(loaded, stream=scene_stream(path.read_bytes()))


def load_scene_xml(xml: str, name: str, capacity: int = 0) -> LoadedScene:
    """Load a scene from MJCF text (generated scenes)."""
    try:
        model = mujoco.MjModel.from_xml_string(xml)
    except ValueError as err:
        raise SceneError(f"{name}: not a valid MJCF text: {_one_line(err)}") from None
    loaded = load_model(model, name, capacity)
    return dataclasses.replace(loaded, name=name, stream=scene_stream(xml.encode()))


def paper_scene_path(group: int) -> pathlib.Path:
    if group not in (1, 2):
        raise SceneError(f"group must be 1 or 2, got {group}")
    return SCENES_DIR / f"paper_group{group}.xml"


def load_paper_scene(group: int, capacity: int = 0) -> LoadedScene:
    loaded = load_scene(paper_scene_path(group), capacity)
    return dataclasses.replace(loaded, name=f"paper_group{group}")
