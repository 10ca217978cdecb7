"""G_sem candidate evaluations and the GNBV gain (value, value + grad) on a rendered map.

    JAX_PLATFORMS=cpu python benchmarks/bench_visibility.py [--out PATH] [--profiles quick paper]

The map is the paper scene (group 1) seen from the initial camera and four ring
views (azimuth 45, 135, 0, 180 deg), integrated with the real perception chain:
render -> label detector -> pixel semantics -> map update. Candidates are ring
points (radius 0.21 m about the true fruit, azimuth 0-185 deg) looking at the fruit.
Every figure is one jitted function, compile time apart, run time the median of
``--repeats`` calls. GNBV's gain runs as ``fused`` (``march_loss`` under
``kernels="xla"``: the forward-mode scan), ``kernel`` (``kernels="pallas"``: the
march kernel, one launch; on a GPU only, and under ``--smoke`` interpreted) and the
plain formulation ``naive`` (trilinear, cumprod, reverse-mode autodiff) in the same
process, so the ratios are per device. A study's own GNBV step
(``stage_times.gnbv.one_evaluation``) takes ``kernels="auto"``: the kernel on a GPU.

``--smoke``: tiny sizes for tests/test_benchmarks_smoke.py (12 mm voxels, candidate
batches 1 and 4, GNBV at 80² only); its numbers mean nothing.
"""

from __future__ import annotations

import argparse
import dataclasses
import pathlib
import time

import jax
import jax.numpy as jnp
import numpy as np
from bench_perf import SMOKE_STATIC

from gsnbv_jax import backend, geometry
from gsnbv_jax.files import output
from gsnbv_jax.mapping import line_of_sight as vis
from gsnbv_jax.mapping import march, walks
from gsnbv_jax.mapping import voxel_map as vm
from gsnbv_jax.mapping.traversal import grid_spec
from gsnbv_jax.perception import detector
from gsnbv_jax.planners import catalog, gnbv
from gsnbv_jax.sim import render, scene
from gsnbv_jax.study.timing import timed

BUILD_AZIMUTHS_DEG = (45.0, 135.0, 0.0, 180.0)
CANDIDATE_BATCHES = (1, 4, 64, 1024)
GNBV_WIDTHS = (160, 320)
SAMPLES_PER_RAY = gnbv.GnbvStatic().samples_per_ray  # the planner's default
SMOKE = {"candidates": (1, 4), "gnbv_widths": (80,)}  # and bench_perf.SMOKE_STATIC
UP = (0.0, 0.0, 1.0)


def ring_poses(fruit, azimuths_deg):
    theta = jnp.deg2rad(jnp.asarray(azimuths_deg, jnp.float32))
    points = geometry.ring_points(fruit, jnp.asarray(UP), jnp.float32(0.21), theta)
    return jax.vmap(lambda p: geometry.look_at(p, fruit))(points)


def build_map(loaded, grid, static, params):
    """The map after the initial view and four ring views; returns (map, build s)."""
    sc = loaded.scene
    fruit = sc.fruit_position

    @jax.jit
    def view(m, pose, key):
        depth, labels = render.render(sc, pose, static, params)
        dets = detector.detect_from_labels(key, labels, static, params)
        pixel_class, pixel_conf = detector.pixel_semantics(dets, params)
        return vm.update_map(m, depth, pixel_class, pixel_conf, pose, static, params, grid)

    ring = ring_poses(fruit, BUILD_AZIMUTHS_DEG)
    poses = [sc.initial_pose] + [jax.tree.map(lambda x, i=i: x[i], ring) for i in range(4)]
    m = vm.init_map(grid, fruit, params)
    t0 = time.perf_counter()
    for i, pose in enumerate(poses):
        m = view(m, pose, jax.random.key(i))
    jax.block_until_ready(m)
    return m, time.perf_counter() - t0


def naive_gnbv_loss(fields, grid, position, target, static, params, beta, threshold, stride, s):
    """The plain formulation: all samples at once, cumprod, reverse-mode autodiff."""
    pose = geometry.look_at(position, target)
    rays = march.strided_rays(static, params, stride) @ jax.lax.stop_gradient(pose.rotation).T
    depths = params.near + (params.far - params.near) * jnp.arange(s, dtype=jnp.float32) / (s - 1)
    x = position[None, None, :] + rays[:, None, :] * depths[None, :, None]
    value, _ = march.trilinear(fields, grid, x.reshape(-1, 3), False)
    value = value.reshape(rays.shape[0], s, 2)
    alpha = jax.nn.sigmoid(beta * (value[..., 0] - threshold))
    p_s = value[..., 1]
    t = jnp.cumprod(1 - alpha, axis=1)
    t = jnp.concatenate([jnp.ones_like(t[:, :1]), t[:, :-1]], axis=1)
    entropy = -(vm._xlog2x(p_s) + vm._xlog2x(1.0 - p_s))
    return -jnp.log(jnp.mean(t * entropy) + 1e-7)


def gnbv_implementations(static, smoke: bool) -> dict:
    """label -> (loss function, the static config it runs under)."""
    scan = dataclasses.replace(static, kernels="xla")
    out = {"fused": (march.march_loss, scan)}
    if smoke or backend.on_gpu():
        out["kernel"] = (march.march_loss, dataclasses.replace(static, kernels="pallas"))
    out["naive"] = (naive_gnbv_loss, static)
    return out


