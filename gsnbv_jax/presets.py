"""The named presets, as Python objects: the shared static values each one sets.

``paper`` is the paper's fidelity (640 px images, 3 mm voxels: SPEC §2, §4); ``quick``
halves the image side and doubles the voxel (a laptop CPU runs it in minutes). A
planner's own preset values (GNBV's quick ray stride, say) are its registration's
``static_presets``: ``planners.catalog.preset`` lays them over ``static(name)``.

Every preset name a user gives (``--quick``, a suite's ``preset``, a study file's) is
checked by ``check`` alone, so the names and the message are the same everywhere.
"""

from __future__ import annotations

import dataclasses
from typing import Any

from gsnbv_jax.config import StaticConfig


@dataclasses.dataclass(frozen=True)
class Preset:
    """A preset's name, what it is for, and the shared static fields it sets."""

    name: str
    note: str
    image_size: int
    voxel_size: float

    def static_values(self) -> dict[str, Any]:
        return {"image_size": self.image_size, "voxel_size": self.voxel_size}


PAPER = Preset("paper", "the paper's fidelity: 640 px images, 3 mm voxels", 640, 0.003)
QUICK = Preset("quick", "320 px images, 6 mm voxels: minutes on a laptop CPU", 320, 0.006)
PRESETS: dict[str, Preset] = {p.name: p for p in (PAPER, QUICK)}
NAMES = tuple(PRESETS)


def refusal(name: Any) -> str:
    """What is wrong with ``name`` as a preset name ("" where it is one): the one message
    every reader of a preset name gives, under its own field and error type."""
    if isinstance(name, str) and name in PRESETS:
        return ""
    return f"must be {' or '.join(repr(n) for n in NAMES)}, got {name!r}"


def check(name: Any, field: str = "preset") -> Preset:
    """The preset called ``name``; a ValueError naming ``field`` and the names otherwise."""
    problem = refusal(name)
    if problem:
        raise ValueError(f"{field}: {problem}")
    return PRESETS[name]


def of_flag(quick: bool) -> str:
    """The CLI's ``--quick`` as a preset name."""
    return QUICK.name if quick else PAPER.name


def static(name: str, **changes: Any) -> StaticConfig:
    """The shared half of preset ``name``'s static config, then ``changes``."""
    return StaticConfig(**{**check(name).static_values(), **changes})
