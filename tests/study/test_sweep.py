"""Sweeps: file checks, expansion, one compile per static group, kill-and-resume."""

from __future__ import annotations

import logging
import os
import pathlib
import signal
import subprocess
import sys
import time

import numpy as np
import pytest

from gsnbv_jax.study import driver, estimate, folder, metrics, records, tables
from gsnbv_jax.study import spec as sweep_spec
from gsnbv_jax.study.spec import SweepFileError
from gsnbv_jax.viz import sweep as sweep_figures

ROOT = pathlib.Path(__file__).resolve().parents[2]

# A sweep small enough for CI: one view and one planning step per trial.
TINY = """
name = "tiny"
planners = ["gsnbv"]
preset = "paper"
trials = 2
[scenes]
groups = [1]
[static]
max_iterations = 1
[params]
gsnbv.ring_radius = { range = { start = 0.14, stop = 0.28, num = 8 } }
"""


def _parse(text: str) -> sweep_spec.SweepSpec:
    return sweep_spec.parse(text, "test.toml", preset_override="quick")


@pytest.mark.parametrize(
    "text, key",
    [
        (
            "planners = ['gsnbv']\n[params]\ngsnbv.ring_radius = { values = [0.2] }\nbogus = 1\n",
            "params.bogus: unknown parameter",
        ),
        (
            "[params]\ngsnbv.ring_radius = { values = [0.2, 9.0] }\n",
            "params.gsnbv.ring_radius.values[1]: must be in [0.05, 0.6]",
        ),
        ("[params]\nimage_size = { values = [320] }\n", "params.image_size: is a static"),
        (
            "[static]\ngsnbv.ring_radius = { values = [0.2] }\n",
            "static.gsnbv.ring_radius: is a traced",
        ),
        (
            "[params]\nring_radius = { values = [0.2] }\n",
            "params.ring_radius: renamed; use gsnbv.ring_radius",
        ),
        (
            "[params]\ngnbv_learning_rate = 0.1\n",
            "params.gnbv_learning_rate: renamed; use gnbv.learning_rate",
        ),
        (
            "[params]\nscnbvp_lambda = 0.1\n",
            "params.scnbvp_lambda: renamed; use scnbvp.motion_lambda",
        ),
        (
            "[params]\nmotion_lambda = 0.1\n",
            "params.motion_lambda: renamed; use gsnbv.motion_lambda",
        ),
        ("[params]\nrrt_step = 0.1\n", "params.rrt_step: renamed; use scnbvp.rrt_step"),
        ("[params]\ngsnbv.bogus = { values = [0.2] }\n", "params.gsnbv.bogus: unknown parameter"),
        (
            "[params]\nnope.ring_radius = { values = [0.2] }\n",
            "params.nope.ring_radius: unknown parameter",
        ),
        (
            "[params]\ngsnbv.ring_radius = { values = [] }\n",
            "params.gsnbv.ring_radius.values: must be a non-empty list",
        ),
        ("[params]\ngsnbv.ring_radius = { values = [0.2\n", "not valid TOML"),
        ("[params]\n", "params: no parameter to vary"),
        (
            "planners = ['nbv']\n[params]\ngsnbv.ring_radius = { values = [0.2] }\n",
            "planners: must be a non-empty list of gnbv, gsnbv, scnbvp",
        ),
        ("[params]\ngsnbv.ring_radius = { uniform = [0.1, 0.2] }\n", "is for random search"),
        (
            "[search]\nkind = 'random'\n[params]\ngsnbv.ring_radius = { uniform = [0.1, 0.2] }\n",
            "search.count: must be an integer",
        ),
        (
            "[static]\nimage_size = { values = [100] }\n[params]\ngsnbv.ring_radius = 0.2\n",
            "static.image_size.values[0]: image_size must be an integer >= 320",
        ),
        (
            "[static]\ngsnbv.samples_per_iteration = 4\n[params]\n"
            "gsnbv.active_samples = { values = [3, 6] }\n",
            "gsnbv.active_samples must be 0 (all) or in [2, samples_per_iteration=4]",
        ),
        (
            "[params]\nroi_size = { values = [0.2] }\n",
            "params.roi_size.values[0]: must be a list of 3",
        ),
        (
            "trials = 0\n[params]\ngsnbv.ring_radius = { values = [0.2] }\n",
            "trials: must be an integer",
        ),
        (
            "[scenes]\ngroups = [3]\n[params]\ngsnbv.ring_radius = { values = [0.2] }\n",
            "scenes.groups",
        ),
    ],
)
def test_bad_sweep_files_name_the_key(text, key):
    with pytest.raises(SweepFileError) as err:
        _parse(text)
    assert key in str(err.value)


