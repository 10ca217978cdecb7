"""Frozen configuration: static shapes vs traced parameters, with named presets.

Every number of SPEC.md lives here, never as a literal inside a kernel.

* ``StaticConfig`` holds what decides array shapes or Python control flow (image
  size, voxel size, capacities, kernel sizes, planner name). It is hashable, so it
  is passed to ``jit`` as a static argument; changing it recompiles.
* ``Params`` holds every other number as a ``jax.Array`` leaf. It is a pytree, so a
  sweep ``vmap``s over it without recompiling. Its fields are the knobs the planners
  share; each planner's own knobs are a group (``params.gsnbv.ring_radius``) whose
  class lives with the planner. Allowed ranges are field metadata (``knob``).

Presets with their planner groups are made by ``planners.catalog.preset``, which knows
the registered planners.

Pixel-sized constants are given for 640 px (SPEC §2) and scaled by ``scaled_px`` /
``scaled_px_area`` / ``scaled_kernel``.
"""

from __future__ import annotations

import dataclasses
import math
from collections.abc import Iterator
from typing import Any, TypeVar

import jax
import jax.numpy as jnp
import numpy as np

REFERENCE_WIDTH_PX = 640
MIN_WIDTH_PX = 320  # SPEC §2: below this the fruit and peduncle fall under the px floors
KERNELS = ("auto", "xla", "pallas")
FRUIT_AXIS_METHODS = ("extremes", "pca")
G = TypeVar("G")  # a planner's static group class


def scaled_kernel(size_at_640: int, width: int) -> int:
    """A morphology kernel size scaled to ``width``: nearest odd size >= 3 (SPEC §2)."""
    k = size_at_640 * width / REFERENCE_WIDTH_PX
    odd = 2 * int(math.floor((k - 1) / 2 + 0.5)) + 1
    return max(3, odd)


def setting(
    default: Any,
    *,
    lo: float | None = None,
    hi: float | None = None,
    unit: str = "",
    note: str = "",
    integer: bool = False,
    choices: tuple[str, ...] | None = None,
    was: str | None = None,
) -> Any:
    """A static field with its allowed values (``check_static`` reads them). ``was`` is
    the flat StaticConfig name a field had before it moved (a planner's into its group):
    sweep files naming it are told the new name, and stored results are read under it."""
    metadata: dict[str, Any] = {}
    if lo is not None or hi is not None:
        metadata.update(range=(lo, hi), unit=unit, note=note, integer=integer)
    if choices is not None:
        metadata["choices"] = choices
    if was is not None:
        metadata["was"] = was
    return dataclasses.field(default=default, metadata=metadata)


def static_group(cls: type) -> type:
    """A planner's static capacities and flags: a frozen (hashable) dataclass of
    ``setting`` fields, held in ``StaticConfig.groups`` under the planner's name and
    checked like the shared fields when made."""
    post = cls.__dict__.get("__post_init__")

    def __post_init__(self) -> None:
        check_static(self)
        if post is not None:
            post(self)

    # Set before the dataclass is made: its __init__ calls __post_init__ only if the class
    # has one then.
    cls.__post_init__ = __post_init__
    cls.__static_group__ = True  # what StaticConfig.groups accepts
    return dataclasses.dataclass(frozen=True)(cls)


