"""The figures' shared look: planner colours and titles (each planner's registration holds
its own), candidate styles, overlay colours, and the matplotlib setup and atomic save every
figure writer uses."""

from __future__ import annotations

import pathlib
import sys

import numpy as np

from gsnbv_jax.planners import base, catalog

__all__ = [
    "CONTOUR_RGB",
    "RING_RGB",
    "STATUS_STYLE",
    "overlay_contour_ring",
    "planner_colour",
    "planner_title",
    "pyplot",
    "save_figure",
]

STATUS_STYLE = {  # candidate status -> (matplotlib colour, marker, legend label)
    base.CAND_CHOSEN: ("tab:red", "*", "chosen"),
    base.CAND_QUEUED: ("tab:green", "o", "queued"),
    base.CAND_SIMILAR: ("tab:grey", "x", "dropped: similar"),
    base.CAND_LOW_GAIN: ("tab:purple", "x", "dropped: low gain"),
    base.CAND_UNREACHABLE: ("tab:orange", "x", "unreachable"),
}
CONTOUR_RGB = (40, 255, 40)  # contour C over a view
RING_RGB = (255, 40, 255)  # ring R over a view


def planner_title(name: str) -> str:
    """The planner's registered title (planners/: each planner owns how it is shown)."""
    return catalog.title_of(name)


def planner_colour(name: str, default: str | None = None) -> str | None:
    return catalog.colour_of(name, default)


def overlay_contour_ring(rgb: np.ndarray, seen) -> np.ndarray:
    """A copy of an (H, W, 3) uint8 image with contour C green and ring R magenta.

    ``seen`` is anything with (H, W) bool ``contour`` and ``ring`` (a ``Perception``,
    or a recorded view of ``study.single``).
    """
    img = np.array(rgb, dtype=np.uint8, copy=True)
    contour, ring = np.asarray(seen.contour, bool), np.asarray(seen.ring, bool)
    if img.shape[:2] != contour.shape:
        raise ValueError(f"image {img.shape[:2]} and masks {contour.shape} differ in size")
    img[contour] = CONTOUR_RGB
    img[ring] = RING_RGB
    return img


def pyplot():
    """matplotlib.pyplot, on the Agg backend unless the session already chose one."""
    import matplotlib

    if "matplotlib.pyplot" not in sys.modules:
        # Files only, no display; a session that already chose a backend (a notebook's
        # inline one) keeps it.
        matplotlib.use("Agg")
    import matplotlib.pyplot as plt

    return plt


def save_figure(fig, path: pathlib.Path, dpi: int = 110) -> None:
    """Save to a temporary name and rename, so a killed run leaves no half PNG."""
    path = pathlib.Path(path)
    tmp = path.with_name(f".{path.name}.tmp.png")
    fig.savefig(tmp, dpi=dpi)
    tmp.replace(path)
