"""Where each stage's time goes: a JAX profiler trace of every stage, summarised per kernel.

For each stage (compiled apart, warmed) the script times calls without the profiler,
then traces a few calls and reads the trace back (``jax.profiler.ProfileData``): the
device kernels per call, their summed time, the device copies per call (a GPU
``while_loop`` copies its predicate to the host every iteration), and the top
kernels by time. "busy" is summed kernel time over wall time: far below 1 means the
stage waits on launches and host round trips, not on the GPU's arithmetic or memory.

    python benchmarks/profile_stages.py --out results/perf-gpu/profile.json   # paper fidelity
    python benchmarks/profile_stages.py --quick --stages render,map_update    # CPU smoke run

``--loop-unroll 1,8`` and ``--kernels xla,pallas`` profile every stage at each
``StaticConfig.loop_unroll`` and ``kernels`` (all pairs).
On the CPU the trace has no device plane, so only wall times are reported.

``--smoke``: tiny sizes for tests/test_benchmarks_smoke.py (the quick preset with 12 mm
voxels and a short IK, one traced call); its numbers mean nothing.
"""

from __future__ import annotations

import argparse
import collections
import dataclasses
import functools
import glob
import itertools
import pathlib
import tempfile
import time

import bench_perf  # noqa: E402
import jax

from gsnbv_jax import config, trial
from gsnbv_jax.files import output
from gsnbv_jax.mapping import line_of_sight as visibility
from gsnbv_jax.mapping import voxel_map
from gsnbv_jax.perception import detector
from gsnbv_jax.perception import scores as perception
from gsnbv_jax.planners import catalog
from gsnbv_jax.sim import render, scene
from gsnbv_jax.study import timing as stage_timing
from gsnbv_jax.study.timing import timed
from gsnbv_jax.types import Pose  # noqa: E402

STAGES = (
    "render",
    "perception",
    "map_update",
    "one_view",
    "gain_1",
    "gain_1024",
    "gsnbv_sampling",
    "gsnbv_step",
    "gnbv_value_and_grad",
)
TRACED_CALLS = 3


def stage_calls(ctx, loaded, static, params) -> dict:
    """{stage: (fn, args)} for the paper scene's initial view (and a map after 3 views)."""
    s, grid, pose = loaded.scene, ctx.plan.grid, loaded.scene.initial_pose
    vmap0 = voxel_map.init_map(grid, s.fruit_position, params)
    depth, labels = jax.jit(lambda p, pa: render.render(s, p, static, pa))(pose, params)
    dets = detector.detect_from_labels(jax.random.key(0), labels, static, params)
    cls, conf = detector.pixel_semantics(dets, params)
    vmap3, targets = bench_perf.map_after_views(ctx, s, params)
    occ = voxel_map.occupied(vmap3)

    def gain(n):
        poses = bench_perf.ring_poses(s, n)
        fn = jax.vmap(
            lambda p, r, pa: visibility.semantic_gain(targets, occ, grid, Pose(p, r), static, pa),
            in_axes=(0, 0, None),
        )
        return fn, (poses.position, poses.rotation, params)

    state = jax.jit(lambda k, sc, pa: trial.reset(k, ctx, sc, pa))(jax.random.key(0), s, params)
    obs = trial.observation(state, s)
    gsnbv_stages = stage_timing.stage_calls(ctx, obs, state, params)
    calls = {
        "render": (lambda p, pa: render.render(s, p, static, pa), (pose, params)),
        "perception": (
            lambda d, pa: perception.perceive(dets, d, pose, static, pa),
            (depth, params),
        ),
        "map_update": (
            lambda m, d, pa: voxel_map.update_map(m, d, cls, conf, pose, static, pa, grid),
            (vmap0, depth, params),
        ),
        "one_view": (
            functools.partial(bench_perf.one_view, ctx, s),
            (jax.random.key(0), vmap0, pose, params),
        ),
        "gain_1": gain(1),
        "gain_1024": gain(1024),
        "gsnbv_sampling": gsnbv_stages["sampling"],
        "gsnbv_step": (
            ctx.planner.plan,
            (jax.random.key(2), state.planner_state, obs, state.voxel_map, params),
        ),
    }
    return calls


def gnbv_call(static, params):
    """GNBV's value and gradient at the initial view (its own context: another planner)."""
    loaded = scene.load_paper_scene(1)
    ctx = trial.make_context(dataclasses.replace(static, planner="gnbv"), loaded.scene)
    state = jax.jit(lambda k, sc, pa: trial.reset(k, ctx, sc, pa))(
        jax.random.key(0), loaded.scene, params
    )
    obs = trial.observation(state, loaded.scene)
    fn, args = stage_timing.stage_calls(ctx, obs, state, params)["one_evaluation"]
    return fn, args


def device_events(trace_dir: str) -> tuple[list, list[str]]:
    """(name, duration_ns) of every event on the device planes' stream lines, and line names."""
    files = glob.glob(f"{trace_dir}/**/*.xplane.pb", recursive=True)
    if not files:
        return [], []
    data = jax.profiler.ProfileData.from_file(sorted(files)[-1])
    events, names = [], []
    for plane in data.planes:
        if not plane.name.startswith("/device:"):
            continue
        lines = list(plane.lines)
        names += [f"{plane.name} | {line.name}" for line in lines]
        # Raw stream lines hold the kernels and copies; derived lines (XLA Ops, Modules)
        # would count them again.
        streams = [line for line in lines if line.name.startswith("Stream")] or lines
        for line in streams:
            events += [(e.name, e.duration_ns) for e in line.events]
    return events, names


