"""The top-down figure of a trial (like the paper's Fig. 5), for notebooks and run reports.

``top_down`` draws onto axes it is given from plain arrays: a scene (truth, arm base,
canopy and obstacle boxes), a ``ViewLog`` (camera path, fruit estimates, every plan's
candidates) and, optionally, the obstacle pairs seen so far. The rear arc and the
obstacle arcs are the planner's own tests (``base.in_rear_arc`` and the test its
registration names, ``catalog.obstacle_arcs_of``), not a re-implementation.
"""

from __future__ import annotations

import jax.numpy as jnp
import numpy as np

from gsnbv_jax import geometry
from gsnbv_jax.planners import base, catalog
from gsnbv_jax.types import GEOM_BOX
from gsnbv_jax.viz.style import STATUS_STYLE


def _ring_xy(center, axis, radius, theta) -> np.ndarray:
    return np.asarray(
        geometry.ring_points(
            jnp.asarray(center, jnp.float32),
            jnp.asarray(axis, jnp.float32),
            radius,
            jnp.asarray(theta, jnp.float32),
        )
    )


def excluded_azimuths(
    center,
    axis,
    arm_base,
    rear_arc_deg: float,
    obstacles=None,
    points: int = 720,
    obstacle_arcs=None,
):
    """Ring azimuths (deg) a ring-sampling planner excludes: (deg, rear arc, obstacle
    arcs) over ``points``.

    The rear arc is ``rear_arc_deg`` wide, centred on the direction from the arm base
    to the fruit (``base.in_rear_arc``); the obstacle arcs are those the planner's test
    ``obstacle_arcs(theta, center, axis, obstacles)`` excludes (its registration's,
    ``catalog.obstacle_arcs_of``; none without it). Both are the planner's own tests.
    """
    center, axis = (
        jnp.asarray(center, jnp.float32),
        geometry.normalize(jnp.asarray(axis, jnp.float32)),
    )
    theta = jnp.arange(points, dtype=jnp.float32) * (2 * jnp.pi / points)
    theta_base = base.arm_azimuth(center, axis, jnp.asarray(arm_base, jnp.float32))
    rear = np.asarray(base.in_rear_arc(theta, theta_base, jnp.asarray(rear_arc_deg, jnp.float32)))
    if obstacles is None or obstacle_arcs is None:
        blocked = np.zeros(points, bool)
    else:
        blocked = np.asarray(obstacle_arcs(theta, center, axis, obstacles))
    return np.degrees(np.asarray(theta)), rear, blocked


def _obstacle_footprints(scene) -> list[np.ndarray]:
    """x-y corners of each ``obstacle`` box geom (the Group 2 board), for a top view."""
    out = []
    kinds, sizes = np.asarray(scene.geom_type), np.asarray(scene.geom_size)
    for g in np.flatnonzero(np.asarray(scene.geom_obstacle)):
        if kinds[g] != GEOM_BOX:
            continue
        sx, sy = sizes[g, :2]
        local = np.array([[sx, sy, 0], [sx, -sy, 0], [-sx, -sy, 0], [-sx, sy, 0]])
        world = local @ np.asarray(scene.geom_mat)[g].T + np.asarray(scene.geom_pos)[g]
        out.append(world[:, :2])
    return out


def top_down(
    ax,
    scene,
    log,
    ring_radius: float,
    rear_arc_deg: float,
    obstacles=None,
    plans=None,
    view: int | None = None,
    ring_view: int | None = None,
    planner: str | None = None,
    title: str = "",
) -> dict:
    """A trial seen from above (like the paper's Fig. 5), up to ``view`` (default: the last).

    ``ring_radius`` (m) and ``rear_arc_deg`` are the trial's picking-ring parameters.
    Draws the true picking ring and, for a ``planner`` that samples a ring about its fruit
    estimate (its registration's ``ring``), that ring at the estimate of ``ring_view``
    (default ``view``) with the arcs it excludes there: the
    rear arc and, given the obstacle pairs seen up to that view (an ``ObstacleBuffer``
    or anything with ``pairs`` (K, 2, 3) and ``valid`` (K,)), the obstacle arcs.
    Then the candidates of the plans in ``plans`` (default: every plan up to ``view``;
    plan k led to view k) by status, the camera path with view numbers, the fruit, the
    arm base, the canopy box and any obstacle box. Returns {"status_counts": {label: n},
    "views": [the view indices on the path], "excluded_deg": {"rear": deg, "obstacle": deg}}.
    """
    taken = np.flatnonzero(np.asarray(log.taken))
    view = int(taken[-1]) if view is None else int(view)
    ring_view = view if ring_view is None else int(ring_view)
    taken = taken[taken <= view]
    plans = [k for k in taken if k >= 1] if plans is None else [int(k) for k in plans]
    theta = np.linspace(0, 2 * np.pi, 361)
    radius = float(ring_radius)
    truth = _ring_xy(scene.fruit_position, scene.fruit_axis, radius, theta)
    ax.plot(truth[:, 0], truth[:, 1], color="magenta", lw=1, label="true ring")
    excluded = {"rear": np.zeros(0), "obstacle": np.zeros(0)}
    if planner is not None and catalog.samples_ring(planner):
        excluded = _draw_estimate_ring(
            ax, scene, log, ring_view, radius, rear_arc_deg, obstacles, planner
        )
    counts = _draw_candidates(ax, log, plans)
    _draw_camera_path(ax, log, taken)
    _draw_scene_marks(ax, scene)
    ax.set_aspect("equal")
    ax.set_xlabel("x (m)")
    ax.set_ylabel("y (m)")
    if title:
        ax.set_title(title, fontsize=9)
    return {"status_counts": counts, "views": [int(k) for k in taken], "excluded_deg": excluded}


