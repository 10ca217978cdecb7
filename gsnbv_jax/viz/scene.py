"""A scene folder's images, from its files only (``curation.scene_stats`` wrote them).

* ``depth.png``: the initial view's z-depth, uint16 millimetres (0 = no return);
* ``depth_preview.png``: the same depth colour-mapped with a colour bar, no-return
  pixels drawn black and named in the legend;
* ``labels.png``: its class labels: avocado red, peduncle yellow, every background geom
  its own grey shade (by geom id), no return black;
* ``rgb.png``: MuJoCo's own RGB of the scene file at the recorded camera;
* ``overlay.png``: that RGB with contour C green, ring R magenta, the occluding ring
  pixels orange, the estimated fruit axis cyan and the pickable verdict written on it.
"""

from __future__ import annotations

import pathlib

import cv2
import numpy as np

from gsnbv_jax.curation import scene_stats
from gsnbv_jax.files import output
from gsnbv_jax.study import single
from gsnbv_jax.viz.rgb import render_rgb
from gsnbv_jax.viz.style import CONTOUR_RGB, RING_RGB, pyplot, save_figure

LABEL_COLOURS = np.array([[40, 40, 40], [220, 30, 30], [240, 220, 40]], np.uint8)
NO_RETURN_RGB = (0, 0, 0)
OCCLUDING_RGB = (255, 150, 0)  # ring pixels nearer than the fruit front + offset
AXIS_RGB = (0, 230, 255)
AXIS_HALF_LENGTH_M = 0.06  # the fruit axis is drawn 6 cm either side of the fruit
FIGURES = ("depth.png", "depth_preview.png", "labels.png", "rgb.png", "overlay.png")


def depth_png(depth: np.ndarray) -> np.ndarray:
    """uint16 millimetres, 0 where there is no return."""
    mm = np.where(np.isfinite(depth), np.round(depth * 1000.0), 0.0)
    return np.clip(mm, 0, 65535).astype(np.uint16)


def labels_image(labels: np.ndarray, geom: np.ndarray | None) -> np.ndarray:
    """(H, W, 3) uint8: fruit red, peduncle yellow, each background geom its own grey
    (shades spread over the geom ids seen), no return black. Without a geom-id image
    (folders written before it was recorded) the background is one grey."""
    img = LABEL_COLOURS[labels].copy()
    if geom is None:
        return img
    background = (labels == 0) & (geom >= 0)
    ids = np.unique(geom[background])
    if len(ids):
        # Neighbouring ids get far-apart shades: order the ids by a fixed shuffle.
        order = np.random.default_rng(0).permutation(len(ids))
        shades = np.linspace(70, 215, max(len(ids), 2))[order[: len(ids)]]
        lut = dict(zip(ids.tolist(), shades.astype(np.uint8).tolist(), strict=True))
        grey = np.vectorize(lut.get, otypes=[np.uint8])(geom[background])
        img[background] = grey[:, None]
    img[geom < 0] = NO_RETURN_RGB
    return img


def depth_preview(depth: np.ndarray, path: pathlib.Path, title: str) -> None:
    """Colour-mapped depth with a colour bar; no-return pixels black, in the legend."""
    plt = pyplot()
    from matplotlib.patches import Patch

    finite = np.isfinite(depth)
    fig, ax = plt.subplots(figsize=(6, 5))
    try:
        cmap = plt.get_cmap("viridis").with_extremes(bad="black")
        shown = np.ma.masked_invalid(np.where(finite, depth, np.nan))
        lo, hi = (
            (float(depth[finite].min()), float(depth[finite].max())) if finite.any() else (0, 1)
        )
        image = ax.imshow(shown, cmap=cmap, vmin=lo, vmax=hi)
        fig.colorbar(image, ax=ax, label="z-depth (m)")
        ax.set_axis_off()
        ax.set_title(title, fontsize=9)
        share = 100.0 * (1.0 - finite.mean())
        ax.legend(
            handles=[
                Patch(color="black", label=f"no return within range ({share:.1f} % of pixels)")
            ],
            loc="lower center",
            bbox_to_anchor=(0.5, -0.12),
            fontsize=8,
            frameon=False,
        )
        fig.tight_layout()
        save_figure(fig, path)
    finally:
        plt.close(fig)


