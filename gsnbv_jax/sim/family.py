"""Seeded scene families (SPEC §1): N distinct trees from one seed, one geom capacity.

Each tree varies its branch layout, leaf count, size and pose, the fruit's size
and shape (round to pear), axis tilt (up to 20°), position in the canopy,
peduncle length and curve, and optionally a board. An occluding leaf is placed
between the initial camera and the fruit so the family is about occlusion; other
leaves keep a clearance from the fruit. Scenes are padded to ``capacity`` geoms
so a family stacks into one batch. Solvability (an oracle view) is checked by
``keep_solvable``, which stores each kept scene's best oracle view.
"""

from __future__ import annotations

import dataclasses
import math

import numpy as np

from gsnbv_jax.sim.builder import (
    PAPER_FRUIT,
    PAPER_ROOT,
    Board,
    Branch,
    Leaf,
    TreeLayout,
    peduncle_tip_world,
)


@dataclasses.dataclass(frozen=True)
class FamilyConfig:
    """Ranges of everything a family varies (uniform draws)."""

    leaves: tuple[int, int] = (6, 14)  # canopy leaves besides the occluder
    leaf_half_length: tuple[float, float] = (0.04, 0.10)  # 8-20 cm leaves
    leaf_aspect: tuple[float, float] = (0.3, 0.5)  # width / length
    leaf_clearance: float = 0.08  # m from the fruit centre to any canopy leaf centre
    branches: tuple[int, int] = (3, 6)
    fruit_width: tuple[float, float] = (0.035, 0.045)
    fruit_height_ratio: tuple[float, float] = (1.2, 1.8)  # height / width
    fruit_pear: tuple[float, float] = (0.0, 1.0)  # 0 round .. 1 pear
    fruit_tilt_deg: float = 20.0
    fruit_offset: tuple[float, float, float] = (0.04, 0.03, 0.05)  # ± around the paper fruit
    peduncle_length: tuple[float, float] = (0.05, 0.10)
    peduncle_curve: float = 0.02  # max tip offset (m)
    occluder_offset: tuple[float, float] = (-0.02, 0.02)  # vertical shift of the occluder edge
    board_probability: float = 0.3
    capacity: int = 40  # geoms per scene after padding


def _uniform(rng: np.random.Generator, lo_hi) -> float:
    return float(rng.uniform(*lo_hi))


def _fruit(rng: np.random.Generator, cfg: FamilyConfig) -> TreeLayout:
    """The tree's fruit and peduncle about the paper's fruit (no canopy yet)."""
    fx, fy, fz = (
        PAPER_FRUIT[i] + rng.uniform(-cfg.fruit_offset[i], cfg.fruit_offset[i]) for i in range(3)
    )
    width = _uniform(rng, cfg.fruit_width)
    height = width * _uniform(rng, cfg.fruit_height_ratio)
    tilt = math.radians(rng.uniform(0.0, cfg.fruit_tilt_deg))
    return TreeLayout(
        fruit_center=(fx, fy, fz),
        fruit_axis_tilt=(tilt, float(rng.uniform(0, 2 * math.pi))),
        fruit_width=width,
        fruit_height=height,
        fruit_pear=_uniform(rng, cfg.fruit_pear),
        peduncle_length=_uniform(rng, cfg.peduncle_length),
        peduncle_curve=tuple(
            float(v) for v in rng.uniform(-cfg.peduncle_curve, cfg.peduncle_curve, 2)
        ),
    )


def _branches(rng: np.random.Generator, cfg: FamilyConfig, base: TreeLayout) -> list[Branch]:
    """The branch to the peduncle tip, then the drawn ones from the trunk."""
    root = np.asarray(PAPER_ROOT)
    tip = tuple(float(v) for v in peduncle_tip_world(base))
    branches = [Branch((root[0], root[1], min(tip[2], 0.60) - 0.02), tip, 0.004)]
    for _ in range(rng.integers(cfg.branches[0], cfg.branches[1] + 1)):
        z0 = rng.uniform(0.30, 0.62)
        end = (
            root[0] + rng.uniform(-0.09, 0.09),
            root[1] + rng.uniform(-0.18, 0.12),
            z0 + rng.uniform(-0.05, 0.08),
        )
        branches.append(Branch((root[0], root[1], z0), tuple(float(v) for v in end), 0.005))
    return branches


