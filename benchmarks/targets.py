"""DESIGN.md's GPU targets beside the paper and our measurements, from results files only.

    python benchmarks/targets.py   # reads results/perf-gpu/*.json, results/paper-gpu/manifest.json
                                   # writes results/perf-gpu/targets.md
"""

from __future__ import annotations

import json
import pathlib

ROOT = pathlib.Path(__file__).resolve().parent.parent


def _load(path: pathlib.Path) -> dict:
    return json.loads(path.read_text()) if path.is_file() else {}


def _ms(seconds: float) -> str:
    return f"{1e3 * seconds:.2f} ms"


def rows(perf: dict, trials: dict, study: dict) -> list[tuple[str, str, str, str, str, str]]:
    """(what, paper, target, measured, measured / target, where the time goes)."""
    out = []
    stages = study.get("stage_times", {}).get("gsnbv", {})
    gain1 = perf.get("gain_batch_1", {}).get("run_s")
    if gain1:
        out.append(("one candidate evaluation (G_sem, batch 1)", "199 ms", "≤ 0.2 ms", _ms(gain1),
                    f"{gain1 / 0.2e-3:.1f}×",
                    f"not profiled: {perf.get('semantic_targets')} line-of-sight walks of "
                    "≤ ~150 voxels are ~0.2 M voxel reads, microseconds of work; the walk's "
                    "while_loop of 32-step blocks (sequential launches) is the likely cost"))
    step = stages.get("planning_step", {}).get("run_s")
    if step:
        samp = stages["sampling"]["run_s"]
        evals = stages["all_evaluations"]["run_s"]
        out.append(("one GS-NBV planning step", "1,576 ms", "≤ 2 ms", _ms(step),
                    f"{step / 2e-3:.1f}×",
                    f"sampling (ring IK, 30 DLS steps × 8 restarts) {_ms(samp)}, "
                    f"4 evaluations {_ms(evals)}"))
    view = perf.get("one_view_1", {}).get("run_s")
    if view:
        out.append(("one view (render 640² + perception + map update)", "—", "≤ 2 ms", _ms(view),
                    f"{view / 2e-3:.1f}×",
                    f"render {_ms(perf['render_1']['run_s'])}, perception "
                    f"{_ms(perf['perception_1']['run_s'])}, map update "
                    f"{_ms(perf['map_update_1']['run_s'])}"))
    octo, mapped = perf.get("octomap_insert_s"), perf.get("map_update_1", {}).get("run_s")
    if octo and mapped:
        out.append(("map update vs OctoMap insertPointCloud (same cloud)", "—", "≥ 100×",
                    f"{octo / mapped:.1f}× ({_ms(mapped)} vs {_ms(octo)})",
                    f"{100 / (octo / mapped):.1f}× short",
                    "not profiled: 409,600 rays walked in 32-voxel blocks until the last ray "
                    "ends (tens of millions of voxel visits, each an int32 scatter); OctoMap "
                    "on one core of the same machine"))
    if study:
        run, comp = study["run_s"], study["compile_s"]
        out.append(("60-trial study after compile", "—", "≤ 5 s", f"{run:.1f} s",
                    f"{run / 5:.1f}×", ", ".join(
                        f"{p} {t['run_s']:.1f} s" for p, t in study["batch"].items())))
        out.append(("60-trial study with compile", "—", "≤ 60 s", f"{run + comp:.1f} s",
                    f"{(run + comp) / 60:.1f}×",
                    f"compile {comp:.1f} s (3 planners, one compile each)"))
    best = max((v for k, v in perf.items() if k.startswith("gain_batch_")),
               key=lambda v: v.get("evaluations_per_s", 0), default=None)
    if best:
        eps = best["evaluations_per_s"]
        out.append(("candidate evaluations per second, batched", "5 /s", "≥ 100,000 /s",
                    f"{eps:,.0f} /s", f"{100_000 / eps:.1f}× short",
                    "G_sem over a batch of ring poses on a map after 3 views"))
    for key in sorted(trials, key=lambda k: int(k.rsplit("_", 1)[-1]) if k[-1].isdigit() else 0):
        if key.startswith("trials_batch_") and "trials_per_s" in trials[key]:
            t = trials[key]
            out.append((f"GS-NBV trials, batch {t['trials']}", "—", "—",
                        f"{t['trials_per_s']:.1f} trials/s, {t['views_per_s']:.0f} views/s",
                        "—", f"compile {t['compile_s']:.1f} s"))
    return out


