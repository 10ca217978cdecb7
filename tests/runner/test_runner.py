"""The batched runner: batch == one at a time, device count and seeds do not change results."""

from __future__ import annotations

import json
import os
import subprocess
import sys
import textwrap

import jax
import numpy as np
import pytest

from gsnbv_jax import runner, trial
from gsnbv_jax.planners import catalog
from gsnbv_jax.study import records

# DESIGN.md: across batch layouts floats agree within 1e-5 (read as relative for values
# above 1, e.g. an axis error of 25 degrees).
FLOAT_TOL = 1e-5
SMALL = {**dict(max_iterations=2, ik_iterations=30, ik_restarts=4), "scnbvp.pool": 16}
DISCRETE = ("success", "iterations", "failure_reason")


def _rows(result, log, planner, items, names):
    trials = [
        records.trial_row(result, planner, names[it.scene], it.seed, index=i)
        for i, it in enumerate(items)
    ]
    views = [
        r
        for i, it in enumerate(items)
        for r in records.view_rows(log, planner, names[it.scene], it.seed, index=i)
    ]
    return trials, views


def _same(a: list[dict], b: list[dict]):
    assert len(a) == len(b)
    for x, y in zip(a, b, strict=True):
        assert x.keys() == y.keys()
        for k in x:
            if isinstance(x[k], float):
                assert abs(x[k] - y[k]) <= FLOAT_TOL * max(1.0, abs(x[k])), (k, x[k], y[k])
            else:
                assert x[k] == y[k], (k, x[k], y[k])


@pytest.fixture(scope="module")
def setup(paper_scenes):
    cfg = catalog.preset("quick", planner="gsnbv", **SMALL)
    from gsnbv_jax.sim.stack import stacked_scenes

    loaded = (paper_scenes[1], paper_scenes[2])
    scenes = stacked_scenes(loaded)
    ctx = trial.make_context(cfg.static, loaded[0].scene)
    names = [s.name for s in loaded]
    return cfg, ctx, scenes, names


def test_batch_equals_one_at_a_time(setup):
    cfg, ctx, scenes, names = setup
    items = [runner.BatchItem(seed=s, scene=g) for g in (0, 1) for s in (0, 1)]
    params = runner.stack([cfg.params])
    batched = runner.run_trials(ctx, scenes, params, items, chunk_size=4)
    single = runner.run_trials(ctx, scenes, params, items, chunk_size=1)
    t_b, v_b = _rows(*batched[:2], "gsnbv", items, names)
    t_s, v_s = _rows(*single[:2], "gsnbv", items, names)
    _same(t_b, t_s)
    _same(v_b, v_s)
    assert batched[2].chunks == 1 and single[2].chunks == 4
    # Same seed, same layout: identical CSV text.
    again = runner.run_trials(ctx, scenes, params, items, chunk_size=4)
    t_a, v_a = _rows(*again[:2], "gsnbv", items, names)
    assert records.csv_text(t_a, records.TRIAL_FIELDS) == records.csv_text(
        t_b, records.TRIAL_FIELDS
    )
    assert records.csv_text(v_a, records.VIEW_FIELDS) == records.csv_text(v_b, records.VIEW_FIELDS)


@pytest.mark.slow  # CI time: 68 s cold
def test_precompiled_runs_the_same_trials_without_compiling(setup):
    cfg, ctx, scenes, names = setup
    items = [runner.BatchItem(seed=s, scene=g) for g in (0, 1) for s in (0, 1)]
    params = runner.stack([cfg.params])
    compiled = runner.compile_trials(ctx, scenes, params, items, chunk_size=2)
    assert compiled.chunk == 2 and compiled.compile_s > 0
    pre = runner.run_trials(ctx, scenes, params, items, chunk_size=2, compiled=compiled)
    plain = runner.run_trials(ctx, scenes, params, items, chunk_size=2)
    assert pre[2].compile_s == compiled.compile_s and pre[2].chunks == 2
    for a, b in zip(jax.tree.leaves(pre[:2]), jax.tree.leaves(plain[:2]), strict=True):
        np.testing.assert_array_equal(np.asarray(a), np.asarray(b))


