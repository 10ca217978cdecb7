"""The store of ready-compiled programs (gsnbv_jax.executables): a program loaded from
it is not traced, runs the same bits as one compiled anew, and is found only under the
key of what it was made from (this package's code, the config, the shapes)."""

from __future__ import annotations

import jax
import numpy as np
import pytest

from gsnbv_jax import executables, runner, trial
from gsnbv_jax.planners import catalog
from gsnbv_jax.sim import scene

SMALL = dict(voxel_size=0.012, max_iterations=2, ik_iterations=30, ik_restarts=2)


@pytest.fixture
def store(tmp_path, monkeypatch):
    """The store on, in a folder of this test's (the conftest turns it off), with XLA's
    persistent cache off so that every compile here is XLA's own (``compile_fresh``)."""
    monkeypatch.setattr(executables, "directory", lambda: tmp_path / executables.SUBDIR)
    jax.config.update("jax_enable_compilation_cache", False)
    try:
        yield tmp_path / executables.SUBDIR
    finally:
        jax.config.update("jax_enable_compilation_cache", True)


def _study(**static):
    cfg = catalog.preset("quick", planner="gsnbv", **{**SMALL, **static})
    loaded = scene.load_paper_scene(1)
    ctx = trial.make_context(cfg.static, loaded.scene)
    scenes, params = runner.stack([loaded.scene]), runner.stack([cfg.params])
    items = [runner.BatchItem(seed=i, scene=0) for i in range(3)]
    return ctx, scenes, params, items


def _leaves(out):
    return [np.asarray(x) for x in jax.tree.leaves(out[:2])]


def test_a_stored_program_loads_untraced_and_runs_the_same_bits(store, monkeypatch):
    ctx, scenes, params, items = _study()
    fresh = runner.compile_stored(ctx, scenes, params, items, chunk_size=2)
    assert not fresh.loaded and len(list(store.glob("*.pkl"))) == 1
    expected = _leaves(runner.run_trials(ctx, scenes, params, items, compiled=fresh))

    def no_trace(*args, **kwargs):
        raise AssertionError("a stored program was traced again")

    monkeypatch.setattr(runner, "lower_trials", no_trace)
    traced = []
    again = runner.compile_stored(
        ctx, scenes, params, items, chunk_size=2, on_traced=lambda: traced.append(1)
    )
    assert again.loaded and traced == [1] and (again.chunk, again.width) == (2, fresh.width)
    got = _leaves(runner.run_trials(ctx, scenes, params, items, compiled=again))
    assert len(got) == len(expected)
    for a, b in zip(expected, got, strict=True):
        np.testing.assert_array_equal(a, b)


def test_the_key_names_what_fixes_the_programs(store, monkeypatch):
    ctx, scenes, params, items = _study()
    how = runner._lowering(ctx, scenes, items, 2, "slots", runner.STEPS_PER_CALL, 0)
    key = runner.program_key(ctx, params, how)
    assert key == runner.program_key(ctx, params, how)  # no trace, the same every time
    other = _study(max_iterations=3)
    assert runner.program_key(other[0], other[2], how) != key  # another static config
    wider = runner._lowering(ctx, scenes, items, 4, "slots", runner.STEPS_PER_CALL, 0)
    assert runner.program_key(ctx, params, wider) != key  # another slot count
    monkeypatch.setitem(executables._digest, "value", "an edited package")
    assert runner.program_key(ctx, params, how) != key  # any edit of the package's code


def test_code_from_outside_the_package_is_never_stored(store):
    ctx, scenes, params, items = _study()
    how = runner._lowering(ctx, scenes, items, 2, "slots", runner.STEPS_PER_CALL, 0)

    def plan(*args):  # defined here, in a test module: its code is not in the key
        return ctx.planner.plan(*args)

    plugin = ctx.__class__(ctx.plan, ctx.planner._replace(plan=plan), ctx.detector)
    assert runner.program_key(plugin, params, how) is None
    assert executables.in_package([ctx.planner.plan]) and not executables.in_package([plan])


def test_the_store_is_on_where_the_xla_cache_is(tmp_path, monkeypatch):
    monkeypatch.setenv(executables.ENV, "1")
    before = jax.config.jax_compilation_cache_dir
    jax.config.update("jax_compilation_cache_dir", str(tmp_path))
    try:
        assert executables.directory() == tmp_path / executables.SUBDIR
        monkeypatch.delenv(executables.ENV)
        assert executables.directory() == tmp_path / executables.SUBDIR  # a CPU: on
        monkeypatch.setattr(jax, "default_backend", lambda: "gpu")
        assert executables.directory() == tmp_path / executables.SUBDIR  # a GPU: on too
        monkeypatch.undo()
        monkeypatch.setenv(executables.ENV, "0")
        assert executables.directory() is None
        monkeypatch.setenv(executables.ENV, "1")
        jax.config.update("jax_enable_compilation_cache", False)
        assert executables.directory() is None
        jax.config.update("jax_enable_compilation_cache", True)
        store = tmp_path / executables.SUBDIR
        store.mkdir()
        (store / "damaged.pkl").write_bytes(b"not a program")
        assert executables.load("damaged") is None  # a miss: compiled again
    finally:
        jax.config.update("jax_enable_compilation_cache", True)
        jax.config.update("jax_compilation_cache_dir", before)


def test_a_program_from_xla_s_cache_is_not_stored(store, monkeypatch):
    """One loaded from XLA's persistent cache serialises without its machine code on a
    CPU, so it is compiled as usual and not stored."""
    ctx, scenes, params, items = _study()
    from_cache = runner.Compiled(executable=object(), chunk=2, compile_s=0.0, fresh=False)
    monkeypatch.setattr(runner, "lower_trials", lambda *args: ("lowered", 2))
    monkeypatch.setattr(runner, "compile_lowered", lambda *args: from_cache)
    compiled = runner.compile_stored(ctx, scenes, params, items, chunk_size=2)
    assert compiled is from_cache and not list(store.glob("*.pkl"))