@dataclasses.dataclass(frozen=True)
class StaticConfig:
    """Shape-deciding configuration (hashable; a change recompiles)."""

    # square images, W = H
    image_size: int = setting(640, lo=MIN_WIDTH_PX, unit=" px", note=" (SPEC §2)", integer=True)
    voxel_size: float = setting(0.003, lo=0.0005, hi=0.05, unit=" m")
    # planning iterations; views = max_iterations + 1
    max_iterations: int = setting(10, lo=0, hi=100)
    # a registered planner's name (planners.catalog.preset sets it and checks it against the
    # registry; "" = none chosen yet: a config for perception and mapping alone)
    planner: str = ""
    # Morphology kernels at 640 px (SPEC §3); scaled with image_size.
    open_kernel_640: int = 15
    contour_erode_kernel_640: int = 3
    ring_outer_kernel_640: int = 9
    ring_inner_kernel_640: int = 7
    # The fruit axis from the filtered surface points (SPEC §3): "extremes" = the paper's
    # unit vector from the lowest to the highest point; "pca" = their principal axis,
    # oriented up. Both are then tilt-clamped (benchmarks/axis_sensitivity.py).
    fruit_axis: str = setting("extremes", choices=FRUIT_AXIS_METHODS)
    # Capacities.
    obstacle_capacity: int = 2 * 11  # two points per view
    dda_max_steps: int = 0  # 0 = derived from far range, field of view and voxel size
    # Work sizes (speed only, never results). 0 = by platform (backend.map_chunk,
    # backend.render_chunk): small chunks keep the CPU's caches warm; a GPU wants every
    # ray at once (each chunk is a kernel launch).
    map_rays_per_chunk: int = 0
    render_rows_per_chunk: int = 0
    # Per-view geom culling and screen-tile binning (sim/cull.py; speed only: the
    # same labels and depths, bit for bit in tests/sim/test_render_cull.py).
    # render_geom_capacity: slots for the geoms a view can see (0 = no culling: every
    # pixel tests every geom; -1 = by scene and platform, backend.cull_capacity: on a GPU
    # at >= 640 px for scenes of >= 128 geoms, off on a CPU). Clipped to the scene's geoms; if more
    # survive than it holds, the view falls back to testing every geom (a lax.cond:
    # under vmap both sides run, so keep it >= the scene's geom count).
    # render_tile_px: tile side in pixels (a divisor of image_size is taken).
    # render_tile_capacity: candidates a tile tests per pass; a tile with more
    # takes further passes (XLA) or walks the view's whole culled list (Pallas).
    # 0 = by path: 8 px tiles and passes of 4 under XLA (the CPU's fastest, 320²),
    # 16 px tiles and lists of 128 in the Pallas kernel. On the CPU culling pays from
    # ~100 geoms (a 400-leaf canopy at 320²: 0.2 s vs 3.5 s) but not on the 28-geom paper
    # scene; benchmarks/bench_render.py --scaling measures both.
    render_geom_capacity: int = setting(-1, lo=-1)
    render_tile_px: int = setting(0, lo=0)
    render_tile_capacity: int = setting(0, lo=0)
    # Loop steps fused per kernel launch in the voxel walks and the IK descent (speed
    # only; results are the same). 1 = no unrolling. On a GPU each un-fused step of a
    # while_loop body is a launch of a few microseconds; unrolling trades compile time
    # for fewer launches. Not yet measured on a GPU: benchmarks/bench_perf.py
    # --loop-unroll compares values.
    loop_unroll: int = setting(1, lo=1)
    # The voxel walks (map update, line of sight), the ray casting and GNBV's ray
    # march: "xla" runs them as XLA loops and fusions, "pallas" as GPU kernels in
    # which each thread walks, casts or marches one ray (walks_pallas.py,
    # render_pallas.py, march_kernel.py; on a CPU they run interpreted, for tests).
    # "auto" = pallas on a GPU, xla elsewhere. The walks visit the same voxels either
    # way; ray-cast depths and the march's gain and gradient agree to float32 rounding.
    kernels: str = setting("auto", choices=KERNELS)
    # Sensing (docs/scores.md "Sensing models"): the names of a registered depth sensor
    # model and detector (perception.components resolves them, built-ins and plugins, and
    # refuses an unknown one where a config is built: planners.catalog.replace_static).
    # Sensors: "ideal" = SPEC §2's Gaussian (sigma = depth_noise_sigma), "realistic" = a
    # D435-like stereo sensor (sim/sensor.py). Detectors: "ideal" (= "labels", SPEC §2's
    # stand-in) or "realistic" (perception/realistic.py).
    # `gsnbv bench --sensor X` sets both to X; a sweep's [static] may set either.
    sensor: str = "ideal"
    detector: str = "ideal"
    # Fruit and peduncle geoms the realistic detector renders alone (first ones by
    # index) for the class's unoccluded silhouette; make_context refuses a scene
    # with more.
    silhouette_geoms: int = setting(8, lo=1)
    ik_iterations: int = 30  # 30 and 60 solve the same share of poses (bench_arm)
    ik_restarts: int = 8
    # The implementation's choices, behind flags (SPEC names them).
    # The authors' code where it departs from the paper's text (docs/planners.md); each is
    # off by default, and `gsnbv bench --variant authors` turns all of them on.
    # Freeze the fruit pose once s_dis = 1 (the paper: keep updating with gain k).
    freeze_fruit_on_discovery: bool = setting(False)
    # d_fmin over the contour C only (the paper: over the opened mask M_open).
    dfmin_contour_only: bool = setting(False)
    # s_dis's proximity: fruit and peduncle rows within proximity_rows_px_640 (the code's
    # 8 px, rows only) instead of a Chebyshev distance of proximity_px_640.
    proximity_rows_only: bool = setting(False)
    # The ROI box of roi_size_truth at the true fruit centre (the paper: roi_size at the
    # first estimate).
    roi_at_truth: bool = setting(False)
    # The authors' GNBV code counts a view with s_dis = 0 and s_occ = 1 (no fruit found) as
    # pickable; with the flag on, every trial's perception does (the paper: not pickable).
    undiscovered_pickable: bool = setting(False, was="gnbv_undiscovered_pickable")
    # Each planner's own capacities and flags (``static_group`` classes, by planner name):
    # only the groups that differ from their defaults, sorted, so that a config is equal
    # to (and hashes like) the same config with its default groups left out. Read with
    # ``group``; a preset and a dotted override (``gnbv.ray_stride``) fill them in
    # (``planners.catalog.replace_static``).
    groups: tuple[tuple[str, Any], ...] = ()

    def __post_init__(self) -> None:
        check_static(self)
        kept = []
        for name, group in self.groups:
            if not getattr(type(group), "__static_group__", False):
                raise TypeError(f"groups[{name!r}] must be a config.static_group instance")
            if group != type(group)():
                kept.append((name, group))
        object.__setattr__(self, "groups", tuple(sorted(kept, key=lambda item: item[0])))

    def group(self, name: str, cls: type[G]) -> G:
        """Planner ``name``'s static group (``cls`` at its defaults where none is set)."""
        for key, group in self.groups:
            if key == name:
                return group
        return cls()

    def with_group(self, name: str, group: Any) -> StaticConfig:
        """This config with planner ``name``'s static group set to ``group``."""
        others = tuple((k, g) for k, g in self.groups if k != name)
        return dataclasses.replace(self, groups=(*others, (name, group)))

    @property
    def views(self) -> int:
        return self.max_iterations + 1

    @property
    def focal_scale(self) -> float:
        return self.image_size / REFERENCE_WIDTH_PX

    def kernel(self, name: str) -> int:
        return scaled_kernel(getattr(self, f"{name}_kernel_640"), self.image_size)

    def unroll(self, length: int) -> int:
        """The ``unroll`` of a ``scan``/``fori_loop`` of ``length`` steps."""
        return max(1, min(self.loop_unroll, length))

    def derived_dda_steps(
        self, far: float = 0.72, near: float = 0.03, focal_640: float = 462.14
    ) -> int:
        """Upper bound on voxels a pixel ray from z-depth near to far crosses (3-D DDA).

        A corner pixel's ray is longer than its z-depth span by
        sqrt(1 + 2 tan^2(half FOV)); a segment of length L crosses at most
        sqrt(3) L / r + 3 voxels.
        """
        if self.dda_max_steps:
            return self.dda_max_steps
        tan_half = REFERENCE_WIDTH_PX / 2 / focal_640
        length = (far - near) * math.sqrt(1.0 + 2.0 * tan_half**2)
        return int(math.ceil(length / self.voxel_size * math.sqrt(3.0))) + 3


