"""Procedural avocado canopies: a branching tree with leaves clustered at its twig tips.

Pure numpy and MJCF text (through ``builder.layout_to_mjcf``, no second writer), seeded
by an int or a ``numpy.random.Generator``; no JAX. One ``CanopyConfig`` fixes the map
box, the arm's keep-out box (the paper's), the arm base (the origin) and the geom
capacity, so every canopy of a config stacks into one batch.

Design and numbers
------------------
* **Skeleton.** A trunk capsule from the pot to the crown base, then scaffold limbs
  spread in azimuth, each splitting recursively (2-3 children per node, ``levels``
  deep) at 25-45 degrees from the parent, length ratio 0.6-0.8, with a tropism that bends
  growth outward from the crown centre and upward, clipped to the crown envelope.
  Radii follow the pipe model (da Vinci's rule): a node's children share its
  cross-section, r_child = r_parent / sqrt(n_children).
* **Crown.** An ellipsoid, wide along the row (x) and narrow across it (y), like a
  hedgerow orchard tree seen from the alley; the fruit lies ``fruit_depth`` behind its
  front surface (toward the camera), so its depth inside the canopy varies.
* **Leaves.** Thin ellipsoids (half-thickness 1 mm), elliptic, 8-25 cm long and 3-10 cm
  wide (the brief's avocado ranges; Morton, *Fruits of Warm Climates*, 1987, gives
  7.5-40 cm for the species, 10-25 cm typical of cultivars). They sit on petioles at
  the distal part of the terminal twigs (attachment parameter s = u^0.35 along the twig,
  median 0.79, plus a tip rosette), pointing outward and drooping: avocado bears its
  leaves "increasingly further from the trunk on the tree periphery" (Wolstenholme &
  Whiley 1999, Revista Chapingo Serie Horticultura 5:77-88).
* **Leaf area density.** The leaf count is ``lad * crown volume / mean leaf area``,
  clipped to ``leaf_count`` (100-600 by default, at most ``max_leaves``). The default
  LAD range is 2.0-3.0 m^2/m^3 (one-sided leaf area per crown volume). Source: voxel
  LAD of avocado, mango and macadamia crowns from terrestrial laser scanning (Wu,
  Phinn, Johansen, Robson, Muir & Searle 2018, Remote Sensing 10(11):1750, 25 cm
  voxels) is of order 1-3 m^2/m^3 in the foliated crown; the exact avocado values of
  that paper could not be checked offline, so 2.0-3.0 is the chosen middle of the
  usual 1-3 range for orchard tree crowns, denser than the crown average because
  the generator's crown envelope is the foliated shell only. ``canopy_stats`` reports
  the achieved LAD of each tree.
* **Fruit.** Round to pear (``fruit_pear`` 0-1), 3.5-4.5 cm wide, height 1.2-1.8 widths,
  axis tilt at most 20 degrees, hanging on its curved peduncle (5-10 cm) from a twig that
  joins the nearest skeleton point above it. Leaves keep a clearance from the fruit
  (no leaf centre within ``fruit_clearance`` of its centre), the pocket a hanging fruit
  sits in; nor any blade (centre and rim) within ``leaf_gap`` of the fruit's bounding
  sphere.
* **Camera.** ``initial`` 0.26-0.40 m in front of the fruit (toward the arm), looking at
  its centre, as in the paper (0.26 m).
* **Boards.** Optional ``obstacle_board`` like the paper's Group 2 board.
"""

from __future__ import annotations

import dataclasses
import math
import pathlib
from typing import NamedTuple

import numpy as np

from gsnbv_jax.sim.builder import (
    PAPER_BOARD,
    PAPER_CAMERA,
    PAPER_CAMERA_TARGET,
    PAPER_FRUIT,
    PAPER_ROOT,
    Board,
    Branch,
    Leaf,
    TreeLayout,
    layout_to_mjcf,
    peduncle_tip_world,
)

# Bumped whenever a seed's canopy changes (draw order, ranges, defaults): a suite file
# names the version it was built with, and a suite of another version is refused.
GENERATOR_VERSION = "canopy-1"
FIXED_GEOMS = 3 + 5  # ground, pot, trunk; the fruit's 2 ellipsoids and 3 peduncle capsules


