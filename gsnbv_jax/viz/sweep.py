"""Sweep figures, from a sweep folder's points.csv / trials.csv only.

* ``fig_<axis>.png``: success against each numeric axis, the 95 % Wilson interval
  as a band, one line per planner (over all scenes; other axes pooled).
* ``fig_heatmap.png``: for a two-axis grid, success over both axes per planner.
* ``fig_scenes.png``: with five or more scenes, small multiples (a row per planner):
  each scene's success and regret against its initial occlusion (1 - the first view's
  unoccluded rate), with the mean over occlusion bins as a line.
"""

from __future__ import annotations

import pathlib
from collections import defaultdict

import numpy as np

from gsnbv_jax.study import metrics, records
from gsnbv_jax.study.spec import SweepSpec, with_unit
from gsnbv_jax.study.tables import uses
from gsnbv_jax.viz.style import planner_colour, planner_title, pyplot, save_figure


def _numeric(label: str) -> float | None:
    try:
        return float(label)
    except ValueError:
        return None  # vectors and words are not plotted on an axis


def _pooled(trial_rows: list[dict], axis: str, planner: str):
    """Per value of ``axis``: (x, rate, lo, hi), pooling every other axis and scene."""
    counts: dict[float, list[int]] = defaultdict(lambda: [0, 0])
    for row in trial_rows:
        x = _numeric(row[axis])
        if row["planner"] != planner or x is None:
            continue
        counts[x][0] += metrics.truthy(row["success"])
        counts[x][1] += 1
    xs = sorted(counts)
    rate = [counts[x][0] / counts[x][1] for x in xs]
    lo_hi = [metrics.wilson_interval(*counts[x]) for x in xs]
    return (
        np.array(xs),
        np.array(rate),
        np.array([a for a, _ in lo_hi]),
        np.array([b for _, b in lo_hi]),
    )


def axis_figure(spec: SweepSpec, trial_rows: list[dict], axis: str, path: pathlib.Path) -> bool:
    """A grid axis as a line with its interval as a band; random draws as points with
    their interval as error bars (neighbouring draws differ in the other knobs too)."""
    plt = pyplot()
    fig, ax = plt.subplots(figsize=(5.5, 4))
    drawn = False
    for planner in spec.planners:
        if not uses(planner, axis):
            continue
        xs, rate, lo, hi = _pooled(trial_rows, axis, planner)
        if len(xs) < 2:
            continue
        colour = planner_colour(planner)
        label = planner_title(planner)
        if spec.search == "grid":
            ax.plot(xs, rate, "o-", color=colour, label=label)
            ax.fill_between(xs, lo, hi, color=colour, alpha=0.2)
        else:
            ax.errorbar(
                xs, rate, yerr=[rate - lo, hi - rate], fmt="o", color=colour, capsize=3, label=label
            )
        drawn = True
    if not drawn:
        plt.close(fig)
        return False
    if any(a.name == axis and a.kind == "log_uniform" for a in spec.axes):
        ax.set_xscale("log")
    ax.set_xlabel(with_unit(axis))
    ax.set_ylabel("success rate (95 % Wilson interval)")
    ax.set_ylim(-0.02, 1.02)
    ax.set_title(f"{spec.name}: success vs {axis} ({spec.preset})")
    ax.legend()
    fig.tight_layout()
    save_figure(fig, path)
    plt.close(fig)
    return True


def heatmap_figure(spec: SweepSpec, points: list[dict], path: pathlib.Path) -> bool:
    a, b = (axis.name for axis in spec.axes)
    plt = pyplot()
    fig, axes = plt.subplots(
        1, len(spec.planners), figsize=(5 * len(spec.planners), 4.2), squeeze=False
    )
    for ax, planner in zip(axes[0], spec.planners, strict=True):
        mine = [p for p in points if p["planner"] == planner and p["scene"] == "all"]
        xs = sorted({str(p[a]) for p in mine}, key=lambda v: _numeric(v) or 0.0)
        ys = sorted({str(p[b]) for p in mine}, key=lambda v: _numeric(v) or 0.0)
        grid = np.full((len(ys), len(xs)), np.nan)
        for p in mine:
            grid[ys.index(str(p[b])), xs.index(str(p[a]))] = float(p["success_rate"])
        im = ax.imshow(grid, origin="lower", vmin=0, vmax=1, cmap="viridis", aspect="auto")
        for (i, j), v in np.ndenumerate(grid):
            if v == v:
                ax.text(
                    j,
                    i,
                    f"{100 * v:.0f}",
                    ha="center",
                    va="center",
                    color="white" if v < 0.6 else "black",
                    fontsize=8,
                )
        ax.set_xticks(range(len(xs)), xs, rotation=45, fontsize=7)
        ax.set_yticks(range(len(ys)), ys, fontsize=7)
        ax.set_xlabel(with_unit(a))
        ax.set_ylabel(with_unit(b))
        ax.set_title(f"{planner_title(planner)}: success %")
    fig.colorbar(im, ax=axes[0].tolist(), shrink=0.8)
    save_figure(fig, path)
    plt.close(fig)
    return True


