"""Render time against geom count (synthetic canopies), culled and binned vs every geom.

One view of ``sim.clutter`` canopies of 32 ... 1024 geoms (thin ellipsoid leaves
around the fruit, in front of the camera) at 320² and 640², with compile and run
apart (``timing.timed``), beside MuJoCo's C ``mj_multiRay`` (one thread; a strided
subset of the rays, scaled) and ``mjx.ray`` (vmapped over rays; on the CPU a
subset, scaled) in the same process. Also one view (render + perception + map) on
the 400-geom canopy and on the paper scene, culled and not. Labels culled vs
unculled are compared (they must be equal) and the largest depth gap in ulp.

    python benchmarks/bench_render.py --scaling --quick   # CPU: 320², 4 counts, ~3 min
    python benchmarks/bench_render.py --scaling           # GPU: results/perf-gpu/
"""

from __future__ import annotations

import contextlib
import dataclasses
import functools
import io as _io
import time

import jax
import jax.numpy as jnp
import mujoco
import numpy as np
from bench_perf import one_view

from gsnbv_jax import camera, trial
from gsnbv_jax.backend import use_pallas
from gsnbv_jax.mapping import voxel_map
from gsnbv_jax.planners import catalog
from gsnbv_jax.sim import clutter, cull, render, scene
from gsnbv_jax.study.timing import timed

with contextlib.redirect_stdout(_io.StringIO()):  # mjx prints "Failed to import warp"
    from mujoco import mjx

GEOM_COUNTS = (32, 64, 128, 256, 400, 512, 1024)
QUICK_GEOM_COUNTS = (32, 128, 400, 1024)  # --quick: a couple of minutes on 2 CPU cores
CANOPY_GEOMS = 400  # the one-view target's canopy
CULL_CAPACITY = 1024  # >= every scene here: no fallback is compiled


def c_multiray_s(loaded, rays, origin, stride: int) -> float:
    """One thread of C mj_multiRay over every ``stride``-th ray, scaled to all rays."""
    model = loaded.model
    data = mujoco.MjData(model)
    mujoco.mj_forward(model, data)
    sub = np.ascontiguousarray(np.asarray(rays, np.float64)[::stride])
    n = len(sub)
    dist, geom = np.zeros(n), np.zeros(n, np.int32)
    best = np.inf
    for _ in range(3):
        t0 = time.perf_counter()
        mujoco.mj_multiRay(model, data, origin, sub.ravel(), None, 1, -1, geom, dist, None, n, 10.0)
        best = min(best, time.perf_counter() - t0)
    return best * len(rays) / n


def mjx_ray(loaded, rays, origin, stride: int) -> dict:
    """``mjx.ray`` vmapped over every ``stride``-th ray, scaled to all rays."""
    model = loaded.model
    data = mujoco.MjData(model)
    mujoco.mj_forward(model, data)
    mx = mjx.put_model(model)
    dx = mjx.make_data(mx).replace(
        geom_xpos=jnp.asarray(data.geom_xpos, jnp.float32),
        geom_xmat=jnp.asarray(data.geom_xmat.reshape(-1, 3, 3), jnp.float32),
    )
    sub = jnp.asarray(np.asarray(rays)[::stride])
    pnt = jnp.asarray(origin, jnp.float32)
    t = timed(lambda v: jax.vmap(lambda r: mjx.ray(mx, dx, pnt, r))(v), sub, repeats=3)
    scale = len(rays) / sub.shape[0]
    return {"compile_s": t.compile_s, "run_s": t.run_s * scale, "ray_fraction": 1 / scale}


def compare(culled, unculled) -> dict:
    """How the culled images differ from the unculled ones (labels must not)."""
    (d_c, l_c), (d_u, l_u) = ((np.asarray(x) for x in img) for img in (culled, unculled))
    both = np.isfinite(d_c) & np.isfinite(d_u)
    gap = np.abs(np.subtract(d_c, d_u, out=np.zeros(d_c.shape, np.float32), where=both))
    ulp = np.abs(
        np.where(both, d_c, 0).view(np.int32).astype(np.int64)
        - np.where(both, d_u, 0).view(np.int32)
    )
    return {
        "labels_equal": bool(np.array_equal(l_c, l_u)),
        "label_mismatch_px": int((l_c != l_u).sum()),
        "return_mismatch_px": int((np.isfinite(d_c) != np.isfinite(d_u)).sum()),
        "depth_mismatch_px": int((both & (d_c != d_u)).sum()),
        "depth_max_ulp": int(ulp.max()),
        "depth_max_gap_m": float(gap.max()),
    }


