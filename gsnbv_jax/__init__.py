"""gsnbv_jax: GS-NBV, GNBV and SC-NBVP as a JAX/GPU-vectorised batch evaluator over MuJoCo.

The package is cut by the stage of the loop it runs (imports only run down):

* ``sim``: scenes, ray casting, the arm; ``perception``: detector, masks, scores,
  fruit pose; ``mapping``: the voxel map, walks, line of sight, GNBV's march;
* ``planners``: the registry and GS-NBV, GNBV, SC-NBVP; ``trial`` / ``runner``: one
  trial as a ``while_loop`` and the one ``jit(vmap)`` entry point;
* ``curation``: the scenes a study runs on (suites, families, scene statistics, the
  ring oracle), chosen by scene statistics only; ``files``: results files' reader
  and writers;
* ``study``: specs, the driver, records and metrics; ``viz``: figures from files.

``import gsnbv_jax as gj`` gives the short public API below. Names load on first
use, so importing the package starts no JAX backend, sets no environment variable
and imports no MuJoCo (whose GL backend is chosen from ``MUJOCO_GL`` at its own
import: the CLI, or a notebook, sets that first).
"""

from __future__ import annotations

import importlib

# Public name -> "module:attribute" (or a whole subpackage / module with no attribute).
PUBLIC = {
    "Config": "gsnbv_jax.config:Config",
    "Params": "gsnbv_jax.config:Params",
    "StaticConfig": "gsnbv_jax.config:StaticConfig",
    "Pose": "gsnbv_jax.types:Pose",
    "Scene": "gsnbv_jax.types:Scene",
    "preset": "gsnbv_jax.planners.catalog:preset",
    "default_params": "gsnbv_jax.planners.catalog:default_params",
    "register": "gsnbv_jax.planners.catalog:register",
    "register_sensor": "gsnbv_jax.perception.components:register_sensor",
    "register_detector": "gsnbv_jax.perception.components:register_detector",
    "load_scene": "gsnbv_jax.sim.scene:load_scene",
    "load_paper_scene": "gsnbv_jax.sim.scene:load_paper_scene",
    "render_view": "gsnbv_jax.sim.render:render",
    "make_context": "gsnbv_jax.trial:make_context",
    "run_trial": "gsnbv_jax.trial:run_trial",
    "run_trials": "gsnbv_jax.runner:run_trials",
    "BatchItem": "gsnbv_jax.runner:BatchItem",
    "camera": "gsnbv_jax.camera",
    "geometry": "gsnbv_jax.geometry",
    "trial": "gsnbv_jax.trial",
    "runner": "gsnbv_jax.runner",
    "sim": "gsnbv_jax.sim",
    "perception": "gsnbv_jax.perception",
    "mapping": "gsnbv_jax.mapping",
    "planners": "gsnbv_jax.planners",
    "curation": "gsnbv_jax.curation",
    "study": "gsnbv_jax.study",
    "viz": "gsnbv_jax.viz",
}

__all__ = sorted(PUBLIC)


def __getattr__(name: str):
    # PEP 562: a public name is imported on first use (see the module docstring for why).
    if name not in PUBLIC:
        raise AttributeError(f"module 'gsnbv_jax' has no attribute {name!r}")
    module, _, attribute = PUBLIC[name].partition(":")
    value = importlib.import_module(module)
    if attribute:
        value = getattr(value, attribute)
    globals()[name] = value
    return value


def __dir__() -> list[str]:
    return sorted(set(globals()) | set(__all__))
