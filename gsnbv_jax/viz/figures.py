"""Figures from a study folder's files only: Fig. 8 (unoccluded rate) and Fig. 6 (views)."""

from __future__ import annotations

import pathlib

import numpy as np

from gsnbv_jax.files import loader
from gsnbv_jax.geometry import quat_to_mat
from gsnbv_jax.study import metrics, records
from gsnbv_jax.viz.rgb import render_rgb, shared_renderers
from gsnbv_jax.viz.style import planner_colour, planner_title, pyplot, save_figure


def unoccluded_figure(out_dir: pathlib.Path) -> None:
    """Fig. 8: mean unoccluded rate per view, successful solid, failed dashed, each with
    its 95 % interval of the mean as a band, and the pickable threshold labelled."""
    plt = pyplot()
    trials = records.read_trials(out_dir / "trials.csv")
    views = records.read_views(out_dir / "views.csv")
    manifest = loader.load_json(out_dir / "manifest.json", records.MANIFEST)
    n_views = int(manifest.get("max_iterations", 10)) + 1
    per_trial = metrics.unoccluded_trials(views, trials, n_views)
    threshold = float(manifest.get("pick_threshold", 0.9))
    scenes = sorted({k[1] for k in per_trial})
    fig, axes = plt.subplots(1, len(scenes), figsize=(5.5 * len(scenes), 4), squeeze=False)
    for ax, scene in zip(axes[0], scenes, strict=True):
        for (planner, sc, ok), rates in sorted(per_trial.items()):
            if sc != scene:
                continue
            colour = planner_colour(planner, "black")
            x = np.arange(n_views)
            ax.plot(
                x,
                rates.mean(axis=0),
                ls="-" if ok else "--",
                color=colour,
                marker="o",
                ms=3,
                label=f"{planner_title(planner)} {'success' if ok else 'failure'} (n={len(rates)})",
            )
            lo, hi = metrics.mean_interval(rates)
            ax.fill_between(x, lo, hi, color=colour, alpha=0.12 if ok else 0.07, lw=0)
        ax.axhline(threshold, color="grey", lw=1, ls=":")
        ax.text(
            n_views - 1,
            threshold + 0.01,
            f"pickable ({threshold:g})",
            ha="right",
            va="bottom",
            fontsize=7,
            color="dimgrey",
        )
        ax.set_title(f"{scene} (bands: 95 % interval of the mean)", fontsize=10)
        ax.set_xlabel("planning iteration")
        ax.set_ylabel("mean unoccluded rate")
        ax.set_ylim(0, 1.02)
        ax.legend(fontsize=7)
    fig.tight_layout()
    save_figure(fig, out_dir / "fig_unoccluded.png")
    plt.close(fig)


def views_figure(
    out_dir: pathlib.Path, scenes: dict, only: list[str] | None = None, seed: int | None = None
) -> None:
    """Fig. 6: initial and final view of one trial per planner and scene (RGB): the trial
    of ``seed``, or by default each planner and scene's first; ``only``: just these
    scenes. Each panel names its seed."""
    plt = pyplot()
    views = records.read_views(out_dir / "views.csv")
    trials = records.read_trials(out_dir / "trials.csv")
    manifest = loader.load_json(out_dir / "manifest.json", records.MANIFEST)
    size = int(manifest.get("image_size", 320))
    focal = 462.14 * size / 640
    firsts = {}
    for row in trials:
        if (only is None or row["scene"] in only) and (
            seed is None or int(row["seed"]) == int(seed)
        ):
            firsts.setdefault((row["planner"], row["scene"]), row["seed"])
    if not firsts:
        seeds = sorted({int(r["seed"]) for r in trials})
        raise ValueError(f"no trial with seed {seed} in {out_dir} (seeds: {seeds})")
    keys = sorted(firsts)
    fig, axes = plt.subplots(len(keys), 2, figsize=(5, 2.5 * len(keys)), squeeze=False)
    with shared_renderers():
        _draw_views(axes, keys, views, firsts, scenes, size, focal)
    fig.tight_layout()
    save_figure(fig, out_dir / "fig_views.png")
    plt.close(fig)


