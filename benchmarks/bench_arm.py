"""Arm FK and IK times: MJX / jnp-chain FK vs a C mj_kinematics loop, batched IK.

    JAX_PLATFORMS=cpu python benchmarks/bench_arm.py [--out PATH] [--repeats N]
        [--ik-iterations N] [--ik-restarts N] [--poses N] [--ring-points N]

FK: 1024 random in-limit configurations through ``arm.camera_fk`` (MJX) and
``arm.chain_frames`` (the IK's jnp chain), jit + vmap, against C ``mj_kinematics`` over
the same configurations in a Python loop in this process. IK: ``solve_ik_batch`` on 1024
poses FK'd from random in-limit angles, and on the paper's 440-point picking ring (what
GS-NBV solves every iteration), without a scene and with the paper's canopy box plus the
Group 2 board. Compile time is reported apart; run time is the median of ``--repeats``.
"""

from __future__ import annotations

import argparse
import json
import os
import platform
import statistics
import tempfile
import time

import jax
import jax.numpy as jnp
import mujoco
import numpy as np

from gsnbv_jax import geometry
from gsnbv_jax.config import StaticConfig
from gsnbv_jax.files import output
from gsnbv_jax.planners import gsnbv
from gsnbv_jax.planners.catalog import default_params
from gsnbv_jax.sim import arm as arm_lib
from gsnbv_jax.study.timing import timed
from gsnbv_jax.types import GEOM_BOX, NO_GEOM, Pose, Scene

N_POSES = 1024
FRUIT = (0.01, -0.36, 0.559)  # SPEC §1
CANOPY_MIN, CANOPY_MAX = (-0.10, -0.715, 0.24), (0.12, -0.285, 0.66)
BOARD = ((-0.10, -0.32, 0.30), -0.6, (0.005, 0.065, 0.30))  # centre, yaw, half extents


def paper_scene(n_geoms: int = 64) -> Scene:
    """The arm-relevant part of the Group 2 scene: canopy box and board (padding geoms)."""
    kind, size = np.full(n_geoms, NO_GEOM), np.zeros((n_geoms, 3))
    pos, mat = np.zeros((n_geoms, 3)), np.tile(np.eye(3), (n_geoms, 1, 1))
    obstacle = np.zeros(n_geoms, bool)
    (centre, yaw, half) = BOARD
    kind[0], size[0], pos[0], obstacle[0] = GEOM_BOX, half, centre, True
    mat[0] = [[np.cos(yaw), -np.sin(yaw), 0], [np.sin(yaw), np.cos(yaw), 0], [0, 0, 1]]
    f = lambda x: jnp.asarray(x, jnp.float32)  # noqa: E731
    return Scene(
        geom_type=jnp.asarray(kind, jnp.int32),
        geom_size=f(size),
        geom_pos=f(pos),
        geom_mat=f(mat),
        geom_class=jnp.zeros(n_geoms, jnp.int32),
        geom_obstacle=jnp.asarray(obstacle),
        geom_radius=f(np.linalg.norm(size, axis=1)),
        fruit_position=f(FRUIT),
        fruit_axis=f((0, 0, 1)),
        initial_pose=Pose(f(np.zeros(3)), f(np.eye(3))),
        map_min=f(CANOPY_MIN),
        map_max=f(CANOPY_MAX),
        canopy_min=f(CANOPY_MIN),
        canopy_max=f(CANOPY_MAX),
        arm_base=f(np.zeros(3)),
    )