def project_points(meta: dict, points: np.ndarray) -> tuple[np.ndarray, np.ndarray]:
    """World points to (col, row) pixel coordinates of the recorded camera, and z."""
    rotation = np.asarray(meta["camera_rotation"], float)
    p_cam = (np.asarray(points, float) - np.asarray(meta["camera_position"], float)) @ rotation
    z = p_cam[:, 2]
    centre = int(meta["image_size"]) / 2.0
    uv = p_cam[:, :2] / np.where(np.abs(z) < 1e-9, 1e-9, z)[:, None] * float(meta["focal_px"])
    return uv + centre - 0.5, z  # pixel i's centre is at i + 0.5


def overlay_image(rgb: np.ndarray, arrays: dict, stats: dict, meta: dict) -> np.ndarray:
    """RGB with C, R, the occluding ring pixels, the fruit axis and the verdict."""
    img = np.array(rgb, np.uint8, copy=True)
    for name, colour in (
        ("contour", CONTOUR_RGB),
        ("ring", RING_RGB),
        ("occluding", OCCLUDING_RGB),
    ):
        if name in arrays:
            img[np.asarray(arrays[name], bool)] = colour
    img = np.ascontiguousarray(img)
    position, axis = stats.get("fruit_position_m"), stats.get("fruit_axis")
    if position is not None and axis is not None and np.linalg.norm(axis) > 0:
        ends = np.asarray(position) + np.outer([-1.0, 1.0], AXIS_HALF_LENGTH_M * np.asarray(axis))
        uv, z = project_points(meta, ends)
        if (z > 0).all():
            a, b = (tuple(int(round(c)) for c in p) for p in uv)
            cv2.arrowedLine(
                img, a, b, AXIS_RGB, max(1, img.shape[1] // 320), cv2.LINE_AA, tipLength=0.1
            )
    verdict = "PICKABLE" if stats.get("pickable") else "not pickable"
    lines = [
        f"{verdict}: s_pick {stats.get('s_pick', float('nan')):.2f} "
        f"(threshold {meta.get('pick_threshold', 0.9):.2f})",
        f"unoccluded {stats.get('unoccluded_rate', float('nan')):.2f}  "
        f"s_dis {stats.get('s_dis', float('nan')):.0f}",
        "C green, R magenta, occluding R orange, axis cyan",
    ]
    scale = img.shape[1] / 640.0
    for i, line in enumerate(lines):
        org = (8, int((24 + 22 * i) * max(scale, 0.6)))
        size = 0.55 * max(scale, 0.6)
        cv2.putText(img, line, org, cv2.FONT_HERSHEY_SIMPLEX, size, (0, 0, 0), 3, cv2.LINE_AA)
        cv2.putText(img, line, org, cv2.FONT_HERSHEY_SIMPLEX, size, (255, 255, 255), 1, cv2.LINE_AA)
    return img


def write_scene_figures(out_dir: pathlib.Path) -> list[str]:
    """Every image of a scene folder (``FIGURES``); returns the names written."""
    out_dir = pathlib.Path(out_dir)
    for name in (scene_stats.SCENE_FILE, scene_stats.ARRAYS_FILE):
        if not (out_dir / name).is_file():
            raise output.OutputError(f"{out_dir}: no {name} (not a `gsnbv scene` folder?)")
    meta = output.read_json(out_dir / scene_stats.SCENE_FILE)
    stats_path = out_dir / scene_stats.STATS_FILE
    stats = output.read_json(stats_path) if stats_path.is_file() else {}
    with np.load(out_dir / scene_stats.ARRAYS_FILE) as npz:
        arrays = {name: npz[name] for name in npz.files}
    depth, labels = arrays["depth"], arrays["labels"]
    loaded = single.load_recorded_scene(meta)
    output.write_png(out_dir / "depth.png", depth_png(depth))
    depth_preview(depth, out_dir / "depth_preview.png", f"{meta['scene']}: initial view z-depth")
    output.write_png(out_dir / "labels.png", labels_image(labels, arrays.get("geom")))
    rgb = render_rgb(
        loaded.model,
        np.asarray(meta["camera_position"]),
        np.asarray(meta["camera_rotation"]),
        int(meta["image_size"]),
        float(meta["focal_px"]),
    )
    output.write_png(out_dir / "rgb.png", rgb)
    output.write_png(out_dir / "overlay.png", overlay_image(rgb, arrays, stats, meta))
    return list(FIGURES)