def bench_profile(name, repeats, group, smoke=False):
    cfg = catalog.preset(name, **(SMOKE_STATIC if smoke else {}))
    static, params = cfg.static, cfg.params
    loaded = scene.load_paper_scene(group)
    sc = loaded.scene
    grid = grid_spec(sc.map_min, sc.map_max, static.voxel_size)
    m, build_s = build_map(loaded, grid, static, params)
    row = {
        "profile": name,
        "image_size": static.image_size,
        "voxel_size_m": static.voxel_size,
        "grid_dims": list(grid.dims),
        "map_build_s": build_s,
    }

    capacity = vis.target_capacity(static)
    t = timed(lambda m_: vis.semantic_targets(m_, grid, static), m, repeats=repeats)
    c_s, run_s = t.compile_s, t.run_s
    targets = jax.jit(lambda m_: vis.semantic_targets(m_, grid, static))(m)
    occupied = vm.occupied(m)
    row.update(
        target_capacity=capacity,
        semantic_roi_voxels=int(targets.count),
        occupied_voxels=int(occupied.sum()),
        los_max_steps=walks.los_max_steps(grid),
        los_steps_per_chunk=walks.LOS_STEPS_PER_CHUNK,
        targets_compile_s=c_s,
        targets_s=run_s,
    )

    def gains(t, occ, poses):
        info = jax.vmap(lambda p: vis.semantic_gain_info(t, occ, grid, p, static, params))(poses)
        return info.gain, jnp.sum(info.visible, axis=1), jnp.sum(info.in_view, axis=1)

    batches = []
    for b in SMOKE["candidates"] if smoke else CANDIDATE_BATCHES:
        poses = ring_poses(sc.fruit_position, np.linspace(0.0, 185.0, b))
        reps = repeats if b <= 64 else max(1, repeats // 3)
        t = timed(gains, targets, occupied, poses, repeats=reps)
        c_s, run_s, times = t.compile_s, t.run_s, t.runs
        gain, visible, in_view = jax.jit(gains)(targets, occupied, poses)
        batches.append(
            {
                "candidates": b,
                "compile_s": c_s,
                "run_s": run_s,
                "run_s_all": times,
                "per_candidate_ms": 1e3 * run_s / b,
                "per_candidate_min_ms": 1e3 * min(times) / b,
                "evaluations_per_s": b / run_s,
                "gain_bits_mean": float(jnp.mean(gain)),
                "visible_mean": float(jnp.mean(visible)),
                "in_view_mean": float(jnp.mean(in_view)),
            }
        )
        print(
            f"{name} G_sem x{b}: {1e3 * run_s:.2f} ms ({b / run_s:.0f} eval/s), "
            f"compile {c_s:.1f} s, visible {float(jnp.mean(visible)):.0f} / "
            f"in view {float(jnp.mean(in_view)):.0f}",
            flush=True,
        )
    row["semantic_gain"] = batches

    fields = jax.jit(march.march_fields)(m)
    t = timed(march.march_fields, m, repeats=repeats)
    c_s, run_s = t.compile_s, t.run_s
    row.update(gnbv_fields_compile_s=c_s, gnbv_fields_s=run_s)
    start = sc.initial_pose.position
    target = sc.fruit_position
    gnbv = []
    for width in SMOKE["gnbv_widths"] if smoke else GNBV_WIDTHS:
        stride = static.image_size // width
        entry = {
            "width_px": width,
            "ray_stride": stride,
            "samples_per_ray": SAMPLES_PER_RAY,
            "beta": float(params.gnbv.beta),
        }
        for label, (fn, st) in gnbv_implementations(static, smoke).items():

            def loss(p, f=fields, fn=fn, st=st, stride=stride):
                sigmoid = (params.gnbv.beta, params.gnbv.opacity_threshold)
                return fn(f, grid, p, target, st, params, *sigmoid, stride, SAMPLES_PER_RAY)

            value, grad = jax.jit(jax.value_and_grad(loss))(start)
            tv = timed(loss, start, repeats=repeats)
            tg = timed(jax.value_and_grad(loss), start, repeats=repeats)
            c_v, t_v, all_v = tv.compile_s, tv.run_s, tv.runs
            c_g, t_g, all_g = tg.compile_s, tg.run_s, tg.runs
            entry[label] = {
                "value_s": t_v,
                "value_and_grad_s": t_g,
                "grad_over_value": t_g / t_v,
                "value_min_s": min(all_v),
                "value_and_grad_min_s": min(all_g),
                "compile_value_s": c_v,
                "compile_grad_s": c_g,
                "loss": float(value),
                "grad": np.asarray(grad).tolist(),
            }
            print(
                f"{name} GNBV {width}^2 {label}: value {1e3 * t_v:.1f} ms, value+grad "
                f"{1e3 * t_g:.1f} ms ({t_g / t_v:.2f}x)",
                flush=True,
            )
        gnbv.append(entry)
    row["gnbv"] = gnbv
    return row


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--out", default="results/perception-cpu/visibility.json")
    parser.add_argument("--profiles", nargs="+", default=["quick", "paper"])
    parser.add_argument("--repeats", type=int, default=5)
    parser.add_argument("--group", type=int, default=1)
    parser.add_argument("--smoke", action="store_true", help="tiny sizes (tests only)")
    args = parser.parse_args()
    rows = [bench_profile(p, args.repeats, args.group, args.smoke) for p in args.profiles]
    payload = {
        "benchmark": "visibility",
        "environment": output.environment(),
        "scene": f"paper_group{args.group}",
        "repeats": args.repeats,
        "profiles": rows,
    }
    out = pathlib.Path(args.out)
    out.parent.mkdir(parents=True, exist_ok=True)
    output.write_json(out, payload)
    print(f"wrote {out}")


if __name__ == "__main__":
    main()
