"""Figure helpers for the notebooks: a view and its masks, candidate poses, sweep curves.

Every function draws onto matplotlib axes it is given, or returns plain arrays; none
chooses a backend or writes a file, so they work inline in Jupyter and in scripts.
Inputs are what the library returns (``Perception``, ``Detections``, ``ViewLog``,
points.csv rows), as JAX or numpy arrays. The top-down trial map is
``viz.topdown.top_down``, the colours and titles are ``viz.style``'s (the reports
draw with the same ones).
"""

from __future__ import annotations

import math
from collections.abc import Iterable, Mapping

import jax
import jax.numpy as jnp
import numpy as np

from gsnbv_jax import geometry
from gsnbv_jax.planners import base
from gsnbv_jax.study import compile_cache, timing
from gsnbv_jax.types import Pose
from gsnbv_jax.viz.style import CONTOUR_RGB, RING_RGB, overlay_contour_ring, planner_colour

__all__ = [
    "CONTOUR_RGB",
    "MASK_RGB",
    "RING_RGB",
    "candidate_rows",
    "compile_and_run",
    "mask_box",
    "mask_image",
    "overlay_contour_ring",
    "poses_around",
    "shared_legend",
    "success_curve",
    "view_panels",
    "view_summary",
]

# Mask composite: fruit mask M, opened mask M_open, peduncle mask P, contour, ring.
MASK_RGB = {
    "fruit": (200, 120, 40),
    "fruit_open": (250, 200, 60),
    "peduncle": (60, 140, 255),
    "contour": CONTOUR_RGB,
    "ring": RING_RGB,
}


def compile_and_run(fn, *args):
    """(output, compiled, line): ``jax.jit(fn)`` compiled for ``args`` and run once.

    ``line`` says how long each took and whether the program was compiled or loaded
    from the persistent compilation cache, so a notebook's saved timings say what they
    include; ``compiled`` is the compiled program, to call again without compiling."""
    before = compile_cache.stats()["hits"]
    once = timing.timed(fn, *args, repeats=1, warm=False)
    loaded = compile_cache.stats()["hits"] > before
    how = "loaded from the compile cache" if loaded else "compiled"
    line = f"{how} in {once.compile_s:.1f} s, ran in {once.run_s:.2f} s"
    return once.output, once.compiled, line


def mask_image(detections, seen) -> np.ndarray:
    """(H, W, 3) uint8 composite: M, M_open, P, C and R in the colours of ``MASK_RGB``.

    Later layers paint over earlier ones: M, then M_open, P, C, R.
    """
    fruit = np.asarray(detections.fruit_mask, bool) & bool(detections.fruit_detected)
    peduncle = np.asarray(detections.peduncle_mask, bool) & bool(detections.peduncle_detected)
    img = np.zeros((*fruit.shape, 3), np.uint8)
    for name, mask in (
        ("fruit", fruit),
        ("fruit_open", np.asarray(seen.mask_open, bool)),
        ("peduncle", peduncle),
        ("contour", np.asarray(seen.contour, bool)),
        ("ring", np.asarray(seen.ring, bool)),
    ):
        img[mask] = MASK_RGB[name]
    return img


def mask_box(detections, seen, margin: int = 12) -> tuple[slice, slice]:
    """Rows and columns around M, P and R (plus ``margin`` px): the part worth zooming into.

    The whole image when nothing was detected.
    """
    fruit = np.asarray(detections.fruit_mask, bool) & bool(detections.fruit_detected)
    peduncle = np.asarray(detections.peduncle_mask, bool) & bool(detections.peduncle_detected)
    union = fruit | peduncle | np.asarray(seen.ring, bool)
    if not union.any():
        return slice(None), slice(None)
    rows, cols = np.flatnonzero(union.any(axis=1)), np.flatnonzero(union.any(axis=0))
    h, w = union.shape
    return (
        slice(max(rows[0] - margin, 0), min(rows[-1] + margin + 1, h)),
        slice(max(cols[0] - margin, 0), min(cols[-1] + margin + 1, w)),
    )


def view_panels(axes, rgb, depth, labels, detections, seen, title: str = "") -> None:
    """Four panels of one view: RGB with C and R, z-depth, labels, the masks zoomed in."""
    from matplotlib.colors import ListedColormap

    depth = np.asarray(depth, np.float32)
    shown = np.where(np.isfinite(depth), depth, np.nan)
    label_cmap = ListedColormap(["#303030", "#f0a030", "#3c8cff"])
    box = mask_box(detections, seen)
    panels = (
        (overlay_contour_ring(rgb, seen), {}, "RGB, contour C (green), ring R (magenta)"),
        (shown, {"cmap": "viridis_r"}, "z-depth (m; white = no return)"),
        (
            np.asarray(labels),
            {"cmap": label_cmap, "vmin": 0, "vmax": 2},
            "labels: background, avocado, peduncle",
        ),
        (mask_image(detections, seen)[box], {}, "zoom: M orange, M_open yellow, P blue, C, R"),
    )
    for ax, (img, style, label) in zip(axes, panels, strict=True):
        im = ax.imshow(img, interpolation="nearest", **style)
        if style.get("cmap") == "viridis_r":
            ax.figure.colorbar(im, ax=ax, fraction=0.046, pad=0.02)
        ax.set_title(label, fontsize=8)
        ax.axis("off")
    if title:
        axes[0].figure.suptitle(title, fontsize=10)