def check_static(cfg: Any) -> None:
    """Reject static values outside their allowed range (field metadata), naming the field
    (of ``StaticConfig`` or a planner's ``static_group``)."""
    for field in dataclasses.fields(cfg):
        value, meta = getattr(cfg, field.name), field.metadata
        if "range" in meta:
            lo, hi = meta["range"]
            is_int = isinstance(value, int) and not isinstance(value, bool)
            ok = is_int if meta["integer"] else isinstance(value, (int, float))
            ok = ok and (lo is None or value >= lo) and (hi is None or value <= hi)
            if not ok:
                kind = "an integer " if meta["integer"] else ""
                allowed = (
                    f"in [{lo}, {hi}]"
                    if lo is not None and hi is not None
                    else (f">= {lo}" if hi is None else f"<= {hi}")
                )
                raise ValueError(
                    f"{field.name} must be {kind}{allowed}{meta['unit']}{meta['note']}, got {value}"
                )
        allowed = meta.get("choices")
        if allowed is not None and value not in allowed:
            raise ValueError(f"{field.name} must be one of {allowed}, got {value!r}")


def _f32(x: Any) -> jax.Array:
    return jnp.asarray(x, dtype=jnp.float32)


def knob(default: Any, lo: float, hi: float, *, was: str | None = None, unit: str = "") -> Any:
    """A traced float32 field and its allowed range [lo, hi] (vectors element-wise).

    ``was`` is the flat name a planner's knob had before it moved into its group:
    sweep files naming it are told the new dotted name. ``unit`` labels tables ("" for a
    ratio, a probability or a count; px at 640 px for the ``*_px_640`` knobs).
    """
    metadata: dict[str, Any] = {"range": (float(lo), float(hi)), "unit": unit}
    if was is not None:
        metadata["was"] = was
    return dataclasses.field(default_factory=lambda: _f32(default), metadata=metadata)