@pytest.mark.slow  # CI time: 58 s cold
def test_noise_off_makes_gsnbv_trials_identical(setup):
    cfg, ctx, scenes, names = setup
    items = [runner.BatchItem(seed=s, scene=0) for s in range(3)]
    params = runner.stack([cfg.params.replace(noise_on=0.0)])
    result, log, _ = runner.run_trials(ctx, scenes, params, items, chunk_size=3)
    trials, views = _rows(result, log, "gsnbv", items, names)
    # The no-detection prior is a draw of the trial's key, noise or not (it is the
    # operator's aim, not sensor noise); the first view here detects the fruit, so the
    # prior is unused and only its logged distance differs.
    unused = {"seed", "prior_error_m"}
    assert all(t["view0_state"] == "detected" for t in trials)
    strip = lambda r: {k: v for k, v in r.items() if k not in unused}  # noqa: E731
    assert all(strip(t) == strip(trials[0]) for t in trials)
    per_seed = [[strip(v) for v in views if v["seed"] == s] for s in range(3)]
    assert per_seed[0] == per_seed[1] == per_seed[2]


SCRIPT = textwrap.dedent("""
    import json, sys
    from gsnbv_jax import runner, trial
    from gsnbv_jax.planners import base, catalog
    from gsnbv_jax.sim import scene
    from gsnbv_jax.sim.stack import stacked_scenes
    from gsnbv_jax.study import records
    import jax
    assert jax.local_device_count() == 4, jax.local_device_count()
    cfg = catalog.preset("quick", planner="gsnbv", **json.loads(sys.argv[1]))
    loaded = (scene.load_paper_scene(1), scene.load_paper_scene(2))
    ctx = trial.make_context(cfg.static, loaded[0].scene)
    items = [runner.BatchItem(seed=s, scene=g) for g in (0, 1) for s in (0, 1)]
    result, log, timing = runner.run_trials(ctx, stacked_scenes(loaded),
                                            runner.stack([cfg.params]), items, chunk_size=4)
    rows = [records.trial_row(result, "gsnbv", loaded[it.scene].name, it.seed, index=i)
            for i, it in enumerate(items)]
    print("ROWS" + json.dumps({"rows": rows, "devices": timing.devices}))
""")


# The CI line runs the same check on the default (slots) executor in
# test_continuous_batching.py; this one, the chunked executor's, is `slow`.
@pytest.mark.slow
def test_four_host_devices_give_the_same_trials(setup):
    cfg, ctx, scenes, names = setup
    items = [runner.BatchItem(seed=s, scene=g) for g in (0, 1) for s in (0, 1)]
    result, log, _ = runner.run_trials(ctx, scenes, runner.stack([cfg.params]), items, chunk_size=4)
    here, _ = _rows(result, log, "gsnbv", items, names)
    env = dict(
        os.environ, XLA_FLAGS="--xla_force_host_platform_device_count=4", JAX_PLATFORMS="cpu"
    )
    out = subprocess.run(
        [sys.executable, "-c", SCRIPT, json.dumps(SMALL)],
        env=env,
        capture_output=True,
        text=True,
        timeout=900,
    )
    assert out.returncode == 0, out.stderr[-2000:]
    payload = json.loads(out.stdout.split("ROWS", 1)[1])
    assert payload["devices"] == 4
    _same(here, payload["rows"])
    # The known outcome, so the comparison is not of two broken runs: the initial view is
    # not pickable (SPEC §1) and GS-NBV picks after one planning iteration in each trial.
    outcome = [
        (r["scene"], r["seed"], r["success"], r["iterations"], r["failure_reason"]) for r in here
    ]
    assert outcome == [(names[g], s, True, 1, "") for g in (0, 1) for s in (0, 1)]


DIST_SCRIPT = textwrap.dedent("""
    import json, sys, time
    from gsnbv_jax import runner
    runner.init_distributed(sys.argv[2], 2, int(sys.argv[3]))
    from gsnbv_jax import trial
    from gsnbv_jax.planners import base, catalog
    from gsnbv_jax.sim import scene
    from gsnbv_jax.sim.stack import stacked_scenes
    from gsnbv_jax.study import records
    import jax
    cfg = catalog.preset("quick", planner="gsnbv", **json.loads(sys.argv[1]))
    loaded = (scene.load_paper_scene(1), scene.load_paper_scene(2))
    ctx = trial.make_context(cfg.static, loaded[0].scene)
    items = [runner.BatchItem(seed=s, scene=g) for g in (0, 1) for s in (0, 1, 2)]
    time.sleep(float(sys.argv[4]))
    result, log, timing = runner.run_trials(ctx, stacked_scenes(loaded),
                                            runner.stack([cfg.params]), items, chunk_size=1)
    rows = [records.trial_row(result, "gsnbv", loaded[it.scene].name, it.seed, index=i)
            for i, it in enumerate(items)]
    print("ROWS" + json.dumps({"rows": rows, "process": jax.process_index()}))
""")


