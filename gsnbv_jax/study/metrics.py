"""Aggregation of trial rows (SPEC §8): success, iterations, pose errors, curves, intervals."""

from __future__ import annotations

import math
from collections import defaultdict

import numpy as np


def truthy(value) -> bool:
    """A CSV cell's boolean: True or the text 'true' (any case)."""
    return value is True or str(value).lower() == "true"


def wilson_interval(successes: int, n: int, z: float = 1.959964) -> tuple[float, float]:
    """95 % Wilson score interval of a success rate."""
    if n == 0:
        return (math.nan, math.nan)
    p = successes / n
    denom = 1 + z * z / n
    centre = (p + z * z / (2 * n)) / denom
    half = z * math.sqrt(p * (1 - p) / n + z * z / (4 * n * n)) / denom
    return (max(0.0, centre - half), min(1.0, centre + half))


def paired_scene_difference(
    rates_a: list[float], rates_b: list[float], resamples: int = 4000, seed: int = 0
) -> dict:
    """Planner a's success rate minus b's, paired by scene: the mean of the per-scene
    differences with a 95 % percentile bootstrap interval that resamples scenes, and how
    many scenes a does better, worse or the same on.

    Trials of one scene share its geometry and succeed or fail together, so an interval
    over trials (Wilson) is too narrow for a comparison; scenes are the independent units.
    The generator is seeded, so a table rewritten from the same trials is the same."""
    a = np.asarray(rates_a, float)
    b = np.asarray(rates_b, float)
    if a.shape != b.shape or a.ndim != 1 or a.size == 0:
        raise ValueError(
            f"need two equal, non-empty lists of per-scene rates, got {a.shape}, {b.shape}"
        )
    diff = a - b
    picks = np.random.default_rng(seed).integers(0, diff.size, size=(resamples, diff.size))
    means = diff[picks].mean(axis=1)
    lo, hi = np.quantile(means, [0.025, 0.975])
    return {
        "difference": float(diff.mean()),
        "lo": float(lo),
        "hi": float(hi),
        "better": int((diff > 0).sum()),
        "worse": int((diff < 0).sum()),
        "tied": int((diff == 0).sum()),
        "scenes": int(diff.size),
    }


def summarise(rows: list[dict], keys: tuple[str, ...] = ("planner", "scene")) -> list[dict]:
    """Per group: n, success rate (+ Wilson 95 %), mean iterations and errors of successes,
    and the believed verdicts beside it (_verdicts).

    ``success`` is the trial's true success where the row also records ``believed_success``
    (docs/scores.md, "True and believed success"); in folders written before that column,
    ``success`` was the believed verdict, and ``true_known`` is False."""
    groups: dict[tuple, list[dict]] = defaultdict(list)
    for row in rows:
        groups[tuple(row[k] for k in keys)].append(row)
    out = []
    for group, members in groups.items():
        ok = [r for r in members if truthy(r["success"])]
        lo, hi = wilson_interval(len(ok), len(members))
        mean = lambda field, rs=ok: (  # noqa: E731
            float(np.mean([float(r[field]) for r in rs])) if rs else math.nan
        )
        out.append(
            {
                **dict(zip(keys, group, strict=True)),
                "trials": len(members),
                "success_rate": len(ok) / len(members),
                "success_lo": lo,
                "success_hi": hi,
                "iterations": mean("iterations"),
                "pos_err_m": mean("pos_err_m"),
                "axis_err_deg": mean("axis_err_deg"),
                "final_unoccluded": float(np.mean([float(r["final_unoccluded"]) for r in members])),
                **_verdicts(members, len(ok)),
            }
        )
    return out


def true_known(row: dict) -> bool:
    """Whether the row's ``success`` is the true verdict (it records the believed one apart)."""
    return row.get("believed_success") not in (None, "")


def believed(row: dict) -> bool:
    """The planner's own verdict; an old row's ``success`` was that verdict."""
    return truthy(row["believed_success"] if true_known(row) else row["success"])


