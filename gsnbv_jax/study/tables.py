"""Table III and Table II as Markdown, made from a study folder's files only."""

from __future__ import annotations

import itertools
import math
import pathlib

import numpy as np

from gsnbv_jax.files import loader, output
from gsnbv_jax.planners import catalog
from gsnbv_jax.study import metrics, records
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
    """Table III's layout (success, iterations, pose errors), ours beside the paper's: true
    success first, then the planner's believed success (the paper's verdict is its own)."""
    lines = [
        "| scene | planner | trials | true success (95 % CI) | believed success (95 % CI) | "
        "paper | planning iterations | paper | position error (m) | paper | axis error (°) | "
        "paper |",
        "|---|---|---|---|---|---|---|---|---|---|---|---|",
    ]
    summaries = metrics.summarise(rows)
    for s in sorted(summaries, key=lambda r: (r["scene"], r["planner"])):
        ref = catalog.paper_table3_of(s["planner"], _group_of(s["scene"]))
        true = _rate(s["success_rate"], s["success_lo"], s["success_hi"])
        lines.append(
            f"| {s['scene']} | {_title(s['planner'])} | {s['trials']} | "
            f"{true if s['true_known'] else '—'} | "
            f"{_rate(s['believed_success_rate'], s['believed_lo'], s['believed_hi'])} | "
            f"{_fmt(100 * ref['success'], 0) + ' %' if ref else '—'} | "
            f"{_fmt(s['iterations'], 1)} | {_fmt(ref.get('iterations'), 1)} | "
            f"{_fmt(s['pos_err_m'], 3)} | {_fmt(ref.get('pos_err_m'), 2)} | "
            f"{_fmt(s['axis_err_deg'], 1)} | {_fmt(ref.get('axis_err_deg'), 1)} |"
        )
    note = (
        "True success: the planner stopped on a view it believed pickable and that view is "
        "truly pickable (noise off, ideal labels); believed success: its own s_pick passed "
        "0.9 (docs/scores.md). Iterations and pose errors are means over (true) successful "
        "trials, as the paper's over its successes; the intervals are 95 % Wilson score "
        "intervals."
    )
    if not all(s["true_known"] for s in summaries):
        note += (
            " These trials were written before true success was recorded: their success "
            "is the believed verdict, and true success shows as —."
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
        ref = catalog.paper_table2_of(planner)
        for stage in (s for s in STAGES if s in stages):  # a plugin's: planning_step only
            ours = stages[stage]["run_s"]
            paper = ref.get(stage)
            ratio = "—"
            if paper and ours > 0:
                r = paper / ours
                ratio = f"{r:,.0f}×" if r >= 10 else f"{r:.2f}×"
            lines.append(
                f"| {catalog.title_of(planner)} | "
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
        busy = f" ({t['occupancy']:.0%} busy)" if "occupancy" in t else ""
        lines.append(
            f"| {catalog.title_of(planner)} | {n} | "
            f"{t['chunks']} × {t['chunk_size']}{busy} | {t['compile_s']:.1f} | "
            f"{t['run_s']:.1f} | {n / t['run_s'] if t['run_s'] else 0:.2f} |"
        )
    lines += ["", _study_times(manifest), ""]
    return "\n".join(lines)


def _study_times(manifest: dict) -> str:
    """Table II's last line: where the study's wall time went. Manifests that record the
    compile cache's state come from studies that compile Table II's programs beside the
    trials' (older ones compiled them one by one between the planners)."""
    wall, run, summed = (manifest.get(k, 0) for k in ("wall_s", "run_s", "compile_s"))
    state = manifest.get("compile_cache_state")
    if state is None:
        return (
            f"Study wall time {wall:.1f} s, of which compile {summed:.1f} s and batched run "
            f"{run:.1f} s (stage micro-benchmarks take the rest)."
        )
    return (
        f"Study wall time {wall:.1f} s, compile cache {state}: compile "
        f"{manifest.get('compile_wall_s', 0):.1f} s of wall ({summed:.1f} s of XLA compile "
        f"summed over the threads that compile at once), batched run {run:.1f} s; the rest "
        "is Table II's stages, whose programs compile in the same threads beside the trials' "
        "(their compile times above are those of busy threads) and are timed alone once the "
        "last trial is in."
    )


# view0_state (trial.VIEW0_STATES): a heading and a short row label each.
VIEW0_TITLES = {
    "detected": ("Starts whose first view detected the fruit", "detected"),
    "visible_undetected": (
        "Starts with the fruit visible at the first view but not detected",
        "visible, not detected",
    ),
    "not_visible": ("Starts with the fruit not visible at the first view", "not visible"),
}
PRIOR_BINS_CM = (4.0, 8.0, 10.0, 14.0)  # issue 27, cause 1: the bins the leak showed in


def suite_table(
    rows: list[dict],
    strata_order: list[str] | None = None,
    track_order: list[str] | None = None,
) -> str:
    """suite_table.md: per track (where the suite has tracks) and per view-0 state, each
    planner's true and believed success by stratum and overall, with the planners compared
    two at a time, paired by scene and seed; then the undetected starts by the prior's
    distance from the truth."""
    strata = _ordered(strata_order, (r["stratum"] for r in rows))
    tracks = _ordered(track_order, (r.get("track", "") for r in rows))
    planners = list(dict.fromkeys(r["planner"] for r in rows))  # the study's order
    known = all(metrics.true_known(r) for r in rows)
    lines = [*_suite_intro(known)]
    if tracks != [""]:
        lines += _tracks_together(rows, tracks, planners)
    for track in tracks:
        mine = [r for r in rows if r.get("track", "") == track]
        if mine:
            lines += _track_section(mine, track, strata, planners)
    lines += _prior_section(rows, tracks, planners)
    return "\n".join(lines) + "\n"


def _ordered(order, values) -> list[str]:
    """The manifest's order, then any value it does not name (none is dropped)."""
    seen = list(dict.fromkeys(values))
    return [v for v in (order or []) if v in seen] + [v for v in seen if v not in (order or [])]


def _suite_intro(known: bool) -> list[str]:
    lines = [
        "# Suite study: true and believed success by track, stratum and view-0 state",
        "",
        "True success: the planner stopped on a view it believed pickable and that view is "
        "truly pickable (re-scored with noise off, ideal labels, as the oracle scores). "
        "Believed success: the planner's own verdict (its s_pick passed 0.9). False pickable: "
        "a believed success that is not truly pickable, counted against the believed ones "
        '(docs/scores.md, "True and believed success"). Strata are the oracle pickable '
        "fraction of the reachable true ring (scene statistics only). Iterations, extra "
        "iterations (moves to the first truly pickable view beyond the oracle's one) and "
        "pose errors are means over true successes; regret (oracle s_pick − best true s_pick "
        "reached) is the mean over all trials, negative where a trial beat the oracle's view "
        "(not clipped). Within each table the planners are ranked by true success in its "
        '"all" row; the paired comparisons keep the study\'s planner order.',
        "",
        PAIRED_NOTE,
        "",
    ]
    if not known:
        lines += [
            "This folder's trials were written before true success was recorded: their "
            "success is the planner's belief, so true success and false pickable show as —, "
            "planners are ranked and compared by believed success, iterations and pose "
            "errors are over believed successes, and regret is oracle s_pick − final s_pick.",
            "",
        ]
    return lines


def _track_section(rows, track: str, strata: list[str], planners: list[str]) -> list[str]:
    """One track's tables: all starts and each view-0 state by stratum, then the paired
    comparisons per stratum and per view-0 state."""
    here = [s for s in strata if any(r["stratum"] == s for r in rows)]
    scenes = len({r["scene"] for r in rows})
    name = f"Track {track}" if track else "All scenes"
    lines = [f"## {name}: {scenes} scenes, {len(rows)} trials", ""]
    ranked = _ranked(rows, planners)
    lines += ["### All starts, by stratum", "", *_ranking_line(rows, ranked), ""]
    lines += _planner_table("stratum", _by_stratum(rows, here), ranked)
    states = _view0_groups(rows)
    for state, mine in states:
        lines += ["", f"### {_view0(state)[0]}, by stratum", ""]
        lines += _planner_table("stratum", _by_stratum(mine, here), _ranked(mine, planners))
    if not states:
        lines += ["", "The view-0 state is not recorded in these trials (an older folder)."]
    groups = _by_stratum(rows, here) + [(f"view 0: {_view0(s)[1]}", m) for s, m in states]
    return [*lines, "", *_paired_lines(groups, planners, name), ""]


def _view0(state: str) -> tuple[str, str]:
    return VIEW0_TITLES.get(state, (f"Starts in view-0 state {state}", state))


def _by_stratum(rows: list[dict], strata: list[str]) -> list[tuple[str, list[dict]]]:
    groups = [(s, [r for r in rows if r["stratum"] == s]) for s in strata]
    return [g for g in groups if g[1]] + [("all", rows)]


def _view0_groups(rows: list[dict]) -> list[tuple[str, list[dict]]]:
    """The trials by view-0 state, in VIEW0_TITLES' order; none in a folder without it."""
    if not all(_present(r, "view0_state") for r in rows):
        return []
    states = _ordered(list(VIEW0_TITLES), (r["view0_state"] for r in rows))
    return [(s, [r for r in rows if r["view0_state"] == s]) for s in states]


def _tracks_together(rows, tracks: list[str], planners: list[str]) -> list[str]:
    """Each track's "all" row and both tracks together, with the paired comparisons per
    track and per view-0 state over both tracks."""
    lines = ["## All tracks: each track and both together", ""]
    groups = [(t, [r for r in rows if r.get("track", "") == t]) for t in tracks]
    groups = [*(g for g in groups if g[1]), ("all", rows)]
    ranked = _ranked(rows, planners)
    lines += [*_ranking_line(rows, ranked), ""]
    lines += _planner_table("track", groups, ranked)
    states = [(f"view 0: {_view0(s)[1]}", m) for s, m in _view0_groups(rows)]
    paired = _paired_lines([*groups, *states], planners, "All tracks", label="track")
    return [*lines, "", *paired, ""]


def _ranked(rows: list[dict], planners: list[str]) -> list[str]:
    """The planners by success over these rows, best first (ties: the study's order)."""
    rate = {s["planner"]: s["success_rate"] for s in _summaries(rows).values()}
    present = [p for p in planners if p in rate]
    return sorted(present, key=lambda p: (-rate[p], present.index(p)))


def _ranking_line(rows: list[dict], ranked: list[str]) -> list[str]:
    summaries = _summaries(rows)
    what = "true" if all(metrics.true_known(r) for r in rows) else "believed"
    order = ", ".join(
        f"{k + 1}. {_title(p)} {100 * summaries[p]['success_rate']:.0f} %"
        for k, p in enumerate(ranked)
    )
    return [f"Ranked by {what} success over all these trials: {order}."]


def _summaries(rows: list[dict]) -> dict[str, dict]:
    """metrics.summarise per planner over all the rows given (their scenes together)."""
    together = metrics.summarise([{**r, "scene": "all"} for r in rows], keys=("planner", "scene"))
    return {s["planner"]: s for s in together}


def _planner_table(label: str, groups, planners: list[str]) -> list[str]:
    lines = [
        f"| {label} | planner | trials | scenes | true success (95 % CI) | believed success "
        "(95 % CI) | false pickable, of believed | iterations | extra iterations | regret "
        "s_pick | pos. error (m) | axis error (deg) |",
        "|---|---|---|---|---|---|---|---|---|---|---|---|",
    ]
    for name, members in groups:
        summaries = _summaries(members)
        for planner in planners:
            if planner in summaries:
                mine = [r for r in members if r["planner"] == planner]
                lines.append(_planner_row(name, planner, mine, summaries[planner]))
    return lines


def _planner_row(name: str, planner: str, mine: list[dict], s: dict) -> str:
    regrets = [float(r["regret_s_pick"]) for r in mine if _present(r, "regret_s_pick")]
    extra = [
        float(r["extra_iterations"])
        for r in mine
        if _present(r, "extra_iterations") and metrics.truthy(r["success"])
    ]
    true = _rate(s["success_rate"], s["success_lo"], s["success_hi"]) if s["true_known"] else "—"
    false = (
        f"{s['false_pickable']} of {s['believed_successes']}"
        f" ({_fmt(100 * s['false_pickable_share'], 0)} %)"
        if s["true_known"]
        else "—"
    )
    return (
        f"| {name} | {_title(planner)} | {s['trials']} | {len({r['scene'] for r in mine})} | "
        f"{true} | {_rate(s['believed_success_rate'], s['believed_lo'], s['believed_hi'])} | "
        f"{false} | {_fmt(s['iterations'])} | {_mean(extra, 2)} | {_mean(regrets, 3)} | "
        f"{_fmt(s['pos_err_m'], 3)} | {_fmt(s['axis_err_deg'], 1)} |"
    )


def _rate(rate: float, lo: float, hi: float) -> str:
    return f"{100 * rate:.0f} % ({100 * lo:.0f}–{100 * hi:.0f})"


def _mean(values: list[float], digits: int) -> str:
    return _fmt(float(np.mean(values)) if values else None, digits)


def _title(planner: str) -> str:
    return catalog.title_of(planner)


PAIRED_NOTE = (
    "Paired comparisons: success of the first planner minus the second, in percentage "
    "points, the mean over the scene × seed cells both ran (their random keys are the same "
    "per scene and seed), with a 95 % crossed two-way bootstrap interval that resamples "
    "scenes and seeds independently (metrics.paired_two_way_difference). Trials of one "
    "scene, or of one seed, are not independent, so the Wilson intervals of the tables are "
    "too narrow to compare planners by. Separated: the interval excludes 0; not separated: "
    "it contains 0 and does not tell the two apart. Scenes better / worse / tied compare "
    "each scene's mean over its seeds."
)


def _paired_lines(groups, planners: list[str], name: str, label: str = "stratum") -> list[str]:
    """The planners compared two at a time, paired by (scene, seed) cell, per group of
    trials (PAIRED_NOTE)."""
    if len(planners) < 2:
        return []
    lines = [
        f"### {name}: planners compared, paired by scene and seed",
        "",
        f"| {label} or view-0 state | first − second | true success difference (pp, 95 % "
        "CI) | true: separated? | believed success difference (pp, 95 % CI) | believed: "
        "separated? | scenes first better / worse / tied | scene × seed cells |",
        "|---|---|---|---|---|---|---|---|",
    ]
    for group, members in groups:
        for i, first in enumerate(planners):
            for second in planners[i + 1 :]:
                lines += _paired_row(group, members, first, second)
    return lines


def _paired_row(label: str, rows: list[dict], first: str, second: str) -> list[str]:
    known = all(metrics.true_known(r) for r in rows)
    believed_cells = metrics.paired_cells(rows, first, second, "believed")
    if not believed_cells:
        return []
    b = metrics.paired_two_way_difference(believed_cells)
    t = (
        metrics.paired_two_way_difference(metrics.paired_cells(rows, first, second))
        if known
        else None
    )
    shown = t or b
    return [
        f"| {label} | {_title(first)} − {_title(second)} | {_difference(t)} | "
        f"{_separated(t)} | {_difference(b)} | {_separated(b)} | "
        f"{shown['better']} / {shown['worse']} / {shown['tied']} | {b['cells']} |"
    ]


def _difference(d: dict | None) -> str:
    if d is None:
        return "—"
    return f"{100 * d['difference']:+.1f} ({100 * d['lo']:+.1f} to {100 * d['hi']:+.1f})"


def _separated(d: dict | None) -> str:
    return "—" if d is None else ("separated" if d["separated"] else "not separated")


def _prior_section(rows: list[dict], tracks: list[str], planners: list[str]) -> list[str]:
    """Undetected starts binned by the no-detection prior's distance from the true fruit:
    a planner blind to the truth should not succeed more where the prior is closer."""
    undetected = [r for r in rows if _undetected_with_prior(r)]
    lines = ["## Undetected starts and the prior's distance from the truth", ""]
    if not all(_present(r, "view0_state") and "prior_error_m" in r for r in rows):
        return [*lines, "Not recorded: these trials predate view0_state and prior_error_m."]
    if not undetected:
        return [*lines, "Every trial's first view detected the fruit."]
    edges = _bin_labels()
    lines += [
        "Trials whose first view did not detect the fruit (visible but not detected, or not "
        "visible): true success and n per bin of prior_error_m, the distance of the "
        "no-detection prior from the true fruit. A planner blind to the truth succeeds no "
        "more often where the prior happens to lie closer than its error model implies.",
        "",
        "| track | planner | " + " | ".join(edges) + " | all |",
        "|---|---|" + "---|" * (len(edges) + 1),
    ]
    for track in tracks:
        mine = [r for r in undetected if r.get("track", "") == track]
        for planner in planners:
            lines += _prior_row(
                track or "all", planner, [r for r in mine if r["planner"] == planner]
            )
    return lines


def _bin_labels() -> list[str]:
    """PRIOR_BINS_CM's bins as column heads: ≤ 4 cm, 4–8 cm, ..., > 14 cm."""
    e = [f"{x:g}" for x in PRIOR_BINS_CM]
    return [f"≤ {e[0]} cm", *(f"{a}–{b} cm" for a, b in itertools.pairwise(e)), f"> {e[-1]} cm"]


def _undetected_with_prior(row: dict) -> bool:
    if not (_present(row, "view0_state") and _present(row, "prior_error_m")):
        return False
    return row["view0_state"] != "detected" and math.isfinite(float(row["prior_error_m"]))


def _prior_row(track: str, planner: str, mine: list[dict]) -> list[str]:
    if not mine:
        return []
    bins: list[list[dict]] = [[] for _ in range(len(PRIOR_BINS_CM) + 1)]
    for r in mine:
        cm = 100 * float(r["prior_error_m"])
        bins[int(np.searchsorted(PRIOR_BINS_CM, cm, side="left"))].append(r)
    cells = [_bin_cell(b) for b in [*bins, mine]]
    return [f"| {track} | {_title(planner)} | " + " | ".join(cells) + " |"]


def _bin_cell(members: list[dict]) -> str:
    if not members:
        return "— (n 0)"
    ok = sum(metrics.truthy(r["success"]) for r in members)
    return f"{100 * ok / len(members):.0f} % (n {len(members)})"


def write_tables(out_dir: pathlib.Path) -> None:
    rows = records.read_trials(out_dir / "trials.csv")
    manifest = loader.load_json(out_dir / "manifest.json", records.MANIFEST)
    text = table3(rows)
    static = manifest.get("fixed_static") or {}
    if static:  # say which settings differ from the paper's text (e.g. --variant authors)
        settings = ", ".join(f"{k} = {str(v).lower()}" for k, v in sorted(static.items()))
        text = text.replace(
            "\n\n", f"\n\nSettings that differ from the defaults: {settings}.\n\n", 1
        )
    output.atomic_write_text(out_dir / "table3.md", text)
    output.atomic_write_text(out_dir / "table2.md", table2(manifest))
    if loader.present(out_dir / "views.csv"):
        views = records.read_views(out_dir / "views.csv")
        output.atomic_write_text(out_dir / "detection.md", detection_table(views, manifest))
    if rows and "stratum" in rows[0]:
        suite = manifest.get("suite") or {}
        text = suite_table(rows, suite.get("strata") or None, suite.get("tracks") or None)
        output.atomic_write_text(out_dir / "suite_table.md", text)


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
                f"| {scene} | {catalog.title_of(planner)} | {len(rows)} | "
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


# points.csv's verdict columns beside success_rate (metrics.summarise): true_known false
# marks a point whose trials predate true success (its success_rate is then believed).
VERDICT_FIELDS = (
    "true_known",
    "believed_success_rate",
    "believed_lo",
    "believed_hi",
    "false_pickable_rate",
)


def write_sweep_tables(spec: SweepSpec, out_dir: pathlib.Path, trial_rows: list[dict]) -> None:
    """points.csv and summary.md of a sweep folder, from its trial rows."""
    points = point_rows(spec, trial_rows)
    output.atomic_write_text(out_dir / "points.csv", records.csv_text(points, point_fields(spec)))
    text = summary_markdown(spec, points) + ranking_by_setting(spec, trial_rows)
    output.atomic_write_text(out_dir / "summary.md", text)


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
                        *VERDICT_FIELDS,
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
        *VERDICT_FIELDS,
        "iterations",
        "pos_err_m",
        "axis_err_deg",
        "final_unoccluded",
        "regret_s_pick",
        "extra_iterations",
    )


def summary_markdown(spec: SweepSpec, points: list[dict], top: int = 10) -> str:
    """The best points over all scenes, per planner, ranked by true success (ties: fewer
    iterations first), believed success beside it; a knob another planner owns shows as ·."""
    axes = [a.name for a in spec.axes]
    lines = [
        f"# Sweep {spec.name}: best points ({spec.preset} preset, {spec.trials} trials per "
        "point and scene)",
        "",
        "| planner | point | "
        + " | ".join(with_unit(a) for a in axes)
        + " | true success (95 % CI) | believed success (95 % CI) | planning iterations | "
        "regret in s_pick (0–1) |",
        "|---" * (len(axes) + 6) + "|",
    ]
    overall = [p for p in points if p["scene"] == "all"]
    for planner in spec.planners:
        mine = [p for p in overall if p["planner"] == planner]
        mine.sort(key=lambda p: (-p["success_rate"], _nan_last(p["iterations"])))
        for p in mine[:top]:
            true = _rate(p["success_rate"], p["success_lo"], p["success_hi"])
            lines.append(
                f"| {_title(planner)} | {p['point']} | "
                + " | ".join(plain(p[a]) if uses(planner, a) else "·" for a in axes)
                + f" | {true if metrics.truthy(p.get('true_known', True)) else '—'} | "
                f"{_rate(p['believed_success_rate'], p['believed_lo'], p['believed_hi'])} | "
                f"{_fmt(p['iterations'], 2)} | {_fmt(p['regret_s_pick'], 3)} |"
            )
    if not all(metrics.truthy(p.get("true_known", True)) for p in overall):
        lines += [
            "",
            "Trials written before true success was recorded: their success is the "
            "planner's belief, the points are ranked by it, and true success shows as —.",
        ]
    return "\n".join(lines) + "\n"


def ranking_by_setting(spec: SweepSpec, trial_rows: list[dict]) -> str:
    """Does the planners' ranking hold across the sweep? For each setting of the swept
    knobs that every planner reads (all axes shared), the planners ranked by true success
    and each pair compared paired by scene and seed (PAIRED_NOTE): ahead, behind or not
    separated. Empty for one planner, or where a swept knob is one planner's own."""
    axes = [a.name for a in spec.axes]
    if len(spec.planners) < 2 or not axes or any(owner_of(a) for a in axes):
        return ""
    setting_of = {p.index: tuple(value_label(v) for _, v in p.values) for p in spec.points}
    settings: dict[tuple, list[dict]] = {}
    for r in trial_rows:
        settings.setdefault(setting_of[int(r["point"])], []).append(r)
    pairs = list(itertools.combinations(spec.planners, 2))
    what = "true" if all(metrics.true_known(r) for r in trial_rows) else "believed"
    lines = [
        "",
        "## The ranking at each setting",
        "",
        f"Planners ranked by {what} success at each setting of the swept knobs; each pair's "
        "difference in pp paired by scene and seed, with its 95 % two-way bootstrap "
        "interval: the first is ahead or behind where the interval excludes 0, else the "
        "two are not separated (tie).",
        "",
        "| "
        + " | ".join(with_unit(a) for a in axes)
        + f" | ranked by {what} success | "
        + " | ".join(f"{_title(a)} − {_title(b)}" for a, b in pairs)
        + " |",
        "|---" * (len(axes) + 1 + len(pairs)) + "|",
    ]
    verdicts = {pair: {"ahead": 0, "behind": 0, "tie": 0} for pair in pairs}
    for setting in sorted(settings, key=lambda v: [_sort_key(x) for x in v]):
        rows = settings[setting]
        present = [p for p in spec.planners if any(r["planner"] == p for r in rows)]
        rate = {p: s["success_rate"] for p, s in _summaries(rows).items()}
        ranked = ", ".join(f"{_title(p)} {100 * rate[p]:.0f} %" for p in _ranked(rows, present))
        cells = []
        for pair in pairs:
            diffs = metrics.paired_cells(rows, *pair, verdict=what)
            if not diffs:
                cells.append("—")
                continue
            d = metrics.paired_two_way_difference(diffs)
            word = "tie" if not d["separated"] else ("ahead" if d["difference"] > 0 else "behind")
            verdicts[pair][word] += 1
            cells.append(f"{_difference(d)} {word}")
        lines.append(
            "| "
            + " | ".join(plain(v) for v in setting)
            + f" | {ranked} | "
            + " | ".join(cells)
            + " |"
        )
    lines += ["", "Over the settings:"]
    for (a, b), n in verdicts.items():
        lines.append(
            f"- {_title(a)} − {_title(b)}: ahead at {n['ahead']}, behind at {n['behind']}, "
            f"not separated at {n['tie']}."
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


def _sort_key(value) -> tuple:
    """Numbers in numeric order, then anything else by its text."""
    try:
        return (0, float(value), "")
    except (TypeError, ValueError):
        return (1, 0.0, str(value))


def _nan_last(x: float) -> float:
    return float("inf") if x != x else x