def test_grid_random_and_static_grouping():
    spec = _parse(
        "planners = ['gsnbv', 'gnbv']\n[static]\nmax_iterations = { values = [1, 2] }\n"
        "[params]\ngsnbv.ring_radius = { range = { start = 0.1, stop = 0.3, num = 3 } }\n"
    )
    assert len(spec.points) == 2 * 3 * 2  # static x traced x planners
    # Axes in file order ([params] then [static]), the last varying fastest, then planners.
    assert [p.traced_values["gsnbv.ring_radius"] for p in spec.points[:5]] == pytest.approx(
        [0.1, 0.1, 0.1, 0.1, 0.2]
    )
    assert [p.static_values["max_iterations"] for p in spec.points[:4]] == [1, 1, 2, 2]
    groups = {spec.group_key(p) for p in spec.points}
    assert len(groups) == 4  # planner x max_iterations
    assert spec.static_for(spec.points[0]).image_size == 320  # --quick overrode the preset
    assert float(spec.params_for(spec.points[1]).semantic_kappa) == 1.0  # GNBV's own default

    text = (  # GNBV's knob in a run with GNBV (a sweep may vary only its planners' knobs)
        "planners = ['gsnbv', 'gnbv']\n"
        "[search]\nkind = 'random'\ncount = 50\nseed = 3\n[params]\n"
        "gnbv.learning_rate = { log_uniform = [0.001, 0.1] }\n"
        "occlusion_offset = { uniform = [0.02, 0.1] }\n"
        "pick_threshold = { choice = [0.85, 0.9] }\n"
    )
    a, b = _parse(text), _parse(text)
    assert a.points == b.points  # seeded
    lr = np.array([p.traced_values["gnbv.learning_rate"] for p in a.points])
    assert lr.min() >= 0.001 and lr.max() <= 0.1 and np.median(lr) < 0.03  # log-spaced
    assert {p.traced_values["pick_threshold"] for p in a.points} == {0.85, 0.9}


class _CompileLog(logging.Handler):
    """Counts compilations of a group's trial program (jax_log_compiles): the slots
    executor's ``advance``, or the chunks executor's ``batched_trials``."""

    def __init__(self):
        super().__init__()
        self.count = 0

    def emit(self, record):
        if record.getMessage().startswith(
            ("Compiling jit(advance)", "Compiling jit(batched_trials)")
        ):
            self.count += 1


def _run(spec, text, out, **kw):
    import jax

    handler = _CompileLog()
    logger = logging.getLogger("jax")
    logger.addHandler(handler)
    # Set for every thread (jax.log_compiles() is the calling thread's): the groups are
    # traced and compiled in pool threads.
    before = jax.config.jax_log_compiles
    jax.config.update("jax_log_compiles", True)
    try:
        outcome = driver.run(spec, text, out, "test", log=lambda s: None, **kw)
    finally:
        jax.config.update("jax_log_compiles", before)
        logger.removeHandler(handler)
    return outcome, handler.count


@pytest.fixture(scope="module")
def reference(tmp_path_factory):
    """The tiny sweep run uninterrupted, in process."""
    out = tmp_path_factory.mktemp("sweep") / "ref"
    spec = _parse(TINY)
    outcome, compiles = _run(spec, TINY, out)
    sweep_figures.write_sweep_figures(spec, out)  # as `gsnbv sweep` does after the run
    return out, outcome, compiles


