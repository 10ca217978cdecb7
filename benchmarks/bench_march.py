"""One GNBV gradient step (value + grad of the ray-marched gain) under the XLA scan and
the Pallas kernel (issue 26: <= 1 ms at 640² on one H100).

    python benchmarks/bench_march.py [--out PATH] [--map scene|synthetic] [--width 640]

The map is the paper scene (group 1) after the initial camera and four ring views
(``bench_visibility.build_map``: render -> detector -> map update), or with ``--map
synthetic`` random occupied balls and an ROI box at the same grid (no rendering). The
step is ``march.march_loss`` at the initial camera looking at the fruit, with GNBV's
samples, opacity knobs and every ``640 // width``-th pixel row and column, under
``StaticConfig.kernels`` "xla" (``march._march``'s scan) and "pallas"
(``march_kernel``: compiled on a GPU, interpreted anywhere else, where its times mean
nothing). Each is one jitted function, compile apart from run (the median of
``--repeats`` calls); value alone is timed beside value + grad. The two paths' loss and
gradient are compared (float32 rounding, not bits).

``--smoke``: tiny sizes for tests/test_benchmarks_smoke.py (12 mm voxels, 40², 16
samples, the synthetic map); its numbers mean nothing.
"""

from __future__ import annotations

import argparse
import dataclasses
import pathlib

import jax
import jax.numpy as jnp
import numpy as np
from bench_perf import SMOKE_STATIC
from bench_visibility import build_map

from gsnbv_jax import backend
from gsnbv_jax.files import output
from gsnbv_jax.mapping import march
from gsnbv_jax.mapping import voxel_map as vm
from gsnbv_jax.mapping.traversal import grid_spec
from gsnbv_jax.planners import catalog, gnbv
from gsnbv_jax.sim import scene
from gsnbv_jax.study.timing import timed

KERNELS = ("xla", "pallas")
SMOKE = {"width": 40, "samples": 16}
BALLS = 150  # the synthetic map's occupied balls, 1-3 cm, in front of the camera


def synthetic_map(grid, fruit, seed: int = 0) -> vm.VoxelMap:
    """Random occupied balls (p_s uniform in (0.05, 0.95)) and a 10 cm ROI box at
    p_s = 0.5 around the fruit; unknown (log-odds 0, transparent) elsewhere."""
    rng = np.random.default_rng(seed)
    x, y, z = np.meshgrid(*(np.asarray(c) for c in vm.axis_centers(grid)), indexing="ij")
    lo, hi = np.asarray(grid.origin), np.asarray(grid.upper)
    log_odds = np.zeros(grid.dims, np.float32)
    conf = np.zeros(grid.dims, np.float32)
    for _ in range(BALLS):
        c, r = rng.uniform(lo, hi), rng.uniform(0.01, 0.03)
        inside = (x - c[0]) ** 2 + (y - c[1]) ** 2 + (z - c[2]) ** 2 < r * r
        log_odds[inside], conf[inside] = 2.0, rng.uniform(0.05, 0.95)
    fruit = np.asarray(fruit)
    roi = (np.abs(x - fruit[0]) < 0.05) & (np.abs(y - fruit[1]) < 0.05)
    conf[roi & (np.abs(z - fruit[2]) < 0.05)] = 0.5
    return vm.VoxelMap(
        log_odds=jnp.asarray(log_odds),
        semantic_class=jnp.zeros(grid.dims, jnp.uint8),
        confidence=jnp.asarray(conf),
        roi_center=jnp.asarray(fruit, jnp.float32),
        roi_size=jnp.full((3,), 0.1, jnp.float32),
    )


def time_step(fields, grid, sc, static, params, stride: int, samples: int, repeats: int):
    """Value and value + grad of one step under ``static.kernels``: times, loss, grad."""

    def loss(p):
        return march.march_loss(
            fields, grid, p, sc.fruit_position, static, params, params.gnbv.beta,
            params.gnbv.opacity_threshold, stride, samples,
        )  # fmt: skip

    start = sc.initial_pose.position
    tv = timed(loss, start, repeats=repeats)
    tg = timed(jax.value_and_grad(loss), start, repeats=repeats)
    value, grad = tg.output
    return {
        "kernels": static.kernels,
        "pallas": backend.use_pallas(static),
        "interpreted": backend.use_pallas(static) and not backend.on_gpu(),
        "compile_value_s": tv.compile_s,
        "compile_grad_s": tg.compile_s,
        "value_s": tv.run_s,
        "value_and_grad_s": tg.run_s,
        "value_min_s": min(tv.runs),
        "value_and_grad_min_s": min(tg.runs),
        "value_and_grad_s_all": tg.runs,
        "loss": float(value),
        "grad": np.asarray(grad).tolist(),
    }