@dataclasses.dataclass(frozen=True)
class CanopyConfig:
    """Ranges of everything a canopy varies (uniform draws unless stated)."""

    # Crown envelope: ellipsoid semi-axes (x along the row, y across it, z up).
    crown_half: tuple[tuple[float, float], ...] = ((0.55, 0.65), (0.30, 0.38), (0.40, 0.48))
    crown_center_z: tuple[float, float] = (0.50, 0.60)
    fruit_depth: tuple[float, float] = (0.04, 0.14)  # m behind the crown's front (+y) surface
    lad: tuple[float, float] = (2.0, 3.0)  # m^2 leaf per m^3 crown (see module docstring)
    leaf_count: tuple[int, int] = (100, 600)  # clip of the LAD-derived count
    max_leaves: int = 240  # capacity bound (<= leaf_count[1]); the count is clipped to it
    leaf_length: tuple[float, float] = (0.08, 0.25)  # m, full length
    leaf_width: tuple[float, float] = (0.03, 0.10)  # m, full width
    leaf_aspect: tuple[float, float] = (0.30, 0.45)  # width / length, clipped to leaf_width
    leaf_thickness: float = 0.001  # half-thickness (m)
    tip_exponent: float = 0.35  # attachment s = u ** tip_exponent along a twig (1 = tip)
    tip_rosette: float = 0.25  # fraction of a twig's leaves at its very tip
    fruit_clearance: float = 0.06  # no leaf centre nearer the fruit centre (m)
    leaf_gap: float = 0.01  # no leaf blade nearer the fruit's bounding sphere (m)
    scaffolds: tuple[int, int] = (3, 5)
    levels: int = 3  # splits below each scaffold
    children: tuple[int, int] = (2, 3)
    split_angle_deg: tuple[float, float] = (25.0, 45.0)
    length_ratio: tuple[float, float] = (0.6, 0.8)
    scaffold_radius: float = 0.012
    max_branches: int = 80  # capacity bound on skeleton capsules (fruit twig included)
    fruit_offset: tuple[float, float, float] = (0.04, 0.03, 0.05)  # ± around the paper fruit
    fruit_width: tuple[float, float] = (0.035, 0.045)
    fruit_height_ratio: tuple[float, float] = (1.2, 1.8)
    fruit_pear: tuple[float, float] = (0.0, 1.0)
    fruit_tilt_deg: float = 20.0
    peduncle_length: tuple[float, float] = (0.05, 0.10)
    peduncle_curve: float = 0.02
    camera_distance: tuple[float, float] = (0.26, 0.40)
    camera_jitter: float = 0.15  # max lateral / vertical component of the view direction
    board_probability: float = 0.3
    # The operator's aim (SPEC §3, "No detection yet"): the initial camera looks at a
    # point off the fruit centre by an angle drawn uniformly over a cone of this half
    # angle (deg). 0 = aimed exactly at the fruit (canopy-1's scenes). Drawn last, from
    # the same stream, so every other draw of a seed is unchanged.
    camera_aim_error_deg: float = 0.0

    @property
    def capacity(self) -> int:
        """Geoms per scene after padding: shared by every canopy of this config."""
        return FIXED_GEOMS + self.max_branches + self.max_leaves + 1


@dataclasses.dataclass(frozen=True)
class Canopy:
    """A generated tree: its layout plus what the generator knows about it."""

    layout: TreeLayout
    seed: int | None
    lad: float  # the drawn target LAD (m^2/m^3)
    crown_center: tuple[float, float, float]
    crown_half: tuple[float, float, float]
    tips: np.ndarray  # (T, 3) terminal twig ends

    @property
    def crown_volume(self) -> float:
        return 4.0 / 3.0 * math.pi * float(np.prod(self.crown_half))

    @property
    def leaf_area(self) -> float:
        """One-sided leaf area (m^2): each leaf an ellipse."""
        return float(sum(math.pi * lf.half_length * lf.half_width for lf in self.layout.leaves))

    @property
    def achieved_lad(self) -> float:
        return self.leaf_area / self.crown_volume


def _uniform(rng: np.random.Generator, lo_hi) -> float:
    return float(rng.uniform(*lo_hi))


def _unit(v) -> np.ndarray:
    v = np.asarray(v, float)
    return v / np.linalg.norm(v)


def _perpendicular(rng: np.random.Generator, d: np.ndarray) -> np.ndarray:
    """A random unit vector perpendicular to ``d``."""
    while True:
        p = np.cross(d, rng.normal(size=3))
        if np.linalg.norm(p) > 1e-6:
            return _unit(p)