def _draw_estimate_ring(
    ax, scene, log, ring_view: int, radius: float, rear_arc_deg, obstacles, planner
) -> dict:
    """The ring about the estimate of ``ring_view`` and the arcs ``planner`` excludes there:
    {"rear": deg, "obstacle": deg}, each arc's azimuths."""
    theta = np.linspace(0, 2 * np.pi, 361)
    fruit = np.asarray(log.fruit_position)[ring_view]
    axis = np.asarray(log.fruit_axis)[ring_view]
    est = _ring_xy(fruit, axis, radius, theta)
    ax.plot(
        est[:, 0],
        est[:, 1],
        color="gold",
        lw=1.5,
        label=f"ring about the estimate (view {ring_view})",
    )
    deg, rear, blocked = excluded_azimuths(
        fruit, axis, scene.arm_base, rear_arc_deg, obstacles,
        obstacle_arcs=catalog.obstacle_arcs_of(planner),
    )  # fmt: skip
    pts = _ring_xy(fruit, axis, radius, np.deg2rad(deg))
    excluded = {}
    for mask, colour, label, key in (
        (rear, "black", "excluded: rear arc", "rear"),
        (blocked, "tab:red", "excluded: obstacle arc", "obstacle"),
    ):
        if mask.any():  # NaN breaks the line between separate arcs
            ax.plot(
                np.where(mask, pts[:, 0], np.nan),
                np.where(mask, pts[:, 1], np.nan),
                color=colour,
                lw=6,
                alpha=0.45,
                solid_capstyle="butt",
                label=label,
            )
        excluded[key] = deg[mask]
    return excluded


def _draw_candidates(ax, log, plans: list[int]) -> dict[str, int]:
    """The candidates of ``plans`` by status; {status label: count}."""
    counts: dict[str, int] = {}
    status_all = np.asarray(log.candidates.status)
    positions_all = np.asarray(log.candidates.positions)
    for k in plans:
        for status, p in zip(status_all[k], positions_all[k], strict=True):
            style = STATUS_STYLE.get(int(status))
            if style is None:
                continue
            colour, marker, label = style
            ax.scatter(
                p[0],
                p[1],
                c=colour,
                marker=marker,
                s=90 if marker == "*" else 55,
                zorder=4,
                label=None if label in counts else label,
            )
            counts[label] = counts.get(label, 0) + 1
    return counts


def _draw_camera_path(ax, log, taken: np.ndarray) -> None:
    """The camera path through the ``taken`` views, one label per spot naming its views."""
    path = np.asarray(log.position)[taken]
    ax.plot(path[:, 0], path[:, 1], "-o", color="tab:blue", ms=4, zorder=3, label="camera path")
    labelled: list[tuple[np.ndarray, list[int]]] = []  # views at one spot share a label
    for k, p in zip(taken, path, strict=True):
        same = next((views for q, views in labelled if np.linalg.norm(q - p) < 1e-3), None)
        if same is None:
            labelled.append((p, [int(k)]))
        else:
            same.append(int(k))
    for p, views in labelled:
        ax.annotate(
            ",".join(map(str, views)),
            p[:2],
            textcoords="offset points",
            xytext=(4, 4),
            fontsize=8,
            color="tab:blue",
        )


def _draw_scene_marks(ax, scene) -> None:
    """The fruit (truth), the arm base, the canopy box and any obstacle box."""
    from matplotlib.patches import Polygon, Rectangle

    ax.scatter(
        *np.asarray(scene.fruit_position)[:2], c="green", s=60, zorder=5, label="fruit (truth)"
    )
    ax.scatter(*np.asarray(scene.arm_base)[:2], c="black", marker="s", s=50, label="arm base")
    lo, hi = np.asarray(scene.canopy_min), np.asarray(scene.canopy_max)
    ax.add_patch(
        Rectangle(
            (lo[0], lo[1]),
            hi[0] - lo[0],
            hi[1] - lo[1],
            fill=False,
            ls="--",
            color="tab:brown",
            label="canopy box",
        )
    )
    for i, corners in enumerate(_obstacle_footprints(scene)):
        ax.add_patch(
            Polygon(
                corners,
                closed=True,
                facecolor="tan",
                edgecolor="black",
                label="obstacle (board)" if i == 0 else None,
            )
        )