def agreement(rows: list[dict]) -> dict:
    """The kernel's loss and gradient against the scan's (float32 rounding)."""
    ref, *others = rows
    out = {}
    for row in others:
        g, g_ref = np.asarray(row["grad"]), np.asarray(ref["grad"])
        out[row["kernels"]] = {
            "loss_abs_diff": abs(row["loss"] - ref["loss"]),
            "grad_max_abs_diff": float(np.max(np.abs(g - g_ref))),
            "grad_rel_diff": float(np.linalg.norm(g - g_ref) / max(np.linalg.norm(g_ref), 1e-30)),
        }
    return out


def parse_args():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    on = "gpu" if backend.on_gpu() else "cpu"
    parser.add_argument("--out", default=f"results/perf-{on}/march.json")
    parser.add_argument("--map", choices=("scene", "synthetic"), default="scene")
    parser.add_argument("--width", type=int, default=640, help="rays a side (640 // stride)")
    parser.add_argument("--samples", type=int, default=gnbv.GnbvStatic().samples_per_ray)
    parser.add_argument("--kernels", nargs="+", choices=KERNELS, default=list(KERNELS))
    parser.add_argument("--repeats", type=int, default=20)
    parser.add_argument("--group", type=int, default=1)
    parser.add_argument("--smoke", action="store_true", help="tiny sizes (tests only)")
    args = parser.parse_args()
    if args.smoke:
        args.map, args.width, args.samples = "synthetic", SMOKE["width"], SMOKE["samples"]
    return args


def main() -> None:
    args = parse_args()
    cfg = catalog.preset("paper", **(SMOKE_STATIC if args.smoke else {}))
    static, params = cfg.static, cfg.params
    sc = scene.load_paper_scene(args.group).scene
    grid = grid_spec(sc.map_min, sc.map_max, static.voxel_size)
    if args.map == "scene":
        m, _ = build_map(scene.load_paper_scene(args.group), grid, static, params)
    else:
        m = synthetic_map(grid, sc.fruit_position)
    fields = jax.jit(march.march_fields)(m)
    stride = max(1, static.image_size // args.width)
    rows = []
    for kernels in args.kernels:
        s = dataclasses.replace(static, kernels=kernels)
        rows.append(time_step(fields, grid, sc, s, params, stride, args.samples, args.repeats))
    payload = {
        "benchmark": "march",
        "environment": output.environment(),
        "scene": f"paper_group{args.group}",
        "map": args.map,
        "grid_dims": list(grid.dims),
        "rays": len(range(stride // 2, static.image_size, stride)) ** 2,
        "ray_stride": stride,
        "samples_per_ray": args.samples,
        "beta": float(params.gnbv.beta),
        "repeats": args.repeats,
        "results": rows,
        "agreement": agreement(rows) if len(rows) > 1 else {},
    }
    out = pathlib.Path(args.out)
    out.parent.mkdir(parents=True, exist_ok=True)
    output.write_json(out, payload)
    print(f"wrote {out}\n{payload['rays']} rays x {args.samples} samples, {args.map} map")
    print(f"{'kernels':8} {'value ms':>9} {'v+grad ms':>10} {'min ms':>8} {'compile s':>10}")
    for r in rows:
        tag = " (interpreted)" if r["interpreted"] else ""
        print(
            f"{r['kernels']:8} {1e3 * r['value_s']:9.3f} {1e3 * r['value_and_grad_s']:10.3f} "
            f"{1e3 * r['value_and_grad_min_s']:8.3f} {r['compile_grad_s']:10.1f}{tag}"
        )
    for k, a in payload["agreement"].items():
        print(f"{k} vs xla: loss {a['loss_abs_diff']:.2e}, grad rel {a['grad_rel_diff']:.2e}")


if __name__ == "__main__":
    main()