def _inside(p, centre, half) -> float:
    """Ellipsoid level: < 1 inside the crown."""
    return float(np.sum(((np.asarray(p) - centre) / half) ** 2))


def _clip_to_crown(start, direction, length, centre, half) -> float:
    """Largest length <= ``length`` that keeps start + l*direction inside the crown."""
    if _inside(start, centre, half) >= 1.0:
        return length
    lo, hi = 0.0, length
    if _inside(start + hi * direction, centre, half) < 1.0:
        return length
    for _ in range(30):
        mid = 0.5 * (lo + hi)
        lo, hi = (mid, hi) if _inside(start + mid * direction, centre, half) < 1.0 else (lo, mid)
    return lo


def _grow(rng, cfg, start, direction, length, radius, level, centre, half, out, tips) -> bool:
    """Grow one segment and its subtree; False when clipped to nothing at the crown."""
    length = _clip_to_crown(start, direction, length, centre, half)
    if length < 0.01:
        return False
    end = start + length * direction
    out.append(Branch(tuple(map(float, start)), tuple(map(float, end)), float(radius)))
    grew = False
    if level < cfg.levels and length >= 0.03:
        n = int(rng.integers(cfg.children[0], cfg.children[1] + 1))
        outward = _unit(end - centre + np.array([0.0, 0.0, 0.05]))
        for _ in range(n):
            angle = math.radians(_uniform(rng, cfg.split_angle_deg))
            p = _perpendicular(rng, direction)
            child = math.cos(angle) * direction + math.sin(angle) * p
            child = _unit(child + 0.35 * outward + np.array([0.0, 0.0, 0.15]))
            grew |= _grow(
                rng,
                cfg,
                end,
                child,
                length * _uniform(rng, cfg.length_ratio),
                max(radius / math.sqrt(n), 0.002),
                level + 1,
                centre,
                half,
                out,
                tips,
            )
    if not grew:
        tips.append((end, start))
    return True


def _closest_on_segment(p, a, b) -> np.ndarray:
    ab = b - a
    t = np.clip(np.dot(p - a, ab) / max(np.dot(ab, ab), 1e-12), 0.0, 1.0)
    return a + t * ab


def _leaf(rng, cfg, attach, twig_dir) -> Leaf:
    length = _uniform(rng, cfg.leaf_length)
    width = float(np.clip(length * _uniform(rng, cfg.leaf_aspect), *cfg.leaf_width))
    d = _unit(0.6 * twig_dir + _perpendicular(rng, twig_dir) + np.array([0.0, 0.0, -0.35]))
    petiole = 0.015
    centre = attach + (petiole + length / 2) * d
    yaw = math.atan2(d[1], d[0])
    pitch = math.asin(float(np.clip(d[2], -1.0, 1.0)))
    roll = float(rng.normal(0.0, 0.6))
    leaf = Leaf(
        tuple(map(float, centre)), length / 2, width / 2, yaw, pitch, roll, cfg.leaf_thickness
    )
    return leaf, d


def _blade_points(leaf: Leaf, n: int = 12) -> np.ndarray:
    """The leaf's centre and n points of its rim (world), R = Rz(yaw) Ry(-pitch) Rx(roll)."""
    cy, sy = math.cos(leaf.yaw), math.sin(leaf.yaw)
    cp, sp = math.cos(-leaf.pitch), math.sin(-leaf.pitch)
    cr, sr = math.cos(leaf.roll), math.sin(leaf.roll)
    rz = np.array([[cy, -sy, 0], [sy, cy, 0], [0, 0, 1]])
    ry = np.array([[cp, 0, sp], [0, 1, 0], [-sp, 0, cp]])
    rx = np.array([[1, 0, 0], [0, cr, -sr], [0, sr, cr]])
    a = np.linspace(0, 2 * math.pi, n, endpoint=False)
    local = np.stack([leaf.half_length * np.cos(a), leaf.half_width * np.sin(a), 0 * a], axis=1)
    local = np.concatenate([np.zeros((1, 3)), local])
    return np.asarray(leaf.center) + local @ (rz @ ry @ rx).T


