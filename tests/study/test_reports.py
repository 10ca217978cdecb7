"""Reports read files only: ``gsnbv report`` redraws a run or scene folder with our
kernels made unavailable, and makes the same PNG files ``gsnbv run`` / ``scene`` made."""

from __future__ import annotations

import contextlib
import io
import json

import mujoco
import numpy as np
import pytest
from PIL import Image

from gsnbv_jax import cli, trial
from gsnbv_jax.curation import oracle, scene_stats
from gsnbv_jax.perception import scores
from gsnbv_jax.sim import render
from gsnbv_jax.study import metrics, records, single, tables
from gsnbv_jax.study import spec as sweep_spec
from gsnbv_jax.viz import figures, replay
from gsnbv_jax.viz import scene as scene_figures


def _unavailable(*args, **kwargs):
    raise AssertionError("a report called one of our kernels")


def _without_kernels(monkeypatch):
    for module, name in (
        (render, "render"),
        (trial, "sense_view"),
        (trial, "run_trial"),
        (scores, "perceive"),
        (oracle, "ring_oracle"),
    ):
        monkeypatch.setattr(module, name, _unavailable)


def _redraw(folder, monkeypatch) -> list[str]:
    made = sorted(p.name for p in folder.glob("*.png"))
    for png in folder.glob("*.png"):
        png.unlink()
    with monkeypatch.context() as patch:
        _without_kernels(patch)
        cli.main(["report", str(folder)])
    assert sorted(p.name for p in folder.glob("*.png")) == made
    return made


@pytest.fixture(scope="module")
def run_dir(tmp_path_factory):
    out = tmp_path_factory.mktemp("run")
    with contextlib.redirect_stdout(io.StringIO()) as printed:
        cli.main(["run", "--quick", "--planner", "gsnbv", "--seed", "0", "--out", str(out)])
    (out.parent / "printed.txt").write_text(printed.getvalue())
    return out


def test_run_says_it_compiles_first_and_how_long_each_took(run_dir):
    lines = (run_dir.parent / "printed.txt").read_text().splitlines()
    assert lines[0].startswith("compiling gsnbv for one trial on paper_group1 (quick preset)")
    took = json.loads((run_dir / "run.json").read_text())["timing"]
    assert took["compile_s"] > 0 and took["run_s"] > 0
    assert lines[1].startswith(f"compile {took['compile_s']:.1f} s, run {took['run_s']:.1f} s")


def test_run_folder_records_what_its_figures_need(run_dir):
    views = records.read_csv(run_dir / "views.csv")
    record = single.read_run(run_dir)
    assert [int(r["view"]) for r in views] == record.images["view"].tolist()
    assert record.row["planner"] == "gsnbv" and record.meta["seed"] == 0
    assert len(record.meta["scene_sha256"]) == 64
    k = len(views)
    size = record.meta["image_size"]
    for name in ("labels", *single.MASK_FIELDS):
        assert record.images[name].shape == (k, size, size), name
    assert record.images["obstacle_pair"].shape == (k, 2, 3)
    assert record.log.candidates.status.shape[0] == record.log.taken.shape[0]
    assert json.loads((run_dir / "trial.json").read_text()) == record.row
    # The replayed views are the trial's: the last one's ring lies on its image.
    assert record.images["contour"][-1].any() and record.images["ring"][-1].any()
    np.testing.assert_allclose(
        [float(r["s_pick"]) for r in views], record.log.s_pick[record.images["view"]], atol=1e-6
    )


def test_report_redraws_a_run_folder_from_its_files(run_dir, monkeypatch):
    made = _redraw(run_dir, monkeypatch)
    views = records.read_csv(run_dir / "views.csv")
    assert made == sorted(["top_down.png", *(f"view_{int(r['view']):02d}.png" for r in views)])