def test_eight_traced_values_compile_once(reference):
    out, outcome, compiles = reference
    assert compiles == 1
    assert outcome["manifest"]["compiles"] == 1 and outcome["ran"] == 16
    rows = records.read_csv(out / "trials.csv")
    assert [int(r["item"]) for r in rows] == list(range(16))
    assert len({r["gsnbv.ring_radius"] for r in rows}) == 8
    points = records.read_csv(out / "points.csv")
    assert len(points) == 8 * 2  # each point over "all" and its one scene
    for name in ("manifest.json", "summary.md", "fig_gsnbv.ring_radius.png", "sweep.toml"):
        assert (out / name).is_file(), name
    summary = (out / "summary.md").read_text()
    assert "| gsnbv.ring_radius (m) |" in summary  # swept values with their unit
    again, compiles = _run(_parse(TINY), TINY, out)
    assert again["ran"] == 0 and compiles == 0  # nothing left to do


@pytest.mark.slow  # CI time: 109 s cold; test_eight_traced_values_compile_once stays
def test_static_values_compile_once_each(reference, tmp_path):
    # Two values of a static field: two groups, one compile each. (On the CPU both
    # values mean 32-row render chunks, so the second is a persistent-cache hit.)
    text = (
        TINY.replace("[params]", "render_rows_per_chunk = { values = [0, 32] }\n[params]")
        .replace("num = 8", "num = 2")
        .replace("trials = 2", "trials = 1")
    )
    outcome, compiles = _run(_parse(text), text, tmp_path / "static")
    assert compiles == 2 and outcome["manifest"]["static_groups"] == 2
    assert outcome["manifest"]["trials"] == 2 * 2


def test_changed_file_is_refused_unless_forced(reference, tmp_path):
    out, _, _ = reference
    changed = TINY.replace("trials = 2", "trials = 3")
    with pytest.raises(folder.FolderStateError, match="different sweep definition"):
        folder.prepare_folder(_parse(changed), changed, "sweep.toml", out, force=False)
    with pytest.raises(folder.FolderStateError, match="different preset"):
        folder.prepare_folder(sweep_spec.parse(TINY, "t"), TINY, "sweep.toml", out, force=False)
    copy = tmp_path / "copy"
    copy.mkdir()
    (copy / "notes.txt").write_text("mine")
    with pytest.raises(folder.FolderStateError, match="not empty"):
        folder.prepare_folder(_parse(TINY), TINY, "sweep.toml", copy, force=False)
    assert (copy / "notes.txt").read_text() == "mine"  # nothing already written is lost


def _trial_parts(parts: pathlib.Path) -> list[pathlib.Path]:
    return [p for p in parts.glob("*.csv") if not p.name.endswith(folder.VIEW_PART_SUFFIX)]


@pytest.mark.slow  # CI time: 68 s cold; the Ctrl-C resume of test_bad_input.py stays
def test_killed_sweep_resumes_row_for_row(reference, tmp_path):
    ref_out, _, _ = reference
    sweep_file = tmp_path / "tiny.toml"
    sweep_file.write_text(TINY)
    out = tmp_path / "killed"
    cmd = [
        sys.executable,
        "-m",
        "gsnbv_jax",
        "sweep",
        str(sweep_file),
        "--quick",
        "--out",
        str(out),
    ]
    env = {**os.environ, "JAX_PLATFORMS": "cpu"}
    proc = subprocess.Popen(
        cmd,
        cwd=ROOT,
        env=env,
        stdout=subprocess.DEVNULL,
        stderr=subprocess.DEVNULL,
        start_new_session=True,
    )
    parts = out / folder.PARTS
    deadline = time.monotonic() + 300
    while time.monotonic() < deadline and proc.poll() is None:
        if parts.is_dir() and len(_trial_parts(parts)) >= 2:
            break
        time.sleep(0.02)
    os.killpg(proc.pid, signal.SIGKILL)
    proc.wait()
    written = len(_trial_parts(parts))
    assert 2 <= written < 16 and not (out / "trials.csv").exists(), "not killed mid-way"
    done = subprocess.run(cmd, cwd=ROOT, env=env, capture_output=True, text=True, timeout=600)
    assert done.returncode == 0, done.stderr[-2000:]
    resumed = records.read_csv(out / "trials.csv")
    expected = records.read_csv(ref_out / "trials.csv")
    assert resumed == expected
    sessions = (out / folder.SESSIONS_FILE).read_text()
    assert f'"trials": {16 - written}' in sessions  # the second run ran only what was left