@pytest.mark.slow  # 140 s on 2 cores; test_continuous_batching.py runs the slots executor's
def test_two_processes_joined_by_jax_distributed_give_the_same_trials(setup):
    import socket

    cfg, ctx, scenes, names = setup
    items = [runner.BatchItem(seed=s, scene=g) for g in (0, 1) for s in (0, 1, 2)]
    result, log, _ = runner.run_trials(ctx, scenes, runner.stack([cfg.params]), items, chunk_size=1)
    here, _ = _rows(result, log, "gsnbv", items, names)
    with socket.socket() as sock:  # a free localhost port for the coordinator
        sock.bind(("127.0.0.1", 0))
        port = sock.getsockname()[1]
    env = dict(os.environ, JAX_PLATFORMS="cpu")
    # Process 1 starts its share 40 s late, as on a loaded machine: the all-gather's
    # CPU context alone would give up after 30 s (seen on 2 busy cores).
    delay = {0: 0, 1: 40}
    procs = [
        subprocess.Popen(
            [
                sys.executable,
                "-c",
                DIST_SCRIPT,
                json.dumps(SMALL),
                f"127.0.0.1:{port}",
                str(pid),
                str(delay[pid]),
            ],
            env=env,
            stdout=subprocess.PIPE,
            stderr=subprocess.PIPE,
            text=True,
        )
        for pid in (0, 1)
    ]
    outputs = [p.communicate(timeout=900) for p in procs]
    for p, (_, err) in zip(procs, outputs, strict=True):
        assert p.returncode == 0, err[-2000:]
    for out, _ in outputs:
        _same(here, json.loads(out.split("ROWS", 1)[1])["rows"])


def test_keys_are_drawn_per_scene_and_seed(paper_scenes):
    """trial_key folds the scene's stream (its file's sha256) into key(seed): the same for
    every planner and batch layout, different across scenes, and what the runner uses."""
    from gsnbv_jax.sim import scene as scene_mod

    s1, s2 = paper_scenes[1].stream, paper_scenes[2].stream
    assert s1 != s2
    text = scene_mod.paper_scene_path(1).read_text()
    assert scene_mod.load_scene_xml(text, "copy").stream == s1  # the bytes decide, not the path

    def data(seed, stream):
        return np.asarray(jax.random.key_data(trial.trial_key(seed, stream)))

    assert np.array_equal(data(4, s1), data(4, s1))
    assert not np.array_equal(data(4, s1), data(4, s2))
    assert not np.array_equal(data(4, s1), data(5, s1))
    from gsnbv_jax.sim.stack import stacked_scenes

    stacked = stacked_scenes([paper_scenes[1], paper_scenes[2]])
    params = runner.stack([catalog.default_params()])
    items = [runner.BatchItem(4, 0, 0, s1), runner.BatchItem(4, 1, 0, s2)]
    keys = runner._chunk_args(stacked, params, items, np.arange(2), 2)[0]
    got = np.asarray(jax.random.key_data(keys))
    np.testing.assert_array_equal(got, np.stack([data(4, s1), data(4, s2)]))


def test_memory_budget_comes_from_the_measured_figure():
    """The paper preset is budgeted MEMORY_MARGIN x the measured bytes a trial; another
    preset is scaled by the work-size model; the manifest says both and the run's peak."""
    from gsnbv_jax.study import driver

    paper, quick = catalog.preset("paper").static, catalog.preset("quick").static
    measured = runner.MEASURED_BYTES_PER_TRIAL * runner.MEMORY_MARGIN
    assert runner.bytes_per_trial(paper) == pytest.approx(measured)
    assert runner.bytes_per_trial(quick) < runner.bytes_per_trial(paper) / 4
    memory = driver.memory_of(paper, {"g": {"chunk_size": 96}}, [{"device_peak_bytes": [9.6e9]}])
    assert memory["peak_bytes_per_trial"] == pytest.approx(1e8)
    assert driver.memory_of(paper, {}, [])["peak_bytes_per_trial"] is None
    sessions = [{"git_commit": "abc"}, {"git_commit": "def"}, {}]
    assert driver.run_commit(sessions) == {"git_commit": "abc"}
    assert driver.run_commit([{}]) == {}