def _fruit_base(rng, cfg: CanopyConfig) -> TreeLayout:
    centre = tuple(
        float(PAPER_FRUIT[i] + rng.uniform(-cfg.fruit_offset[i], cfg.fruit_offset[i]))
        for i in range(3)
    )
    width = _uniform(rng, cfg.fruit_width)
    tilt = math.radians(rng.uniform(0.0, cfg.fruit_tilt_deg))
    fruit = TreeLayout(
        fruit_center=centre,
        fruit_axis_tilt=(tilt, float(rng.uniform(0, 2 * math.pi))),
        fruit_width=width,
        fruit_height=width * _uniform(rng, cfg.fruit_height_ratio),
        fruit_pear=_uniform(rng, cfg.fruit_pear),
        peduncle_length=_uniform(rng, cfg.peduncle_length),
        peduncle_curve=tuple(
            float(v) for v in rng.uniform(-cfg.peduncle_curve, cfg.peduncle_curve, 2)
        ),
    )
    dist = _uniform(rng, cfg.camera_distance)
    view = _unit(
        [
            rng.uniform(-cfg.camera_jitter, cfg.camera_jitter),
            1.0,
            rng.uniform(-cfg.camera_jitter, cfg.camera_jitter),
        ]
    )
    camera = tuple(float(v) for v in np.asarray(centre) + dist * view)
    return dataclasses.replace(fruit, camera=camera, camera_target=centre)


class _Crown(NamedTuple):
    """The crown ellipsoid drawn about a fruit: its centre and half axes, the trunk top."""

    centre: np.ndarray
    half: np.ndarray
    trunk_top: float


def _crown(rng: np.random.Generator, cfg: CanopyConfig, fruit_c: np.ndarray) -> _Crown:
    """A crown whose front surface lies a drawn depth in front of the fruit."""
    half = np.array([_uniform(rng, r) for r in cfg.crown_half])
    depth = _uniform(rng, cfg.fruit_depth)
    # The fruit sits `depth` behind the crown's front surface along +y, at its x, z.
    cz = _uniform(rng, cfg.crown_center_z)
    cx = PAPER_ROOT[0]
    lateral = ((fruit_c[0] - cx) / half[0]) ** 2 + ((fruit_c[2] - cz) / half[2]) ** 2
    front_y = half[1] * math.sqrt(max(1.0 - lateral, 0.05))
    cy = fruit_c[1] + depth - front_y
    return _Crown(np.array([cx, cy, cz]), half, float(cz - 0.55 * half[2]))


def _scaffolds(rng: np.random.Generator, cfg: CanopyConfig, base: np.ndarray, crown: _Crown):
    """The skeleton grown from the trunk top: (branches, tips (end, start) of the twigs)."""
    branches: list[Branch] = []
    tips: list[tuple[np.ndarray, np.ndarray]] = []
    centre, half = crown.centre, crown.half
    n_scaffold = int(rng.integers(cfg.scaffolds[0], cfg.scaffolds[1] + 1))
    azim0 = rng.uniform(0, 2 * math.pi)
    for k in range(n_scaffold):
        azim = azim0 + 2 * math.pi * k / n_scaffold + rng.uniform(-0.3, 0.3)
        elev = math.radians(rng.uniform(35.0, 65.0))
        d = _unit(
            [math.cos(azim) * math.cos(elev), math.sin(azim) * math.cos(elev), math.sin(elev)]
        )
        # Bend toward the crown centre's side so limbs fill the (offset) crown.
        d = _unit(d + 0.6 * _unit(centre - base))
        length = 0.45 * float(np.min(half)) + 0.15 * _uniform(rng, (0.0, 1.0))
        _grow(rng, cfg, base, d, length, cfg.scaffold_radius, 1, centre, half, branches, tips)
    return branches, tips


def _fruiting_twig(fruit: TreeLayout, branches: list[Branch], base: np.ndarray) -> Branch:
    """From the peduncle tip to the nearest skeleton point above it (else the trunk top)."""
    tip = peduncle_tip_world(fruit)
    best, best_d = None, np.inf
    for b in branches:
        q = _closest_on_segment(tip, np.asarray(b.start), np.asarray(b.end))
        if q[2] < tip[2] - 0.005:
            continue
        dist = float(np.linalg.norm(q - tip))
        if dist < best_d:
            best, best_d = q, dist
    if best is None:
        best = base
    return Branch(tuple(map(float, best)), tuple(map(float, tip)), 0.003)


