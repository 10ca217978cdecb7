"""Table III and Table II as Markdown, made from a study folder's files only."""

from __future__ import annotations

import json
import math
import pathlib

import numpy as np

from gsnbv_jax.study import io, metrics, records
from gsnbv_jax.study.spec import SweepSpec, owner_of, value_label, with_unit
from gsnbv_jax.study.timing import STAGES

STAGE_TITLES = {
    "sampling": "viewpoint sampling",
    "one_evaluation": "one candidate evaluation",
    "all_evaluations": "all candidate evaluations",
    "selection": "next-best-view selection",
    "planning_step": "whole planning step",
}


def _fmt(value: float, digits: int = 2) -> str:
    return (
        "—"
        if value is None or (isinstance(value, float) and math.isnan(value))
        else (f"{value:.{digits}f}")
    )


def _group_of(scene: str) -> int | None:
    return {"paper_group1": 1, "paper_group2": 2}.get(scene)


def table3(rows: list[dict]) -> str:
    """Table III's layout (success, iterations, pose errors), ours beside the paper's."""
    lines = [
        "| scene | planner | trials | success (95 % CI) | paper | planning iterations | "
        "paper | position error (m) | paper | axis error (°) | paper |",
        "|---|---|---|---|---|---|---|---|---|---|---|",
    ]
    for s in sorted(metrics.summarise(rows), key=lambda r: (r["scene"], r["planner"])):
        ref = metrics.PAPER_TABLE3.get((s["planner"], _group_of(s["scene"])), {})
        lines.append(
            f"| {s['scene']} | {metrics.PLANNER_TITLES.get(s['planner'], s['planner'])} | "
            f"{s['trials']} | {100 * s['success_rate']:.0f} % ({100 * s['success_lo']:.0f}–"
            f"{100 * s['success_hi']:.0f}) | "
            f"{_fmt(100 * ref['success'], 0) + ' %' if ref else '—'} | "
            f"{_fmt(s['iterations'], 1)} | {_fmt(ref.get('iterations'), 1)} | "
            f"{_fmt(s['pos_err_m'], 3)} | {_fmt(ref.get('pos_err_m'), 2)} | "
            f"{_fmt(s['axis_err_deg'], 1)} | {_fmt(ref.get('axis_err_deg'), 1)} |"
        )
    note = (
        "Iterations and pose errors are means over successful trials (as the paper); "
        "the interval is a 95 % Wilson score interval."
    )
    return "\n".join(["# Table III: planner performance", "", *lines, "", note, ""])


def table2(manifest: dict) -> str:
    """Time per sub-process: each stage jitted alone at batch 1, compile time apart."""
    device = manifest.get("device_kind", "?")
    lines = [
        f"# Table II: time per sub-process ({device}, {manifest.get('preset')} preset)",
        "",
        "| planner | sub-process | ours (ms) | compile (s) | paper (ms) | paper / ours |",
        "|---|---|---|---|---|---|",
    ]
    for planner, stages in manifest.get("stage_times", {}).items():
        ref = metrics.PAPER_TABLE2.get(planner, {})
        for stage in (s for s in STAGES if s in stages):  # a plugin's: planning_step only
            ours = stages[stage]["run_s"]
            paper = ref.get(stage)
            ratio = "—"
            if paper and ours > 0:
                r = paper / ours
                ratio = f"{r:,.0f}×" if r >= 10 else f"{r:.2f}×"
            lines.append(
                f"| {metrics.PLANNER_TITLES.get(planner, planner)} | "
                f"{STAGE_TITLES[stage]} | {1e3 * ours:.3f} | "
                f"{stages[stage]['compile_s']:.2f} | "
                f"{_fmt(1e3 * paper if paper is not None else None, 0)} | {ratio} |"
            )
    lines += [
        "",
        "Batched study (all trials of a planner per compiled call):",
        "",
        "| planner | trials | chunks × size | compile (s) | run (s) | trials/s |",
        "|---|---|---|---|---|---|",
    ]
    for planner, t in manifest.get("batch", {}).items():
        n = t.get("trials", 0)
        lines.append(
            f"| {metrics.PLANNER_TITLES.get(planner, planner)} | {n} | "
            f"{t['chunks']} × {t['chunk_size']} | {t['compile_s']:.1f} | "
            f"{t['run_s']:.1f} | {n / t['run_s'] if t['run_s'] else 0:.2f} |"
        )
    lines += [
        "",
        f"Study wall time {manifest.get('wall_s', 0):.1f} s, of which compile "
        f"{manifest.get('compile_s', 0):.1f} s and batched run {manifest.get('run_s', 0):.1f}"
        " s (stage micro-benchmarks take the rest).",
        "",
    ]
    return "\n".join(lines)


