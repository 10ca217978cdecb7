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
from gsnbv_jax.perception import scores as perception
from gsnbv_jax.sim import render
from gsnbv_jax.study import metrics, oracle, records, scene_stats, single, tables
from gsnbv_jax.viz import figures, replay
from gsnbv_jax.viz import scene as scene_figures


def _unavailable(*args, **kwargs):
    raise AssertionError("a report called one of our kernels")


def _without_kernels(monkeypatch):
    for module, name in (
        (render, "render"),
        (trial, "sense"),
        (trial, "run_trial"),
        (perception, "perceive"),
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
    folder.mkdir(exist_ok=True)
    (folder / "trials.csv").write_text(
        "planner,scene,seed,success\n"
        + "".join(f"gsnbv,paper_group1,{s},{int(s < 2)}\n" for s in range(3))
    )
    (folder / "views.csv").write_text(
        "planner,scene,seed,view,unoccluded_rate\n"
        + "".join(
            f"gsnbv,paper_group1,{s},{v},{0.5 + 0.1 * v + 0.01 * s}\n"
            for s in range(3)
            for v in range(3)
        )
    )
    (folder / "manifest.json").write_text(json.dumps({"max_iterations": 3}))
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


def test_suite_table_compares_planners_paired_by_scene():
    def trial(planner, scene, stratum, success):
        return {
            "planner": planner,
            "scene": scene,
            "stratum": stratum,
            "seed": "0",
            "success": success,
            "iterations": "1",
            "pos_err_m": "0.01",
            "axis_err_deg": "5",
            "final_unoccluded": "1",
            "regret_s_pick": "0",
            "extra_iterations": "0",
        }

    rows = []
    # Scene s0 (stratum lo): gsnbv 2/2, gnbv 0/2; scene s1 (hi): gsnbv 1/2, gnbv 1/2.
    for planner, scene, stratum, wins in [
        ("gsnbv", "s0", "lo", ["true", "true"]),
        ("gnbv", "s0", "lo", ["false", "false"]),
        ("gsnbv", "s1", "hi", ["true", "false"]),
        ("gnbv", "s1", "hi", ["false", "true"]),
    ]:
        rows += [trial(planner, scene, stratum, w) for w in wins]
    text = tables.suite_table(rows, ["lo", "hi"])
    assert "| lo | GS-NBV − GNBV | +100.0 (+100.0 to +100.0) | 1 / 0 / 0 |" in text
    assert "| hi | GS-NBV − GNBV | +0.0 (+0.0 to +0.0) | 0 / 0 / 1 |" in text
    # Over both scenes the mean per-scene gap is (1.0 + 0.0) / 2.
    assert "| all | GS-NBV − GNBV | +50.0 (" in text and " | 1 / 0 / 1 |" in text
    assert "SC-NBVP" not in text  # only the planners the study ran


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
