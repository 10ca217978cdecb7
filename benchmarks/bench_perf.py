"""DESIGN.md's performance figures: per-view kernels, batched throughput, and the peers.

Each figure is compiled apart (compile time reported) and timed as the median of
repeated calls. Peers run in the same process: MuJoCo's C ``mj_multiRay`` (one CPU
thread) for rendering and OctoMap's ``insertPointCloud`` for the map update.

    python benchmarks/bench_perf.py --out results/perf-gpu/perf.json          # paper fidelity
    python benchmarks/bench_perf.py --quick --out results/perf-cpu/perf.json  # laptop sizes

``--smoke``: tiny sizes for tests/test_benchmarks_smoke.py (the quick preset with 12 mm
voxels, 2 planning iterations and a short IK; batches of 1 and 2 views, 1 and 4
candidates, one trial); its numbers mean nothing.
"""

from __future__ import annotations

import argparse
import functools
import pathlib
import time

import jax
import jax.numpy as jnp
import mujoco
import numpy as np

from gsnbv_jax import config, geometry, runner, trial
from gsnbv_jax.backend import use_pallas
from gsnbv_jax.files import output
from gsnbv_jax.mapping import line_of_sight as visibility
from gsnbv_jax.mapping import voxel_map
from gsnbv_jax.perception import detector, sense
from gsnbv_jax.perception import scores as perception
from gsnbv_jax.planners import base, catalog
from gsnbv_jax.sim import render, scene
from gsnbv_jax.study.timing import timed
from gsnbv_jax.types import Pose  # noqa: E402


def ring_poses(s, n: int) -> Pose:
    theta = jnp.linspace(0.0, jnp.pi, n)
    eyes = geometry.ring_points(s.fruit_position, s.fruit_axis, 0.21, theta)
    poses = [geometry.look_at(e, s.fruit_position) for e in eyes]
    return runner.stack(poses)


def c_multiray_s(loaded, pose, static, params) -> float:
    from gsnbv_jax.camera import pixel_rays_world

    model = loaded.model
    data = mujoco.MjData(model)
    mujoco.mj_forward(model, data)
    rays = np.asarray(pixel_rays_world(pose, static, params), np.float64).reshape(-1, 3)
    n = len(rays)
    dist, geom = np.zeros(n), np.zeros(n, np.int32)
    t0 = time.perf_counter()
    mujoco.mj_multiRay(
        model,
        data,
        np.asarray(pose.position, np.float64),
        rays.ravel(),
        None,
        1,
        -1,
        geom,
        dist,
        None,
        n,
        10.0,
    )
    return time.perf_counter() - t0


def octomap_insert_s(depth, pose, static, params, voxel) -> float | None:
    try:
        import pyoctomap
    except ImportError:
        return None
    from gsnbv_jax.camera import backproject

    pts = np.asarray(backproject(pose, jnp.asarray(depth), static, params)).reshape(-1, 3)
    d = np.asarray(depth).reshape(-1)
    pts = pts[np.isfinite(d)].astype(np.float64)
    tree = pyoctomap.OcTree(voxel)
    t0 = time.perf_counter()
    tree.insertPointCloud(pts, np.asarray(pose.position, np.float64), max_range=0.72 * 1.3)
    return time.perf_counter() - t0


SECTIONS = ("kernels", "render", "gain", "trials")
# --smoke: the static changes on the quick preset of every script's --smoke (one set, so
# their programs compile once through the persistent cache: tests/test_benchmarks_smoke.py),
# and this script's batch sizes.
SMOKE_STATIC = {
    "voxel_size": 0.012,
    "max_iterations": 2,
    "ik_iterations": 30,
    "ik_restarts": 2,
    "gnbv.ray_stride": 4,
}
SMOKE_BATCHES = {"render": [1, 2], "gain": [1, 4], "trials": "1"}


