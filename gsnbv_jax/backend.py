"""The one place that reads which platform JAX runs on, and what follows from it.

``StaticConfig.kernels`` is ``auto`` (Pallas on a GPU, XLA elsewhere), ``xla`` or
``pallas``; a Pallas kernel off a GPU runs interpreted (the CPU tests). The ray
casting (``sim.render``), the voxel walks (``mapping.walks``) and the ray march
(``mapping.march``) ask here, and only here, so the choice cannot differ between them.
The sizes that differ by platform (rays mapped and image rows cast a step, the study's
chunks, the oracle's batch) and the manifests' ``backend`` read ``platform`` /
``on_cpu`` too, and the executable store's key the devices (``devices``).
"""

from __future__ import annotations

import jax

from gsnbv_jax.config import StaticConfig


def platform() -> str:
    """JAX's default backend: "cpu", "gpu" (or another that a plugin brings)."""
    return jax.default_backend()


def devices() -> list:
    """This process's devices, as the executable store keys its programs
    (``executables.key``): [platform, device kind, local device count]."""
    local = jax.local_devices()
    return [platform(), local[0].device_kind, len(local)]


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


# Where the automatic geom culling pays. Culled and unculled images are the same bits
# (tests/sim/test_render_cull.py; on one H200 at 77236b6, results/perf-gpu/render_scaling.json,
# at every size measured). On the GPU at 640 px culled is 1.5x faster at 32 geoms and 3.6x
# at 1024, at 320 px slower below ~1000 geoms; below 128 geoms (the paper scenes' 28) a view
# is cheap either way and the culled program compiles longer. On the CPU it stays off by
# default: a 400-leaf canopy renders in 0.2 s culled against 3.5 s at 320 px (hard-v1's
# quick study: 66 s of batched run against 103 s, the same bytes), but the culled trial
# programs compile longer, and a CPU run is mostly compiling (set render_geom_capacity to
# the scene's geom count, e.g. 1024, to cull there).
CULL_MIN_GEOMS = 128
CULL_MIN_WIDTH_PX_GPU = 640


def cull_capacity(static: StaticConfig, n_geoms: int) -> int:
    """Geom slots a view culls into (0 = no culling): ``static.render_geom_capacity``
    clipped to the scene's geoms, or with -1 (the default) by platform: on a GPU at
    >= 640 px every geom of a scene of >= 128 geoms; none otherwise (the CPU: none)."""
    if static.render_geom_capacity >= 0:
        return min(static.render_geom_capacity, n_geoms)
    pays = n_geoms >= CULL_MIN_GEOMS and static.image_size >= CULL_MIN_WIDTH_PX_GPU
    return n_geoms if on_gpu() and pays else 0


def use_pallas(static: StaticConfig) -> bool:
    """Whether the walks, the ray casting and the march run as Pallas kernels
    (``static.kernels``)."""
    if static.kernels == "auto":
        return on_gpu()
    return static.kernels == "pallas"


def interpret_default(interpret: bool | None) -> bool:
    """None: compile a Pallas kernel on a GPU, interpret it anywhere else."""
    return not on_gpu() if interpret is None else interpret
