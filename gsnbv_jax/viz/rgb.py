"""RGB images from MuJoCo's own renderer (figures only; the study uses ``render``)."""

from __future__ import annotations

import contextlib
import os

import mujoco
import numpy as np

from gsnbv_jax.geometry import MJ_FROM_CV, mat_to_quat

NEAR_PLANE_M = 0.01  # RGB figures: anything beyond 1 cm of the lens is drawn


class RgbUnavailable(RuntimeError):
    """MuJoCo cannot open an OpenGL context here (no EGL/OSMesa, or MUJOCO_GL=disable)."""


# Renderers kept for reuse inside ``shared_renderers()``: {(id(model), size): renderer}.
_shared: dict | None = None


@contextlib.contextmanager
def shared_renderers():
    """Within this block each (model, size) keeps one renderer: opening one (a GL
    context) costs about 0.4 s on a CPU, as much as a figure panel's render."""
    global _shared
    outer, _shared = _shared, {} if _shared is None else _shared
    try:
        yield
    finally:
        if outer is None:
            for renderer, _model in _shared.values():
                renderer.close()
        _shared = outer


def _renderer(model: mujoco.MjModel, size: int) -> mujoco.Renderer:
    if _shared is not None and (id(model), size) in _shared:
        return _shared[(id(model), size)][0]
    try:
        renderer = mujoco.Renderer(model, size, size)
    except Exception as err:  # noqa: BLE001 - MuJoCo raises several kinds for "no GL"
        backend = os.environ.get("MUJOCO_GL", "(unset)")
        raise RgbUnavailable(
            f"MuJoCo cannot render RGB images here (MUJOCO_GL={backend}: "
            f"{type(err).__name__}: {err}); set MUJOCO_GL=egl or osmesa"
        ) from None
    if _shared is not None:  # the model is kept with it, so its id is not reused
        _shared[(id(model), size)] = (renderer, model)
    return renderer


def render_rgb(
    model: mujoco.MjModel,
    position: np.ndarray,
    rotation: np.ndarray,
    size: int,
    focal: float,
) -> np.ndarray:
    """(size, size, 3) uint8 RGB from a CV-convention camera pose (R_world_cam)."""
    cam = mujoco.mj_name2id(model, mujoco.mjtObj.mjOBJ_CAMERA, "initial")
    saved = (
        model.cam_pos[cam].copy(),
        model.cam_quat[cam].copy(),
        model.cam_fovy[cam].copy(),
        model.vis.map.znear,
    )
    rot_mj = np.asarray(rotation, np.float64) @ np.asarray(MJ_FROM_CV, np.float64)
    model.cam_pos[cam] = np.asarray(position, np.float64)
    model.cam_quat[cam] = np.asarray(mat_to_quat(rot_mj), np.float64)
    model.cam_fovy[cam] = np.degrees(2 * np.arctan(size / 2 / focal))
    # MuJoCo's near plane is znear x the model's extent; padded scenes park spare geoms
    # far away, which stretches the extent until the near plane passes the tree.
    model.vis.map.znear = NEAR_PLANE_M / max(float(model.stat.extent), 1e-6)
    model.vis.global_.offwidth = max(model.vis.global_.offwidth, size)
    model.vis.global_.offheight = max(model.vis.global_.offheight, size)
    data = mujoco.MjData(model)
    mujoco.mj_forward(model, data)
    renderer = _renderer(model, size)
    try:
        option = mujoco.MjvOption()
        option.sitegroup[:] = 0  # the map and canopy boxes are bookkeeping, not scenery
        renderer.update_scene(data, camera=cam, scene_option=option)
        return renderer.render().copy()
    finally:
        if _shared is None:
            renderer.close()
        model.cam_pos[cam], model.cam_quat[cam], model.cam_fovy[cam] = saved[:3]
        model.vis.map.znear = saved[3]
