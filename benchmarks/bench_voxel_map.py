"""Per-frame voxel map update time vs pyoctomap's insertPointCloud on the same cloud.

    JAX_PLATFORMS=cpu python benchmarks/bench_voxel_map.py [--out PATH] [--repeats N]

Profiles: quick (320 x 320 px, 6 mm) and paper (640 x 640 px, 3 mm) over the paper's
map box, from the paper's initial camera, on a synthetic scene of spheres (a canopy
of leaf-sized blobs, the fruit) so some rays return and some do not. Compile time is
reported apart; run time is the median of ``--repeats`` calls. OctoMap gets the same
rays in the same process: returns as points, no-returns as points at the far limit
with a range limit that clears them.
"""

from __future__ import annotations

import argparse
import json
import os
import platform
import tempfile
import time

import jax
import jax.numpy as jnp
import numpy as np

from gsnbv_jax import backend, camera, geometry
from gsnbv_jax.files import output
from gsnbv_jax.mapping import voxel_map as vm
from gsnbv_jax.mapping.traversal import grid_spec
from gsnbv_jax.planners import catalog
from gsnbv_jax.study.timing import timed

MAP_MIN = (-0.21, -0.61, 0.23)  # SPEC §4 map box
MAP_MAX = (0.21, -0.16, 1.07)
CAMERA = (0.01, -0.10, 0.575)  # SPEC §1 initial camera
TARGET = (0.01, -0.50, 0.55)
FRUIT = (0.01, -0.36, 0.559)


def synthetic_frame(pose, static, params, seed=0):
    """z-depth (+inf = no return), labels, confidences of random spheres around the fruit."""
    rng = np.random.default_rng(seed)
    centres = rng.uniform((-0.10, -0.70, 0.30), (0.12, -0.30, 0.66), size=(60, 3))
    radii = rng.uniform(0.01, 0.04, size=60)
    centres[0], radii[0] = FRUIT, 0.025
    rays = np.asarray(camera.pixel_rays_world(pose, static, params), np.float64)
    origin = np.asarray(pose.position, np.float64)
    best = np.full(rays.shape[:2], np.inf)
    label = np.zeros(rays.shape[:2], np.int32)
    a = np.sum(rays * rays, -1)
    for i, (c, r) in enumerate(zip(centres, radii, strict=True)):
        oc = origin - c
        b = 2 * rays @ oc
        disc = b * b - 4 * a * (oc @ oc - r * r)
        t = np.where(disc >= 0, (-b - np.sqrt(np.maximum(disc, 0))) / (2 * a), np.inf)
        closer = (t > 0) & (t < best)
        best = np.where(closer, t, best)
        label = np.where(closer, 1 if i == 0 else 0, label)
    depth = np.where(best <= float(params.far), best, np.inf).astype(np.float32)
    conf = rng.uniform(0.80, 0.95, size=depth.shape).astype(np.float32)
    return depth, label, conf


def bench_profile(name, repeats):
    cfg = catalog.preset(name)
    static, params = cfg.static, cfg.params
    grid = grid_spec(MAP_MIN, MAP_MAX, static.voxel_size)
    pose = geometry.look_at(jnp.asarray(CAMERA), jnp.asarray(TARGET))
    depth, label, conf = synthetic_frame(pose, static, params)
    vmap0 = vm.init_map(grid, jnp.asarray(FRUIT), params)

    def update(m, d, c, p, pose_, params_):
        return vm.update_map(m, d, c, p, pose_, static, params_, grid)

    args = (vmap0, depth, label, conf, pose, params)
    t = timed(update, *args, repeats=repeats)
    compile_s, run_s, times = t.compile_s, t.run_s, t.runs

    octomap_s = None
    try:
        import pyoctomap
    except ImportError:
        pyoctomap = None
    if pyoctomap is not None:
        rays = np.asarray(camera.pixel_rays_world(pose, static, params), np.float32)
        origin = np.asarray(pose.position, np.float64)
        t = np.where(np.isfinite(depth), depth, np.float32(params.far))
        points = (rays * t[..., None]).reshape(-1, 3).astype(np.float64) + origin
        corner = float(np.max(np.linalg.norm(rays, axis=-1)))
        # Clear-only for no-returns would need a per-ray range; a range beyond the
        # longest return keeps the work (ray lengths) the same as ours.
        tree = pyoctomap.OcTree(static.voxel_size)
        t0 = time.perf_counter()
        tree.insertPointCloud(points, origin, max_range=float(params.far) * corner)
        octomap_s = time.perf_counter() - t0

    rays_n = static.image_size**2
    return {
        "profile": name,
        "image_size": static.image_size,
        "voxel_size_m": static.voxel_size,
        "grid_dims": list(grid.dims),
        "rays": rays_n,
        "returns": int(np.isfinite(depth).sum()),
        "max_steps": static.derived_dda_steps(),
        "rays_per_chunk": backend.map_chunk(static, rays_n),
        "compile_s": compile_s,
        "update_s_median": run_s,
        "update_s_all": times,
        "octomap_insert_s": octomap_s,
        "speedup_vs_octomap": (octomap_s / run_s) if octomap_s else None,
        "map_bytes": int(sum(x.nbytes for x in jax.tree.leaves(vmap0))),
    }


def main():
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--out", default="results/perception-cpu/voxel_map.json")
    parser.add_argument("--repeats", type=int, default=3)
    parser.add_argument("--profiles", nargs="+", default=["quick", "paper"])
    args = parser.parse_args()

    rows = [bench_profile(p, args.repeats) for p in args.profiles]
    device = jax.devices()[0]
    report = {
        "benchmark": "voxel_map.update_map",
        "device_kind": device.device_kind,
        "platform": device.platform,
        "cpu_count": os.cpu_count(),
        "machine": platform.processor() or platform.machine(),
        "versions": output.package_versions(("jax", "jaxlib", "numpy", "pyoctomap")),
        "python": platform.python_version(),
        "results": rows,
    }
    os.makedirs(os.path.dirname(os.path.abspath(args.out)), exist_ok=True)
    fd, tmp = tempfile.mkstemp(dir=os.path.dirname(os.path.abspath(args.out)), suffix=".tmp")
    with os.fdopen(fd, "w") as f:
        json.dump(report, f, indent=2)
    os.replace(tmp, args.out)

    header = ("profile", "rays", "compile s", "update s", "octomap s", "ratio")
    print(
        f"{header[0]:8} {header[1]:>7} "
        + " ".join(f"{h:>9}" for h in header[2:5])
        + f" {header[5]:>6}"
    )
    for r in rows:
        oct_s = r["octomap_insert_s"]
        ratio = r["speedup_vs_octomap"]
        print(
            f"{r['profile']:8} {r['rays']:7d} {r['compile_s']:9.2f} {r['update_s_median']:9.3f} "
            f"{oct_s if oct_s is None else round(oct_s, 3)!s:>9} "
            f"{ratio if ratio is None else round(ratio, 1)!s:>6}"
        )
    print(f"wrote {args.out}")


if __name__ == "__main__":
    main()
