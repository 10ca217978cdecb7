"""DESIGN.md's GPU targets beside the paper and our measurements, from results files only.

python benchmarks/targets.py   # reads results/perf-gpu/*.json, results/paper-gpu/manifest.json,
                               # results/paper-quick-cpu/manifest.json
                               # writes results/perf-gpu/targets.md and targets.json

``--out DIR`` writes targets.md and targets.json to DIR instead (tests/test_benchmarks_smoke.py).
"""

from __future__ import annotations

import argparse
import json
import pathlib

ROOT = pathlib.Path(__file__).resolve().parent.parent


def _load(path: pathlib.Path) -> dict:
    return json.loads(path.read_text()) if path.is_file() else {}


def _ms(seconds: float) -> str:
    return f"{1e3 * seconds:.2f} ms"


def _over(measured: float, target: float) -> str:
    """A lower-is-better figure against its target."""
    r = measured / target
    return f"{r:.2f}× (met)" if r <= 1 else f"{r:.1f}× over"


def _ratio(target: float, measured: float) -> str:
    """A higher-is-better figure against its target."""
    if measured >= target:
        return f"met, {measured / target:.1f}× the target"
    return f"{target / measured:.1f}× short"


def kernels_of(d: dict) -> str:
    """Which kernels a benchmark file was measured with (its own fields say)."""
    if d.get("kernels") and d.get("pallas"):
        return "Pallas walks and ray casting"
    if d.get("pallas_walk"):
        return "Pallas walks, XLA ray casting"
    return "XLA walks and ray casting"


def _first_run(profile: dict) -> dict:
    runs = profile.get("runs", {})
    return next(iter(runs.values()), {})


def profiled(profiles: list[dict], stage: str) -> str:
    """One stage's trace summary: launches, GPU time, top kernel (first profile that has it)."""
    found = [(i, _first_run(prof).get(stage)) for i, prof in enumerate(profiles)]
    found = [(i, p) for i, p in found if p and "kernels_per_call" in p]
    if not found:
        return "not profiled"
    i, p = found[0]
    older = " (profile_walks_only.json: XLA ray casting)" if i else ""
    top = p["top_kernels"][0]
    return (
        f"profile: {p['kernels_per_call']:.0f} kernel launches, {_ms(p['kernel_s_per_call'])}"
        f" of GPU time in {_ms(p['run_s'])} ({100 * p['busy']:.0f} % busy); largest "
        f"`{top['name'][:40]}` ×{top['per_call']:.0f} {top['us_per_call'] / 1e3:.2f} ms" + older
    )


def _row(what, target, measured, unit, met, source, d: dict, note="") -> dict:
    """One target as data (targets.json); measured None = not measured yet."""
    return {
        "what": what,
        "target": target,
        "measured": measured,
        "unit": unit,
        "met": bool(met) if measured is not None else False,
        "device": d.get("device_kind") if measured is not None else None,
        "commit": (d.get("git_commit") or "")[:7] or None if measured is not None else None,
        "source": source if measured is not None else None,
        "note": note
        if measured is not None or note.startswith("not measured")
        else "; ".join(x for x in ("not measured", note) if x),
    }


# The hard-suite row's studies, newest first: the first complete one of >= 6,000 trials, else
# the largest complete one (its row then says how many trials it had, and is not met).
SUITE_STUDIES = (
    "suite-hard-v1-gpu-all",
    "suite-hard-v1-ideal-gpu",
    "suite-hard-v1-realistic-gpu",
    "suite-hard-v2-realistic-gpu",
    "suite-hard-v2-ideal-gpu",
    "suite-hard-v1-gpu",
)


def _occupancy(manifest: dict) -> str:
    occupancy = manifest.get("occupancy")
    return "not recorded" if occupancy is None else f"{occupancy:.2f}"


def hard_suite(root: pathlib.Path = ROOT) -> tuple[str, dict]:
    found = []
    for name in SUITE_STUDIES:
        folder = root / "results" / name
        if (folder / "manifest.json").is_file() and not (folder / "parts").is_dir():
            found.append((name, _load(folder / "manifest.json")))
    for name, d in found:
        if d.get("trials", 0) >= 6000:
            return name, d
    return max(found, key=lambda x: x[1].get("trials", 0), default=("?", {}))


