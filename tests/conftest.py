"""Shared fixtures: scenes, presets and a jitted renderer, built once per session."""

from __future__ import annotations

import os
import pathlib

os.environ.setdefault("JAX_PLATFORMS", "cpu")
os.environ.setdefault("MUJOCO_GL", "egl")
# One persistent XLA cache for the session and the CLI subprocesses it starts: a
# function compiled by one test (or process) with the same shapes is loaded, not
# recompiled. Results never depend on it; CI starts it empty.
os.environ.setdefault(
    "JAX_COMPILATION_CACHE_DIR",
    str(pathlib.Path(__file__).resolve().parent.parent / ".pytest_cache" / "xla"),
)

# The store of ready-compiled programs (gsnbv_jax.executables) is off: a test that
# patches a function must have it traced again (tests/runner/test_executables.py turns it on).
os.environ.setdefault("GSNBV_EXECUTABLE_CACHE", "0")

import jax  # noqa: E402
import pytest  # noqa: E402

# Strict shapes: an implicit rank promotion (a (3,) array meeting a (N, 3) one by
# accident) is an error in every test, not a silent broadcast.
# (GSNBV_RANK_PROMOTION=warn lists every site in one run, for fixing them.)
RANK_PROMOTION = os.environ.get("GSNBV_RANK_PROMOTION", "raise")
jax.config.update("jax_numpy_rank_promotion", RANK_PROMOTION)
if RANK_PROMOTION == "warn":
    import traceback
    import warnings

    _show = warnings.showwarning

    def _show_site(message, category, filename, lineno, file=None, line=None):
        if "rank promotion" in str(message):  # name our innermost frame, not jax's
            ours = [f for f in traceback.extract_stack() if "site-packages" not in f.filename]
            if ours:
                site = ours[-2] if ours[-1].filename == __file__ else ours[-1]
                print(f"RANK-PROMOTION {site.filename}:{site.lineno}: {site.line}")
        _show(message, category, filename, lineno, file, line)

    warnings.showwarning = _show_site

from gsnbv_jax.planners import catalog  # noqa: E402
from gsnbv_jax.sim import render, scene  # noqa: E402


def pytest_xdist_auto_num_workers(config):
    """``-n auto`` (pyproject's addopts): one worker a core, at most 4. Each worker is a
    JAX process with its own thread pool and a few GB of compiled programs, so more
    would compete for cores and memory rather than finish sooner."""
    return max(1, min(4, os.cpu_count() or 1))


@pytest.fixture(scope="session")
def paper_scenes():
    return {g: scene.load_paper_scene(g) for g in (1, 2)}


@pytest.fixture(scope="session")
def quick():
    return catalog.preset("quick")


@pytest.fixture(scope="session")
def paper():
    return catalog.preset("paper")


@pytest.fixture(scope="session")
def render_fn():
    return jax.jit(render.render, static_argnums=2)


@pytest.fixture(scope="session")
def octomap():
    """pyoctomap, the reference of the map tests. It is in the dev extra, so a missing one
    is an install error: the tests that need it fail, they never skip."""
    try:
        import pyoctomap
    except ImportError as error:
        pytest.fail(f"pyoctomap is missing, install the dev extra: {error}")
    return pyoctomap