def kernels(out, ctx, loaded, static, params) -> None:
    """One view at batch 1 (render + detect + perceive + map update) and the C peers."""
    s, grid, pose = loaded.scene, ctx.plan.grid, loaded.scene.initial_pose
    vmap0 = voxel_map.init_map(grid, s.fruit_position, params)
    out["render_1"] = timed(lambda p, pa: render.render(s, p, static, pa), pose, params).as_dict()
    depth, labels = jax.jit(lambda p, pa: render.render(s, p, static, pa))(pose, params)
    dets = detector.detect_from_labels(jax.random.key(0), labels, static, params)
    cls, conf = detector.pixel_semantics(dets, params)
    out["perception_1"] = timed(
        lambda d, pa: perception.perceive(dets, d, pose, static, pa), depth, params
    ).as_dict()
    out["map_update_1"] = timed(
        lambda m, d, pa: voxel_map.update_map(m, d, cls, conf, pose, static, pa, grid),
        vmap0,
        depth,
        params,
    ).as_dict()
    out["one_view_1"] = timed(
        functools.partial(one_view, ctx, s), jax.random.key(0), vmap0, pose, params
    ).as_dict()
    out["c_multiray_s"] = c_multiray_s(loaded, pose, static, params)
    out["octomap_insert_s"] = octomap_insert_s(depth, pose, static, params, static.voxel_size)


def one_view(ctx, s, key, vmap_, pose, params):
    depth, dets, seen = sense.sense(key, ctx.static, ctx.detector, s, pose, params)
    cls, conf = detector.pixel_semantics(dets, params)
    return voxel_map.update_map(
        vmap_, depth, cls, conf, pose, ctx.static, params, ctx.plan.grid
    ), seen


def render_batches(out, s, static, params, sizes) -> None:
    """Views per second, batched over ring poses."""
    for b in sizes:
        poses = ring_poses(s, b)
        t = timed(
            jax.vmap(lambda p, pa: render.render(s, p, static, pa), in_axes=(0, None)),
            poses,
            params,
        ).as_dict()
        t["views_per_s"] = b / t["run_s"]
        out[f"render_batch_{b}"] = t


def map_after_views(ctx, s, params):
    """The map after the initial view and 3 ring views, and its semantic targets."""
    state = jax.jit(lambda k, sc, pa: trial.reset(k, ctx, sc, pa))(jax.random.key(0), s, params)
    vmap_ = state.voxel_map
    view = jax.jit(functools.partial(one_view, ctx, s))
    for p in ring_poses(s, 3).position:
        vmap_, _ = view(jax.random.key(1), vmap_, geometry.look_at(p, s.fruit_position), params)
    targets = jax.jit(lambda m: visibility.semantic_targets(m, ctx.plan.grid, ctx.static))(vmap_)
    return vmap_, targets


def gain_batches(out, ctx, s, static, params, sizes, save) -> None:
    """Candidate evaluations per second: G_sem over N candidates on a map after 3 views."""
    grid = ctx.plan.grid
    vmap_, targets = map_after_views(ctx, s, params)
    occ = voxel_map.occupied(vmap_)
    out["semantic_targets"] = int(targets.count)
    for n in sizes:
        poses = ring_poses(s, n)
        gain = jax.vmap(
            lambda p, r, pa: visibility.semantic_gain(targets, occ, grid, Pose(p, r), static, pa),
            in_axes=(0, 0, None),
        )
        t = timed(gain, poses.position, poses.rotation, params).as_dict()
        t["evaluations_per_s"] = n / t["run_s"]
        out[f"gain_batch_{n}"] = t
        save()
    out[f"gain_loop_{LOOP}"] = gain_loop(targets, occ, grid, s, static, params)
    save()


LOOP = 100  # DESIGN.md's amortised candidate evaluation: one compiled loop of this many


def gain_loop(targets, occ, grid, s, static, params) -> dict:
    """G_sem of LOOP candidates one after another inside one compiled fori_loop: the
    per-evaluation cost with no host round trip and no batch to share launches."""
    poses = ring_poses(s, LOOP)

    def loop(position, rotation, pa):
        def body(i, acc):
            pose = Pose(position[i], rotation[i])
            return acc + visibility.semantic_gain(targets, occ, grid, pose, static, pa)

        return jax.lax.fori_loop(0, LOOP, body, jnp.zeros((), jnp.float32))

    t = timed(loop, poses.position, poses.rotation, params).as_dict()
    t["evaluations"] = LOOP
    t["per_evaluation_s"] = t["run_s"] / LOOP
    return t