def summarise(events, calls: int, wall_s: float) -> dict:
    copies = [(n, d) for n, d in events if "memcpy" in n.lower() or "memset" in n.lower()]
    kernels = [(n, d) for n, d in events if (n, d) not in set(copies)]
    per_name = collections.defaultdict(lambda: [0, 0.0])
    for name, dur in kernels:
        per_name[name][0] += 1
        per_name[name][1] += dur
    top = sorted(per_name.items(), key=lambda kv: -kv[1][1])[:8]
    kernel_s = sum(d for _, d in kernels) * 1e-9 / calls
    return {
        "kernels_per_call": len(kernels) / calls,
        "kernel_s_per_call": kernel_s,
        "copies_per_call": len(copies) / calls,
        "copy_s_per_call": sum(d for _, d in copies) * 1e-9 / calls,
        "busy": kernel_s / wall_s if wall_s else None,
        "top_kernels": [
            {"name": n[:120], "per_call": c / calls, "us_per_call": d * 1e-3 / calls}
            for n, (c, d) in top
        ],
    }


def profile(fn, args, repeats: int, traced_calls: int = TRACED_CALLS) -> dict:
    timing = timed(fn, *args, repeats=repeats)
    t, compiled = timing.as_dict(), timing.compiled  # traced: the program just timed
    with tempfile.TemporaryDirectory() as trace_dir:
        jax.profiler.start_trace(trace_dir)
        for _ in range(traced_calls):
            jax.block_until_ready(compiled(*args))
        jax.profiler.stop_trace()
        events, lines = device_events(trace_dir)
    out = {"compile_s": t["compile_s"], "run_s": t["run_s"]}
    if events:
        out |= summarise(events, traced_calls, t["run_s"])
        out["trace_lines"] = lines[:12]
    return out


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__)
    ap.add_argument("--quick", action="store_true", help="quick preset (CPU smoke runs)")
    ap.add_argument("--stages", default=",".join(STAGES), help=f"comma list of {', '.join(STAGES)}")
    ap.add_argument("--loop-unroll", default="1", help="comma list of StaticConfig.loop_unroll")
    ap.add_argument(
        "--kernels", default="auto", help="comma list of StaticConfig.kernels: auto, xla, pallas"
    )
    ap.add_argument("--repeats", type=int, default=5)
    ap.add_argument("--out", type=pathlib.Path, default=None)
    ap.add_argument("--smoke", action="store_true", help="tiny sizes (tests only)")
    args = ap.parse_args()
    args.quick = args.quick or args.smoke
    traced_calls = 1 if args.smoke else TRACED_CALLS
    stages = [x for x in args.stages.split(",") if x]
    for name in stages:
        if name not in STAGES:
            ap.error(f"--stages: {name!r} is not one of {', '.join(STAGES)}")
    unrolls = [int(u) for u in args.loop_unroll.split(",") if u]
    if any(u < 1 for u in unrolls):
        ap.error("--loop-unroll: every value must be an integer >= 1")
    walks = [w for w in args.kernels.split(",") if w]
    for w in walks:
        if w not in config.KERNELS:
            ap.error(f"--kernels: {w!r} is not one of {', '.join(config.KERNELS)}")
    path = (
        args.out
        or pathlib.Path("results")
        / (f"perf-{'cpu' if jax.default_backend() == 'cpu' else 'gpu'}")
        / "profile.json"
    )
    path.parent.mkdir(parents=True, exist_ok=True)
    out: dict = {
        "preset": "quick" if args.quick else "paper",
        "traced_calls": traced_calls,
        **output.environment(),
        "runs": {},
    }
    loaded = scene.load_paper_scene(1)
    for walk, unroll in itertools.product(walks, unrolls):
        cfg = catalog.preset(
            "quick" if args.quick else "paper",
            loop_unroll=unroll,
            kernels=walk,
            **(bench_perf.SMOKE_STATIC if args.smoke else {}),
        )
        ctx = trial.make_context(cfg.static, loaded.scene)
        calls = stage_calls(ctx, loaded, cfg.static, cfg.params)
        if "gnbv_value_and_grad" in stages:
            calls["gnbv_value_and_grad"] = gnbv_call(cfg.static, cfg.params)
        run = out["runs"].setdefault(f"kernels_{walk}_unroll_{unroll}", {})
        for name in stages:
            t0 = time.perf_counter()
            run[name] = profile(*calls[name], repeats=args.repeats, traced_calls=traced_calls)
            r = run[name]
            busy = (
                f"busy {r['busy']:.2f}, {r['kernels_per_call']:.0f} kernels" if "busy" in r else ""
            )
            print(
                f"{walk:6s} unroll {unroll:2d} {name:20s} run {1e3 * r['run_s']:9.3f} ms  "
                f"compile {r['compile_s']:6.1f} s  {busy}  ({time.perf_counter() - t0:.0f} s)",
                flush=True,
            )
            output.write_json(path, out)  # after every stage: a cut-off run keeps what it measured
    print(f"wrote {path}")


if __name__ == "__main__":
    main()