def work_lines(work: dict, perf: dict) -> list[str]:
    """The work behind three targets (results/perf-gpu/work.json) and the rate achieved."""
    r, m, g = work["render"], work["map_update"], work["semantic_gain"]
    t_r, t_m = perf["render_1"]["run_s"], perf["map_update_1"]["run_s"]
    t_g = perf["gain_batch_1"]["run_s"]
    return [
        "## The work behind them (counted by `python benchmarks/work_counts.py`)", "",
        "| kernel | work | measured | rate | overhead in the work itself |",
        "|---|---|---|---|---|",
        f"| render 640² | {r['rays']:,} rays × {r['geoms']} geoms = {r['ray_geom_tests']:,} "
        f"tests | {_ms(t_r)} | {r['ray_geom_tests'] / t_r / 1e9:.1f} G tests/s | every ray "
        "tests every geom (no culling) |",
        f"| map update | {m['voxel_visits']:,} voxel visits ({m['rays']:,} rays, longest "
        f"{m['longest_ray']}) | {_ms(t_m)} | {m['voxel_visits'] / t_m / 1e9:.1f} G visits/s | "
        f"the block walk executes {m['block_walk_steps']:,} steps "
        f"({m['block_walk_steps'] / m['voxel_visits']:.2f}× the visits) |",
        f"| G_sem, one candidate | {g['voxel_reads']:,} voxel reads ({g['in_view']} targets in "
        f"view, longest {g['longest_segment']}) | {_ms(t_g)} | "
        f"{g['voxel_reads'] / t_g / 1e6:.0f} M reads/s | "
        f"{-(-g['longest_segment'] // 32)} sequential 32-step blocks: latency, not work |",
        "", "Counts are for Group 1's initial view (noise off) and a ring candidate after "
        "three views; the GPU times are perf.json's (noise on, so its target count differs "
        f"slightly: {perf.get('semantic_targets')}).", ""]


def main() -> None:
    perf = _load(ROOT / "results/perf-gpu/perf.json")
    trials = _load(ROOT / "results/perf-gpu/perf_trials.json")
    study = _load(ROOT / "results/paper-gpu/manifest.json")
    device = perf.get("device_kind") or study.get("device_kind", "?")
    lines = [f"# GPU targets (DESIGN.md) on {device}, paper fidelity (640², 3 mm)", "",
             "| what | paper | target | measured | measured / target | where the time goes |",
             "|---|---|---|---|---|---|"]
    lines += ["| " + " | ".join(r) + " |" for r in rows(perf, trials, study)]
    lines += ["", "Made by `python benchmarks/targets.py` from `results/perf-gpu/perf.json`, "
              "`perf_trials.json` and `results/paper-gpu/manifest.json`. Peers (C "
              f"`mj_multiRay`: {perf.get('c_multiray_s', float('nan')) * 1e3:.0f} ms a view; "
              f"OctoMap: {perf.get('octomap_insert_s', float('nan')) * 1e3:.0f} ms) ran in the "
              "same process on that machine's CPU, one thread.", ""]
    work = _load(ROOT / "results/perf-gpu/work.json")
    if work and perf:
        lines += work_lines(work, perf)
    path = ROOT / "results/perf-gpu/targets.md"
    path.write_text("\n".join(lines))
    print("\n".join(lines))


if __name__ == "__main__":
    main()