def test_replay_writes_a_gif_frame_and_a_marker_per_view(run_dir, monkeypatch):
    monkeypatch.delenv("DISPLAY", raising=False)  # headless: files only, no viewer
    with monkeypatch.context() as patch:
        _without_kernels(patch)
        cli.main(["replay", str(run_dir)])
    record = single.read_run(run_dir)
    views = [int(k) for k in record.images["view"]]
    with Image.open(run_dir / "replay.gif") as gif:
        assert gif.n_frames == len(views)
    model = mujoco.MjModel.from_xml_path(str(run_dir / "path.xml"))
    markers = [model.body(b).name for b in range(model.nbody)]
    assert [n for n in markers if n.startswith("view_")] == [replay.marker_name(k) for k in views]
    # Each view's keyframe puts the arm's camera on that view's marker (the logged pose).
    data = mujoco.MjData(model)
    for k in views:
        mujoco.mj_resetDataKeyframe(model, data, model.key(replay.marker_name(k)).id)
        mujoco.mj_forward(model, data)
        np.testing.assert_allclose(
            data.site("arm_camera").xpos, data.body(replay.marker_name(k)).xpos, atol=2e-3
        )


def test_pickable_arcs_join_runs_across_zero():
    theta = np.arange(8) * 45.0
    flags = np.array([1, 1, 0, 0, 1, 0, 1, 1], bool)
    assert scene_stats.pickable_arcs(theta, flags) == [[180.0, 180.0], [270.0, 45.0]]
    assert scene_stats.pickable_arcs(theta, np.zeros(8, bool)) == []
    assert scene_stats.pickable_arcs(theta, np.ones(8, bool)) == [[0.0, 315.0]]


def test_labels_image_gives_each_background_geom_its_own_grey():
    labels = np.array([[0, 0, 1], [2, 0, 0]], np.uint8)
    geom = np.array([[3, 4, 7], [8, 3, -1]], np.int32)
    img = scene_figures.labels_image(labels, geom)
    assert (img[0, 0] == img[1, 1]).all() and (img[0, 0] != img[0, 1]).any()
    assert img[0, 0, 0] == img[0, 0, 1] == img[0, 0, 2]  # grey
    assert (img[1, 2] == 0).all()  # no return
    assert (img[0, 2] == scene_figures.LABEL_COLOURS[1]).all()


@pytest.mark.slow
def test_report_redraws_a_scene_folder_from_its_files(tmp_path, monkeypatch):
    cli.main(["scene", "--quick", "--group", "2", "--out", str(tmp_path)])
    assert _redraw(tmp_path, monkeypatch) == sorted(scene_figures.FIGURES)
    stats = json.loads((tmp_path / "stats.json").read_text())
    described = set(stats.pop("fields"))
    assert set(stats) <= described
    oracle_views = records.read_csv(tmp_path / "oracle_views.csv")
    assert sum(int(r["pickable"]) for r in oracle_views) == stats["oracle_pickable_views"]
    with np.load(tmp_path / "scene.npz") as arrays:
        assert {"geom", "contour", "ring", "occluding"} <= set(arrays.files)
        assert not (arrays["occluding"] & ~arrays["ring"]).any()
    assert (tmp_path / "index.html").is_file()


def _tiny_study(folder):
    """A study folder by hand, its files as their schemas say (records, checked on read)."""
    folder.mkdir(exist_ok=True)
    trials = [_trial("gsnbv", "paper_group1", s, s < 2) for s in range(3)]
    fields = records.TRIAL_FIELDS[:9]
    (folder / "trials.csv").write_text(records.csv_text(trials, fields))
    views = [
        {"planner": "gsnbv", "scene": "paper_group1", "seed": s, "view": v}
        | dict.fromkeys(("s_dis", "s_occ", "s_pick", *records.VIEW_FIELDS[-7:]), 0.5)
        | {"unoccluded_rate": 0.5 + 0.1 * v + 0.01 * s}
        for s in range(3)
        for v in range(3)
    ]
    fields = tuple(f for f in records.VIEW_FIELDS if f != "true_s_pick")
    (folder / "views.csv").write_text(records.csv_text(views, fields))
    manifest = {"planners": ["gsnbv"], "scenes": ["paper_group1"], "preset": "quick"}
    (folder / "manifest.json").write_text(json.dumps({**manifest, "max_iterations": 3}))
    return folder