def suite_table(rows: list[dict], strata_order: list[str] | None = None) -> str:
    """suite_table.md: per stratum and overall, each planner's success (95 % Wilson
    interval), mean iterations (successes), mean regret against the oracle view's s_pick
    and extra iterations over the oracle's one move, and pose errors (successes)."""
    strata = strata_order or sorted({r["stratum"] for r in rows})
    lines = [
        "# Suite study: success and cost by difficulty stratum",
        "",
        "Strata are the oracle pickable fraction of the reachable true ring (scene statistics "
        "only). Iterations, extra iterations and pose errors are means over successful "
        "trials; regret (oracle s_pick - final s_pick) is over all trials.",
        "",
        "| stratum | planner | scenes | trials | success (95 % CI) | iterations | "
        "extra iterations | regret s_pick | pos. error (m) | axis error (deg) |",
        "|---|---|---|---|---|---|---|---|---|---|",
    ]
    planners = list(dict.fromkeys(r["planner"] for r in rows))
    for stratum in [*strata, "all"]:
        for planner in planners:
            mine = [r for r in rows if r["planner"] == planner and stratum in ("all", r["stratum"])]
            if not mine:
                continue
            (summary,) = metrics.summarise(
                [{**r, "scene": "x"} for r in mine], keys=("planner", "scene")
            )
            regrets = [float(r["regret_s_pick"]) for r in mine if _present(r, "regret_s_pick")]
            extra = [
                float(r["extra_iterations"])
                for r in mine
                if _present(r, "extra_iterations") and metrics.truthy(r["success"])
            ]
            lines.append(
                f"| {stratum} | {metrics.PLANNER_TITLES.get(planner, planner)} | "
                f"{len({r['scene'] for r in mine})} | {summary['trials']} | "
                f"{100 * summary['success_rate']:.0f} % ({100 * summary['success_lo']:.0f}–"
                f"{100 * summary['success_hi']:.0f}) | {_fmt(summary['iterations'])} | "
                f"{_fmt(float(np.mean(extra)) if extra else None)} | "
                f"{_fmt(float(np.mean(regrets)) if regrets else None, 3)} | "
                f"{_fmt(summary['pos_err_m'], 3)} | {_fmt(summary['axis_err_deg'], 1)} |"
            )
    return "\n".join([*lines, "", *_paired_lines(rows, strata, planners)]) + "\n"


def _paired_lines(rows: list[dict], strata: list[str], planners: list[str]) -> list[str]:
    """The planners compared two at a time, paired by scene (metrics.paired_scene_difference)."""
    if len(planners) < 2:
        return []
    lines = [
        "## Planners compared, paired by scene",
        "",
        "Success of the first planner minus the second: the mean over scenes of the "
        "per-scene difference in success rate, in percentage points, with a 95 % bootstrap "
        "interval that resamples scenes (trials of one scene are not independent, so the "
        "intervals above are too narrow to compare planners by). An interval that contains "
        "0 does not tell the two apart.",
        "",
        "| stratum | first − second | difference (pp, 95 % CI) | scenes first better / "
        "worse / tied |",
        "|---|---|---|---|",
    ]
    rate = {(s["planner"], s["scene"]): s["success_rate"] for s in metrics.summarise(rows)}
    stratum_of = {r["scene"]: r["stratum"] for r in rows}
    title = metrics.PLANNER_TITLES
    for stratum in [*strata, "all"]:
        scenes = sorted(s for s, st in stratum_of.items() if stratum in ("all", st))
        for i, first in enumerate(planners):
            for second in planners[i + 1 :]:
                both = [s for s in scenes if (first, s) in rate and (second, s) in rate]
                if not both:
                    continue
                d = metrics.paired_scene_difference(
                    [rate[(first, s)] for s in both], [rate[(second, s)] for s in both]
                )
                lines.append(
                    f"| {stratum} | {title.get(first, first)} − {title.get(second, second)} | "
                    f"{100 * d['difference']:+.1f} ({100 * d['lo']:+.1f} to "
                    f"{100 * d['hi']:+.1f}) | {d['better']} / {d['worse']} / {d['tied']} |"
                )
    return lines