def params_group(cls: type) -> type:
    """A planner's traced parameters: a frozen dataclass pytree of ``knob`` fields.

    A group may define ``check(self, static)`` for rules that tie its values to the
    static config; ``check_params`` calls it.
    """
    cls = jax.tree_util.register_dataclass(dataclasses.dataclass(frozen=True)(cls))
    for field in dataclasses.fields(cls):
        if "range" not in field.metadata:
            raise TypeError(f"{cls.__name__}.{field.name}: declare it with knob(default, lo, hi)")
    return cls


def _replace_knobs(obj: Any, changes: dict[str, Any], prefix: str) -> Any:
    """``dataclasses.replace`` of knob fields by name, refusing names that are not knobs."""
    names = {f.name for f in dataclasses.fields(obj) if "range" in f.metadata}
    for name in changes:
        if name not in names:
            raise ValueError(f"{prefix}{name}: {_unknown_knob_hint(name, obj)}")
    return dataclasses.replace(obj, **{k: _f32(v) for k, v in changes.items()})


def _unknown_knob_hint(name: str, obj: Any) -> str:
    groups = getattr(obj, "groups", None) or {}
    moved = [
        f"{g}.{f.name}"
        for g, group in sorted(groups.items())
        for f in dataclasses.fields(group)
        if f.metadata.get("was", f.name) == name
    ]
    if moved:
        return f"a planner's knob; use {' or '.join(moved)} (Params.replace_dotted)"
    return "no such knob"