def test_fig8_draws_from_csvs_and_fig6_refuses_an_absent_seed(tmp_path):
    folder = _tiny_study(tmp_path / "study")
    figures.unoccluded_figure(folder)
    assert (folder / "fig_unoccluded.png").stat().st_size > 0
    with pytest.raises(ValueError, match="no trial with seed 7"):
        figures.views_figure(folder, {}, seed=7)


def test_mean_interval_and_plain_numbers():
    lo, hi = metrics.mean_interval(np.array([[0.0, 1.0], [0.4, 1.0]]))
    np.testing.assert_allclose(lo, [0.0, 1.0], atol=1e-9)  # clipped at 0; no spread
    assert hi[0] == pytest.approx(0.2 + 1.96 * np.sqrt(0.08) / np.sqrt(2))
    assert [tables.plain(v) for v in (549907654.3, 0.0635331, 0.2, 12.0)] == [
        "549908000",
        "0.0635331",
        "0.2",
        "12",
    ]


def test_paired_scene_difference_against_theory_and_by_hand():
    shift = metrics.paired_scene_difference([0.5, 0.9, 0.3], [0.4, 0.8, 0.2])
    assert shift["difference"] == pytest.approx(0.1)  # the same gap on every scene:
    assert shift["lo"] == pytest.approx(0.1) and shift["hi"] == pytest.approx(0.1)  # no spread
    mixed = metrics.paired_scene_difference([1.0, 0.0, 0.5, 0.2], [0.0, 1.0, 0.5, 0.1])
    assert (mixed["better"], mixed["worse"], mixed["tied"], mixed["scenes"]) == (2, 1, 1, 4)
    swapped = metrics.paired_scene_difference([0.0, 1.0, 0.5, 0.1], [1.0, 0.0, 0.5, 0.2])
    assert swapped["difference"] == pytest.approx(-mixed["difference"])
    # Many scenes: the bootstrap interval of a mean approaches mean ± 1.96 sd / sqrt(n).
    rng = np.random.default_rng(3)
    a, b = rng.uniform(0, 1, 400), rng.uniform(0, 1, 400)
    d = metrics.paired_scene_difference(list(a), list(b))
    half = 1.96 * np.std(a - b) / np.sqrt(400)
    assert d["lo"] == pytest.approx((a - b).mean() - half, abs=0.15 * half)
    assert d["hi"] == pytest.approx((a - b).mean() + half, abs=0.15 * half)
    with pytest.raises(ValueError, match="equal, non-empty"):
        metrics.paired_scene_difference([0.1, 0.2], [0.1])


def _trial(planner, scene, seed, success, **extra):
    """A hand-built trials.csv row; with ``believed`` it has the true-success columns."""
    row = {
        "planner": planner,
        "scene": scene,
        "seed": str(seed),
        "success": str(success).lower(),
        "iterations": "1",
        "pos_err_m": "0.01",
        "axis_err_deg": "5",
        "final_unoccluded": "1",
        "failure_reason": "" if success else "max_iterations",
        "stratum": "lo",
        "regret_s_pick": "0",
        "extra_iterations": "0",
    }
    if "believed" in extra:
        believed = extra.pop("believed")
        row["believed_success"] = str(believed).lower()
        row["failure_reason"] = (
            "" if success else ("false_pickable" if believed else "max_iterations")
        )
        row.setdefault("view0_state", "detected")
    return {**row, **extra}


