"""Progress that is true on a cold cache (issue 25, item 6): what a run says and when.

Compiles are stubbed (a compile is a minute on a CPU): the order of a run's messages,
Ctrl-C during a compile, Table II's programs shared and compiled beside the trials',
the compile cache's state in a word, and ``gsnbv scene``'s ring oracle on request.
"""

from __future__ import annotations

import os
import pathlib
import signal
import subprocess
import sys
import time

import jax
import pytest

from gsnbv_jax import cli, trial
from gsnbv_jax.curation import scene_stats
from gsnbv_jax.planners import catalog
from gsnbv_jax.study import compile_cache, driver, estimate, timing, workers
from gsnbv_jax.study import spec as spec_mod

ROOT = pathlib.Path(__file__).resolve().parents[2]


class Recorder(driver.Status):
    def __init__(self):
        self.events = []

    def compiling(self, what, total, done=0):
        self.events.append(("compiling", what))

    def compiled(self, key):
        self.events.append(("compiled", key))

    def phase(self, message):
        self.events.append(("phase", message))

    def __call__(self, n, total, label):  # the trials' progress
        self.events.append(("trials", n))


class FakeStages:
    """Stands in for timing.StageSet: two programs, timed by appending an event."""

    def __init__(self, planners, scene_, events):
        self.planners, self.events = planners, events

    def jobs(self):
        return {("first", "k"): lambda: ("p", 1.0), ("gsnbv", "planning_step"): lambda: ("q", 1.0)}

    def time(self, compiled):
        self.events.append(("timed", sorted(compiled)))
        return {
            label: {"planning_step": {"compile_s": 1.0, "run_s": 0.1}} for label in self.planners
        }


def test_a_run_says_compiling_then_counts_trials_then_times_the_stages(monkeypatch, tmp_path):
    # Table II's micro-benchmarks sat inside the study bar, compiling at each planner
    # boundary with a wrong ETA; now they are timed after the last trial.
    study, _ = spec_mod.study_spec(
        ["gsnbv", "gnbv"], spec_mod.SceneSpec(groups=(1,)), 1, "quick", True
    )
    scenes = driver.load_scenes(study, tmp_path, print)
    todo = driver.items_of(study, len(scenes))
    rec = Recorder()

    def run_group(spec, scenes_, stacked, group, *args):
        rec(0, len(todo), group.label)
        rec(1, len(todo), group.label)
        return {"label": group.label, "planner": group.planner}

    def trial_job(group, scenes_, chunk, traced):
        def job():
            traced.set()
            return f"compiled {group.label}"

        return job

    monkeypatch.setattr(driver, "_trial_job", trial_job)
    monkeypatch.setattr(driver, "_run_group", run_group)
    monkeypatch.setattr(driver, "_finish_session", lambda *a: None)
    monkeypatch.setattr(timing, "StageSet", lambda p, s: FakeStages(p, s, rec.events))
    driver._run_todo(study, scenes, todo, tmp_path, 0, True, len(todo), rec, rec)
    kinds = [e[0] for e in rec.events]
    assert kinds[0] == "compiling" and "gsnbv, gnbv for 2 trials" in rec.events[0][1]
    first_trial = kinds.index("trials")
    assert kinds[1:first_trial].count("compiled") >= 2  # both planners' programs first
    last_trial = len(kinds) - 1 - kinds[::-1].index("trials")
    table2 = rec.events[last_trial + 1 :]
    assert table2[0] == ("compiling", "compiling Table II's stage programs")
    assert [e for e in table2 if e[0] == "phase"][0][1].startswith("timing Table II's stages")
    assert table2[-1][0] == "timed"


SLOW_COMPILE = """
import sys, time
from gsnbv_jax import cli
from gsnbv_jax.study import driver

def slow(group, scenes, chunk, traced=None):
    return lambda: time.sleep(600)  # a compile that never ends in time, the GIL released

driver._trial_job = slow
cli.main(sys.argv[1:])
"""


def test_ctrl_c_during_a_compile_acts_within_seconds(tmp_path):
    # Ctrl-C took about 50 s to act, waiting out the compile in flight.
    out = tmp_path / "out"
    argv = ["bench", "--quick", "--planners", "gsnbv", "--groups", "1", "--trials", "1"]
    argv += ["--no-stages", "--no-figures", "--out", str(out)]
    proc = subprocess.Popen(
        [sys.executable, "-c", SLOW_COMPILE, *argv],
        cwd=ROOT,
        env={**os.environ, "JAX_PLATFORMS": "cpu"},
        stdout=subprocess.PIPE,
        stderr=subprocess.PIPE,
        text=True,
        # A background job inherits SIGINT ignored (POSIX): restore it (test_bad_input).
        preexec_fn=lambda: signal.signal(signal.SIGINT, signal.SIG_DFL),
    )
    line = proc.stdout.readline()  # "compiling gsnbv for 1 trials ..."
    assert line.startswith("compiling gsnbv"), line
    time.sleep(1.0)  # inside the stubbed compile
    sent = time.monotonic()
    proc.send_signal(signal.SIGINT)
    _, err = proc.communicate(timeout=60)
    took = time.monotonic() - sent
    assert proc.returncode == 130, err[-2000:]
    assert "interrupted" in err and "Traceback" not in err, err[-2000:]
    assert took < 5, f"Ctrl-C took {took:.1f} s"
    assert (out / "state.json").is_file()  # the folder stays the run's, to resume


