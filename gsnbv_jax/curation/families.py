"""Scene families: generated layouts kept only where the oracle finds a pickable view.

A layout (``sim.family``) becomes a scene file here, is scored by the ring oracle
(``oracle``, on ``FAMILY_RING``) and is kept with its best view (for regret); scene
statistics decide, never a planner.
"""

from __future__ import annotations

import dataclasses
import itertools
import pathlib
from collections.abc import Callable

import numpy as np

from gsnbv_jax import geometry
from gsnbv_jax.curation import canopy_stats, oracle, parse
from gsnbv_jax.files import output
from gsnbv_jax.sim import family, scene
from gsnbv_jax.sim.arm import load_arm
from gsnbv_jax.sim.builder import layout_to_mjcf

# A family is judged on the true picking ring (SPEC §8), whatever a planner's ring.
FAMILY_RING = oracle.TRUE_RING


@dataclasses.dataclass(frozen=True)
class FamilyScene:
    name: str
    xml: str
    oracle_views: int
    best_theta_deg: float | None
    best_s_pick: float | None
    best_position: list[float] | None
    best_quat: list[float] | None


def keep_solvable(
    layouts, static, params, ring: oracle.OracleRing, progress=None, want: int | None = None
) -> list[FamilyScene]:
    """Run the oracle on ``ring`` on each layout (any iterable); keep those with an oracle
    view, with their best view; stop once ``want`` are kept."""
    arm = load_arm()
    kept = []
    for name, layout in layouts:
        xml = layout_to_mjcf(layout, name=name)
        loaded = scene.load_scene_xml(xml, name)
        result = oracle.ring_oracle(loaded.scene, arm, static, params, ring)
        best = result.best
        if progress is not None:
            progress(name, int(result.pickable.sum()))
        if best < 0:
            continue
        quat = np.asarray(geometry.mat_to_quat(result.rotation[best])).tolist()
        kept.append(
            FamilyScene(
                name,
                xml,
                int(result.pickable.sum()),
                float(result.theta_deg[best]),
                float(result.s_pick[best]),
                result.position[best].tolist(),
                quat,
            )
        )
        if want is not None and len(kept) >= want:
            break
    return kept


def write_family(
    seed: int,
    count: int,
    preset: str,
    folder: pathlib.Path,
    log: Callable[[str], None],
    until_kept: bool = True,
) -> dict:
    """Generate trees from ``seed`` and write those with an oracle view, with family.json.

    ``until_kept``: generate until ``count`` are kept (sweeps; at most 4 count + 10
    tries); otherwise generate exactly ``count`` and keep what is solvable (``gsnbv
    family``).
    """

    static, params = canopy_stats.shared_preset(preset)
    folder = output.prepare_out_dir(folder)
    generated = 0

    def progress(name: str, views: int) -> None:
        nonlocal generated
        generated += 1
        log(
            f"family tree {generated}: {name} "
            f"{f'kept ({views} oracle views)' if views else 'dropped (no oracle view)'}"
        )

    limit = 4 * count + 10 if until_kept else count  # a family this unsolvable is a
    layouts = itertools.islice(family.family_layouts(seed), limit)  # generator problem
    kept = keep_solvable(
        layouts, static, params, FAMILY_RING, progress, want=count if until_kept else None
    )
    if until_kept and len(kept) < count:
        raise RuntimeError(
            f"family seed {seed}: only {len(kept)} of {generated} generated "
            "trees have an oracle view"
        )
    for item in kept:
        output.atomic_write_text(folder / f"{item.name}.xml", item.xml)
    meta = {
        "seed": seed,
        "generated": generated,
        "kept": len(kept),
        "preset": preset,
        "scenes": [{k: v for k, v in vars(item).items() if k != "xml"} for item in kept],
    }
    output.write_json(folder / parse.FAMILY_FILE, meta)
    return meta