@jax.tree_util.register_dataclass
@dataclasses.dataclass(frozen=True)
class Params:
    """Traced parameters (every leaf a float32 array; sweeping one does not recompile).

    The fields are the knobs every planner shares (sensor, perception, map, arm);
    ``groups`` holds each planner's own knobs by planner name, so ``params.gsnbv``
    is GS-NBV's group (``planners.gsnbv.GsnbvParams``). The group classes live with
    their planners, above this module; ``planners.catalog.default_params`` fills in
    every registered planner's group.
    """

    # Camera and noise (SPEC §2). Focal length is given for 640 px.
    focal_640: jax.Array = knob(462.14, 50.0, 5000.0, unit="px")
    near: jax.Array = knob(0.03, 0.0, 0.5, unit="m")
    far: jax.Array = knob(0.72, 0.1, 5.0, unit="m")
    noise_on: jax.Array = knob(1.0, 0.0, 1.0)
    depth_noise_sigma: jax.Array = knob(0.001, 0.0, 0.05, unit="m")
    mask_jitter_px_640: jax.Array = knob(1.0, 0.0, 10.0, unit="px")
    confidence_low: jax.Array = knob(0.80, 0.0, 1.0)
    confidence_high: jax.Array = knob(0.95, 0.0, 1.0)
    detect_min_area_px_640: jax.Array = knob(30.0, 0.0, 1e5, unit="px²")
    detect_min_confidence: jax.Array = knob(0.62, 0.0, 1.0)
    # The realistic stereo sensor (StaticConfig.sensor = "realistic"; sim/sensor.py;
    # sources in docs/scores.md). sigma_z = z^2 * subpixel / (f_px * baseline), f_px =
    # focal_640 (Intel, "Tuning depth cameras for best performance": RMS error formula,
    # subpixel 0.08 on a textured target; D435 baseline 50 mm).
    stereo_subpixel: jax.Array = knob(0.08, 0.0, 2.0, unit="px")
    stereo_baseline: jax.Array = knob(0.050, 0.005, 1.0, unit="m")
    # No return closer than this (Intel support: D435 min depth 0.11 m; SPEC's near
    # 0.03 m is the renderer's clip, not the sensor's).
    stereo_min_range: jax.Array = knob(0.11, 0.0, 1.0, unit="m")
    # Share of pixels without return, at random (D400 datasheet: fill rate >= 99 %).
    depth_dropout: jax.Array = knob(0.01, 0.0, 1.0)
    # The band along depth jumps: pixels within edge_band_px_640 (x W/640) px of a jump
    # larger than edge_jump drop out (edge_dropout) or take an in-between depth
    # (edge_flying, "flying pixels"); the rest keep theirs. Chosen, no datasheet figure.
    edge_band_px_640: jax.Array = knob(2.0, 0.0, 20.0, unit="px")
    edge_jump: jax.Array = knob(0.02, 0.0, 1.0, unit="m")
    edge_dropout: jax.Array = knob(0.5, 0.0, 1.0)
    edge_flying: jax.Array = knob(0.25, 0.0, 1.0)
    # The realistic detector (StaticConfig.detector = "realistic"; perception/realistic.py).
    # Recall P = 1 / (1 + exp(-(v - v50) / width)), v = visible share of the class's
    # unoccluded silhouette (orchard YOLO studies: about half of heavily occluded
    # fruit found; docs/scores.md).
    recall_v50_fruit: jax.Array = knob(0.25, 0.0, 1.0)
    recall_width_fruit: jax.Array = knob(0.08, 0.001, 1.0)
    recall_v50_peduncle: jax.Array = knob(0.4, 0.0, 1.0)
    recall_width_peduncle: jax.Array = knob(0.1, 0.001, 1.0)
    # Confidence = confidence_max * sigmoid((v - confidence_v50) / confidence_width)
    # + N(0, confidence_sigma), clipped to [0, 1]: low visibility falls under the gate.
    confidence_max: jax.Array = knob(0.95, 0.0, 1.0)
    confidence_v50: jax.Array = knob(0.10, 0.0, 1.0)
    confidence_width: jax.Array = knob(0.10, 0.001, 1.0)
    confidence_sigma: jax.Array = knob(0.05, 0.0, 1.0)
    # A whole-mask dilation (> 0) or erosion (< 0) per view and class, an integer drawn
    # uniformly in [-b, b], b = mask_bias_px_640 * W/640 (YOLOv8-seg masks come from
    # 160 x 160 prototypes at 640 px: a 4 px grid, so edges off by up to 2 px).
    mask_bias_px_640: jax.Array = knob(2.0, 0.0, 20.0, unit="px")
    # False-positive blobs: per view and class with this probability, a disc of this
    # radius on leaf pixels (background with a return), confidence
    # false_positive_confidence + N(0, confidence_sigma).
    false_positive_rate_fruit: jax.Array = knob(0.05, 0.0, 1.0)
    false_positive_rate_peduncle: jax.Array = knob(0.05, 0.0, 1.0)
    false_positive_radius_px_640_fruit: jax.Array = knob(10.0, 0.0, 200.0, unit="px")
    false_positive_radius_px_640_peduncle: jax.Array = knob(4.0, 0.0, 200.0, unit="px")
    false_positive_confidence: jax.Array = knob(0.7, 0.0, 1.0)
    # Perception (SPEC §3).
    # A pixel without stereo data (a D4xx reports depth 0: dropout, the band at depth
    # jumps, closer than its minimum range) read through the paper's clip to [near, far]
    # becomes `near`, so on R it counts as occluding (1). 0 = free, as a no-return ray
    # (before 2026-12-21 every realistic dropout read as free). docs/scores.md.
    invalid_depth_occludes: jax.Array = knob(1.0, 0.0, 1.0)
    # The no-detection prior (SPEC §3, perception/prior.py): with no fruit in the first
    # view, every planner is told the fruit lies along the initial camera's optical axis,
    # turned by an angle drawn uniformly over a cone of prior_aim_error_deg, at a depth
    # drawn uniformly in [prior_depth_min, prior_depth_max] (the canopy generator's
    # camera distances). A suite file may set them ([prior]).
    prior_aim_error_deg: jax.Array = knob(5.0, 0.0, 45.0, unit="deg")
    prior_depth_min: jax.Array = knob(0.26, 0.03, 2.0, unit="m")
    prior_depth_max: jax.Array = knob(0.40, 0.03, 2.0, unit="m")
    proximity_px_640: jax.Array = knob(5.0, 0.0, 100.0, unit="px")
    occlusion_offset: jax.Array = knob(0.06, 0.0, 0.5, unit="m")
    pick_threshold: jax.Array = knob(0.9, 0.0, 1.0)
    axis_max_tilt_deg: jax.Array = knob(30.0, 0.0, 90.0, unit="deg")
    fruit_update_gain: jax.Array = knob(0.7, 0.0, 1.0)
    position_filter_sigmas: jax.Array = knob(1.0, 0.1, 10.0)
    # Voxel map (SPEC §4).
    hit_logodds: jax.Array = knob(2.2, 0.0, 10.0, unit="log-odds")
    miss_logodds: jax.Array = knob(-1.4, -10.0, 0.0, unit="log-odds")
    clamp_min_prob: jax.Array = knob(0.12, 0.001, 0.5)
    clamp_max_prob: jax.Array = knob(0.97, 0.5, 0.999)
    semantic_kappa: jax.Array = knob(0.9, 0.0, 1.0)
    background_confidence: jax.Array = knob(0.5, 0.0, 1.0)
    roi_size: jax.Array = knob([0.2, 0.2, 0.3], 0.01, 1.0, unit="m")
    roi_confidence_init: jax.Array = knob(0.5, 0.0, 1.0)
    outside_confidence_init: jax.Array = knob(1e-7, 0.0, 1.0)
    # The authors' code's ROI (StaticConfig.roi_at_truth) and proximity rule
    # (StaticConfig.proximity_rows_only).
    roi_size_truth: jax.Array = knob([0.06, 0.06, 0.09], 0.01, 1.0, unit="m")
    proximity_rows_px_640: jax.Array = knob(8.0, 0.0, 100.0, unit="px")
    # Arm reach (SPEC §5, §6: GS-NBV's and SC-NBVP's reach shell).
    reach_min: jax.Array = knob(0.10, 0.0, 1.0, unit="m")
    reach_max: jax.Array = knob(0.60, 0.0, 2.0, unit="m")
    shoulder: jax.Array = knob([0.0, 0.0, 0.2755], -2.0, 2.0, unit="m")
    # Arm (SPEC §7).
    ik_position_tol: jax.Array = knob(1e-3, 1e-5, 0.1, unit="m")
    ik_axis_tol_deg: jax.Array = knob(2.0, 0.01, 45.0, unit="deg")
    ik_damping: jax.Array = knob(1e-2, 1e-6, 1.0)
    # Each planner's own knobs, by planner name (a dict is a pytree: sorted keys).
    groups: dict[str, Any] = dataclasses.field(default_factory=dict)

    def __getattr__(self, name: str) -> Any:
        # Only reached when ordinary lookup fails: ``params.gsnbv`` is a group.
        if name.startswith("__") or name == "groups":
            raise AttributeError(name)
        groups = self.__dict__.get("groups") or {}
        if name in groups:
            return groups[name]
        raise AttributeError(
            f"Params has no shared knob or planner group {name!r} "
            f"(groups: {', '.join(sorted(groups)) or 'none'}; "
            "planners.catalog.default_params() holds every registered planner's group)"
        )

    def replace(self, **changes: Any) -> Params:
        """New values of shared knobs (a planner's knobs: ``replace_dotted``)."""
        return _replace_knobs(self, changes, "")

    def with_group(self, name: str, group: Any) -> Params:
        """These params with planner ``name``'s group set to ``group``."""
        return dataclasses.replace(self, groups={**self.groups, name: group})

    def replace_dotted(self, changes: dict[str, Any]) -> Params:
        """New values by knob name: shared knobs plain, a planner's as ``planner.knob``."""
        flat = {k: v for k, v in changes.items() if "." not in k}
        out = self.replace(**flat) if flat else self
        by_group: dict[str, dict[str, Any]] = {}
        for key, value in changes.items():
            if "." in key:
                group, _, name = key.partition(".")
                by_group.setdefault(group, {})[name] = value
        groups = dict(out.groups)
        for group, values in by_group.items():
            if group not in groups:
                raise ValueError(
                    f"{group}.{next(iter(values))}: no planner group {group!r} "
                    f"(groups: {', '.join(sorted(groups)) or 'none'})"
                )
            groups[group] = _replace_knobs(groups[group], values, f"{group}.")
        return dataclasses.replace(out, groups=groups) if by_group else out

    def get_dotted(self, key: str) -> jax.Array:
        """A knob's value by its (dotted) name."""
        group, _, name = key.rpartition(".")
        return getattr(self.groups[group] if group else self, name)