def _section(text: str, heading: str) -> str:
    """The lines under a Markdown heading, up to the next heading of any level."""
    start = text.index(f"{heading}\n")
    rest = text[start + len(heading) + 1 :]
    following = [i for i in (rest.find("\n#"),) if i >= 0]
    return rest[: following[0]] if following else rest


def test_suite_table_of_old_rows_compares_planners_paired_by_scene():
    # Rows without believed_success: written when success was the planner's belief.
    rows = []
    # Scene s0 (stratum lo): gsnbv 2/2, gnbv 0/2; scene s1 (hi): gsnbv 1/2, gnbv 1/2.
    for planner, scene, stratum, wins in [
        ("gsnbv", "s0", "lo", [True, True]),
        ("gnbv", "s0", "lo", [False, False]),
        ("gsnbv", "s1", "hi", [True, False]),
        ("gnbv", "s1", "hi", [False, True]),
    ]:
        rows += [_trial(planner, scene, k, w, stratum=stratum) for k, w in enumerate(wins)]
    text = tables.suite_table(rows, ["lo", "hi"])
    # True success unknown (—); believed success is compared: +100 pp on s0's two seeds.
    lo = "| lo | GS-NBV − GNBV | — | — | +100.0 (+100.0 to +100.0) | separated | 1 / 0 / 0 |"
    hi = "| hi | GS-NBV − GNBV | — | — | +0.0 (-100.0 to +100.0) | not separated | 0 / 0 / 1 |"
    assert lo in text and hi in text
    # Over both scenes the mean over the four cells is (1 + 1 + 1 - 1) / 4.
    assert "| all | GS-NBV − GNBV | — | — | +50.0 (" in text and " | 1 / 0 / 1 | 4 |" in text
    assert "| all | GS-NBV | 4 | 2 | — | 75 % (30–95) | — |" in text
    assert "SC-NBVP" not in text  # only the planners the study ran
    assert "Ranked by believed success over all these trials: 1. GS-NBV 75 %, 2. GNBV 25 %" in text
    assert "The view-0 state is not recorded" in text


def test_two_way_bootstrap_constant_gap_missing_cell_and_determinism():
    cells = {(s, t): 0.25 for s in "abcd" for t in range(3)}
    del cells[("b", 1)]  # a cell one planner did not run
    d = metrics.paired_two_way_difference(cells)
    assert d["difference"] == pytest.approx(0.25)  # the same gap in every cell: no width
    assert d["lo"] == pytest.approx(0.25) and d["hi"] == pytest.approx(0.25)
    assert d["separated"] and (d["scenes"], d["seeds"], d["cells"]) == (4, 3, 11)
    # A missing cell drops out of the mean (not counted as 0, not a per-scene mean).
    masked = metrics.paired_two_way_difference({("a", 0): 1.0, ("a", 1): 1.0, ("b", 0): 0.0})
    assert masked["difference"] == pytest.approx(2 / 3)
    assert (masked["better"], masked["worse"], masked["tied"]) == (1, 0, 1)
    rng = np.random.default_rng(5)
    noisy = {(f"s{i}", t): float(rng.normal()) for i in range(30) for t in range(5)}
    again = metrics.paired_two_way_difference(dict(reversed(list(noisy.items()))))
    assert metrics.paired_two_way_difference(noisy) == again  # seeded: a rewrite is the same
    other = metrics.paired_two_way_difference(noisy, seed=1)
    assert other["lo"] != again["lo"]  # the seed is what fixes it
    assert not metrics.paired_two_way_difference({("a", 0): 0.0})["separated"]


def _width(d: dict) -> float:
    return d["hi"] - d["lo"]