def _draw_views(axes, keys, views, firsts, scenes, size, focal) -> None:
    """Fig. 6's panels: each (planner, scene)'s first and last view of its trial."""
    for row_axes, (planner, scene) in zip(axes, keys, strict=True):
        seq = sorted(
            (
                r
                for r in views
                if r["planner"] == planner
                and r["scene"] == scene
                and r["seed"] == firsts[(planner, scene)]
            ),
            key=lambda r: int(r["view"]),
        )
        for ax, view, label in ((row_axes[0], seq[0], "initial"), (row_axes[1], seq[-1], "final")):
            pos = np.array([float(view[f"cam_{a}"]) for a in "xyz"])
            quat = np.array([float(view[f"cam_q{a}"]) for a in "wxyz"])
            img = render_rgb(scenes[scene].model, pos, np.asarray(quat_to_mat(quat)), size, focal)
            ax.imshow(img)
            ax.set_title(
                f"{planner_title(planner)} {scene} seed {firsts[(planner, scene)]}\n"
                f"{label} (view {view['view']}), unoccluded "
                f"{float(view['unoccluded_rate']):.2f}",
                fontsize=7,
            )
            ax.axis("off")


def suite_figure(out_dir: pathlib.Path) -> None:
    """Success (95 % Wilson interval) and mean iterations of successes against the suite's
    difficulty stratum, one line per planner (from trials.csv and manifest.json)."""
    plt = pyplot()
    trials = records.read_trials(out_dir / "trials.csv")
    manifest = loader.load_json(out_dir / "manifest.json", records.MANIFEST)
    order = list((manifest.get("suite") or {}).get("strata", [])) or sorted(
        {r["stratum"] for r in trials}
    )
    order = [s for s in order if any(r["stratum"] == s for r in trials)]
    planners = list(dict.fromkeys(r["planner"] for r in trials))
    fig, (ax_s, ax_i) = plt.subplots(1, 2, figsize=(10, 4))
    x = np.arange(len(order))
    for k, planner in enumerate(planners):
        mine = [r for r in trials if r["planner"] == planner]
        rate, lo, hi, iters = [], [], [], []
        for stratum in order:
            rows = [r for r in mine if r["stratum"] == stratum]
            ok = [r for r in rows if metrics.truthy(r["success"])]
            a, b = metrics.wilson_interval(len(ok), len(rows))
            rate.append(len(ok) / max(len(rows), 1))
            lo.append(a)
            hi.append(b)
            iters.append(np.mean([float(r["iterations"]) for r in ok]) if ok else np.nan)
        rate, lo, hi = np.asarray(rate), np.asarray(lo), np.asarray(hi)
        colour = planner_colour(planner, "black")
        dx = (k - (len(planners) - 1) / 2) * 0.06
        ax_s.errorbar(
            x + dx,
            rate,
            yerr=np.stack([rate - lo, hi - rate]),
            marker="o",
            capsize=3,
            color=colour,
            label=planner_title(planner),
        )
        ax_i.plot(x + dx, iters, marker="o", color=colour, label=planner_title(planner))
    for ax, label in ((ax_s, "success rate (95 % CI)"), (ax_i, "mean iterations (successes)")):
        ax.set_xticks(x, order)
        ax.set_xlabel("oracle pickable fraction of the reachable true ring (stratum)")
        ax.set_ylabel(label)
        ax.legend(fontsize=8)
    ax_s.set_ylim(0, 1.02)
    fig.suptitle(f"suite {(manifest.get('suite') or {}).get('name', '')}: harder to the left")
    fig.tight_layout()
    save_figure(fig, out_dir / "fig_suite.png")
    plt.close(fig)


SUITE_VIEW_SCENES = 2  # a suite study draws the views of its first scenes only


def write_study_figures(out_dir: pathlib.Path, scenes: dict, seed: int | None = None) -> list[str]:
    """Fig. 8 and Fig. 6 (of ``seed``'s trials, default each first) of a study folder (a
    suite study: the suite figure and the views of its first scenes); returns the file
    names written."""
    manifest = loader.load_json(out_dir / "manifest.json", records.MANIFEST)
    if manifest.get("suite"):
        suite_figure(out_dir)
        first = manifest.get("scenes", [])[:SUITE_VIEW_SCENES]
        views_figure(out_dir, {k: v for k, v in scenes.items() if k in first}, first, seed)
        return ["fig_suite.png", "fig_views.png"]
    unoccluded_figure(out_dir)
    views_figure(out_dir, scenes, seed=seed)
    return ["fig_unoccluded.png", "fig_views.png"]
