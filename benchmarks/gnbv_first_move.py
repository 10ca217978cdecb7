"""GNBV's first move (issue 16): how often view 1 repeats view 0, by IK restarts.

Runs the GNBV study trials (paper scene groups, seeded, noise on) once per value of
``gnbv.ik_restarts`` and prints, per group: trials whose view 1 pose
equals view 0 (the camera stayed), failed IK solves per view, success, mean
planning iterations of successful trials and the final axis error.
``--restarts 8`` is the behaviour before the fix (GNBV's IK used the shared
``ik_restarts`` = 8); 0 = every seed the arm has (the default since).

    python benchmarks/gnbv_first_move.py --quick --trials 10 --restarts 8,0

``--smoke``: tiny sizes for tests/test_benchmarks_smoke.py (the quick preset with 12 mm
voxels, 2 planning iterations, a short IK, GNBV's gain on every 4th pixel).
"""

from __future__ import annotations

import argparse
import json

import numpy as np
from bench_perf import SMOKE_STATIC

from gsnbv_jax import runner, trial
from gsnbv_jax.planners import base, catalog
from gsnbv_jax.sim import scene as scene_mod


def run(preset: str, restarts: int, group: int, trials: int, smoke: bool = False) -> dict:
    changes = SMOKE_STATIC if smoke else {}
    cfg = catalog.preset(preset, planner="gnbv", **{"gnbv.ik_restarts": restarts}, **changes)
    loaded = scene_mod.load_paper_scene(group)
    ctx = trial.make_context(cfg.static, loaded.scene)
    items = [runner.BatchItem(seed=s, scene=0) for s in range(trials)]
    result, log, timing = runner.run_trials(
        ctx, runner.stack([loaded.scene]), runner.stack([cfg.params]), items
    )
    taken = log.taken
    same = np.all(np.abs(log.position[:, 1] - log.position[:, 0]) < 1e-6, axis=1) & taken[:, 1]
    ik_failed = taken[:, 1:] & ~log.moved[:, 1:]  # a plan ran and the camera stayed
    success = result.success.astype(bool)
    return {
        "preset": preset,
        "gnbv_ik_restarts": restarts,
        "group": group,
        "trials": trials,
        "view1_equals_view0": int(same.sum()),
        "stays_per_view": ik_failed.sum(axis=0).tolist(),
        "success": int(success.sum()),
        "iterations_successful_mean": float(result.iterations[success].mean())
        if success.any()
        else None,
        "axis_error_deg_mean": float(result.axis_error_deg[success].mean())
        if success.any()
        else None,
        "failures": {
            base.FAILURE_NAMES[f] or "ok": int((result.failure == f).sum())
            for f in np.unique(result.failure)
        },
        "compile_s": round(timing.compile_s, 1),
        "run_s": round(timing.run_s, 1),
    }


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--quick", action="store_true")
    parser.add_argument("--trials", type=int, default=10)
    parser.add_argument("--groups", default="1,2")
    parser.add_argument("--restarts", default="8,0", help="gnbv.ik_restarts values")
    parser.add_argument("--out", default="", help="write the rows as JSON here")
    parser.add_argument("--smoke", action="store_true", help="tiny sizes (tests only)")
    args = parser.parse_args()
    preset = "quick" if args.quick or args.smoke else "paper"
    rows = []
    for restarts in (int(v) for v in args.restarts.split(",")):
        for group in (int(v) for v in args.groups.split(",")):
            row = run(preset, restarts, group, args.trials, args.smoke)
            print(json.dumps(row), flush=True)
            rows.append(row)
    if args.out:
        with open(args.out, "w") as f:
            json.dump(rows, f, indent=1)


if __name__ == "__main__":
    main()
