"""Perception of one view: the detectors (and the registry of sensing components), masks
and morphology, scores, fruit pose."""

from gsnbv_jax.perception import components, detector, morphology, realistic, scores, sense

__all__ = ["components", "detector", "morphology", "realistic", "scores", "sense"]