def test_the_pool_hands_back_results_and_raises_a_jobs_error():
    pool = workers.Pool(2)
    pool.submit({"a": lambda: 1, "b": lambda: 2})
    assert pool.wait(["b", "a"]) == {"b": 2, "a": 1}
    pool.submit({"c": lambda: 1 / 0})
    with pytest.raises(ZeroDivisionError):
        pool.wait(["c"])
    assert not workers.abandoned()


def test_table2_programs_share_the_first_view_where_shapes_and_knobs_agree(paper_scenes):
    loaded = paper_scenes[1]
    planners = {}
    for name in ("gsnbv", "scnbvp", "gnbv"):
        cfg = catalog.preset("quick", planner=name)
        planners[name] = (trial.make_context(cfg.static, loaded.scene), cfg.params)
    stage_set = timing.StageSet(planners, loaded.scene)  # traces, compiles nothing
    firsts = [k for k in stage_set.jobs() if k[0] == "first"]
    # GS-NBV and SC-NBVP see the same first view; GNBV's own knobs (fruit_update_gain,
    # semantic_kappa) change its map, so it keeps its own.
    assert len(firsts) == 2
    assert stage_set.planners["gsnbv"].first == stage_set.planners["scnbvp"].first
    gnbv = {k[1] for k in stage_set.jobs() if k[0] == "gnbv"}
    assert gnbv == {"start", "one_evaluation", "selection", "planning_step"}  # "all" = "one"


def test_a_groups_streams_add_up_to_one_record():
    # On a CPU a group's trials run in one stream a core (item k in stream k mod S), each
    # with the same slots and programs; the record adds the counts and keeps the rest.
    a = {"compile_s": 9.0, "run_s": 5.0, "chunks": 3, "chunk_size": 1, "trials": 3,
         "busy_slot_steps": 6, "offered_slot_steps": 8, "occupancy": 0.75}  # fmt: skip
    b = {**a, "run_s": 4.0, "chunks": 2, "trials": 2, "busy_slot_steps": 4}
    merged = driver._merged([a, b], run_s=5.5)
    assert merged["trials"] == 5 and merged["chunks"] == 5 and merged["chunk_size"] == 1
    assert merged["run_s"] == 5.5 and merged["compile_s"] == 9.0
    assert merged["occupancy"] == 10 / 16
    assert 1 <= driver.trial_streams() <= 4


@pytest.mark.parametrize(
    "stats, word",
    [
        ({"enabled": False, "hits": 0, "misses": 0}, "off"),
        ({"enabled": True, "hits": 0, "misses": 9}, "cold"),
        ({"enabled": True, "hits": 9, "misses": 0}, "warm"),
        ({"enabled": True, "hits": 3, "misses": 2}, "partly warm"),
        ({"enabled": True, "hits": 0, "misses": 0}, "unused"),
    ],
)
def test_the_manifest_says_cold_or_warm_in_a_word(stats, word):
    assert compile_cache.state_of(stats) == word
    assert driver.cache_state({"compile_cache": stats}) == word  # an older session
    assert driver.cache_state({"compile_cache_state": "warm", "compile_cache": stats}) == "warm"


def test_the_oracle_estimate_comes_from_the_last_oracle_here(monkeypatch, tmp_path):
    monkeypatch.setenv("JAX_COMPILATION_CACHE_DIR", str(tmp_path))
    assert "no earlier oracle" in estimate.oracle_estimate("quick", 300)
    if jax.default_backend() == "cpu":
        assert "13 min" in estimate.oracle_estimate("paper", 440)  # the measured figure
    estimate.record_oracle("quick", 200, 100.0)
    assert estimate.oracle_estimate("quick", 300).startswith("about 2.5 min (0.50 s a view")


@pytest.mark.parametrize(
    "argv, oracle_on",
    [([], False), (["--oracle"], True), (["--quick"], True), (["--quick", "--no-oracle"], False)],
)
def test_gsnbv_scene_runs_the_ring_oracle_only_at_quick_or_asked(
    argv, oracle_on, monkeypatch, tmp_path, capsys
):
    # At paper fidelity the 440-view oracle took over 13 minutes on the CPU, unasked.
    monkeypatch.setenv("JAX_COMPILATION_CACHE_DIR", str(tmp_path / "cache"))
    seen = {}

    def record(loaded, path, out_dir, preset, command, oracle_on, on_reachable, progress, ring):
        seen["oracle"], seen["ring"] = oracle_on, ring
        if oracle_on:
            on_reachable(16)
            progress(16)
        return {"scene": loaded.name, "oracle": oracle_on}

    monkeypatch.setattr(scene_stats, "write_scene_record", record)
    monkeypatch.setattr(cli.scene_figures, "write_scene_figures", lambda out: [])
    monkeypatch.setattr(cli.html, "write_index", lambda out: "index.html")
    cli.main(["scene", *argv, "--out", str(tmp_path / "o")])
    said = capsys.readouterr().out
    assert seen["oracle"] is oracle_on
    assert seen["ring"] == (0.21, 440)  # the true picking ring, whatever the preset
    if oracle_on:
        assert "ring oracle: 16 reachable views to render and score" in said
    else:
        assert "the ring oracle is off (440 ring views" in said and "--oracle" in said