def write_tables(out_dir: pathlib.Path) -> None:
    rows = records.read_csv(out_dir / "trials.csv")
    manifest = json.loads((out_dir / "manifest.json").read_text())
    text = table3(rows)
    static = manifest.get("fixed_static") or {}
    if static:  # say which settings differ from the paper's text (e.g. --variant authors)
        settings = ", ".join(f"{k} = {str(v).lower()}" for k, v in sorted(static.items()))
        text = text.replace(
            "\n\n", f"\n\nSettings that differ from the defaults: {settings}.\n\n", 1
        )
    io.atomic_write_text(out_dir / "table3.md", text)
    io.atomic_write_text(out_dir / "table2.md", table2(manifest))
    if (out_dir / "views.csv").is_file():
        views = records.read_csv(out_dir / "views.csv")
        io.atomic_write_text(out_dir / "detection.md", detection_table(views, manifest))
    if rows and "stratum" in rows[0]:
        order = list((manifest.get("suite") or {}).get("strata", [])) or None
        io.atomic_write_text(out_dir / "suite_table.md", suite_table(rows, order))


def detection_table(views: list[dict], manifest: dict | None = None) -> str:
    """How often discoverability failed: views with s_dis = 0 (fruit or peduncle not
    detected, or the two more than 5 px apart; docs/scores.md), per scene and planner and
    overall, and the trials with at least one such view."""
    sensor = (manifest or {}).get("sensor", "?")
    groups: dict[tuple[str, str], list[dict]] = {}
    for v in views:
        groups.setdefault((v["scene"], v["planner"]), []).append(v)
        groups.setdefault(("all", v["planner"]), []).append(v)
    lines = [
        f"# Discoverability: views with s_dis = 0 (sensor: {sensor})",
        "",
        "| scene | planner | views | s_dis = 0 views | trials | trials with an s_dis = 0 view |",
        "|---|---|---|---|---|---|",
    ]
    scenes = sorted({k[0] for k in groups if k[0] != "all"}) + ["all"]
    planners = list(dict.fromkeys(v["planner"] for v in views))  # the study's order
    for scene in scenes:
        for planner in planners:
            rows = groups.get((scene, planner))
            if not rows:
                continue
            missed = [r for r in rows if float(r["s_dis"]) == 0.0]
            trials = {(r["scene"], r["seed"]) for r in rows}
            hit = {(r["scene"], r["seed"]) for r in missed}
            lines.append(
                f"| {scene} | {metrics.PLANNER_TITLES.get(planner, planner)} | {len(rows)} | "
                f"{len(missed)} ({100 * len(missed) / len(rows):.0f} %) | {len(trials)} | "
                f"{len(hit)} ({100 * len(hit) / len(trials):.0f} %) |"
            )
    lines += [
        "",
        "Every view a trial took, the initial view included. s_dis = 0: the fruit or the "
        "peduncle was not detected, or the two were more than 5 px apart (docs/scores.md).",
    ]
    return "\n".join(lines) + "\n"


# ------------------------------------------------------------------ sweeps


def write_sweep_tables(spec: SweepSpec, out_dir: pathlib.Path, trial_rows: list[dict]) -> None:
    """points.csv and summary.md of a sweep folder, from its trial rows."""
    points = point_rows(spec, trial_rows)
    io.atomic_write_text(out_dir / "points.csv", records.csv_text(points, point_fields(spec)))
    io.atomic_write_text(out_dir / "summary.md", summary_markdown(spec, points))