def _leaf_count(rng: np.random.Generator, cfg: CanopyConfig, half: np.ndarray):
    """(the drawn LAD, the leaf count it gives the crown's volume, within the bounds)."""
    lad = _uniform(rng, cfg.lad)
    volume = 4.0 / 3.0 * math.pi * float(np.prod(half))
    mean_len = np.mean(cfg.leaf_length)
    mean_area = (
        math.pi
        / 4
        * mean_len
        * float(np.clip(mean_len * np.mean(cfg.leaf_aspect), *cfg.leaf_width))
    )
    count = int(round(lad * volume / mean_area))
    count = int(np.clip(count, cfg.leaf_count[0], min(cfg.leaf_count[1], cfg.max_leaves)))
    return lad, count


def _leaves(rng: np.random.Generator, cfg: CanopyConfig, tips, count: int, fruit: TreeLayout):
    """``count`` leaves spread over the terminal twigs by length, clear of the fruit."""
    fruit_c = np.asarray(fruit.fruit_center)
    fruit_radius = max(fruit.fruit_width, fruit.fruit_height) / 2
    ends = np.array([e for e, _ in tips])
    starts = np.array([s for _, s in tips])
    lengths = np.linalg.norm(ends - starts, axis=1)
    weights = lengths / lengths.sum()
    leaves: list[Leaf] = []
    tries = 0
    while len(leaves) < count:
        tries += 1
        if tries > 50 * count:
            raise RuntimeError("could not place the leaves (fruit clearance too large?)")
        j = int(rng.choice(len(tips), p=weights))
        a, e = starts[j], ends[j]
        s = 1.0 if rng.uniform() < cfg.tip_rosette else float(rng.uniform() ** cfg.tip_exponent)
        attach = a + s * (e - a)
        leaf, d = _leaf(rng, cfg, attach, _unit(e - a))
        centre_l = np.asarray(leaf.center)
        if np.linalg.norm(centre_l - fruit_c) < cfg.fruit_clearance:
            continue
        # Nor may the blade come within leaf_gap of the fruit's bounding sphere.
        if (
            np.min(np.linalg.norm(_blade_points(leaf) - fruit_c, axis=1))
            < fruit_radius + cfg.leaf_gap
        ):
            continue
        leaves.append(leaf)
    return leaves


def _drawn_boards(rng: np.random.Generator, cfg: CanopyConfig, fruit_c) -> tuple[Board, ...]:
    """A board beside the fruit with probability ``cfg.board_probability``."""
    if rng.uniform() < cfg.board_probability:
        return (
            Board(
                (fruit_c[0] - 0.11, fruit_c[1] + 0.04, 0.30),
                (0.005, 0.065, 0.30),
                float(rng.uniform(-0.8, -0.4)),
            ),
        )
    return ()


def canopy_around(
    rng: np.random.Generator,
    cfg: CanopyConfig,
    fruit: TreeLayout,
    boards: tuple[Board, ...] | None = None,
    seed: int | None = None,
) -> Canopy:
    """Grow a canopy around the fruit (and camera) of ``fruit``; ``boards`` None = drawn.

    The draws come in one order (a seed's canopy depends on it): the crown, the
    scaffolds and their twigs, the leaf count, the leaves, then the board."""
    fruit_c = np.asarray(fruit.fruit_center)
    crown = _crown(rng, cfg, fruit_c)
    root = np.array([PAPER_ROOT[0], PAPER_ROOT[1], PAPER_ROOT[2]])
    base = np.array([root[0], root[1], crown.trunk_top])
    branches, tips = _scaffolds(rng, cfg, base, crown)
    branches.append(_fruiting_twig(fruit, branches, base))
    if len(branches) > cfg.max_branches:
        raise ValueError(
            f"{len(branches)} skeleton capsules exceed max_branches={cfg.max_branches}"
        )
    lad, count = _leaf_count(rng, cfg, crown.half)
    leaves = _leaves(rng, cfg, tips, count, fruit)
    if boards is None:
        boards = _drawn_boards(rng, cfg, fruit_c)
    used = FIXED_GEOMS + len(branches) + len(leaves) + len(boards)
    layout = dataclasses.replace(
        fruit,
        trunk_top=crown.trunk_top,
        root=tuple(map(float, root)),
        branches=tuple(branches),
        leaves=tuple(leaves),
        boards=tuple(boards),
        padding_geoms=cfg.capacity - used,
    )
    return Canopy(
        layout=layout,
        seed=seed,
        lad=lad,
        crown_center=tuple(map(float, crown.centre)),
        crown_half=tuple(map(float, crown.half)),
        tips=np.array([e for e, _ in tips]),
    )