OCCLUSION_BINS = 8  # the binned-mean line of fig_scenes.png


def _binned_mean(x: np.ndarray, y: np.ndarray, bins: int = OCCLUSION_BINS):
    """(bin centres, mean y per bin) over equal-width bins of x; empty bins dropped."""
    keep = np.isfinite(x) & np.isfinite(y)
    x, y = x[keep], y[keep]
    if len(x) == 0:
        return np.array([]), np.array([])
    edges = np.linspace(x.min(), x.max() + 1e-9, bins + 1)
    idx = np.clip(np.digitize(x, edges) - 1, 0, bins - 1)
    centres, means = [], []
    for b in range(bins):
        if (idx == b).any():
            centres.append(0.5 * (edges[b] + edges[b + 1]))
            means.append(float(y[idx == b].mean()))
    return np.asarray(centres), np.asarray(means)


def scenes_figure(spec: SweepSpec, trial_rows: list[dict], path: pathlib.Path) -> bool:
    """Small multiples, one row per planner: each scene's success rate (and mean regret)
    against its initial occlusion, one dot per scene, with the mean over occlusion bins
    as a line, on shared axes so the planners compare row to row."""
    per: dict[tuple[str, str], list[dict]] = defaultdict(list)
    for row in trial_rows:
        per[(row["planner"], row["scene"])].append(row)
    if len({scene for _, scene in per}) < 5:
        return False
    has_regret = any(row.get("regret_s_pick") not in (None, "") for row in trial_rows)
    planners = [p for p in spec.planners if any(k[0] == p for k in per)]
    plt = pyplot()
    cols = 2 if has_regret else 1
    fig, axes = plt.subplots(
        len(planners),
        cols,
        figsize=(5.2 * cols, 2.6 * len(planners) + 0.6),
        squeeze=False,
        sharex=True,
        sharey="col",
    )
    for row_axes, planner in zip(axes, planners, strict=True):
        occ, rate, regret = [], [], []
        for (p, _), rows in sorted(per.items()):
            if p != planner:
                continue
            occ.append(1 - float(np.mean([float(r["initial_unoccluded"]) for r in rows])))
            rate.append(np.mean([metrics.truthy(r["success"]) for r in rows]))
            vals = [
                float(r["regret_s_pick"]) for r in rows if r.get("regret_s_pick") not in (None, "")
            ]
            regret.append(np.mean(vals) if vals else np.nan)
        occ_a = np.asarray(occ)
        colour = planner_colour(planner, "black")
        title = f"{planner_title(planner)} ({len(occ)} scenes)"
        panels = [(rate, "success rate per scene")]
        if has_regret:
            panels.append((regret, "mean regret s_pick\n(oracle - final)"))
        for ax, (values, ylabel) in zip(row_axes, panels, strict=True):
            values = np.asarray(values, float)
            ax.scatter(occ_a, values, s=10, alpha=0.45, color=colour, label="one scene")
            cx, cy = _binned_mean(occ_a, values)
            ax.plot(cx, cy, color="black", lw=1.5, marker="o", ms=3, label="binned mean")
            ax.set_ylabel(ylabel, fontsize=8)
            ax.set_title(title, fontsize=9)
            ax.grid(alpha=0.3)
        row_axes[0].set_ylim(-0.05, 1.05)
    axes[0, 0].legend(fontsize=7, loc="lower left")
    for ax in axes[-1]:
        ax.set_xlabel("initial occlusion (1 - first view's unoccluded rate)")
    fig.suptitle(f"{spec.name}: per-scene outcome vs initial occlusion ({spec.preset})")
    fig.tight_layout()
    save_figure(fig, path)
    plt.close(fig)
    return True


def write_sweep_figures(spec: SweepSpec, out_dir: pathlib.Path) -> list[str]:
    """Every figure the sweep's shape allows; returns the file names written."""
    trial_rows = records.read_trials(out_dir / "trials.csv")
    points = records.read_csv(out_dir / "points.csv")
    written = []
    for axis in spec.axes:
        name = f"fig_{axis.name}.png"
        if axis_figure(spec, trial_rows, axis.name, out_dir / name):
            written.append(name)
    if spec.search == "grid" and len(spec.axes) == 2:
        if heatmap_figure(spec, points, out_dir / "fig_heatmap.png"):
            written.append("fig_heatmap.png")
    if scenes_figure(spec, trial_rows, out_dir / "fig_scenes.png"):
        written.append("fig_scenes.png")
    return written