def test_bad_file_on_the_command_line_is_one_line_before_any_write(tmp_path):
    bad = tmp_path / "bad.toml"
    bad.write_text("[params]\ngsnbv.ring_radius = { values = [0.2, 9.0] }\n")
    out = tmp_path / "never"
    proc = subprocess.run(
        [sys.executable, "-m", "gsnbv_jax", "sweep", str(bad), "--out", str(out)],
        cwd=ROOT,
        capture_output=True,
        text=True,
        timeout=120,
    )
    assert proc.returncode == 2
    lines = proc.stderr.strip().splitlines()
    assert (
        len(lines) == 1 and "params.gsnbv.ring_radius.values[1]: must be in [0.05, 0.6]" in lines[0]
    )
    assert not out.exists()


def test_regret_against_the_oracle_view():
    row = {"iterations": "3", "final_s_pick": "0.8", "oracle_s_pick": "0.95", "success": "true"}
    got = metrics.derive_regret(row)
    assert got["regret_s_pick"] == pytest.approx(0.15) and got["extra_iterations"] == 2
    # Pickable at the first view: no move was needed, so none is extra.
    assert metrics.derive_regret({**row, "iterations": "0"})["extra_iterations"] == 0
    assert metrics.derive_regret({**row, "oracle_s_pick": ""})["regret_s_pick"] == ""


def test_summary_hides_the_other_planners_knobs():
    assert tables.uses("gnbv", "gnbv.beta") and not tables.uses("scnbvp", "gnbv.beta")
    assert not tables.uses("gnbv", "scnbvp.rrt_step") and tables.uses("gsnbv", "gsnbv.ring_radius")
    assert not tables.uses("gnbv", "gsnbv.ring_radius") and tables.uses("gnbv", "noise_on")
    # Static fields: ownership declared in their metadata.
    assert not tables.uses("gsnbv", "scnbvp.pool") and tables.uses("scnbvp", "scnbvp.rrt_nodes")
    assert tables.uses("gnbv", "image_size")
    assert not tables.uses("gnbv", "gsnbv.samples_per_iteration")
    assert sweep_spec.owner_of("gsnbv.ring_radius") == "gsnbv"
    assert sweep_spec.owner_of("gnbv.ray_stride") == "gnbv" and sweep_spec.owner_of("near") is None


def test_dotted_keys_as_tables_and_quoted_keys():
    # TOML reads gsnbv.x = ... as a nested table; [params.gsnbv] and "gsnbv.x" say the same.
    texts = [
        "[params]\ngsnbv.ring_radius = { values = [0.2, 0.3] }\ngsnbv.rear_arc_deg = 80.0\n",
        "[params.gsnbv]\nring_radius = { values = [0.2, 0.3] }\nrear_arc_deg = 80.0\n",
        '[params]\n"gsnbv.ring_radius" = { values = [0.2, 0.3] }\n"gsnbv.rear_arc_deg" = 80.0\n',
    ]
    specs = [_parse(t) for t in texts]
    for spec in specs:
        assert [a.name for a in spec.axes] == ["gsnbv.ring_radius"]
        assert spec.fixed_params == {"gsnbv.rear_arc_deg": 80.0}
        params = spec.params_for(spec.points[1])
        assert float(params.gsnbv.ring_radius) == pytest.approx(0.3)
        assert float(params.gsnbv.rear_arc_deg) == pytest.approx(80.0)


def test_shipped_sweep_files_parse():
    for path in sorted((ROOT / "sweeps").glob("*.toml")):
        sweep_spec.load(path, preset_override="quick")


def test_dry_run_counts_estimates_and_writes_nothing(reference, tmp_path, monkeypatch):
    out, _, _ = reference
    spec = _parse(TINY)
    fresh = tmp_path / "fresh"
    plan = estimate.plan(spec, fresh)
    assert (plan.trials, plan.compiles, plan.done) == (16, 1, 0)
    # The reference run recorded its compile and per-trial run time for this device.
    assert plan.compile_s is not None and plan.compile_s > 0 and plan.run_s > 0
    assert estimate.plan(spec, out).done == 16 and estimate.plan(spec, out).run_s == 0
    lines = estimate.describe(spec, fresh)
    assert lines[0].startswith("sweep tiny: preset quick, 8 points x 1 scenes x 2 seeds")
    assert len([line for line in lines if line.startswith("      ")]) == 8  # a row a point
    assert any(line.startswith("estimate on ") for line in lines)
    monkeypatch.setenv("JAX_COMPILATION_CACHE_DIR", str(tmp_path / "empty"))  # no rates
    unknown = estimate.plan(spec, fresh)
    assert unknown.compile_s is None and unknown.missing == ("gsnbv",)
    assert any(line.startswith("no estimate: ") for line in estimate.describe(spec, fresh))
    assert not fresh.exists()