def trial_batches(out, ctx, s, params, sizes, save) -> None:
    """GS-NBV trials, views and candidate evaluations per second, one chunk per batch."""

    scenes = runner.stack([s])
    for b in sizes:
        items = [runner.BatchItem(seed=i, scene=0) for i in range(b)]
        try:
            _, log, timing = runner.run_trials(
                ctx, scenes, runner.stack([params]), items, chunk_size=b
            )
        except Exception as err:  # noqa: BLE001 - out of device memory is a result too
            out[f"trials_batch_{b}"] = {"error": f"{type(err).__name__}: {str(err)[:300]}"}
            save()
            continue
        views = int(np.asarray(log.taken).sum())
        evals = int((np.asarray(log.candidates.status) != base.CAND_EMPTY).sum())
        out[f"trials_batch_{b}"] = {
            "compile_s": timing.compile_s,
            "run_s": timing.run_s,
            "trials": b,
            "views": views,
            "candidate_evaluations": evals,
            "trials_per_s": b / timing.run_s,
            "views_per_s": views / timing.run_s,
            "evaluations_per_s": evals / timing.run_s,
        }
        print(f"trials batch {b}: {out[f'trials_batch_{b}']}", flush=True)
        save()


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__)
    ap.add_argument("--quick", action="store_true", help="quick preset and small batches")
    ap.add_argument("--out", type=pathlib.Path, default=None)
    ap.add_argument(
        "--sections", default=",".join(SECTIONS), help=f"comma list of {', '.join(SECTIONS)}"
    )
    ap.add_argument(
        "--trial-batches",
        default="",
        help="comma list; 'max' = the runner's memory-bound chunk; default by preset",
    )
    ap.add_argument(
        "--loop-unroll",
        type=int,
        default=1,
        help="StaticConfig.loop_unroll: walk/IK steps fused per launch",
    )
    ap.add_argument(
        "--kernels",
        default="auto",
        choices=config.KERNELS,
        help="StaticConfig.kernels: voxel walks as XLA loops or one Pallas kernel",
    )
    ap.add_argument("--smoke", action="store_true", help="tiny sizes (tests only)")
    args = ap.parse_args()
    args.quick = args.quick or args.smoke
    sections = [x for x in args.sections.split(",") if x]
    for name in sections:
        if name not in SECTIONS:
            ap.error(f"--sections: {name!r} is not one of {', '.join(SECTIONS)}")
    cfg = catalog.preset(
        "quick" if args.quick else "paper",
        loop_unroll=args.loop_unroll,
        kernels=args.kernels,
        **(SMOKE_STATIC if args.smoke else {}),
    )
    static, params = cfg.static, cfg.params
    loaded = scene.load_paper_scene(1)
    s = loaded.scene
    ctx = trial.make_context(static, s)
    out: dict = {
        "preset": "quick" if args.quick else "paper",
        "sections": sections,
        "loop_unroll": args.loop_unroll,
        "kernels": args.kernels,
        "pallas": use_pallas(static),
        **output.environment(),
    }
    path = (
        args.out
        or pathlib.Path("results")
        / (f"perf-{'cpu' if jax.default_backend() == 'cpu' else 'gpu'}")
        / "perf.json"
    )
    path.parent.mkdir(parents=True, exist_ok=True)

    def save() -> None:
        # Written after every section, so a run cut off by a time limit keeps what it measured.
        output.write_json(path, out)

    if "kernels" in sections:
        kernels(out, ctx, loaded, static, params)
        save()
    if "render" in sections:
        sizes = [1, 8] if args.quick else [1, 8, 64]
        render_batches(out, s, static, params, SMOKE_BATCHES["render"] if args.smoke else sizes)
        save()
    if "gain" in sections:
        sizes = [1, 4, 64, 1024] if args.quick else [1, 4, 64, 1024, 4096]
        sizes = SMOKE_BATCHES["gain"] if args.smoke else sizes
        gain_batches(out, ctx, s, static, params, sizes, save)
    if "trials" in sections:
        default = "1,4" if args.quick else "1,64,256,max"
        spec = args.trial_batches or (SMOKE_BATCHES["trials"] if args.smoke else default)
        sizes = [
            runner.default_chunk_size(static, 10**6, jax.local_device_count())
            if b == "max"
            else int(b)
            for b in spec.split(",")
            if b
        ]
        trial_batches(out, ctx, s, params, sizes, save)
    for k, v in out.items():
        if isinstance(v, dict) and "run_s" in v:
            print(f"{k:24s} run {1e3 * v['run_s']:10.3f} ms  compile {v['compile_s']:6.1f} s")
    if "kernels" in sections:
        print(f"c_multiray {out['c_multiray_s']:.4f} s, octomap {out['octomap_insert_s']} s")
    print(f"wrote {path}")


if __name__ == "__main__":
    main()
