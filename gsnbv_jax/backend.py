"""The one place that reads which platform JAX runs on, and what follows from it.

``StaticConfig.kernels`` is ``auto`` (Pallas on a GPU, XLA elsewhere), ``xla`` or
``pallas``; a Pallas kernel off a GPU runs interpreted (the CPU tests). The ray
casting (``sim.render``) and the voxel walks (``mapping.walks``) ask here, and only
here, so the choice cannot differ between them. The sizes that differ by platform
(rays mapped and image rows cast a step, the study's chunks, the oracle's batch) and
the manifests' ``backend`` read ``platform`` / ``on_cpu`` too.
"""

from __future__ import annotations

import jax

from gsnbv_jax.config import StaticConfig


def platform() -> str:
    """JAX's default backend: "cpu", "gpu" (or another that a plugin brings)."""
    return jax.default_backend()


def on_gpu() -> bool:
    return platform() == "gpu"


def on_cpu() -> bool:
    return platform() == "cpu"


def map_chunk(static: StaticConfig, n_rays: int) -> int:
    """Rays the map update walks a step: ``static.map_rays_per_chunk``, or by platform
    (1024 on a CPU, where a wider step only costs memory; all of them elsewhere)."""
    if static.map_rays_per_chunk:
        return min(static.map_rays_per_chunk, n_rays)
    return min(1024, n_rays) if on_cpu() else n_rays


def render_chunk(static: StaticConfig) -> int:
    """Image rows ray-cast per step (``static.render_rows_per_chunk``, or 32 on a CPU
    and the whole image elsewhere); always a divisor of image_size."""
    rows = static.render_rows_per_chunk or (32 if on_cpu() else static.image_size)
    rows = min(rows, static.image_size)
    while static.image_size % rows:
        rows -= 1
    return rows


def use_pallas(static: StaticConfig) -> bool:
    """Whether the walks and the ray casting run as Pallas kernels (``static.kernels``)."""
    if static.kernels == "auto":
        return on_gpu()
    return static.kernels == "pallas"


def interpret_default(interpret: bool | None) -> bool:
    """None: compile a Pallas kernel on a GPU, interpret it anywhere else."""
    return not on_gpu() if interpret is None else interpret