def knobs(params: Params) -> Iterator[tuple[str, dataclasses.Field, jax.Array]]:
    """(dotted name, field, value) of every knob: the shared ones, then each group's."""
    for field in dataclasses.fields(params):
        if "range" in field.metadata:
            yield field.name, field, getattr(params, field.name)
    for group_name, group in sorted(params.groups.items()):
        for field in dataclasses.fields(group):
            yield f"{group_name}.{field.name}", field, getattr(group, field.name)


def knob_names(params: Params) -> tuple[str, ...]:
    return tuple(name for name, _, _ in knobs(params))


def shared_knob_names() -> tuple[str, ...]:
    return tuple(f.name for f in dataclasses.fields(Params) if "range" in f.metadata)


def check_params(params: Params, static: StaticConfig | None = None) -> None:
    """Reject traced values outside their allowed range, naming the field (host side).

    Ranges come from each field's metadata (``knob``), groups included and named
    by their dotted names. With ``static``, also each group's ``check``: the rules
    that tie a traced value to a static capacity.
    """
    if static is not None:
        for group in params.groups.values():
            check = getattr(group, "check", None)
            if check is not None:
                check(static)
    for name, field, leaf in knobs(params):
        lo, hi = field.metadata["range"]
        value = np.asarray(leaf, dtype=np.float64)
        if not np.all(np.isfinite(value)) or np.any(value < lo) or np.any(value > hi):
            raise ValueError(f"{name} must be in [{lo}, {hi}], got {value.tolist()}")
    if float(params.near) >= float(params.far):
        raise ValueError(f"near must be < far, got near={float(params.near)}")
    if float(params.confidence_low) > float(params.confidence_high):
        raise ValueError("confidence_low must be <= confidence_high")
    if float(params.prior_depth_min) > float(params.prior_depth_max):
        raise ValueError("prior_depth_min must be <= prior_depth_max")
    if float(params.edge_dropout) + float(params.edge_flying) > 1.0:
        raise ValueError("edge_dropout + edge_flying must be <= 1")


@dataclasses.dataclass(frozen=True)
class Config:
    """A static config and its traced parameters, as one named preset
    (``planners.catalog.preset`` makes them)."""

    static: StaticConfig
    params: Params


# `gsnbv bench --variant authors`: every shared flag of the authors' code on
# (docs/planners.md); each planner's registration adds its own (``variants["authors"]``).
AUTHORS_CODE = {
    "freeze_fruit_on_discovery": True,
    "dfmin_contour_only": True,
    "proximity_rows_only": True,
    "roi_at_truth": True,
    "undiscovered_pickable": True,
}
