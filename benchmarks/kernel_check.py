"""On the device: the Pallas kernels against the XLA paths, at paper fidelity.

The tests compare the two on the CPU with the kernels interpreted; this runs the
compiled Triton kernels where they are used. It checks that the map after four
views (initial + 3 ring views) and G_sem over ring candidates are bit-identical
(``identical``), and how the ray-cast images of those views agree (``render``:
labels equal, depths to float32 rounding), and times G_sem both ways.

    python benchmarks/kernel_check.py --out results/perf-gpu/kernel_check.json

``--smoke``: tiny sizes for tests/test_benchmarks_smoke.py (the quick preset with 12 mm
voxels, 4 candidates, 2 rendered views; the key stays ``gain_batch_64``); on a CPU the
kernels run interpreted.
"""

from __future__ import annotations

import argparse
import pathlib

import bench_perf  # noqa: E402
import jax
import numpy as np

from gsnbv_jax import trial
from gsnbv_jax.backend import use_pallas
from gsnbv_jax.files import output
from gsnbv_jax.mapping import line_of_sight as visibility
from gsnbv_jax.mapping import voxel_map  # noqa: E402
from gsnbv_jax.planners import catalog
from gsnbv_jax.sim import render, scene
from gsnbv_jax.study.timing import timed
from gsnbv_jax.types import Pose  # noqa: E402

CANDIDATES = 64
RENDERED = 8  # views of the candidates ray-cast both ways
SMOKE = {"candidates": 4, "rendered": 2}  # and bench_perf.SMOKE_STATIC


def run(kernels: str, quick: bool, smoke: bool = False) -> tuple[dict, dict]:
    cfg = catalog.preset(
        "quick" if quick else "paper", kernels=kernels, **(bench_perf.SMOKE_STATIC if smoke else {})
    )
    loaded = scene.load_paper_scene(1)
    ctx = trial.make_context(cfg.static, loaded.scene)
    vmap_, targets = bench_perf.map_after_views(ctx, loaded.scene, cfg.params)
    occ = voxel_map.occupied(vmap_)
    poses = bench_perf.ring_poses(loaded.scene, SMOKE["candidates"] if smoke else CANDIDATES)
    gain = jax.vmap(
        lambda p, r, pa: visibility.semantic_gain_info(
            targets, occ, ctx.plan.grid, Pose(p, r), cfg.static, pa
        ),
        in_axes=(0, 0, None),
    )
    info = jax.jit(gain)(poses.position, poses.rotation, cfg.params)
    timing = timed(gain, poses.position, poses.rotation, cfg.params).as_dict()
    view = jax.jit(
        jax.vmap(lambda p, r: render.render(loaded.scene, Pose(p, r), cfg.static, cfg.params))
    )
    n = SMOKE["rendered"] if smoke else RENDERED
    images = view(poses.position[:n], poses.rotation[:n])
    arrays = {"map": jax.tree.leaves(vmap_), "gain": jax.tree.leaves(info), "render": images}
    return arrays, {"gain_batch_64": timing, "pallas": use_pallas(cfg.static)}


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__)
    ap.add_argument("--quick", action="store_true")
    ap.add_argument("--out", type=pathlib.Path, required=True)
    ap.add_argument("--smoke", action="store_true", help="tiny sizes (tests only)")
    args = ap.parse_args()
    args.quick = args.quick or args.smoke
    xla, xla_t = run("xla", args.quick, args.smoke)
    pallas, pallas_t = run("pallas", args.quick, args.smoke)
    same = {
        name: all(
            np.asarray(a).tobytes() == np.asarray(b).tobytes()
            for a, b in zip(xla[name], pallas[name], strict=True)
        )
        for name in ("map", "gain")
    }
    (d_x, l_x), (d_p, l_p) = (
        (np.asarray(a) for a in r[k]) for r, k in ((xla, "render"), (pallas, "render"))
    )
    hit = np.isfinite(d_x) & np.isfinite(d_p)
    agree = {
        "views": int(d_x.shape[0]),
        "labels_equal": float((l_x == l_p).mean()),
        "returns_equal": float((np.isfinite(d_x) == np.isfinite(d_p)).mean()),
        "depth_max_rel_diff": float(np.max(np.abs(d_p[hit] - d_x[hit]) / d_x[hit])),
        "depth_bit_equal": float((d_p[hit] == d_x[hit]).mean()),
    }
    out = {
        "preset": "quick" if args.quick else "paper",
        **output.environment(),
        "identical": same,
        "render": agree,
        "xla": xla_t,
        "pallas": pallas_t,
        "visible_targets": int(np.asarray(pallas["gain"][-2]).sum()),
    }
    args.out.parent.mkdir(parents=True, exist_ok=True)
    output.write_json(args.out, out)
    print(
        f"identical {same}; render {agree}; G_sem x{CANDIDATES}: "
        f"xla {1e3 * xla_t['gain_batch_64']['run_s']:.3f} ms, "
        f"pallas {1e3 * pallas_t['gain_batch_64']['run_s']:.3f} ms; wrote {args.out}"
    )


if __name__ == "__main__":
    main()