def test_two_way_bootstrap_resamples_scenes_and_seeds_both():
    rng = np.random.default_rng(7)
    scene, seed = rng.normal(0, 0.3, 40), rng.normal(0, 0.3, 10)
    small = rng.normal(0, 0.02, (40, 10))
    by_scene = {(f"s{i:02d}", j): scene[i] + small[i, j] for i in range(40) for j in range(10)}
    by_seed = {(f"s{i:02d}", j): seed[j] + small[i, j] for i in range(40) for j in range(10)}
    # A scene effect: two-way is as wide as resampling scenes, far wider than seeds only.
    two_way = metrics.paired_two_way_difference(by_scene)
    assert _width(two_way) > 4 * _width(metrics.paired_two_way_difference(by_scene, axes=("seed",)))
    half = 1.96 * scene.std() / np.sqrt(40)
    assert _width(two_way) == pytest.approx(2 * half, rel=0.25)
    # A seed effect (one seed's draws shared by every scene): seeds must be resampled too.
    two_way = metrics.paired_two_way_difference(by_seed)
    scenes_only = metrics.paired_two_way_difference(by_seed, axes=("scene",))
    assert _width(two_way) > 4 * _width(scenes_only)


def test_paired_cells_pair_trials_by_scene_and_seed():
    rows = [
        _trial("gsnbv", "a", 0, True, believed=True),
        _trial("gsnbv", "a", 1, False, believed=True),
        _trial("gnbv", "a", 0, False, believed=False),
        _trial("gnbv", "a", 1, True, believed=True),
        _trial("gnbv", "b", 0, True, believed=True),  # gsnbv did not run (b, 0)
    ]
    assert metrics.paired_cells(rows, "gsnbv", "gnbv") == {("a", "0"): 1.0, ("a", "1"): -1.0}
    believed = metrics.paired_cells(rows, "gsnbv", "gnbv", "believed")
    assert believed == {("a", "0"): 1.0, ("a", "1"): 0.0}


def test_summarise_counts_believed_success_and_false_pickable():
    rows = [
        _trial("gsnbv", "a", 0, True, believed=True),
        _trial("gsnbv", "a", 1, False, believed=True),  # false_pickable
        _trial("gsnbv", "a", 2, False, believed=True),  # false_pickable
        _trial("gsnbv", "a", 3, False, believed=False),
    ]
    (s,) = metrics.summarise(rows)
    assert s["true_known"] and s["success_rate"] == 0.25 and s["believed_success_rate"] == 0.75
    assert (s["believed_lo"], s["believed_hi"]) == pytest.approx(metrics.wilson_interval(3, 4))
    assert s["false_pickable"] == 2 and s["false_pickable_rate"] == 0.5
    assert s["false_pickable_share"] == pytest.approx(2 / 3)
    (old,) = metrics.summarise(
        [{k: v for k, v in r.items() if k != "believed_success"} for r in rows]
    )
    assert not old["true_known"] and old["believed_success_rate"] == old["success_rate"] == 0.25
    assert old["false_pickable"] is None and np.isnan(old["false_pickable_share"])
    text = tables.suite_table(
        [{**r, "regret_s_pick": g} for r, g in zip(rows, "-0.4 0.1 0.1 0".split(), strict=True)]
    )
    row = "| all | GS-NBV | 4 | 1 | 25 % (5–70) | 75 % (30–95) | 2 of 3 (67 %) | 1.00 |"
    assert row in text
    assert "| -0.050 |" in _section(text, "### All starts, by stratum")  # negative mean kept


def _split_rows():
    """Two tracks; in acquisition the view-0 states differ by seed. gsnbv wins on seed 0,
    gnbv on seed 1; gsnbv believes every stop, so its seed-1 trials are false_pickable."""
    rows = []
    for track, scenes in (("discoverable", ("d0", "d1")), ("acquisition", ("q0", "q1", "q2"))):
        for i, scene in enumerate(scenes):
            for seed in range(2):
                state = (
                    "detected"
                    if track == "discoverable"
                    else ("not_visible", "visible_undetected")[seed]
                )
                extra = dict(track=track, stratum=("lo", "hi")[i % 2], view0_state=state)
                rows.append(_trial("gsnbv", scene, seed, seed == 0, believed=True, **extra))
                rows.append(_trial("gnbv", scene, seed, seed == 1, believed=seed == 1, **extra))
    return rows