def _verdicts(members: list[dict], true_ok: int) -> dict:
    """Believed success (+ Wilson 95 %) and the false_pickable stops: their count, their
    rate over the trials and their share of the believed successes (NaN where unknown)."""
    n = len(members)
    known = all(true_known(r) for r in members)
    held = sum(believed(r) for r in members) if known else true_ok
    lo, hi = wilson_interval(held, n)
    false = sum(r.get("failure_reason") == "false_pickable" for r in members) if known else None
    return {
        "true_known": known,
        "believed_successes": held,
        "believed_success_rate": held / n,
        "believed_lo": lo,
        "believed_hi": hi,
        "false_pickable": false,
        "false_pickable_rate": false / n if known else math.nan,
        "false_pickable_share": false / held if known and held else math.nan,
    }


def success_cells(rows: list[dict], planner: str, verdict: str = "true") -> dict[tuple, float]:
    """One planner's success per (scene, seed) cell (the mean where a cell holds several
    trials): ``verdict`` "true" (the ``success`` column) or "believed" (metrics.believed)."""
    cells: dict[tuple, list[float]] = defaultdict(list)
    for r in rows:
        if r["planner"] == planner:
            hit = truthy(r["success"]) if verdict == "true" else believed(r)
            cells[(r["scene"], str(r["seed"]))].append(float(hit))
    return {k: float(np.mean(v)) for k, v in cells.items()}


def paired_cells(
    rows: list[dict], first: str, second: str, verdict: str = "true"
) -> dict[tuple, float]:
    """success of ``first`` minus ``second`` on each (scene, seed) cell both ran: their keys
    are the same per scene and seed, so a cell is a paired comparison."""
    a = success_cells(rows, first, verdict)
    b = success_cells(rows, second, verdict)
    return {k: a[k] - b[k] for k in a if k in b}


def paired_two_way_difference(
    diffs_by_scene_seed: dict[tuple, float],
    resamples: int = 4000,
    seed: int = 0,
    axes: tuple[str, ...] = ("scene", "seed"),
) -> dict:
    """The mean over scene x seed cells of a paired difference, with a 95 % percentile
    bootstrap interval of the crossed two-way kind: each resample draws scenes S* and seeds
    T* independently, both with replacement, and takes the mean over S* x T* of the cells
    present (a missing cell drops out of the mean). Also how many scenes (mean over their
    seeds) the first does better, worse or the same on.

    Scenes differ in geometry and seeds in the sensor's draws, and a seed's draws are
    shared by every scene: resampling one factor alone makes the interval too narrow.
    ``axes`` names the factors resampled (("seed",) shows what resampling seeds alone
    gives). Seeded, so a table rewritten from the same trials is the same."""
    if not diffs_by_scene_seed:
        raise ValueError("need at least one (scene, seed) cell")
    grid, mask = _grid(diffs_by_scene_seed)
    rng = np.random.default_rng(seed)
    counts = [_draw_counts(rng, n, resamples) for n in grid.shape]  # scenes, seeds
    for k, name in enumerate(("scene", "seed")):
        if name not in axes:
            counts[k] = np.ones_like(counts[k])
    total = ((counts[0] @ np.where(mask, grid, 0.0)) * counts[1]).sum(1)
    weight = ((counts[0] @ mask.astype(float)) * counts[1]).sum(1)
    means = total[weight > 0] / weight[weight > 0]  # a resample of missing cells only: none
    lo, hi = np.quantile(means, [0.025, 0.975])
    per_scene = np.where(mask, grid, 0.0).sum(1) / np.maximum(mask.sum(1), 1)
    return {
        "difference": float(grid[mask].mean()),
        "lo": float(lo),
        "hi": float(hi),
        "separated": bool(lo > 0 or hi < 0),
        "better": int((per_scene > 0).sum()),
        "worse": int((per_scene < 0).sum()),
        "tied": int((per_scene == 0).sum()),
        "scenes": int(grid.shape[0]),
        "seeds": int(grid.shape[1]),
        "cells": int(mask.sum()),
    }


