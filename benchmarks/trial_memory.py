"""Bytes per trial at both presets, and the runner's chunk bound they imply.

For each preset and planner, ``runner.lower_trials`` is compiled at two chunk sizes;
XLA's ``memory_analysis()`` of each executable gives its argument, output and
temporary bytes, and the slope between the two sizes is the memory one more trial
of a chunk needs (the intercept is what a chunk needs whatever its size). On a GPU
the chunks also run, and the device's ``peak_bytes_in_use`` after each is recorded
(a peak over the process so far, so the chunks go in increasing size). The implied
bound is ``0.5 * bytes_limit / slope`` trials a device (the budget
``runner.default_chunk_size`` uses), printed beside that function's hand formula.

    python benchmarks/trial_memory.py --out results/perf-cpu/trial_memory.json
    python benchmarks/trial_memory.py --out results/perf-gpu/trial_memory.json

``--smoke``: tiny sizes for tests/test_benchmarks_smoke.py (12 mm voxels, 2 planning
iterations, a short IK; chunks of 1 and 2 unless ``--sizes``).
"""

from __future__ import annotations

import argparse
import pathlib

import jax
from bench_perf import SMOKE_STATIC

from gsnbv_jax import runner, trial
from gsnbv_jax.files import output
from gsnbv_jax.planners import catalog
from gsnbv_jax.sim import scene

GPU_BUDGET_FRACTION = 0.5  # runner.default_chunk_size's share of the device memory


def _bytes(compiled) -> dict:
    m = compiled.memory_analysis()
    fields = (
        "argument_size_in_bytes",
        "output_size_in_bytes",
        "temp_size_in_bytes",
        "generated_code_size_in_bytes",
        "alias_size_in_bytes",
    )
    out = {f: int(getattr(m, f, 0) or 0) for f in fields}
    out["total"] = (
        out["argument_size_in_bytes"]
        + out["output_size_in_bytes"]
        + out["temp_size_in_bytes"]
        - out["alias_size_in_bytes"]
    )
    return out


def hand_formula(static) -> float:
    """runner.default_chunk_size's per-trial budget (bytes), to compare with the measure."""
    return runner.bytes_per_trial(static)


def measure(
    preset: str, planner: str, sizes: tuple[int, int], run: bool, smoke: bool = False
) -> dict:
    cfg = catalog.preset(preset, planner=planner, **(SMOKE_STATIC if smoke else {}))
    loaded = scene.load_paper_scene(1)
    ctx = trial.make_context(cfg.static, loaded.scene)
    scenes, params = runner.stack([loaded.scene]), runner.stack([cfg.params])
    rows = {}
    for b in sizes:
        items = [runner.BatchItem(seed=i, scene=0) for i in range(b)]
        compiled = runner.compile_trials(ctx, scenes, params, items, chunk_size=b)
        row = {"compile_s": compiled.compile_s, **_bytes(compiled.executable)}
        if run:
            runner.run_trials(ctx, scenes, params, items, chunk_size=b, compiled=compiled)
            stats = jax.local_devices()[0].memory_stats() or {}
            row["peak_bytes_in_use"] = stats.get("peak_bytes_in_use")
        rows[str(b)] = row
        print(f"{preset} {planner} chunk {b}: {row}", flush=True)
    lo, hi = (rows[str(b)] for b in sizes)
    slope = (hi["total"] - lo["total"]) / (sizes[1] - sizes[0])
    out = {
        "chunks": rows,
        "bytes_per_trial": slope,
        "bytes_fixed": lo["total"] - slope * sizes[0],
        "hand_formula_bytes_per_trial": hand_formula(cfg.static),
    }
    if run and lo.get("peak_bytes_in_use") and hi.get("peak_bytes_in_use"):
        out["peak_bytes_per_trial"] = (hi["peak_bytes_in_use"] - lo["peak_bytes_in_use"]) / (
            sizes[1] - sizes[0]
        )
    stats = jax.local_devices()[0].memory_stats() or {}
    limit = stats.get("bytes_limit")
    if limit and slope > 0:
        out["bytes_limit"] = limit
        out["implied_chunk"] = int(GPU_BUDGET_FRACTION * limit // slope)
        out["hand_formula_chunk"] = int(GPU_BUDGET_FRACTION * limit // hand_formula(cfg.static))
    return out


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__)
    ap.add_argument("--out", type=pathlib.Path, required=True)
    ap.add_argument("--presets", default="quick,paper")
    ap.add_argument("--planners", default="gsnbv")
    ap.add_argument("--sizes", default="", help="two chunk sizes (default 1,4 CPU; 8,64 GPU)")
    ap.add_argument("--smoke", action="store_true", help="tiny sizes (tests only)")
    args = ap.parse_args()
    gpu = jax.default_backend() != "cpu"
    default = "1,2" if args.smoke else "8,64" if gpu else "1,4"
    sizes = tuple(int(x) for x in (args.sizes or default).split(","))
    out: dict = {**output.environment(), "sizes": list(sizes), "results": {}}
    args.out.parent.mkdir(parents=True, exist_ok=True)
    for preset in args.presets.split(","):
        for planner in args.planners.split(","):
            out["results"][f"{preset}/{planner}"] = measure(preset, planner, sizes, gpu, args.smoke)
            output.write_json(args.out, out)
    for key, r in out["results"].items():
        print(
            f"{key}: {r['bytes_per_trial'] / 1e6:.1f} MB a trial (+{r['bytes_fixed'] / 1e6:.1f} MB"
            f" a chunk); hand formula {r['hand_formula_bytes_per_trial'] / 1e6:.1f} MB"
            + (
                f"; chunk bound {r['implied_chunk']} vs formula {r['hand_formula_chunk']}"
                if "implied_chunk" in r
                else ""
            )
        )
    print(f"wrote {args.out}")


if __name__ == "__main__":
    main()
