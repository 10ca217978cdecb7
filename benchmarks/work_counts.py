"""The work each GPU target does, counted (device-independent), for the floors in targets.md.

    python benchmarks/work_counts.py   # paper fidelity; writes results/perf-gpu/work.json

``--quick``: the quick preset; ``--smoke``: tiny sizes for tests/test_benchmarks_smoke.py
(the quick preset with 12 mm voxels); ``--out PATH``: write there instead.

* render: rays x geoms, the ray-geom tests of one 640² view;
* map update: voxel visits of the initial view's rays (the useful walk), and the
  steps the block walk executes (every ray of a chunk walks until the longest has
  ended, in blocks of ``voxel_map.STEP_BLOCK``);
* G_sem: line-of-sight voxel reads of one candidate (the map after 3 views, as
  bench_perf's gain section), useful and as the block walk executes them.
"""

from __future__ import annotations

import argparse
import pathlib

import jax
import jax.numpy as jnp
import numpy as np
from bench_perf import SMOKE_STATIC, map_after_views, ring_poses  # noqa: E402

from gsnbv_jax import trial
from gsnbv_jax.files import output
from gsnbv_jax.mapping import line_of_sight as vis  # noqa: E402
from gsnbv_jax.mapping import voxel_map as vm  # noqa: E402
from gsnbv_jax.mapping import walks
from gsnbv_jax.mapping.traversal import ray_voxels  # noqa: E402
from gsnbv_jax.planners import catalog
from gsnbv_jax.sim import (
    render,
    scene,  # noqa: E402
)


def _lengths(grid, starts, ends, max_steps: int) -> np.ndarray:
    """Voxels each segment visits (chunks of rays, so memory stays small)."""
    count = jax.jit(jax.vmap(lambda s, e: jnp.sum(ray_voxels(grid, s, e, max_steps)[1])))
    out = [
        np.asarray(count(starts[i : i + 4096], ends[i : i + 4096]))
        for i in range(0, len(starts), 4096)
    ]
    return np.concatenate(out)


def _block_steps(lengths: np.ndarray, block: int) -> int:
    """Steps a block walk over one batch executes: all rays until the longest ends."""
    longest = int(lengths.max()) if len(lengths) else 0
    return len(lengths) * block * -(-longest // block)


ROOT = pathlib.Path(__file__).resolve().parent.parent


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("--quick", action="store_true", help="the quick preset")
    ap.add_argument("--smoke", action="store_true", help="tiny sizes (tests only)")
    ap.add_argument("--out", type=pathlib.Path, default=ROOT / "results/perf-gpu/work.json")
    args = ap.parse_args()
    preset = "quick" if args.quick or args.smoke else "paper"
    cfg = catalog.preset(preset, **(SMOKE_STATIC if args.smoke else {}))
    static, params = cfg.static, cfg.params.replace(noise_on=0.0)
    loaded = scene.load_paper_scene(1)
    s = loaded.scene
    ctx = trial.make_context(static, s)
    grid = ctx.plan.grid
    pose = s.initial_pose
    out: dict = {"preset": preset, "computed_on": output.environment()["device_kind"]}

    rays_n = static.image_size**2
    geoms = int(loaded.model.ngeom)
    out["render"] = {"rays": rays_n, "geoms": geoms, "ray_geom_tests": rays_n * geoms}

    depth, _ = jax.jit(lambda p, pa: render.render(s, p, static, pa))(pose, params)
    starts, ends, _ = vm.ray_segments(depth, pose, static, params)
    lengths = _lengths(grid, np.asarray(starts), np.asarray(ends), static.derived_dda_steps())
    out["map_update"] = {
        "rays": rays_n,
        "voxel_visits": int(lengths.sum()),
        "longest_ray": int(lengths.max()),
        "block_walk_steps": _block_steps(lengths, walks.STEP_BLOCK),
        "grid_voxels": int(grid.num_voxels),
    }

    vmap_, targets = map_after_views(ctx, s, params)
    candidate = ring_poses(s, 4)
    cand = jax.tree.map(lambda a: a[1], candidate)
    in_view = np.asarray(targets.valid & vis.in_frustum(cand, targets.centers, static, params))
    centers = np.asarray(targets.centers)[in_view]
    seg = _lengths(
        grid,
        np.repeat(np.asarray(cand.position)[None], len(centers), 0),
        centers,
        walks.los_max_steps(grid),
    )
    out["semantic_gain"] = {
        "targets": int(targets.count),
        "in_view": int(in_view.sum()),
        "voxel_reads": int(seg.sum()),
        "longest_segment": int(seg.max()) if len(seg) else 0,
        "block_walk_steps": _block_steps(seg, walks.LOS_STEPS_PER_CHUNK),
    }
    args.out.parent.mkdir(parents=True, exist_ok=True)
    output.write_json(args.out, out)
    print(out)


if __name__ == "__main__":
    main()
