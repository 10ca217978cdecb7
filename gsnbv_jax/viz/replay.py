"""``gsnbv replay RUN_DIR``: a recorded trial played back, from the run folder's files only.

* ``path.xml``: the recorded scene file with the Jaco2 arm attached at the scene's arm
  base (joints ``arm_joint_1..6``), one marker body ``view_NN`` per view taken (a sphere
  at the camera, coloured from the first view, dark blue, to the last, yellow, and a
  thin capsule along the optical axis) and one keyframe ``view_NN`` per view with the
  arm's recorded joint configuration (``log_q``); it loads with
  ``mujoco.MjModel.from_xml_path`` and in MuJoCo's own viewer (``simulate``).
* ``replay.gif``: one frame per view: the view's image with contour C and ring R
  (as ``view_NN.png``) beside the top-down of the path so far.
* ``show``: MuJoCo's passive viewer (a display is needed) with the arm at each view's
  joint configuration, stepped with the keys.

No kernel of ours runs; the scene file is checked against its recorded sha256.
"""

from __future__ import annotations

import io as _bytes_io
import pathlib
import time

import mujoco
import numpy as np
from PIL import Image

from gsnbv_jax import geometry
from gsnbv_jax.files import output
from gsnbv_jax.sim.arm.model import ARM_XML, N_JOINTS
from gsnbv_jax.study import single
from gsnbv_jax.viz.style import planner_title, pyplot
from gsnbv_jax.viz.topdown import top_down
from gsnbv_jax.viz.trial_figures import obstacles_seen, view_image

GIF_FILE = "replay.gif"
PATH_FILE = "path.xml"
ARM_PREFIX = "arm_"
MARKER_RADIUS_M = 0.015
AXIS_LENGTH_M = 0.08  # the optical-axis stick of each marker
FRAME_MS = 1200  # each view's time in the gif

# GLFW key codes the viewer passes to its key callback.
KEY_RIGHT, KEY_LEFT, KEY_SPACE, KEY_BACKSPACE = 262, 263, 32, 259


def marker_name(k: int) -> str:
    return f"view_{int(k):02d}"


def _marker_colour(i: int, n: int) -> list[float]:
    import matplotlib

    r, g, b, _ = matplotlib.colormaps["viridis"](i / max(n - 1, 1))
    return [float(r), float(g), float(b), 1.0]


def has_joints(record: single.RunRecord) -> bool:
    """Did the run record the arm's joints (folders written before ``log_q`` did not)?"""
    q = np.asarray(record.log.q)[record.images["view"]]
    return bool(np.isfinite(q).all())


def path_spec(record: single.RunRecord, loaded) -> mujoco.MjSpec:
    """The scene with the arm attached, a marker per view, a keyframe per view."""
    spec = mujoco.MjSpec.from_file(str(record.meta["scene_file"]))
    arm = mujoco.MjSpec.from_file(str(ARM_XML))
    base = np.asarray(loaded.scene.arm_base, float)
    frame = spec.worldbody.add_frame(pos=base.tolist())
    frame.attach_body(arm.body("base_link"), ARM_PREFIX, "")
    for geom in spec.geoms:
        if geom.name.startswith(ARM_PREFIX):
            geom.group = 0  # the arm model hides its capsules (group 3); show them here
    views = [int(k) for k in record.images["view"]]
    for i, k in enumerate(views):
        pose = single.logged_pose(record.log, k)
        rot_mj = np.asarray(pose.rotation, float) @ np.asarray(geometry.MJ_FROM_CV, float)
        body = spec.worldbody.add_body(
            name=marker_name(k),
            pos=np.asarray(pose.position, float).tolist(),
            quat=np.asarray(geometry.mat_to_quat(rot_mj), float).tolist(),
        )
        colour = _marker_colour(i, len(views))
        body.add_geom(
            name=f"{marker_name(k)}_camera",
            type=mujoco.mjtGeom.mjGEOM_SPHERE,
            size=[MARKER_RADIUS_M, 0, 0],
            rgba=colour,
            contype=0,
            conaffinity=0,
        )
        # MuJoCo's camera looks down its -z: the optical axis.
        body.add_geom(
            name=f"{marker_name(k)}_axis",
            type=mujoco.mjtGeom.mjGEOM_CAPSULE,
            fromto=[0, 0, 0, 0, 0, -AXIS_LENGTH_M],
            size=[MARKER_RADIUS_M / 4, 0, 0],
            rgba=colour,
            contype=0,
            conaffinity=0,
        )
    if has_joints(record):
        model = spec.compile()
        for k in views:
            spec.add_key(name=marker_name(k), qpos=qpos_of(model, record.log.q[k]).tolist())
    return spec


