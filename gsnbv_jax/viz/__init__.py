"""Figures, drawn from a run folder's files only."""

from gsnbv_jax.viz import figures, notebook, rgb, scene, style, sweep, topdown, trial_figures

__all__ = [
    "figures",
    "notebook",
    "rgb",
    "scene",
    "style",
    "sweep",
    "topdown",
    "trial_figures",
]