def view_summary(seen) -> dict:
    """The view's numbers (SPEC §3) as plain floats, for a table row."""
    return {
        "s_dis": float(seen.s_dis),
        "s_occ": float(seen.s_occ),
        "unoccluded": float(seen.unoccluded),
        "s_pick": float(seen.s_pick),
        "pickable": bool(seen.pickable),
        "d_fmin_m": float(seen.d_fmin),
        "obstacle_pair": bool(seen.obstacle_valid),
    }


def poses_around(
    center, axis, radii: Iterable[float], azimuth_deg: Iterable[float]
) -> tuple[Pose, tuple[int, int]]:
    """Camera poses on a polar grid in the plane normal to ``axis``, each looking at ``center``.

    Azimuth as the picking ring's (SPEC §5). Returns the poses flattened radius-major
    (leading axis R * A) and the grid shape (R, A).
    """
    radii = jnp.asarray(list(radii), jnp.float32)
    theta = jnp.deg2rad(jnp.asarray(list(azimuth_deg), jnp.float32))
    center, axis = jnp.asarray(center, jnp.float32), jnp.asarray(axis, jnp.float32)
    eyes = jax.vmap(lambda r: geometry.ring_points(center, axis, r, theta))(radii)
    flat = eyes.reshape(-1, 3)
    poses = jax.vmap(geometry.look_at, in_axes=(0, None))(flat, center)
    return poses, (int(radii.shape[0]), int(theta.shape[0]))


def shared_legend(fig, axes, **kwargs):
    """One legend for several axes: every label once, in the order first drawn."""
    handles: dict[str, object] = {}
    for ax in np.ravel(axes):
        for handle, label in zip(*ax.get_legend_handles_labels(), strict=True):
            handles.setdefault(label, handle)
    style = {"loc": "center left", "bbox_to_anchor": (1.0, 0.5), "fontsize": 8, **kwargs}
    return fig.legend(list(handles.values()), list(handles), **style)


def candidate_rows(log, views: Iterable[int] | None = None) -> list[dict]:
    """One row per logged candidate of each plan (plan k led to view k): status, gain, utility."""
    status = np.asarray(log.candidates.status)
    taken = np.flatnonzero(np.asarray(log.taken))
    views = [k for k in taken if k >= 1] if views is None else list(views)
    rows = []
    for k in views:
        for c, code in enumerate(status[k]):
            if code == base.CAND_EMPTY:
                continue
            p = np.asarray(log.candidates.positions)[k, c]
            rows.append(
                {
                    "plan": int(k),
                    "candidate": c,
                    "status": base.CANDIDATE_STATUS[code],
                    "gain": float(np.asarray(log.candidates.gains)[k, c]),
                    "utility": float(np.asarray(log.candidates.utilities)[k, c]),
                    "x": float(p[0]),
                    "y": float(p[1]),
                    "z": float(p[2]),
                }
            )
    return rows


def _number(value) -> float:
    try:
        return float(value)
    except (TypeError, ValueError):
        return math.nan


def success_curve(
    ax,
    rows: Iterable[Mapping],
    axis: str,
    scene: str = "all",
    planner: str | None = None,
    label: str | None = None,
    offset: float = 0.0,
    **style,
) -> dict:
    """Success rate against a swept ``axis`` with its 95 % interval, from points.csv rows.

    ``rows`` are dicts (``records.read_csv``) or a DataFrame; only rows of ``scene``
    (``"all"``: pooled over scenes) and ``planner`` (default: every planner, one line
    each) are drawn, shifted by ``offset`` along x so that curves sharing x values stay
    apart. Returns {planner: (x, rate, lo, hi)} as numpy arrays (x unshifted).
    """
    if hasattr(rows, "to_dict"):
        rows = rows.to_dict("records")
    rows = [
        r for r in rows if str(r["scene"]) == scene and (planner is None or r["planner"] == planner)
    ]
    out = {}
    for name in sorted({r["planner"] for r in rows}):
        mine = sorted(
            (r for r in rows if r["planner"] == name and not math.isnan(_number(r[axis]))),
            key=lambda r: _number(r[axis]),
        )
        if not mine:
            continue
        x = np.array([_number(r[axis]) for r in mine])
        rate, lo, hi = (
            np.array([_number(r[k]) for r in mine])
            for k in ("success_rate", "success_lo", "success_hi")
        )
        kwargs = {"color": planner_colour(name), "marker": "o", "capsize": 3, **style}
        ax.errorbar(
            x + offset,
            rate,
            yerr=np.stack([rate - lo, hi - rate]),
            label=label or f"{name} ({scene})",
            **kwargs,
        )
        out[name] = (x, rate, lo, hi)
    ax.set_xlabel(axis)
    ax.set_ylabel("success rate (95 % Wilson interval)")
    ax.set_ylim(-0.03, 1.03)
    return out