def arm_qpos_index(model: mujoco.MjModel) -> np.ndarray:
    """The qpos entries of the attached arm's joints 1..6."""
    return np.array(
        [model.joint(f"{ARM_PREFIX}joint_{j}").qposadr[0] for j in range(1, N_JOINTS + 1)]
    )


def qpos_of(model: mujoco.MjModel, q) -> np.ndarray:
    """The model's qpos0 with the arm's joints at ``q``."""
    qpos = model.qpos0.copy()
    qpos[arm_qpos_index(model)] = np.asarray(q, float)
    return qpos


def write_path_xml(record: single.RunRecord, loaded, out: pathlib.Path) -> None:
    spec = path_spec(record, loaded)
    spec.compile()
    output.atomic_write_text(out, spec.to_xml())


def _figure_rgb(fig) -> np.ndarray:
    fig.canvas.draw()
    return np.asarray(fig.canvas.buffer_rgba())[..., :3].copy()


def top_down_frame(record: single.RunRecord, scene, view: int, height: int) -> np.ndarray:
    """The top-down of views 0..view as an RGB image ``height`` pixels tall."""
    plt = pyplot()
    meta = record.meta
    dpi = 100
    fig, ax = plt.subplots(figsize=(1.25 * height / dpi, height / dpi), dpi=dpi)
    try:
        top_down(
            ax,
            scene,
            record.log,
            meta["ring_radius_m"],
            meta["rear_arc_deg"],
            obstacles=obstacles_seen(record, view),
            view=view,
            planner=meta["planner"],
            title=f"{planner_title(meta['planner'])}, seed {meta['seed']}: up to view {view}",
        )
        fig.tight_layout()
        return _figure_rgb(fig)
    finally:
        plt.close(fig)


def gif_frames(record: single.RunRecord, loaded) -> list[np.ndarray]:
    """One (H, W, 3) uint8 frame per view taken: view image | top-down so far."""
    frames = []
    for i, k in enumerate(record.images["view"]):
        view = view_image(record, loaded.model, i)
        side = top_down_frame(record, loaded.scene, int(k), view.shape[0])
        h = min(view.shape[0], side.shape[0])
        frames.append(np.concatenate([view[:h], side[:h]], axis=1))
    return frames


def write_gif(frames: list[np.ndarray], out: pathlib.Path) -> None:
    images = [Image.fromarray(f) for f in frames]
    buf = _bytes_io.BytesIO()
    images[0].save(
        buf, format="GIF", save_all=True, append_images=images[1:], duration=FRAME_MS, loop=0
    )
    output.atomic_write_bytes(out, buf.getvalue())


def write_replay(run_dir: pathlib.Path) -> list[str]:
    """``replay.gif`` and ``path.xml`` of a run folder; returns the names written."""
    run_dir = pathlib.Path(run_dir)
    record = single.read_run(run_dir)
    loaded = single.load_recorded_scene(record.meta)
    write_gif(gif_frames(record, loaded), run_dir / GIF_FILE)
    write_path_xml(record, loaded, run_dir / PATH_FILE)
    return [GIF_FILE, PATH_FILE]


def show(run_dir: pathlib.Path, log=print) -> None:
    """MuJoCo's viewer on ``path.xml``'s model, the arm at view 0's joints; right arrow
    or space: next view, left arrow or backspace: previous; close the window to end."""
    import mujoco.viewer

    run_dir = pathlib.Path(run_dir)
    record = single.read_run(run_dir)
    loaded = single.load_recorded_scene(record.meta)
    model = path_spec(record, loaded).compile()
    data = mujoco.MjData(model)
    views = [int(k) for k in record.images["view"]]
    joints = has_joints(record)
    state = {"i": 0, "shown": -1}

    def on_key(key: int) -> None:
        if key in (KEY_RIGHT, KEY_SPACE):
            state["i"] = min(state["i"] + 1, len(views) - 1)
        elif key in (KEY_LEFT, KEY_BACKSPACE):
            state["i"] = max(state["i"] - 1, 0)

    if not joints:
        log("this run recorded no joint configurations (made before log_q): arm at home")
    log("right arrow / space: next view; left arrow / backspace: previous; close to end")
    with mujoco.viewer.launch_passive(model, data, key_callback=on_key) as viewer:
        while viewer.is_running():
            if state["i"] != state["shown"]:
                k = views[state["i"]]
                if joints:
                    data.qpos[:] = qpos_of(model, record.log.q[k])
                mujoco.mj_forward(model, data)
                log(
                    f"view {k}: s_pick {float(record.log.s_pick[k]):.2f}, unoccluded "
                    f"{float(record.log.unoccluded[k]):.2f}"
                )
                state["shown"] = state["i"]
            viewer.sync()
            time.sleep(0.03)