def one_row(loaded, static, params, args) -> dict:
    s, pose = loaded.scene, loaded.scene.initial_pose
    culled = dataclasses.replace(static, render_geom_capacity=CULL_CAPACITY)
    n = int(loaded.model.ngeom)

    def view(st):  # the scene is an argument, as in the runner (not folded as constants)
        return lambda sc, p, pa: render.render(sc, p, st, pa)

    row: dict = {"geoms": n}
    bins = jax.jit(lambda sc, p, pa: cull.bin_geoms(sc, p, culled, pa, n))(s, pose, params)
    counts = np.asarray(bins.tile_count)
    row.update(
        visible=int(bins.geom_count),
        tile_px=cull.tile_px(culled),
        tile_slots=cull.tile_slots_per_pass(culled, n),
        tile_candidates_mean=float(counts.mean()),
        tile_candidates_max=int(counts.max()),
    )
    t = timed(view(culled), s, pose, params, repeats=args.repeats)
    row["culled"] = t.as_dict()
    if n <= args.unculled_max:
        u = timed(view(static), s, pose, params, repeats=args.unculled_repeats)
        row["unculled"] = u.as_dict()
        row.update(compare(t.output, u.output))
        row["speedup_vs_unculled"] = u.run_s / t.run_s
    rays = np.asarray(camera.pixel_rays_world(pose, static, params)).reshape(-1, 3)
    origin = np.asarray(pose.position, np.float64)
    row["c_multiray_s"] = c_multiray_s(loaded, rays, origin, args.c_stride)
    row["c_ray_fraction"] = 1 / args.c_stride
    row["mjx_ray"] = mjx_ray(loaded, rays, origin, args.mjx_stride)
    row["speedup_vs_c"] = row["c_multiray_s"] / t.run_s
    row["speedup_vs_mjx"] = row["mjx_ray"]["run_s"] / t.run_s
    return row


def one_view_times(loaded, static, params, repeats: int = 5) -> dict:
    """Render + perception + map update at batch 1, culled and not."""
    out = {}
    s = loaded.scene
    for name, capacity in (("culled", CULL_CAPACITY), ("unculled", 0)):
        st = dataclasses.replace(static, render_geom_capacity=capacity)
        ctx = trial.make_context(st, s)
        vmap0 = voxel_map.init_map(ctx.plan.grid, s.fruit_position, params)
        fn = functools.partial(one_view, ctx)
        t = timed(fn, s, jax.random.key(0), vmap0, s.initial_pose, params, repeats=repeats)
        out[name] = t.as_dict()
    return out


def scaling(args) -> dict:
    # 640² first: the one-view target is there, and a device call may be cut off.
    sizes = (320,) if args.quick else (640, 320)
    counts = tuple(int(n) for n in args.geoms.split(",") if n) or (
        QUICK_GEOM_COUNTS if args.quick else GEOM_COUNTS
    )
    out: dict = {"geom_counts": list(counts), "cull_capacity": CULL_CAPACITY, "sizes": {}}
    for size in sizes:
        preset = "quick" if size == 320 else "paper"
        cfg = catalog.preset(preset, kernels=args.kernels, **args.static_changes)
        static, params = cfg.static, cfg.params
        out["pallas"] = use_pallas(static)
        canopy = scene.load_scene_xml(clutter.clutter_xml(args.canopy_geoms, seed=0), "canopy")
        paper = scene.load_paper_scene(1)
        out.setdefault("one_view", {})[str(size)] = {
            f"canopy_{args.canopy_geoms}": one_view_times(
                canopy, static, params, args.one_view_repeats
            ),
            "paper_group1": one_view_times(paper, static, params, args.one_view_repeats),
        }
        for name, v in out["one_view"][str(size)].items():
            print(
                f"{size}² one view, {name}: culled {1e3 * v['culled']['run_s']:.2f} ms, "
                f"unculled {1e3 * v['unculled']['run_s']:.2f} ms",
                flush=True,
            )
        args.save(out)
        rows = out["sizes"].setdefault(str(size), [])
        for n in counts:
            loaded = scene.load_scene_xml(clutter.clutter_xml(n, seed=0), f"clutter_{n}")
            row = one_row(loaded, static, params, args)
            rows.append(row)
            unc = row.get("unculled", {}).get("run_s")
            print(
                f"{size}² {n:5d} geoms ({row['visible']} visible, tiles ≤ "
                f"{row['tile_candidates_max']}): culled {1e3 * row['culled']['run_s']:9.2f} ms"
                f" (compile {row['culled']['compile_s']:4.1f} s), every geom "
                + (f"{1e3 * unc:9.2f} ms" if unc else "   -     ")
                + f", C {1e3 * row['c_multiray_s']:9.1f} ms, mjx "
                f"{1e3 * row['mjx_ray']['run_s']:9.1f} ms; ×{row['speedup_vs_c']:.0f} C, "
                f"×{row['speedup_vs_mjx']:.1f} mjx",
                flush=True,
            )
            args.save(out)
    return out