def test_dry_run_on_the_command_line_writes_nothing(tmp_path):
    sweep_file = tmp_path / "tiny.toml"
    sweep_file.write_text(TINY)
    out = tmp_path / "never"
    proc = subprocess.run(
        [
            sys.executable,
            "-m",
            "gsnbv_jax",
            "sweep",
            str(sweep_file),
            "--dry-run",
            "--out",
            str(out),
        ],
        cwd=ROOT,
        capture_output=True,
        text=True,
        timeout=120,
    )
    assert proc.returncode == 0, proc.stderr[-2000:]
    assert "= 16 trials, 1 compile" in proc.stdout and "nothing was run or written" in proc.stdout
    assert not out.exists()


def test_a_sweep_on_a_suite_track_takes_its_scenes_and_prior():
    """[scenes] suite/track/count (sweeps/detector.toml): the track's scenes in manifest
    order, their strata and oracle, and the suite's [prior] knobs as fixed values."""
    path = ROOT / "sweeps" / "detector.toml"
    full = sweep_spec.parse(path.read_text(), str(path))
    assert full.scenes.suite == "hard-v2" and len(full.scenes.files) == 150
    assert set(full.scenes.tracks) == {"discoverable"}
    assert full.scenes.oracle_preset == "paper" and len(full.points) == 36
    assert full.fixed_params["prior_aim_error_deg"] == 0.0
    small = ROOT / "sweeps" / "detector-cpu.toml"
    sub = sweep_spec.parse(small.read_text(), str(small))
    assert sub.scenes.files == full.scenes.files[:6] and sub.scenes.oracle_preset == "quick"
    bad = path.read_text().replace('track = "discoverable"', 'track = "nope"')
    with pytest.raises(SweepFileError, match="track"):
        sweep_spec.parse(bad, str(path))


def test_ranking_at_each_setting_of_a_shared_knob():
    """Two settings of a knob both planners read: GS-NBV wins every scene x seed cell at the
    first, the two tie cell by cell at the second. Ahead / tie by hand; a planner-owned
    knob gives no section (its points do not pair across planners)."""
    spec = _parse(
        'planners = ["gsnbv", "scnbvp"]\n[scenes]\ngroups = [1]\n'
        "[params]\nnoise_on = { values = [0.0, 1.0] }\n"
    )
    point = {(p.planner, dict(p.values)["noise_on"]): p.index for p in spec.points}
    rows = []
    for noise, wins in ((0.0, {"gsnbv": True, "scnbvp": False}), (1.0, None)):
        for scene in ("a", "b", "c", "d"):
            for seed in (0, 1):
                for planner in ("gsnbv", "scnbvp"):
                    hit = wins[planner] if wins else (seed == 0)
                    rows.append(
                        {
                            "point": point[(planner, noise)],
                            "planner": planner,
                            "scene": scene,
                            "seed": seed,
                            "success": "true" if hit else "false",
                            "believed_success": "true" if hit else "false",
                            "failure_reason": "" if hit else "max_iterations",
                            "iterations": 1,
                            "pos_err_m": 0.01,
                            "axis_err_deg": 5.0,
                            "final_unoccluded": 0.5,
                        }
                    )
    text = tables.ranking_by_setting(spec, rows)
    lines = {line.split(" | ")[0]: line for line in text.splitlines() if line.startswith("| ")}
    assert "GS-NBV 100 %, SC-NBVP 0 %" in lines["| 0"] and "+100.0" in lines["| 0"]
    assert lines["| 0"].endswith("ahead |") and lines["| 1"].endswith("+0.0 to +0.0) tie |")
    assert "GS-NBV − SC-NBVP: ahead at 1, behind at 0, not separated at 1." in text
    owned = _parse(
        'planners = ["gsnbv", "scnbvp"]\n[params]\ngsnbv.ring_radius = { values = [0.2, 0.3] }\n'
    )
    assert tables.ranking_by_setting(owned, rows) == ""