def bench(repeats: int, static: StaticConfig, n_poses: int = N_POSES, ring_points: int = 0) -> dict:
    arm = arm_lib.load_arm()
    params = default_params()
    lo = np.where(np.isfinite(arm.q_min), arm.q_min, -np.pi)
    hi = np.where(np.isfinite(arm.q_max), arm.q_max, np.pi)
    qs = jnp.asarray(np.random.default_rng(0).uniform(lo, hi, (n_poses, 6)), jnp.float32)
    rows = {}

    def fk_row(t):
        return {"n": n_poses, "compile_s": t.compile_s, "run_s": t.run_s, "run_s_all": t.runs}

    rows["fk_mjx"] = fk_row(
        timed(jax.vmap(lambda q: arm_lib.camera_fk(arm, q)), qs, repeats=repeats)
    )
    t = timed(jax.vmap(lambda q: arm_lib.chain_frames(arm, q)), qs, repeats=repeats)
    frames = t.output
    rows["fk_chain"] = fk_row(t)
    m = mujoco.MjModel.from_xml_path(str(arm_lib.ARM_XML))
    d = mujoco.MjData(m)
    q64 = np.asarray(qs, np.float64)
    c_times = []
    for _ in range(repeats):
        t0 = time.perf_counter()
        for q in q64:
            d.qpos[:] = q
            mujoco.mj_kinematics(m, d)
        c_times.append(time.perf_counter() - t0)
    c_run = statistics.median(c_times)
    rows["fk_c_loop"] = {"n": n_poses, "run_s": c_run, "run_s_all": c_times}
    rows["fk_mjx"]["speedup_vs_c_loop"] = c_run / rows["fk_mjx"]["run_s"]
    rows["fk_chain"]["speedup_vs_c_loop"] = c_run / rows["fk_chain"]["run_s"]

    ring_points = ring_points or gsnbv.GsnbvStatic().ring_points  # 0: GS-NBV's count
    theta = jnp.arange(ring_points) * 2 * jnp.pi / ring_points
    ring = geometry.ring_points(
        jnp.asarray(FRUIT), jnp.array([0.0, 0.0, 1.0]), params.gsnbv.ring_radius, theta
    )
    targets = {
        "random_poses": (frames[0][:, -1], frames[1][:, -1, :, 2]),
        "paper_ring": (ring, geometry.normalize(jnp.asarray(FRUIT)[None] - ring)),
    }
    for name, (points, axes) in targets.items():
        for scene_name, scene in (("no_scene", None), ("group2_scene", paper_scene())):

            def solve(p, a, s, scene=scene):
                return arm_lib.solve_ik_batch(arm, p, a, arm.home, static, s, scene)

            t = timed(solve, points, axes, params, repeats=repeats)
            out = t.output
            reach = np.asarray(out.reachable)
            rows[f"ik_{name}_{scene_name}"] = {
                "n": int(points.shape[0]),
                "compile_s": t.compile_s,
                "run_s": t.run_s,
                "run_s_all": t.runs,
                "reachable_fraction": float(reach.mean()),
                "max_position_error_m": float(np.asarray(out.position_error)[reach].max()),
                "max_axis_error_deg": float(np.asarray(out.axis_error_deg)[reach].max()),
            }
    rows["ik_settings"] = {"ik_iterations": static.ik_iterations, "ik_restarts": static.ik_restarts}
    return rows


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--out", default="results/foundation-cpu/arm.json")
    parser.add_argument("--repeats", type=int, default=5)
    parser.add_argument("--ik-iterations", type=int, default=StaticConfig().ik_iterations)
    parser.add_argument("--ik-restarts", type=int, default=StaticConfig().ik_restarts)
    parser.add_argument("--poses", type=int, default=N_POSES, help="random FK / IK poses")
    parser.add_argument("--ring-points", type=int, default=gsnbv.GsnbvStatic().ring_points)
    args = parser.parse_args()

    static = StaticConfig(
        ik_iterations=args.ik_iterations,
        ik_restarts=args.ik_restarts,
    )
    rows = bench(args.repeats, static, args.poses, args.ring_points)
    device = jax.devices()[0]
    report = {
        "benchmark": "arm.camera_fk / arm.solve_ik_batch",
        "device_kind": device.device_kind,
        "platform": device.platform,
        "cpu_count": os.cpu_count(),
        "machine": platform.processor() or platform.machine(),
        "versions": output.package_versions(("jax", "jaxlib", "numpy", "mujoco", "mujoco-mjx")),
        "python": platform.python_version(),
        "results": rows,
    }
    out_dir = os.path.dirname(os.path.abspath(args.out))
    os.makedirs(out_dir, exist_ok=True)
    fd, tmp = tempfile.mkstemp(dir=out_dir, suffix=".tmp")
    with os.fdopen(fd, "w") as f:
        json.dump(report, f, indent=2)
    os.replace(tmp, args.out)

    print(f"{'case':34} {'n':>5} {'compile s':>9} {'run ms':>8} {'reach':>6} {'vs C':>6}")
    for name, r in rows.items():
        if "run_s" not in r:
            continue
        compile_s = f"{r['compile_s']:9.2f}" if "compile_s" in r else f"{'-':>9}"
        reach = f"{r['reachable_fraction']:6.3f}" if "reachable_fraction" in r else f"{'-':>6}"
        ratio = f"{r['speedup_vs_c_loop']:6.1f}" if "speedup_vs_c_loop" in r else f"{'-':>6}"
        print(f"{name:34} {r['n']:5d} {compile_s} {r['run_s'] * 1e3:8.1f} {reach} {ratio}")
    print(
        f"ik_iterations={rows['ik_settings']['ik_iterations']} "
        f"ik_restarts={rows['ik_settings']['ik_restarts']}; wrote {args.out}"
    )


if __name__ == "__main__":
    main()
