"""Multi-device scaling of the batched study (results/scaling/, one folder a machine size).

Runs ``gsnbv bench`` (all planners, both groups, ``--trials`` seeded trials each,
paper fidelity unless ``--quick``) once per device count, each in its own process
that sees only that many devices: ``CUDA_VISIBLE_DEVICES`` on a GPU host, XLA's
forced host-device count with ``--cpu``. The runner shards each chunk's batch axis
over every device it sees. Then writes OUT/scaling.json and OUT/scaling.md:
trials/s and candidate evaluations/s after compile, per-device peak memory,
scaling efficiency against the 1-device run, and whether each run's trials.csv is
the same as the 1-device run's as DESIGN.md defines it (discrete columns equal,
floats within 1e-5).

    python benchmarks/scaling.py --trials 100 --devices 1,2 --out OUT     # a 2-GPU host
    python benchmarks/scaling.py --cpu --quick --trials 1 --devices 1,2 --out /tmp/sc

``--planners`` and ``--groups`` are passed on to ``gsnbv bench`` (default: all of each).
"""

from __future__ import annotations

import argparse
import csv
import json
import os
import pathlib
import subprocess
import sys

ROOT = pathlib.Path(__file__).resolve().parent.parent
DISCRETE = ("success", "iterations", "failure_reason")
FLOAT_COLUMNS = ("pos_err_m", "axis_err_deg", "final_unoccluded")
FLOAT_TOL = 1e-5


def run_one(devices: int, args, out: pathlib.Path) -> dict:
    env = dict(os.environ)
    if args.cpu:
        env["XLA_FLAGS"] = (
            env.get("XLA_FLAGS", "") + f" --xla_force_host_platform_device_count={devices}"
        ).strip()
        env["JAX_PLATFORMS"] = "cpu"
    else:
        env["CUDA_VISIBLE_DEVICES"] = ",".join(str(i) for i in range(devices))
    cmd = [
        sys.executable,
        "-m",
        "gsnbv_jax",
        "bench",
        "--trials",
        str(args.trials),
        "--out",
        str(out),
        "--no-figures",
        "--no-stages",
    ]
    if args.quick:
        cmd.append("--quick")
    if args.chunk:
        cmd += ["--chunk", str(args.chunk)]
    if args.planners:
        cmd += ["--planners", args.planners]
    if args.groups:
        cmd += ["--groups", args.groups]
    print(f"== {devices} device(s): {' '.join(cmd)}", flush=True)
    subprocess.run(cmd, env=env, cwd=ROOT, check=True)
    return json.loads((out / "manifest.json").read_text())


def same_trials(a: pathlib.Path, b: pathlib.Path) -> tuple[bool, str]:
    """DESIGN.md's "the same" for two trials.csv files of one study."""
    rows_a = list(csv.DictReader(a.open()))
    rows_b = list(csv.DictReader(b.open()))
    if len(rows_a) != len(rows_b):
        return False, f"{len(rows_a)} rows against {len(rows_b)}"
    for x, y in zip(rows_a, rows_b, strict=True):
        for k in ("planner", "scene", "seed", *DISCRETE):
            if x[k] != y[k]:
                return False, f"{x['planner']} {x['scene']} seed {x['seed']}: {k} {x[k]} vs {y[k]}"
        for k in FLOAT_COLUMNS:
            if x[k] != y[k] and abs(float(x[k]) - float(y[k])) > FLOAT_TOL * max(
                1.0, abs(float(x[k]))
            ):
                return False, f"{x['planner']} {x['scene']} seed {x['seed']}: {k} {x[k]} vs {y[k]}"
    return True, ""


def summary(manifest: dict) -> dict:
    batch = manifest["batch"]
    run_s = sum(b["run_s"] for b in batch.values())
    trials = sum(b["trials"] for b in batch.values())
    evals = sum(b.get("candidate_evaluations", 0) for b in batch.values())
    return {
        "devices": manifest["device_count"],
        "device_kind": manifest["device_kind"],
        "trials": trials,
        "run_s": run_s,
        "compile_wall_s": manifest.get("compile_wall_s"),
        "trials_per_s": trials / run_s,
        "evaluations_per_s": evals / run_s,
        "chunk_size": {p: b["chunk_size"] for p, b in batch.items()},
        "device_peak_bytes": manifest.get("device_peak_bytes"),
    }


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__)
    ap.add_argument("--trials", type=int, required=True, help="seeded trials per planner and group")
    ap.add_argument("--devices", default="1,2", help="comma list of device counts, 1 first")
    ap.add_argument("--chunk", type=int, default=0, help="trials per compiled call (0 = automatic)")
    ap.add_argument("--quick", action="store_true")
    ap.add_argument("--cpu", action="store_true", help="forced host devices instead of GPUs")
    ap.add_argument("--planners", default="", help="gsnbv bench --planners (default: all)")
    ap.add_argument("--groups", default="", help="gsnbv bench --groups (default: both)")
    ap.add_argument("--out", type=pathlib.Path, required=True)
    args = ap.parse_args()
    sizes = [int(x) for x in args.devices.split(",") if x]
    if not sizes or sizes[0] != 1 or any(n < 1 for n in sizes):
        ap.error("--devices: a comma list of counts >= 1 starting with 1 (the baseline)")
    if args.trials < 1:
        ap.error("--trials must be >= 1")
    args.out.mkdir(parents=True, exist_ok=True)
    runs = []
    for n in sizes:
        folder = args.out / f"{n}-device"
        row = summary(run_one(n, args, folder))
        same, why = same_trials(args.out / "1-device" / "trials.csv", folder / "trials.csv")
        row |= {
            "folder": folder.name,
            "same_as_1_device": same,
            "difference": why,
            "speedup": row["trials_per_s"] / runs[0]["trials_per_s"] if runs else 1.0,
        }
        row["efficiency"] = row["speedup"] / n
        runs.append(row)
        (args.out / "scaling.json").write_text(
            json.dumps(
                {"quick": args.quick, "trials_per_planner_and_group": args.trials, "runs": runs},
                indent=2,
            )
            + "\n"
        )
    lines = [
        f"# Scaling on {runs[0]['device_kind']} ({'quick' if args.quick else 'paper'} "
        f"preset, {runs[0]['trials']} trials)",
        "",
        "| devices | trials/s | candidate evaluations/s | speed-up | efficiency | "
        "peak memory a device (GB) | same as 1 device |",
        "|---|---|---|---|---|---|---|",
    ]
    for r in runs:
        peak = r["device_peak_bytes"] or []
        mem = ", ".join(f"{b / 1e9:.1f}" for b in peak if b) or "—"
        lines.append(
            f"| {r['devices']} | {r['trials_per_s']:.1f} | {r['evaluations_per_s']:.0f} "
            f"| {r['speedup']:.2f}× | {100 * r['efficiency']:.0f} % | {mem} | "
            f"{'yes' if r['same_as_1_device'] else 'no: ' + r['difference']} |"
        )
    lines += [
        "",
        "Made by `python benchmarks/"
        + " ".join([pathlib.Path(__file__).name, *sys.argv[1:]])
        + "`; each folder holds that run's "
        "manifest and files.",
        "",
    ]
    (args.out / "scaling.md").write_text("\n".join(lines))
    print("\n".join(lines))


if __name__ == "__main__":
    main()