def test_suite_table_splits_by_track_and_view0_state():
    text = tables.suite_table(_split_rows(), ["lo", "hi"], ["discoverable", "acquisition"])
    together = _section(text, "## All tracks: each track and both together")
    assert (
        "| discoverable | GS-NBV | 4 | 2 | 50 % (15–85) | 100 % (51–100) | 2 of 4 (50 %) |"
        in together
    )
    assert "| acquisition | GNBV | 6 | 3 | 50 % (" in together
    assert "| all | GS-NBV | 10 | 5 |" in together
    track = _section(text, "### All starts, by stratum")  # the first: discoverable's
    assert "| lo | GS-NBV | 2 | 1 |" in track and "| hi | GS-NBV | 2 | 1 |" in track
    assert "| all | GS-NBV | 4 | 2 |" in track and "acquisition" not in track
    assert "Track acquisition: 3 scenes, 12 trials" in text
    hidden = _section(text, "### Starts with the fruit not visible at the first view, by stratum")
    # Acquisition's seed-0 starts: q0 and q2 in stratum lo, q1 in hi; gsnbv wins them all.
    assert "| lo | GS-NBV | 2 | 2 | 100 % (" in hidden and "| hi | GNBV | 1 | 1 | 0 % (" in hidden
    assert "| all | GS-NBV | 3 | 3 | 100 % (" in hidden
    assert hidden.index("| all | GS-NBV") < hidden.index("| all | GNBV")  # ranked by true success
    seen = _section(
        text, "### Starts with the fruit visible at the first view but not detected, by stratum"
    )
    assert seen.index("| all | GNBV | 3 | 3 | 100 % (") < seen.index("| all | GS-NBV")
    paired = _section(text, "### Track acquisition: planners compared, paired by scene and seed")
    assert (
        "| view 0: not visible | GS-NBV − GNBV | +100.0 (+100.0 to +100.0) | separated |" in paired
    )
    assert (
        "| view 0: visible, not detected | GS-NBV − GNBV | -100.0 (-100.0 to -100.0) | separated |"
        in paired
    )
    assert "| all | GS-NBV − GNBV | +0.0 (" in paired and "| not separated |" in paired
    assert "view 0: detected" not in paired  # acquisition has no detected start
    assert len([line for line in paired.splitlines() if line.startswith("| ")]) == 1 + 5


def test_suite_table_bins_undetected_starts_by_the_priors_distance():
    rows = []
    errors = {
        "0.03": True,
        "0.04": True,
        "0.05": False,
        "0.09": True,
        "0.12": False,
        "0.2": True,
        "nan": True,
    }
    for k, (error, ok) in enumerate(errors.items()):
        state = ("visible_undetected", "not_visible")[k % 2]
        rows.append(
            _trial("gsnbv", f"s{k}", 0, ok, believed=ok, view0_state=state, prior_error_m=error)
        )
    rows.append(_trial("gsnbv", "d", 0, False, believed=False, prior_error_m="0.01"))  # detected
    text = _section(
        tables.suite_table(rows), "## Undetected starts and the prior's distance from the truth"
    )
    assert "| track | planner | ≤ 4 cm | 4–8 cm | 8–10 cm | 10–14 cm | > 14 cm | all |" in text
    assert (
        "| all | GS-NBV | 100 % (n 2) | 0 % (n 1) | 100 % (n 1) | 0 % (n 1) | 100 % (n 1) | "
        "67 % (n 6) |" in text
    )


