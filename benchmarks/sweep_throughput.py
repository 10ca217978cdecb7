"""Sweep throughput from the committed sweep manifests, against one `gsnbv bench` a point.

    python benchmarks/sweep_throughput.py   # writes results/sweeps/throughput.md

``--results DIR`` reads the manifests from another results folder and ``--out PATH``
writes the table elsewhere (tests/test_benchmarks_smoke.py).

For each sweep: trials/s of its batched run and its compile time apart. The
one-bench-a-point figure is made from the study manifest of the same device and
preset (results/paper-gpu/, results/paper-quick-cpu/, ...): each point would pay
that planner's compile once and run its trials at that study's trials/s.
"""

from __future__ import annotations

import argparse
import json
import pathlib

ROOT = pathlib.Path(__file__).resolve().parent.parent
STUDIES = {
    ("gpu", "paper"): "paper-gpu",
    ("gpu", "quick"): "paper-quick-gpu",
    ("cpu", "paper"): "paper-cpu",
    ("cpu", "quick"): "paper-quick-cpu",
}


def _study(results: pathlib.Path, backend: str, preset: str) -> dict | None:
    path = results / STUDIES[(backend, preset)] / "manifest.json"
    return json.loads(path.read_text()) if path.is_file() else None


def one_bench_per_point_s(sweep: dict, study: dict) -> float | None:
    """Compile + run time of the sweep's points run one study-style call each."""
    total = 0.0
    for session in sweep["sessions"]:
        for group in session["groups"]:
            ref = study["batch"].get(group["planner"])
            if ref is None:
                return None
            per_trial = ref["run_s"] / ref["trials"]
            total += group["points"] * ref["compile_s"] + group["trials"] * per_trial
    return total


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--results", type=pathlib.Path, default=ROOT / "results")
    ap.add_argument("--out", type=pathlib.Path, default=None, help="default RESULTS/sweeps/")
    args = ap.parse_args()
    lines = [
        "# Sweep throughput",
        "",
        "| sweep | device | preset | trials | compiles | compile (s) | run (s) | trials/s "
        "| one bench a point (s, estimated) | sweep (s) | ratio |",
        "|---" * 11 + "|",
    ]
    for path in sorted((args.results / "sweeps").glob("*/manifest.json")):
        m = json.loads(path.read_text())
        if m.get("kind", "sweep") != "sweep":
            continue
        backend = m.get("backend", "gpu" if "NVIDIA" in m.get("device_kind", "") else "cpu")
        study = _study(args.results, backend, m["preset"])
        ours = m["compile_s"] + m["run_s"]
        alone = one_bench_per_point_s(m, study) if study else None
        ratio = f"{alone / ours:.1f}×" if alone else "—"
        name = m.get("name", m.get("sweep"))  # older manifests call it "sweep"
        lines.append(
            f"| {name} | {m['device_kind']} | {m['preset']} | {m['trials']} | "
            f"{m['compiles']} | {m['compile_s']:.1f} | {m['run_s']:.1f} | "
            f"{m['trials'] / m['run_s']:.1f} | {f'{alone:.0f}' if alone else '—'} | "
            f"{ours:.0f} | {ratio} |"
        )
    lines += [
        "",
        "The estimate charges every point its planner's compile and the study's "
        "per-trial run time (from `results/paper-<preset>-<device>/manifest.json`); "
        "— where no study of that device and preset is committed. Compile times of "
        "sweeps run after another with the same static config are persistent-cache "
        "loads (benchmarks/gpu_sweeps.sh shares one cache).",
        "",
    ]
    out = args.out or args.results / "sweeps" / "throughput.md"
    out.parent.mkdir(parents=True, exist_ok=True)
    out.write_text("\n".join(lines))
    print("\n".join(lines))


if __name__ == "__main__":
    main()
