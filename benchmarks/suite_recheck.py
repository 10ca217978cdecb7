"""Recompute a built suite's scene statistics on this device and compare with its manifest.

    python benchmarks/suite_recheck.py hard-v1 --per-stratum 2 --last \\
        --out results/suite-hard-v1-recheck-cpu

The suite's statistics are float32 renders decided on whatever device built it; this
re-runs ``suite.scene_statistics`` (initial view and ring oracle, no planner) for a
few kept scenes, chosen by a fixed rule (the first ``--per-stratum`` of each stratum
in manifest order, or the last with ``--last``), and reports where this device agrees:
the initial view's pickable verdict, the oracle's reachable and pickable ring points,
the pickable fraction and the stratum. It writes ``recheck.json`` and prints one line a scene.

``--scenes N`` keeps the first N chosen scenes; ``--ring-points N`` overrides the suite's
ring points (the counts then differ from the manifest's: for tests/test_benchmarks_smoke.py).
"""

from __future__ import annotations

import argparse
import dataclasses
import pathlib
import time

import jax

from gsnbv_jax.curation import suite as suite_mod
from gsnbv_jax.files import output
from gsnbv_jax.sim.arm import load_arm


def chosen(manifest: dict, per_stratum: int, last: bool) -> list[dict]:
    """The first (or, with ``last``, the last) ``per_stratum`` scenes of each stratum in
    manifest order."""
    entries = manifest["scenes"][::-1] if last else manifest["scenes"]
    taken: dict[str, int] = {}
    out = []
    for entry in entries:
        if taken.get(entry["stratum"], 0) < per_stratum:
            taken[entry["stratum"]] = taken.get(entry["stratum"], 0) + 1
            out.append(entry)
    return out[::-1] if last else out


def main() -> None:
    ap = argparse.ArgumentParser(description=__doc__.splitlines()[0])
    ap.add_argument("name", help="a built suite (suites/<name>/)")
    ap.add_argument("--per-stratum", type=int, default=2)
    ap.add_argument(
        "--last",
        action="store_true",
        help="the last scenes of each stratum (the latest-built: another device's, say)",
    )
    ap.add_argument("--out", type=pathlib.Path, required=True)
    ap.add_argument("--scenes", type=int, default=0, help="at most N scenes (0 = every chosen)")
    ap.add_argument(
        "--ring-points", type=int, default=0, help="the oracle's ring points (0 = the suite's)"
    )
    args = ap.parse_args()
    if args.per_stratum < 1:
        raise SystemExit(f"--per-stratum must be >= 1, got {args.per_stratum}")
    _, manifest = suite_mod.read_manifest(args.name)
    the_suite, _ = suite_mod.load(args.name)
    if args.ring_points:
        ring = the_suite.ring._replace(points=args.ring_points)
        the_suite = dataclasses.replace(the_suite, ring=ring)
    out_dir = output.prepare_out_dir(args.out)
    arm = load_arm()
    rows = []
    entries = chosen(manifest, args.per_stratum, args.last)
    for entry in entries[: args.scenes] if args.scenes else entries:
        t0 = time.perf_counter()
        here = suite_mod.scene_statistics(the_suite, entry["seed"], arm)
        fraction = here["oracle_pickable_fraction"]
        stratum = suite_mod.stratum_of(fraction, the_suite)
        row = {
            "scene": entry["name"],
            "seed": entry["seed"],
            "built": {
                "initial_pickable": entry["initial_view"]["pickable"],
                "reachable": entry["oracle_reachable_views"],
                "pickable": entry["oracle_pickable_views"],
                "fraction": entry["oracle_pickable_fraction"],
                "stratum": entry["stratum"],
            },
            "here": {
                "initial_pickable": here["pickable"],
                "reachable": here["oracle_reachable_views"],
                "pickable": here["oracle_pickable_views"],
                "fraction": fraction,
                "stratum": None if stratum is None else stratum.name,
            },
            "seconds": round(time.perf_counter() - t0, 1),
        }
        row["same_stratum"] = row["here"]["stratum"] == row["built"]["stratum"]
        rows.append(row)
        b, h = row["built"], row["here"]
        print(
            f"{entry['name']} (seed {entry['seed']}): pickable ring points {b['pickable']}/"
            f"{b['reachable']} built, {h['pickable']}/{h['reachable']} here; stratum "
            f"{'same' if row['same_stratum'] else 'DIFFERENT'} ({row['seconds']} s)",
            flush=True,
        )
    payload = output.manifest(
        "python benchmarks/suite_recheck.py " + " ".join(f"{k}={v}" for k, v in vars(args).items()),
        suite=args.name,
        device_here=jax.devices()[0].device_kind,
        built_on=[s.get("device") for s in manifest.get("sessions", [])],
        scenes=rows,
        same_stratum=sum(r["same_stratum"] for r in rows),
        same_counts=sum(r["built"]["pickable"] == r["here"]["pickable"] for r in rows),
    )
    output.write_json(out_dir / "recheck.json", payload)
    print(f"wrote {out_dir}/recheck.json")


if __name__ == "__main__":
    main()