def test_old_rows_make_every_table_with_true_success_unknown():
    rows = [_trial("gsnbv", "paper_group1", k, k < 2) for k in range(3)]
    text = tables.table3(rows)
    assert "| paper_group1 | GS-NBV | 3 | — | 67 % (21–94) | 100 % |" in text
    assert "true success shows as —" in text
    new = [_trial("gsnbv", "paper_group1", k, k < 1, believed=k < 2) for k in range(3)]
    assert "| paper_group1 | GS-NBV | 3 | 33 % (6–79) | 67 % (21–94) | 100 % |" in tables.table3(
        new
    )
    spec = sweep_spec.parse(
        'planners = ["gsnbv"]\ntrials = 3\n[scenes]\ngroups = [1]\n'
        "[params]\ngsnbv.ring_radius = { values = [0.2, 0.3] }\n"
    )
    old = [{**r, "point": str(p)} for p in range(2) for r in rows]
    summary = tables.summary_markdown(spec, tables.point_rows(spec, old))
    assert "| GS-NBV | 0 | 0.2 | — | 67 % (21–94) |" in summary and "ranked by it" in summary


def test_sweep_points_carry_true_and_believed_success_and_rank_by_true():
    spec = sweep_spec.parse(
        'planners = ["gsnbv"]\ntrials = 4\n[scenes]\ngroups = [1]\n'
        "[params]\ngsnbv.ring_radius = { values = [0.2, 0.3] }\n"
    )
    # Point 0: believed 4/4, true 2/4; point 1: believed 3/4, true 3/4.
    rows = [
        _trial("gsnbv", "paper_group1", k, k < (2, 3)[p], believed=k < (4, 3)[p], point=str(p))
        for p in range(2)
        for k in range(4)
    ]
    points = tables.point_rows(spec, rows)
    first = next(r for r in points if r["point"] == 0 and r["scene"] == "all")
    assert first["success_rate"] == 0.5 and first["believed_success_rate"] == 1.0
    assert first["true_known"] and first["false_pickable_rate"] == 0.5
    assert set(tables.VERDICT_FIELDS) <= set(tables.point_fields(spec))
    summary = tables.summary_markdown(spec, points)
    assert summary.index("| GS-NBV | 1 | 0.3 | 75 % (") < summary.index(
        "| GS-NBV | 0 | 0.2 | 50 % ("
    )
    assert "| 50 % (15–85) | 100 % (51–100) |" in summary


def test_detection_table_counts_views_and_trials_with_s_dis_zero():
    def view(planner, seed, k, s_dis):
        return {"planner": planner, "scene": "a", "seed": str(seed), "view": str(k), "s_dis": s_dis}

    views = [
        view("gsnbv", 0, 0, "1"),
        view("gsnbv", 0, 1, "0"),
        view("gsnbv", 1, 0, "1.0"),
        view("gnbv", 0, 0, "0.0"),
    ]
    text = tables.detection_table(views, {"sensor": "realistic"})
    assert "(sensor: realistic)" in text
    assert "| a | GS-NBV | 3 | 1 (33 %) | 2 | 1 (50 %) |" in text
    assert "| all | GNBV | 1 | 1 (100 %) | 1 | 1 (100 %) |" in text
    assert text.index("| a | GS-NBV") < text.index("| a | GNBV")  # the paper's planner order


def test_no_opengl_is_one_line_naming_the_fix_and_keeps_the_files(run_dir, monkeypatch, capsys):
    def no_gl(*args, **kwargs):
        raise AttributeError("module 'mujoco.rendering.classic.gl_context' has no 'GLContext'")

    monkeypatch.setattr(mujoco, "Renderer", no_gl)
    monkeypatch.setenv("MUJOCO_GL", "disable")
    with pytest.raises(SystemExit) as exit_info:
        cli.main(["report", str(run_dir)])
    assert exit_info.value.code == 2
    lines = capsys.readouterr().err.strip().splitlines()
    assert len(lines) == 1 and "figures not drawn" in lines[0] and "MUJOCO_GL=disable" in lines[0]
    assert "set MUJOCO_GL=egl or osmesa" in lines[0]
    assert (run_dir / "trial.json").is_file() and (run_dir / "views.npz").is_file()
