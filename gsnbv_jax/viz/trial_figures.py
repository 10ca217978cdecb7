"""A run folder's figures, from its files only (``study.single`` wrote them).

* ``view_NN.png``: view NN's RGB (MuJoCo's own renderer at the recorded pose) with the
  recorded contour C green and ring R magenta, and its s_pick and unoccluded rate;
* ``top_down.png``: the trial from above (``viz.topdown.top_down``).

No kernel of ours runs here: ``gsnbv report RUN_DIR`` redraws a folder anywhere the
scene file is.
"""

from __future__ import annotations

import pathlib
from types import SimpleNamespace

import cv2
import jax.numpy as jnp
import numpy as np

from gsnbv_jax.files import output
from gsnbv_jax.perception.scores import ObstacleBuffer
from gsnbv_jax.study import single
from gsnbv_jax.viz.rgb import render_rgb
from gsnbv_jax.viz.style import overlay_contour_ring, planner_title, pyplot, save_figure
from gsnbv_jax.viz.topdown import top_down

TOP_DOWN_FILE = "top_down.png"


def view_file(k: int) -> str:
    return f"view_{int(k):02d}.png"


def view_image(record: single.RunRecord, model, i: int) -> np.ndarray:
    """The i-th view taken: RGB, contour C and ring R, and its numbers written on it."""
    k = int(record.images["view"][i])
    pose = single.logged_pose(record.log, k)
    meta = record.meta
    rgb = render_rgb(
        model,
        np.asarray(pose.position),
        np.asarray(pose.rotation),
        int(meta["image_size"]),
        float(meta["focal_px"]),
    )
    img = np.ascontiguousarray(
        overlay_contour_ring(
            rgb, SimpleNamespace(contour=record.images["contour"][i], ring=record.images["ring"][i])
        )
    )
    text = (
        f"view {k}  s_pick {float(record.log.s_pick[k]):.2f}  "
        f"unoccluded {float(record.log.unoccluded[k]):.2f}"
    )
    cv2.putText(img, text, (8, 22), cv2.FONT_HERSHEY_SIMPLEX, 0.55, (255, 255, 255), 1, cv2.LINE_AA)
    return img


def obstacles_seen(record: single.RunRecord, view: int) -> ObstacleBuffer | None:
    """The obstacle pairs of views 0..view (None when there are none)."""
    upto = (record.images["view"] <= view) & record.images["obstacle_valid"]
    if not upto.any():
        return None
    pairs = record.images["obstacle_pair"][upto]
    return ObstacleBuffer(
        pairs=jnp.asarray(pairs),
        valid=jnp.ones(len(pairs), bool),
        count=jnp.asarray(len(pairs), jnp.int32),
    )


def top_down_figure(record: single.RunRecord, scene, path: pathlib.Path) -> None:
    plt = pyplot()
    meta = record.meta
    last = int(record.images["view"][-1])
    fig, ax = plt.subplots(figsize=(7.5, 6))
    try:
        top_down(
            ax,
            scene,
            record.log,
            meta["ring_radius_m"],
            meta["rear_arc_deg"],
            obstacles=obstacles_seen(record, last),
            planner=meta["planner"],  # the ring and arcs it samples, if any
            title=f"{planner_title(meta['planner'])} on {meta['scene']}, seed {meta['seed']}",
        )
        ax.legend(fontsize=7, loc="upper left", bbox_to_anchor=(1.02, 1.0))
        fig.tight_layout()
        save_figure(fig, path)
    finally:
        plt.close(fig)


def write_run_figures(run_dir: pathlib.Path) -> list[str]:
    """Every figure of a run folder, from its files; returns the file names written."""
    run_dir = pathlib.Path(run_dir)
    record = single.read_run(run_dir)
    loaded = single.load_recorded_scene(record.meta)
    written = []
    for i, k in enumerate(record.images["view"]):
        output.write_png(run_dir / view_file(k), view_image(record, loaded.model, i))
        written.append(view_file(k))
    top_down_figure(record, loaded.scene, run_dir / TOP_DOWN_FILE)
    written.append(TOP_DOWN_FILE)
    return written