def _occluder(rng: np.random.Generator, cfg: FamilyConfig, base: TreeLayout) -> Leaf:
    """A leaf 4-6 cm in front of the fruit (toward the initial camera) whose upper edge
    crosses the fruit's lower half."""
    fx, fy, fz = base.fruit_center
    edge = fz + _uniform(rng, cfg.occluder_offset) - 0.2 * base.fruit_height
    half_width = 0.023
    return Leaf(
        (fx + rng.uniform(-0.01, 0.01), fy + rng.uniform(0.04, 0.06), edge - half_width),
        _uniform(rng, (0.045, 0.06)),
        half_width,
        float(rng.uniform(-0.2, 0.2)),
        0.0,
        math.pi / 2,
    )


def _canopy_leaves(rng: np.random.Generator, cfg: FamilyConfig, fruit: np.ndarray) -> list[Leaf]:
    """The drawn canopy leaves, each centre ``leaf_clearance`` from the fruit or more."""
    leaves: list[Leaf] = []
    n_leaves = int(rng.integers(cfg.leaves[0], cfg.leaves[1] + 1))
    while len(leaves) < n_leaves:
        centre = np.array(
            [rng.uniform(-0.09, 0.11), rng.uniform(-0.70, -0.30), rng.uniform(0.30, 0.66)]
        )
        if np.linalg.norm(centre - fruit) < cfg.leaf_clearance:
            continue
        half_length = _uniform(rng, cfg.leaf_half_length)
        leaves.append(
            Leaf(
                tuple(float(v) for v in centre),
                half_length,
                half_length * _uniform(rng, cfg.leaf_aspect),
                float(rng.uniform(0, 2 * math.pi)),
                float(rng.uniform(-0.5, 0.5)),
                float(rng.uniform(-1.5, 1.5)),
            )
        )
    return leaves


def family_layout(rng: np.random.Generator, cfg: FamilyConfig) -> TreeLayout:
    """One random tree of the family (the draws in this order: a seed's tree depends on it)."""
    base = _fruit(rng, cfg)
    fx, fy, fz = base.fruit_center
    branches = _branches(rng, cfg, base)
    leaves = [_occluder(rng, cfg, base), *_canopy_leaves(rng, cfg, np.array([fx, fy, fz]))]
    boards = ()
    if rng.uniform() < cfg.board_probability:
        boards = (
            Board(
                (fx - 0.11, fy + 0.04, 0.30), (0.005, 0.065, 0.30), float(rng.uniform(-0.8, -0.4))
            ),
        )
    used = 3 + len(branches) + len(leaves) + len(boards) + 5  # ground, pot, trunk; fruit 5
    if used > cfg.capacity:
        raise ValueError(f"capacity must be >= {used} geoms for this family, got {cfg.capacity}")
    return dataclasses.replace(
        base,
        branches=tuple(branches),
        leaves=tuple(leaves),
        boards=boards,
        padding_geoms=cfg.capacity - used,
    )


def family_layouts(seed: int, cfg: FamilyConfig = FamilyConfig()):
    """An endless stream of (name, layout) from one seed; any prefix is the same family."""
    rng = np.random.default_rng(seed)
    i = 0
    while True:
        yield f"family{seed}-{i}", family_layout(rng, cfg)
        i += 1


def generate_family(seed: int, count: int, cfg: FamilyConfig = FamilyConfig()):
    """``count`` distinct layouts from one seed: [(name, layout)], names family<seed>-<i>."""
    if count < 1:
        raise ValueError(f"count must be >= 1, got {count}")
    stream = family_layouts(seed, cfg)
    return [next(stream) for _ in range(count)]
