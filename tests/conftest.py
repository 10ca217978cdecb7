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


# The modules that take longest, by their tests' sum in a `pytest --durations=60` run on
# 2 cores (seconds there, a weight here). Left in file order, they ran wherever
# worksteal's first split put them, and CI waited on the worker that drew two of them
# last. Here whole modules (so that a module's fixtures are set up once a worker) are
# dealt out greedily, longest first, to the head of each worker's share of the list;
# the other modules keep their order behind them.
LONG_MODULES = {
    "tests/sim/test_scene_frames.py": 633,
    "tests/runner/test_continuous_batching.py": 540,
    "tests/planners/test_truth_blind.py": 525,
    "tests/study/test_bad_input.py": 383,
    "tests/runner/test_runner.py": 267,
    "tests/study/test_sweep.py": 233,
    "tests/planners/test_planners.py": 230,
    "tests/planners/test_plugins.py": 203,
    "tests/sim/test_arm.py": 192,
    "tests/runner/test_executables.py": 185,
    "tests/sim/test_render_cull.py": 128,
}


def _module(item) -> str:
    return item.nodeid.split("::", 1)[0]


def pytest_collection_modifyitems(config, items):
    """Deal the long modules out over the xdist workers (worksteal first gives each worker
    a contiguous share of this list, then steals from the tails); a lone run (no xdist)
    takes the long modules first."""
    workers = getattr(config, "workerinput", {}).get("workercount", 1)
    by_module: dict[str, list] = {}
    for item in items:
        by_module.setdefault(_module(item), []).append(item)
    long = sorted((m for m in by_module if m in LONG_MODULES), key=LONG_MODULES.get, reverse=True)
    rest = [i for i in items if _module(i) not in LONG_MODULES]
    bins: list[list] = [[] for _ in range(workers)]
    loads = [0.0] * workers
    for module in long:
        k = loads.index(min(loads))
        bins[k] += by_module[module]
        loads[k] += LONG_MODULES[module]
    ordered: list = []
    remaining = len(items)
    for k in range(workers):
        share = remaining // (workers - k)  # worksteal's first split (check_schedule)
        remaining -= share
        fill = max(0, share - len(bins[k]))
        ordered += bins[k] + rest[:fill]
        rest = rest[fill:]
    items[:] = ordered + rest
