"""``gsnbv scene``: the initial view's images and statistics, written to a folder."""

from __future__ import annotations

import pathlib

import jax
import numpy as np

from gsnbv_jax import config, io, render, scene_stats
from gsnbv_jax.camera import intrinsics
from gsnbv_jax.rgb import render_rgb
from gsnbv_jax.scene import LoadedScene

LABEL_COLOURS = np.array([[40, 40, 40], [220, 30, 30], [240, 220, 40]], np.uint8)


def depth_png(depth: np.ndarray) -> np.ndarray:
    """uint16 millimetres, 0 where there is no return."""
    mm = np.where(np.isfinite(depth), np.round(depth * 1000.0), 0.0)
    return np.clip(mm, 0, 65535).astype(np.uint16)


def write_scene_report(loaded: LoadedScene, out_dir: pathlib.Path, preset_name: str) -> dict:
    cfg = config.preset(preset_name)
    static, params = cfg.static, cfg.params
    pose = loaded.scene.initial_pose
    render_fn = jax.jit(render.render, static_argnums=2)
    depth, labels = render_fn(loaded.scene, pose, static, params)
    _, clear = render_fn(scene_stats.without_occluders(loaded.scene), pose, static, params)
    depth, labels, clear = np.asarray(depth), np.asarray(labels), np.asarray(clear)
    stats = {
        "scene": loaded.name,
        "preset": preset_name,
        "image_size": static.image_size,
        "visible_fraction": float(scene_stats.visible_fraction(labels, clear)),
        "fruit_pixels_visible": int((labels == 1).sum()),
        "fruit_pixels_unoccluded": int((clear == 1).sum()),
        "peduncle_pixels_visible": int((labels == 2).sum()),
    }
    focal = float(intrinsics(static, params)[0])
    io.write_png(out_dir / "depth.png", depth_png(depth))
    io.write_png(out_dir / "labels.png", LABEL_COLOURS[labels])
    rgb = render_rgb(loaded.model, np.asarray(pose.position), np.asarray(pose.rotation),
                     static.image_size, focal)
    io.write_png(out_dir / "rgb.png", rgb)
    io.write_json(out_dir / "stats.json", stats)
    return stats
