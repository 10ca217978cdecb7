"""gsnbv_jax: GS-NBV, GNBV and SC-NBVP as a JAX/GPU-vectorised batch evaluator over MuJoCo.

Public API, one import away: ``import gsnbv_jax as gj`` then ``gj.preset``,
``gj.load_paper_scene``, ``gj.render``, ``gj.run_trial`` and the modules below.
The stage modules past the first few (``gj.trial``, ``gj.runner``, ``gj.sweep``, ...)
are imported on first use, so ``import gsnbv_jax`` stays cheap and starts no backend.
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

import importlib  # noqa: E402

from gsnbv_jax import camera, config, geometry, perception, render, scene, voxel_map  # noqa: E402
from gsnbv_jax.config import Config, Params, StaticConfig, preset  # noqa: E402
from gsnbv_jax.render import render as render_view  # noqa: E402
from gsnbv_jax.scene import load_paper_scene, load_scene  # noqa: E402

# Imported on first attribute access (PEP 562): gj.trial, gj.runner, ...
LAZY_MODULES = (
    "arm", "detector", "io", "metrics", "notebook_plots", "oracle", "planners", "plots",
    "records", "rgb", "run_report", "runner", "scene_builder", "scene_family", "stage_timing",
    "study", "sweep", "sweep_plots", "sweep_spec", "tables", "trial", "visibility",
)


def __getattr__(name: str):
    if name in LAZY_MODULES:
        module = importlib.import_module(f"gsnbv_jax.{name}")
        globals()[name] = module
        return module
    if name == "run_trial":
        from gsnbv_jax.trial import run_trial

        return run_trial
    raise AttributeError(f"module 'gsnbv_jax' has no attribute {name!r}")


def __dir__() -> list[str]:
    return sorted(set(globals()) | set(__all__))


__all__ = [
    "Config", "Params", "StaticConfig", "camera", "config", "geometry", "load_paper_scene",
    "load_scene", "perception", "preset", "render", "render_view", "run_trial", "scene",
    "voxel_map", *LAZY_MODULES,
]