def _grid(cells: dict[tuple, float]) -> tuple[np.ndarray, np.ndarray]:
    """The cells as a (scenes, seeds) array and the mask of those present."""
    scenes = {s: i for i, s in enumerate(sorted({k[0] for k in cells}))}
    seeds = {t: j for j, t in enumerate(sorted({k[1] for k in cells}))}
    grid = np.zeros((len(scenes), len(seeds)))
    mask = np.zeros(grid.shape, bool)
    for (s, t), value in cells.items():
        grid[scenes[s], seeds[t]] = value
        mask[scenes[s], seeds[t]] = True
    return grid, mask


def _draw_counts(rng: np.random.Generator, n: int, resamples: int) -> np.ndarray:
    """How often each of n units is drawn, per resample of n with replacement: (resamples, n)."""
    picks = rng.integers(0, n, size=(resamples, n)) + n * np.arange(resamples)[:, None]
    return np.bincount(picks.ravel(), minlength=resamples * n).reshape(resamples, n).astype(float)


def unoccluded_curves(view_rows: list[dict], trial_rows: list[dict], views: int):
    """Mean unoccluded rate per view index, successful and failed apart (flat after the end).

    Returns {(planner, scene, success): (mean (views,), count)}.
    """
    trials = unoccluded_trials(view_rows, trial_rows, views)
    return {k: (v.mean(axis=0), len(v)) for k, v in trials.items()}


def unoccluded_trials(view_rows: list[dict], trial_rows: list[dict], views: int):
    """Each trial's unoccluded rate per view index (flat after its last view), successful
    and failed apart: {(planner, scene, success): (trials, views) array}."""
    success = {(r["planner"], r["scene"], str(r["seed"])): truthy(r["success"]) for r in trial_rows}
    per_trial: dict[tuple, list[tuple[int, float]]] = defaultdict(list)
    for row in view_rows:
        per_trial[(row["planner"], row["scene"], str(row["seed"]))].append(
            (int(row["view"]), float(row["unoccluded_rate"]))
        )
    curves: dict[tuple, list[np.ndarray]] = defaultdict(list)
    for key, seq in per_trial.items():
        seq.sort()
        curve = np.full(views, seq[-1][1])
        for k, value in seq:
            curve[k] = value
        curves[(key[0], key[1], success.get(key, False))].append(curve)
    return {k: np.stack(v) for k, v in curves.items()}


def mean_interval(values: np.ndarray, z: float = 1.96) -> tuple[np.ndarray, np.ndarray]:
    """The normal-approximation 95 % interval of the mean over axis 0, (lo, hi), clipped
    to [0, 1]; no width for a single trial."""
    values = np.asarray(values, float)
    mean = values.mean(axis=0)
    if len(values) < 2:
        return mean, mean
    half = z * values.std(axis=0, ddof=1) / np.sqrt(len(values))
    return np.clip(mean - half, 0.0, 1.0), np.clip(mean + half, 0.0, 1.0)


def derive_regret(row: dict) -> dict:
    """The columns computed from the measured ones (docs/scores.md, "Regret").

    regret_s_pick = the oracle view's s_pick minus the best true s_pick the trial reached
    (negative: the trial found a better view than the oracle's ring; kept, not clipped).
    extra_iterations = moves to the first truly pickable view beyond the oracle's one
    (empty where none was reached). Rows written before true scoring existed (no
    best_true_s_pick) keep the old definition: the oracle's s_pick minus the final one.
    """
    if row.get("oracle_s_pick") in (None, ""):
        return {**row, "regret_s_pick": "", "extra_iterations": ""}
    oracle = float(row["oracle_s_pick"])
    if row.get("best_true_s_pick") in (None, ""):
        return {
            **row,
            "regret_s_pick": oracle - float(row["final_s_pick"]),
            "extra_iterations": max(int(row["iterations"]) - 1, 0),
        }
    first = int(row["first_true_pickable_view"])
    return {
        **row,
        "regret_s_pick": oracle - float(row["best_true_s_pick"]),
        "extra_iterations": max(first - 1, 0) if first >= 0 else "",
    }
