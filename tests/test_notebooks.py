"""The notebooks: they execute top to bottom in QUICK mode (``-m slow``), and the committed
ones were executed (the CI line).

The execution test runs all four through ``notebooks/run_all.py`` (two at once, as the
documented regenerate command does) in fresh ``python3`` kernels of this interpreter,
with ``GSNBV_QUICK=1``, the notebooks folder as working directory and a fresh JAX
compilation cache, so it costs what a clean CI checkout pays (about 2 minutes on 2 cores).
"""

from __future__ import annotations

import importlib.util
import json
import os
import pathlib
import subprocess
import sys

import pytest

ROOT = pathlib.Path(__file__).resolve().parent.parent
NOTEBOOK_DIR = ROOT / "notebooks"


def _run_all():
    spec = importlib.util.spec_from_file_location("run_all", NOTEBOOK_DIR / "run_all.py")
    module = importlib.util.module_from_spec(spec)
    spec.loader.exec_module(module)
    return module


RUN_ALL = _run_all()


def _cells(name: str) -> list[dict]:
    return json.loads((NOTEBOOK_DIR / name).read_text())["cells"]


def test_every_notebook_is_listed():
    assert sorted(p.name for p in NOTEBOOK_DIR.glob("*.ipynb")) == sorted(RUN_ALL.NOTEBOOKS)
    lanes = RUN_ALL._lanes(list(RUN_ALL.NOTEBOOKS), 2)
    assert sorted(n for lane in lanes for n in lane) == sorted(RUN_ALL.NOTEBOOKS)
    # 04 runs after 03 in one lane: it reuses 03's compiled trial from the cache.
    lane = next(lane for lane in lanes if "04_sweeps.ipynb" in lane)
    assert lane.index("03_batch_and_jax.ipynb") < lane.index("04_sweeps.ipynb")


@pytest.mark.parametrize("name", RUN_ALL.NOTEBOOKS)
def test_committed_notebook_was_executed_top_to_bottom(name):
    code = [c for c in _cells(name) if c["cell_type"] == "code"]
    assert code, f"{name} has no code cells"
    counts = [c.get("execution_count") for c in code]
    assert counts == list(range(1, len(code) + 1)), (
        f"{name}: execution counts {counts}; re-run `python notebooks/run_all.py`"
    )
    for i, cell in enumerate(code):
        for out in cell.get("outputs", []):
            assert out["output_type"] != "error", (
                f"{name}, code cell {i + 1}: {out.get('ename')}: {out.get('evalue')}"
            )
    first = "".join(code[0]["source"])
    assert 'QUICK = os.environ.get("GSNBV_QUICK") == "1"' in first, f"{name}: no QUICK switch"


def test_import_is_cheap_and_modules_resolve():
    """``import gsnbv_jax`` starts no JAX backend; the public names load on first use."""
    script = (
        "import gsnbv_jax as gj\n"
        "from jax._src import xla_bridge\n"
        "assert not xla_bridge.backends_are_initialized(), 'import started a backend'\n"
        "import sys\n"
        "assert 'gsnbv_jax.study.driver' not in sys.modules and 'mujoco' not in sys.modules\n"
        "for name, target in gj.PUBLIC.items():\n"
        "    module, _, attr = target.partition(':')\n"
        "    value = getattr(gj, name)\n"
        "    assert (value.__name__ == module) if not attr else (value is not None), name\n"
        "assert gj.run_trial is gj.trial.run_trial\n"
        "assert set(gj.__all__) == set(gj.PUBLIC) and set(gj.__all__) <= set(dir(gj))\n"
        "assert not xla_bridge.backends_are_initialized(), 'a module import started a backend'\n"
    )
    env = {**os.environ, "JAX_PLATFORMS": "cpu"}
    done = subprocess.run(
        [sys.executable, "-c", script],
        cwd=ROOT,
        env=env,
        capture_output=True,
        text=True,
        timeout=120,
    )
    assert done.returncode == 0, done.stderr[-2000:]


@pytest.fixture(scope="module")
def executed(tmp_path_factory):
    cache = tmp_path_factory.mktemp("jax_cache")
    saved = {k: os.environ.get(k) for k in ("JAX_COMPILATION_CACHE_DIR", "GSNBV_QUICK")}
    os.environ["JAX_COMPILATION_CACHE_DIR"] = str(cache)
    try:
        yield RUN_ALL.run(quick=True, save=False, jobs=2, log=lambda msg: None, cold=False)
    finally:
        for key, value in saved.items():
            if value is None:
                os.environ.pop(key, None)
            else:
                os.environ[key] = value


# Executing the four notebooks is about 280 s of a cold CI run on 2 cores (their kernels
# compile apart from the test workers): `slow`. The CI line keeps the checks of the
# committed notebooks (executed top to bottom, no error output, the QUICK switch).
@pytest.mark.slow
@pytest.mark.parametrize("name", RUN_ALL.NOTEBOOKS)
def test_notebook_executes_in_quick_mode(executed, name):
    nb, outcome = executed[name]
    if isinstance(outcome, BaseException):
        pytest.fail(f"{name} failed: {type(outcome).__name__}: {str(outcome)[-3000:]}")
    code = [c for c in nb.cells if c.cell_type == "code"]
    assert [c.execution_count for c in code] == list(range(1, len(code) + 1))
    images = sum("image/png" in out.get("data", {}) for c in code for out in c.outputs)
    assert images >= 1, f"{name} drew no figure"


def _printed(name: str) -> str:
    return "".join(
        "".join(out.get("text", ""))
        for cell in _cells(name)
        if cell["cell_type"] == "code"
        for out in cell.get("outputs", [])
    )


def test_committed_walk_through_takes_several_steps_and_compiled_cold():
    text = _printed("02_one_trial.ipynb")
    # The walk-through needs more than one plan, on the dense paper scene, uncapped.
    assert "scene paper_dense_group2" in text and "at most 10 planning iterations" in text
    assert "step to view 2:" in text and "plan 2:" in text
    # Saved once with an empty compile cache: its timings are real compiles, not loads.
    assert "reset: compiled in" in text and "step to view 1: compiled in" in text
    assert "loaded from the compile cache" not in text