def target_rows(files: dict[str, dict]) -> list[dict]:
    """Every target of DESIGN.md's performance table (round two) and issue 17, with the
    measurement where a results file has it."""
    perf, study, scaling = files["perf"], files["study"], files["scaling"]
    quick_cpu = files["quick_cpu"]
    out = []
    one_view = scaling.get("one_view", {}).get("640", {})
    canopy = one_view.get("canopy_400", {}).get("culled", {}).get("run_s")
    out.append(
        _row(
            "one view (render 640² + perception + map), 400-leaf canopy",
            2.0,
            None if canopy is None else 1e3 * canopy,
            "ms",
            canopy is not None and canopy <= 2e-3,
            "results/perf-gpu/render_scaling.json one_view.640.canopy_400.culled",
            scaling,
            "synthetic canopy (sim/clutter.py), culled and binned render",
        )
    )
    paper_view = one_view.get("paper_group1", {})
    best_paper = min((v["run_s"] for v in paper_view.values() if "run_s" in v), default=None)
    view = best_paper or perf.get("one_view_1", {}).get("run_s")
    src = (
        "results/perf-gpu/render_scaling.json one_view.640.paper_group1 (faster of culled / not)"
        if best_paper
        else "results/perf-gpu/perf.json one_view_1"
    )
    out.append(
        _row(
            "one view (render 640² + perception + map), paper scene",
            1.5,
            None if view is None else 1e3 * view,
            "ms",
            view is not None and view <= 1.5e-3,
            src,
            scaling if best_paper else perf,
        )
    )
    rows640 = {r["geoms"]: r for r in scaling.get("sizes", {}).get("640", [])}
    r400 = rows640.get(400, {})
    curve = ", ".join(
        f"{n}: {1e3 * r['culled']['run_s']:.2f} ms" for n, r in sorted(rows640.items())
    )
    for peer, key, target in (
        ("C mj_multiRay (one thread)", "speedup_vs_c", 100.0),
        ("mjx.ray (vmapped)", "speedup_vs_mjx", 10.0),
    ):
        m = r400.get(key)
        out.append(
            _row(
                f"render 640², 400 geoms: speed-up over {peer}",
                target,
                m,
                "×",
                m is not None and m >= target,
                "results/perf-gpu/render_scaling.json sizes.640 (geoms 400)",
                scaling,
                f"render vs geom count (culled): {curve}" if curve else "",
            )
        )
    gnbv_step = study.get("stage_times", {}).get("gnbv", {}).get("one_evaluation", {})
    m = gnbv_step.get("run_s")
    out.append(
        _row(
            "one GNBV gradient step, 640²",
            1.0,
            None if m is None else 1e3 * m,
            "ms",
            m is not None and m <= 1e-3,
            "results/paper-gpu/manifest.json stage_times.gnbv.one_evaluation",
            study,
            "value and gradient of the ray-marched gain w.r.t. the camera, batch 1",
        )
    )
    step = study.get("stage_times", {}).get("gsnbv", {}).get("planning_step", {}).get("run_s")
    out.append(
        _row(
            "one GS-NBV planning step (4 candidates)",
            1.0,
            None if step is None else 1e3 * step,
            "ms",
            step is not None and step <= 1e-3,
            "results/paper-gpu/manifest.json stage_times.gsnbv.planning_step",
            study,
        )
    )
    loop = perf.get("gain_loop_100", {}).get("per_evaluation_s")
    out.append(
        _row(
            "one candidate evaluation, amortised in a compiled loop of 100",
            0.05,
            None if loop is None else 1e3 * loop,
            "ms",
            loop is not None and loop <= 0.05e-3,
            "results/perf-gpu/perf.json gain_loop_100.per_evaluation_s",
            perf,
            "G_sem of 100 ring candidates one after another in one fori_loop",
        )
    )
    best = max(
        (v.get("evaluations_per_s", 0) for k, v in perf.items() if k.startswith("gain_batch_")),
        default=None,
    )
    out.append(
        _row(
            "candidate evaluations per second, batched",
            1_000_000,
            best or None,
            "/s",
            best is not None and best >= 1_000_000,
            "results/perf-gpu/perf.json gain_batch_* (best)",
            perf,
        )
    )
    run = study.get("run_s")
    comp = study.get("compile_wall_s", study.get("compile_s"))
    out.append(
        _row(
            "60-trial paper study after compile",
            1.0,
            run,
            "s",
            run is not None and run <= 1.0,
            "results/paper-gpu/manifest.json run_s",
            study,
        )
    )
    out.append(
        _row(
            "60-trial paper study with compile",
            30.0,
            None if run is None else run + comp,
            "s",
            run is not None and run + comp <= 30.0,
            "results/paper-gpu/manifest.json run_s + compile_wall_s",
            study,
            _warm_note(study, files.get("study_warm", {})),
        )
    )
    suite_name, suite = files["suite"]
    run = suite.get("run_s")
    out.append(
        _row(
            "hard suite, ≥ 6,000 trials, paper fidelity, after compile",
            60.0,
            run,
            "s",
            run is not None and run <= 60.0 and suite.get("trials", 0) >= 6000,
            f"results/{suite_name}/manifest.json run_s",
            suite,
            f"{suite.get('trials', 0):,} trials, {suite.get('suite', {}).get('name', '?')}, "
            f"{suite.get('sensor', '?')} sensing, slot occupancy {_occupancy(suite)}"
            if run is not None
            else "not measured",
        )
    )
    for label, target, d, name in (
        ("cold", 180.0, quick_cpu, "cold"),
        ("warm cache", 60.0, files["quick_cpu_warm"], "warm"),
    ):
        wall = d.get("wall_s")
        out.append(
            _row(
                f"gsnbv bench --quick on 2 CPU cores, {label}",
                target,
                wall,
                "s",
                wall is not None and wall <= target,
                f"results/bench-quick-alone-cpu/{name}/manifest.json wall_s",
                d,
                f"compile cache {d.get('compile_cache_state', 'not recorded')}, from a fresh "
                "clone, nothing else running",
            )
        )
    return out


