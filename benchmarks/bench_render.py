"""Render time per view at 640² and 320², 1 pose and a batch of poses, vs C mj_multiRay.

python benchmarks/bench_render.py --out results/foundation-cpu/render.json

``--scaling``: render time against geom count, culled vs every geom, beside C
``mj_multiRay`` and ``mjx.ray`` (render_scaling.py), to
results/perf-{cpu,gpu}/render_scaling.json:

python benchmarks/bench_render.py --scaling --quick   # 320², 4 geom counts, ~3 min on 2 cores
python benchmarks/bench_render.py --scaling           # 320² and 640² (the GPU run)

``--smoke``: tiny sizes for tests/test_benchmarks_smoke.py (320² only, one timed call;
with ``--scaling``: the quick sizes, 32 geoms, a 32-leaf canopy for the one-view rows,
12 mm voxels); its numbers mean nothing.
"""

from __future__ import annotations

import argparse
import dataclasses
import pathlib

import jax
import render_scaling
from bench_perf import SMOKE_STATIC, c_multiray_s, ring_poses  # noqa: E402

from gsnbv_jax import config
from gsnbv_jax.files import output
from gsnbv_jax.planners import catalog
from gsnbv_jax.sim import (
    render,
    scene,  # noqa: E402
)
from gsnbv_jax.study.timing import timed


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__)
    ap.add_argument("--out", type=pathlib.Path, default=None)
    ap.add_argument("--batch", type=int, default=64)
    ap.add_argument("--scaling", action="store_true", help="render time vs geom count")
    ap.add_argument("--quick", action="store_true", help="--scaling: 320², 4 geom counts")
    ap.add_argument("--kernels", default="auto", choices=config.KERNELS)
    ap.add_argument("--repeats", type=int, default=None, help="timed calls (default 3 / 10)")
    ap.add_argument(
        "--unculled-max", type=int, default=None, help="time every-geom renders up to this count"
    )
    ap.add_argument("--geoms", default="", help="--scaling: comma list of geom counts")
    ap.add_argument("--c-stride", type=int, default=16, help="C times every k-th ray")
    ap.add_argument("--mjx-stride", type=int, default=None, help="mjx.ray times every k-th ray")
    ap.add_argument("--smoke", action="store_true", help="tiny sizes (tests only)")
    args = ap.parse_args()
    device = "cpu" if jax.default_backend() == "cpu" else "gpu"
    if args.scaling:
        cpu = device == "cpu"
        if args.smoke:
            args.quick, args.geoms = True, args.geoms or "32"
            args.repeats, args.unculled_max = args.repeats or 1, args.unculled_max or 32
        args.repeats = args.repeats or (2 if cpu else 10)
        args.unculled_repeats = 1 if cpu else 5
        args.unculled_max = args.unculled_max or (400 if args.quick else 1024)
        args.mjx_stride = args.mjx_stride or (256 if args.smoke else 32 if cpu else 1)
        args.canopy_geoms = 32 if args.smoke else render_scaling.CANOPY_GEOMS
        args.one_view_repeats = 1 if args.smoke else 5
        args.static_changes = SMOKE_STATIC if args.smoke else {}
        root = pathlib.Path(__file__).resolve().parent.parent
        path = args.out or root / "results" / f"perf-{device}" / "render_scaling.json"
        path.parent.mkdir(parents=True, exist_ok=True)
        env = {**output.environment(), "quick": args.quick, "kernels": args.kernels}
        env.update(c_stride=args.c_stride, mjx_stride=args.mjx_stride, repeats=args.repeats)
        args.save = lambda out: output.write_json(path, {**env, **out})
        args.save(render_scaling.scaling(args))
        print(f"wrote {path}")
        return
    loaded = scene.load_paper_scene(1)
    s = loaded.scene
    out = {**output.environment(), "geoms": int(loaded.model.ngeom), "batch": args.batch}
    one_repeats, many_repeats, c_calls = (1, 1, 1) if args.smoke else (5, 3, 3)
    for size in (320,) if args.smoke else (320, 640):
        cfg = catalog.preset("paper")
        static = dataclasses.replace(cfg.static, image_size=size)
        params = cfg.params

        def view(pose, params, static=static):
            return render.render(s, pose, static, params)

        one = timed(view, s.initial_pose, params, repeats=one_repeats).as_dict()
        poses = ring_poses(s, args.batch)
        many = timed(jax.vmap(view, in_axes=(0, None)), poses, params, repeats=many_repeats)
        many = many.as_dict()
        c_s = min(c_multiray_s(loaded, s.initial_pose, static, params) for _ in range(c_calls))
        out[f"{size}"] = {
            "one_pose": one,
            "batch": many,
            "batch_per_view_s": many["run_s"] / args.batch,
            "c_multiray_s": c_s,
            "c_over_jax_one_pose": c_s / one["run_s"],
        }
        print(
            f"{size}²: 1 pose {1e3 * one['run_s']:.2f} ms, {args.batch} poses "
            f"{1e3 * many['run_s'] / args.batch:.2f} ms/view, C mj_multiRay "
            f"{1e3 * c_s:.2f} ms (compile {one['compile_s']:.1f} s)",
            flush=True,
        )
    path = args.out or pathlib.Path("results") / f"foundation-{device}" / "render.json"
    path.parent.mkdir(parents=True, exist_ok=True)
    output.write_json(path, out)
    print(f"wrote {path}")


if __name__ == "__main__":
    main()
