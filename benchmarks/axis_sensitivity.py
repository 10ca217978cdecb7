"""How the fruit axis estimate (SPEC §3) responds to the detector's ±1 px mask jitter.

For a few fixed views of a paper scene (the initial camera and points of the true
picking ring, looking at the fruit), each rendered once, the detector's noise is
re-drawn with K keys and the view re-perceived. Per view, noise source and axis
rule it reports the axis error against the truth (degrees): mean, standard deviation,
min, max, and its value with the noise off. Noise sources: the mask jitter alone
(depth noise 0), the depth noise alone (σ = 1 mm, no jitter), both (the default).
Axis rules: "extremes" (the paper's: lowest to highest filtered point) and "pca"
(principal axis of the filtered points), each with the 30° tilt clamp and without
it (clamp 90°, the raw direction). Also the spread of the position estimate (mm).

    python benchmarks/axis_sensitivity.py --quick --keys 32 --out results/axis-sensitivity
"""

from __future__ import annotations

import argparse
import dataclasses
import json
import pathlib

import jax
import jax.numpy as jnp
import numpy as np

from gsnbv_jax import config, geometry
from gsnbv_jax.perception import detector
from gsnbv_jax.perception import scores as perception
from gsnbv_jax.planners.catalog import preset
from gsnbv_jax.sim import render
from gsnbv_jax.sim import scene as scene_mod
from gsnbv_jax.types import Pose

METHODS = ("extremes", "pca")
RING_THETAS_DEG = (30.0, 60.0, 90.0, 120.0, 150.0)  # the front half (SPEC §5)
NOISES = {  # name: (mask jitter px at 640, depth sigma m)
    "jitter": (1.0, 0.0),
    "depth": (0.0, 0.001),
    "both": (1.0, 0.001),
}


def views(scene) -> dict[str, Pose]:
    truth = np.asarray(scene.fruit_position, np.float64)
    out = {"initial": scene.initial_pose}
    for theta in RING_THETAS_DEG:
        t = np.deg2rad(theta)
        eye = truth + 0.21 * np.array([np.cos(t), np.sin(t), 0.0])
        out[f"ring_{theta:g}"] = geometry.look_at(
            jnp.asarray(eye, jnp.float32), jnp.asarray(truth, jnp.float32)
        )
    return out


def make_perceive(static: config.StaticConfig):
    statics = {m: dataclasses.replace(static, fruit_axis=m) for m in METHODS}

    def one(key, depth, labels, pose, params):
        k_depth, k_detect = jax.random.split(key)
        noisy = render.add_depth_noise(k_depth, depth, params)
        found = detector.label_detector.detect(k_detect, labels, static, params)
        out = {}
        for method, st in statics.items():
            for clamp in (True, False):
                p = params if clamp else params.replace(axis_max_tilt_deg=90.0)
                seen = perception.perceive(found, noisy, pose, st, p)
                name = f"{method}{'' if clamp else '_raw'}"
                out[name] = seen.fruit_axis_new
                out["position"] = seen.fruit_position_new
                out["points"] = seen.fruit_point_count
                out["s_pick"] = seen.s_pick
        return out

    return jax.jit(jax.vmap(one, in_axes=(0, None, None, None, None)))


def angle_deg(axes: np.ndarray, truth: np.ndarray) -> np.ndarray:
    axes = axes / np.linalg.norm(axes, axis=-1, keepdims=True)
    cos = np.clip(axes @ (truth / np.linalg.norm(truth)), -1.0, 1.0)
    return np.degrees(np.arccos(cos))


def summary(values: np.ndarray) -> dict:
    return {
        "mean": round(float(values.mean()), 2),
        "std": round(float(values.std()), 2),
        "min": round(float(values.min()), 2),
        "max": round(float(values.max()), 2),
    }


def main() -> None:
    parser = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    parser.add_argument("--quick", action="store_true", help="320 px instead of 640")
    parser.add_argument("--group", type=int, default=1)
    parser.add_argument("--keys", type=int, default=32)
    parser.add_argument("--out", default="", help="folder for axis_sensitivity.json/.md")
    args = parser.parse_args()
    cfg = preset("quick" if args.quick else "paper")
    static, base = cfg.static, cfg.params
    scene = scene_mod.load_paper_scene(args.group).scene
    truth_axis = np.asarray(scene.fruit_axis, np.float64)
    truth_pos = np.asarray(scene.fruit_position, np.float64)
    run = make_perceive(static)
    keys = jax.random.split(jax.random.key(0), args.keys)
    rows = []
    for view, pose in views(scene).items():
        depth, labels = render.render(scene, pose, static, base)
        off = jax.tree.map(
            lambda a: np.asarray(a)[0], run(keys[:1], depth, labels, pose, base.replace(noise_on=0))
        )
        for noise, (jitter, sigma) in NOISES.items():
            params = base.replace(mask_jitter_px_640=jitter, depth_noise_sigma=sigma)
            got = jax.tree.map(np.asarray, run(keys, depth, labels, pose, params))
            row = {
                "view": view,
                "noise": noise,
                "fruit_points": int(off["points"]),
                "s_pick_off": round(float(off["s_pick"]), 3),
            }
            for rule in ("extremes", "extremes_raw", "pca", "pca_raw"):
                row[rule] = summary(angle_deg(got[rule], truth_axis))
                row[rule]["noise_off"] = round(float(angle_deg(off[rule], truth_axis)), 2)
            spread = np.linalg.norm(got["position"] - got["position"].mean(0), axis=1) * 1e3
            row["position_spread_mm"] = round(float(spread.max()), 2)
            row["position_error_mm"] = round(
                float(np.linalg.norm(got["position"].mean(0) - truth_pos) * 1e3), 1
            )
            rows.append(row)
            print(json.dumps(row), flush=True)
    meta = {
        "preset": "quick" if args.quick else "paper",
        "image_size": static.image_size,
        "group": args.group,
        "keys": args.keys,
        "backend": jax.default_backend(),
    }
    if args.out:
        out = pathlib.Path(args.out)
        out.mkdir(parents=True, exist_ok=True)
        (out / f"axis_sensitivity_{meta['preset']}.json").write_text(
            json.dumps({"meta": meta, "rows": rows}, indent=1)
        )
        (out / f"axis_sensitivity_{meta['preset']}.md").write_text(markdown(meta, rows))


def markdown(meta: dict, rows: list[dict]) -> str:
    lines = [
        f"# Fruit axis error vs detector noise ({meta['preset']} preset, "
        f"{meta['image_size']} px, paper Group {meta['group']}, {meta['keys']} noise keys, "
        f"{meta['backend']})",
        "",
        "Axis error against the truth in degrees, mean ± std [min, max] over the keys; "
        "'off' = noise off. `_raw` = without the 30° tilt clamp.",
        "",
        "| view | s_pick | noise | points | extremes | extremes_raw | pca | pca_raw "
        "| pos. spread (mm) |",
        "|---|---|---|---|---|---|---|---|---|",
    ]
    for r in rows:
        cells = [
            f"{r[k]['mean']:.1f} ± {r[k]['std']:.1f} [{r[k]['min']:.1f}, {r[k]['max']:.1f}]"
            f" (off {r[k]['noise_off']:.1f})"
            for k in ("extremes", "extremes_raw", "pca", "pca_raw")
        ]
        lines.append(
            f"| {r['view']} | {r['s_pick_off']:.2f} | {r['noise']} | {r['fruit_points']} | "
            + " | ".join(cells)
            + f" | {r['position_spread_mm']:.1f} |"
        )
    return "\n".join(lines) + "\n"


if __name__ == "__main__":
    main()