def _warm_note(cold: dict, warm: dict) -> str:
    state = f"compile cache {cold.get('compile_cache_state', 'not recorded')}"
    if warm.get("run_s") is None:
        return state
    again = warm["run_s"] + warm.get("compile_wall_s", warm.get("compile_s", 0.0))
    return (
        f"{state}; again with the cache {warm.get('compile_cache_state', 'warm')} "
        f"(results/paper-gpu-warm): {again:.2f} s"
    )


def _fmt(value, unit: str) -> str:
    if value is None:
        return "—"
    if unit == "×":
        return f"{value:,.1f}×"
    if unit == "/s":
        return f"{value:,.0f} /s"
    return f"{value:,.2f} {unit}"


def target_table(targets: list[dict]) -> list[str]:
    lines = [
        "| what | target | measured | met | device, commit | from | note |",
        "|---|---|---|---|---|---|---|",
    ]
    for t in targets:
        bound = "≥" if t["unit"] in ("×", "/s") else "≤"
        where = f"{t['device']}, {t['commit']}" if t["device"] else "—"
        lines.append(
            f"| {t['what']} | {bound} {_fmt(t['target'], t['unit'])} | "
            f"{_fmt(t['measured'], t['unit'])} | {'yes' if t['met'] else 'no'} | {where} | "
            f"{t['source'] or '—'} | {t['note']} |"
        )
    return lines


def work_lines(work: dict, perf: dict) -> list[str]:
    """The work behind three targets (results/perf-gpu/work.json) and the rate achieved."""
    r, m, g = work["render"], work["map_update"], work["semantic_gain"]
    t_r, t_m = perf["render_1"]["run_s"], perf["map_update_1"]["run_s"]
    t_g = perf["gain_batch_1"]["run_s"]
    return [
        "## The work behind them (counted by `python benchmarks/work_counts.py`)",
        "",
        "| kernel | work | measured | rate | overhead in the work itself |",
        "|---|---|---|---|---|",
        f"| render 640² | {r['rays']:,} rays × {r['geoms']} geoms = {r['ray_geom_tests']:,} "
        f"tests | {_ms(t_r)} | {r['ray_geom_tests'] / t_r / 1e9:.1f} G tests/s | every ray "
        "tests every geom (no culling), but only that geom's type's intersection (a uniform "
        "branch in the kernel; the XLA path computed all five types) |",
        f"| map update | {m['voxel_visits']:,} voxel visits ({m['rays']:,} rays, longest "
        f"{m['longest_ray']}) | {_ms(t_m)} | {m['voxel_visits'] / t_m / 1e9:.1f} G visits/s | "
        "one thread walks each ray to its end: no wasted steps (the XLA block walk "
        f"executed {m['block_walk_steps']:,}, {m['block_walk_steps'] / m['voxel_visits']:.2f}× "
        "the visits); the floor is the random byte stores |",
        f"| G_sem, one candidate | {g['voxel_reads']:,} voxel reads ({g['in_view']} targets in "
        f"view, longest {g['longest_segment']}) | {_ms(t_g)} | "
        f"{g['voxel_reads'] / t_g / 1e6:.0f} M reads/s | "
        "the walk itself is ~0.03 ms; the rest is the launches of set-up and sum "
        "(see the profile note) |",
        "",
        "Counts are for Group 1's initial view (noise off) and a ring candidate after "
        "three views; the GPU times are perf.json's (noise on, so its target count differs "
        f"slightly: {perf.get('semantic_targets')}).",
        "",
    ]