def generate_canopy(seed: int | np.random.Generator, cfg: CanopyConfig = CanopyConfig()) -> Canopy:
    """One canopy from a seed (int) or a Generator: fruit, camera, canopy, maybe a board."""
    rng = seed if isinstance(seed, np.random.Generator) else np.random.default_rng(seed)
    fruit = _fruit_base(rng, cfg)
    tree = canopy_around(rng, cfg, fruit, seed=seed if isinstance(seed, int) else None)
    if cfg.camera_aim_error_deg > 0:
        target = aimed_target(rng, tree.layout.camera, fruit.fruit_center, cfg.camera_aim_error_deg)
        tree = dataclasses.replace(
            tree, layout=dataclasses.replace(tree.layout, camera_target=target)
        )
    return tree


def aimed_target(rng: np.random.Generator, camera, centre, max_error_deg: float):
    """A look-at point as far from ``camera`` as ``centre``, off the true direction by an
    angle uniform over the cone of half angle ``max_error_deg`` (area-uniform: the angle
    is max * sqrt(u)), in a uniformly drawn direction around it."""
    camera, centre = np.asarray(camera, float), np.asarray(centre, float)
    offset = centre - camera
    dist = float(np.linalg.norm(offset))
    view = offset / dist
    side = _perpendicular(rng, view)
    up = np.cross(view, side)
    angle = math.radians(max_error_deg) * math.sqrt(float(rng.uniform()))
    turn = float(rng.uniform(0.0, 2.0 * math.pi))
    aimed = math.cos(angle) * view + math.sin(angle) * (math.cos(turn) * side + math.sin(turn) * up)
    return tuple(float(v) for v in camera + dist * aimed)


def canopy_xml(seed: int, cfg: CanopyConfig = CanopyConfig()) -> str:
    return layout_to_mjcf(generate_canopy(seed, cfg).layout, name=f"canopy{seed}")


# ---- dense paper scenes -------------------------------------------------------------

# The config the dense paper scenes are grown with: the fruit 12-22 cm inside the crown
# (the paper's sits 7.5 cm inside its canopy box), so that leaves in front of it occlude
# it at all, in a wider pocket (no blade within 3 cm of the fruit): SPEC §1's targets
# need the space just behind the fruit's silhouette clear.
DENSE_PAPER_CONFIG = CanopyConfig(fruit_depth=(0.12, 0.22), fruit_clearance=0.06, leaf_gap=0.03)
# Found by ``curation.canopy_stats.find_dense_paper_seed`` (scene statistics only); see
# scenes/paper_dense.json for the statistics.
DENSE_PAPER_SEED = 534


def dense_paper_canopy(group: int, seed: int = DENSE_PAPER_SEED) -> Canopy:
    """The paper's fruit, initial camera and (Group 2) board inside a generated canopy."""
    if group not in (1, 2):
        raise ValueError(f"group must be 1 or 2, got {group}")
    fruit = TreeLayout(camera=PAPER_CAMERA, camera_target=PAPER_CAMERA_TARGET)
    boards = (Board(**PAPER_BOARD),) if group == 2 else ()
    # Both groups grow the same canopy (the board is not drawn from the stream).
    return canopy_around(np.random.default_rng(seed), DENSE_PAPER_CONFIG, fruit, boards, seed)


def dense_paper_xml(group: int, seed: int = DENSE_PAPER_SEED) -> str:
    return layout_to_mjcf(dense_paper_canopy(group, seed).layout, name=f"paper_dense_group{group}")


def write_dense_paper_scenes(directory: pathlib.Path) -> list[pathlib.Path]:
    """Write scenes/paper_dense_group1.xml and paper_dense_group2.xml; returns the paths."""
    directory.mkdir(parents=True, exist_ok=True)
    paths = []
    for group in (1, 2):
        path = directory / f"paper_dense_group{group}.xml"
        tmp = path.with_suffix(".xml.tmp")
        tmp.write_text(dense_paper_xml(group))
        tmp.replace(path)
        paths.append(path)
    return paths