def point_rows(spec: SweepSpec, trial_rows: list[dict]) -> list[dict]:
    """points.csv: per point x scene, and per point over all its scenes ("all")."""
    by_scene = metrics.summarise(trial_rows, keys=("point", "scene"))
    overall = metrics.summarise(
        [{**r, "scene": "all"} for r in trial_rows], keys=("point", "scene")
    )
    groups: dict[tuple[int, str], list[dict]] = {}
    for r in trial_rows:  # each row counts for its scene and for "all"
        for scene in (r["scene"], "all"):
            groups.setdefault((int(r["point"]), scene), []).append(r)
    out = []
    for summary in overall + by_scene:
        point = spec.points[int(summary["point"])]
        members = groups[(point.index, summary["scene"])]
        regrets = [float(r["regret_s_pick"]) for r in members if _present(r, "regret_s_pick")]
        extra = [
            float(r["extra_iterations"])
            for r in members
            if _present(r, "extra_iterations") and metrics.truthy(r["success"])
        ]
        out.append(
            {
                "point": point.index,
                "planner": point.planner,
                "scene": summary["scene"],
                **{k: value_label(v) for k, v in point.values},
                **{
                    k: summary[k]
                    for k in (
                        "trials",
                        "success_rate",
                        "success_lo",
                        "success_hi",
                        "iterations",
                        "pos_err_m",
                        "axis_err_deg",
                        "final_unoccluded",
                    )
                },
                "regret_s_pick": float(np.mean(regrets)) if regrets else float("nan"),
                "extra_iterations": float(np.mean(extra)) if extra else float("nan"),
            }
        )
    out.sort(key=lambda r: (r["point"], r["scene"] != "all", r["scene"]))
    return out


def _present(row: dict, field: str) -> bool:
    return row.get(field) not in (None, "")


def point_fields(spec: SweepSpec) -> tuple[str, ...]:
    return (
        "point",
        "planner",
        "scene",
        *(a.name for a in spec.axes),
        "trials",
        "success_rate",
        "success_lo",
        "success_hi",
        "iterations",
        "pos_err_m",
        "axis_err_deg",
        "final_unoccluded",
        "regret_s_pick",
        "extra_iterations",
    )


def summary_markdown(spec: SweepSpec, points: list[dict], top: int = 10) -> str:
    """The best points over all scenes, per planner (ties: fewer iterations first); a knob
    another planner owns shows as ·."""
    axes = [a.name for a in spec.axes]
    lines = [
        f"# Sweep {spec.name}: best points ({spec.preset} preset, {spec.trials} trials per "
        "point and scene)",
        "",
        "| planner | point | "
        + " | ".join(with_unit(a) for a in axes)
        + " | success (95 % CI) | planning iterations | regret in s_pick (0–1) |",
        "|---" * (len(axes) + 5) + "|",
    ]
    for planner in spec.planners:
        mine = [p for p in points if p["scene"] == "all" and p["planner"] == planner]
        mine.sort(key=lambda p: (-p["success_rate"], _nan_last(p["iterations"])))
        for p in mine[:top]:
            lines.append(
                f"| {metrics.PLANNER_TITLES.get(planner, planner)} | {p['point']} | "
                + " | ".join(plain(p[a]) if uses(planner, a) else "·" for a in axes)
                + f" | {100 * p['success_rate']:.0f} % ({100 * p['success_lo']:.0f}–"
                f"{100 * p['success_hi']:.0f}) | {_fmt(p['iterations'], 2)} | "
                f"{_fmt(p['regret_s_pick'], 3)} |"
            )
    return "\n".join(lines) + "\n"


# Parameters only one baseline reads (by name); every other parameter may matter to all.
def uses(planner: str, name: str) -> bool:
    """False for a knob that belongs to another planner (shown as · in summaries)."""
    owner = owner_of(name)
    return owner is None or owner == planner


def plain(value) -> str:
    """A swept value as a plain number: no exponent (549908000, not 5.49908e+08), at
    most 6 significant digits; anything not a number as it is."""
    try:
        x = float(value)
    except (TypeError, ValueError):
        return str(value)
    if math.isnan(x) or math.isinf(x):
        return str(value)
    if x == int(x) and abs(x) >= 1:
        return str(int(round(x)))
    return np.format_float_positional(x, precision=6, unique=False, fractional=False, trim="-")


def _nan_last(x: float) -> float:
    return float("inf") if x != x else x