def before_after(old: dict, new: dict) -> list[str]:
    """The XLA paths (perf_xla_walk.json) against the Pallas kernels (perf.json)."""
    keys = [
        k
        for k in (
            "render_1",
            "map_update_1",
            "one_view_1",
            "gain_batch_1",
            "gain_batch_64",
            "gain_batch_1024",
            "gain_batch_4096",
        )
        if k in old and k in new
    ]
    if not keys or old.get("device_kind") != new.get("device_kind"):
        return []
    lines = [
        f"## XLA paths → Pallas kernels (voxel walks, ray casting) ({new['device_kind']})",
        "",
        "| figure | XLA | Pallas | speed-up |",
        "|---|---|---|---|",
    ]
    for k in keys:
        a, b = old[k]["run_s"], new[k]["run_s"]
        lines.append(f"| {k} | {_ms(a)} | {_ms(b)} | {a / b:.1f}× |")
    lines += [
        "",
        "From `perf_xla_walk.json` (before the kernels existed) and `perf.json` "
        "(`bench_perf.py`, kernels auto = Pallas on a GPU); `kernel_check.json` "
        "(`benchmarks/kernel_check.py`) checks on the device that both give "
        "bit-identical maps after four views and G_sem over 64 candidates, and how "
        "their ray-cast images agree.",
        "",
    ]
    return lines


def _peer_ms(perf: dict, key: str) -> str:
    value = perf.get(key)
    return "not run there" if value is None else f"{value * 1e3:.0f} ms"


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--out", type=pathlib.Path, default=ROOT / "results/perf-gpu")
    args = ap.parse_args()
    perf = _load(ROOT / "results/perf-gpu/perf.json")
    study = _load(ROOT / "results/paper-gpu/manifest.json")
    files = {
        "perf": perf,
        "study": study,
        "study_warm": _load(ROOT / "results/paper-gpu-warm/manifest.json"),
        "scaling": _load(ROOT / "results/perf-gpu/render_scaling.json"),
        "quick_cpu": _load(ROOT / "results/bench-quick-alone-cpu/cold/manifest.json"),
        "quick_cpu_warm": _load(ROOT / "results/bench-quick-alone-cpu/warm/manifest.json"),
        "suite": hard_suite(),
    }
    targets = target_rows(files)
    device = perf.get("device_kind") or study.get("device_kind", "?")
    lines = [
        f"# Performance targets (DESIGN.md, issue 17) on {device}, paper fidelity (640², 3 mm)",
        "",
        *target_table(targets),
        "",
        "Made by `python benchmarks/targets.py` from the files named in *from* "
        "(also written as `results/perf-gpu/targets.json`); a row without a measurement "
        "says so. Peers (C "
        f"`mj_multiRay`: {_peer_ms(perf, 'c_multiray_s')} a view of the "
        f"paper scene; OctoMap: {_peer_ms(perf, 'octomap_insert_s')}) "
        "ran in the same process on that machine's CPU, one thread.",
        "",
        f"Kernels: `perf.json` {kernels_of(perf)}; the study "
        f"({study.get('git_commit', '?')[:7]}) Pallas walks and ray casting (the GPU default).",
        "",
    ]
    octo, mapped = perf.get("octomap_insert_s"), perf.get("map_update_1", {}).get("run_s")
    if octo and mapped:
        lines += [
            f"Map update vs OctoMap `insertPointCloud` on the same cloud: {octo / mapped:.1f}× "
            f"({_ms(mapped)} vs {_ms(octo)}; target ≥ 100×, {_ratio(100, octo / mapped)}); "
            + profiled(
                [
                    _load(ROOT / "results/perf-gpu/profile.json"),
                    _load(ROOT / "results/perf-gpu/profile_walks_only.json"),
                ],
                "map_update",
            )
            + ".",
            "",
        ]
    work = _load(ROOT / "results/perf-gpu/work.json")
    if work and perf:
        lines += work_lines(work, perf)
    lines += before_after(_load(ROOT / "results/perf-gpu/perf_xla_walk.json"), perf)
    args.out.mkdir(parents=True, exist_ok=True)
    (args.out / "targets.md").write_text("\n".join(lines))
    (args.out / "targets.json").write_text(json.dumps(targets, indent=1) + "\n")
    print("\n".join(lines))


if __name__ == "__main__":
    main()
