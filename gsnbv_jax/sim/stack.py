"""Scenes of one batch: padded to one geom capacity and stacked.

Their map boxes may lie anywhere (each is mapped at its own place, ``trial.bind_scenes``);
scenes of one compiled batch share the grid's voxel counts and the arm base, which the
runner checks and ``study.driver`` groups by (``trial.frame_key``)."""

from __future__ import annotations

from collections.abc import Sequence

import jax
import jax.numpy as jnp

from gsnbv_jax.sim.scene import LoadedScene, load_model
from gsnbv_jax.types import Scene


def stack(trees: Sequence) -> object:
    """Stack pytrees of equal structure along a new leading axis."""
    return jax.tree.map(lambda *xs: jnp.stack(xs), *trees)


def stacked_scenes(scenes: Sequence[LoadedScene]) -> Scene:
    """All scenes padded to one geom capacity and stacked on a leading axis."""
    capacity = max(s.model.ngeom for s in scenes)
    return stack([load_model(s.model, s.name, capacity).scene for s in scenes])
