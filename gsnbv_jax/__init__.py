"""gsnbv_jax: GS-NBV, GNBV and SC-NBVP as a JAX/GPU-vectorised batch evaluator over MuJoCo.

Public API, one import away: ``import gsnbv_jax as gj`` then ``gj.preset``,
``gj.load_paper_scene``, ``gj.render``, ``gj.run_trial`` and the modules below.
"""

from __future__ import annotations

import contextlib
import io as _io
import os

# Headless rendering by default; set before mujoco is imported, which reads it then.
os.environ.setdefault("MUJOCO_GL", "egl")

# mujoco.mjx prints "Failed to import warp" on stdout when imported; keep it out of
# machine-read output (TOOLCHAIN.md).
with contextlib.redirect_stdout(_io.StringIO()):
    from mujoco import mjx as _mjx  # noqa: F401

from gsnbv_jax import camera, config, geometry, perception, render, scene, voxel_map  # noqa: E402
from gsnbv_jax.config import Config, Params, StaticConfig, preset  # noqa: E402
from gsnbv_jax.render import render as render_view  # noqa: E402
from gsnbv_jax.scene import load_paper_scene, load_scene  # noqa: E402

__all__ = [
    "Config", "Params", "StaticConfig", "camera", "config", "geometry", "load_paper_scene",
    "load_scene", "perception", "preset", "render", "render_view", "scene", "voxel_map",
]
