"""One view sensed: render with noise, detect, perceive (what a trial and the oracle share).

It sits in perception (above sim, below planners) so the oracle and the scene
statistics sense a view exactly as a trial does without importing a planner.
"""

from __future__ import annotations

import dataclasses
from typing import NamedTuple

import jax

from gsnbv_jax.config import Params, StaticConfig
from gsnbv_jax.perception import components, scores
from gsnbv_jax.perception import detector as detector_mod
from gsnbv_jax.sim import render, sensor
from gsnbv_jax.types import Pose, Scene


def truth_rules(static: StaticConfig) -> StaticConfig:
    """The perception rules a view is truly scored by: the paper's (SPEC §3), whatever
    authors'-code flags the trial runs with."""
    return dataclasses.replace(static, dfmin_contour_only=False, proximity_rows_only=False)


def true_view(
    labels, true_depth, pose: Pose, static: StaticConfig, params: Params
) -> scores.Perception:
    """A rendered view scored as the oracle scores it: noise off, the ideal (label)
    detector, noise-free z-depth, the paper's rules. Its ``pickable`` is the truth
    about the view; a trial's own verdict (``sense``) is what its planner believes."""
    rules = truth_rules(static)
    noise_free = params.replace(noise_on=0.0)
    detections = detector_mod.detect_from_labels(jax.random.key(0), labels, rules, noise_free)
    return scores.perceive(detections, true_depth, pose, rules, noise_free)


class SensedView(NamedTuple):
    depth: jax.Array  # (H, W) measured z-depth
    detections: detector_mod.Detections
    seen: scores.Perception  # what the planner is told
    truth: scores.Perception  # ``true_view`` of the same render
    labels: jax.Array  # (H, W) rendered classes


def sense_view(
    key,
    static: StaticConfig,
    detector: detector_mod.Detector,
    scene: Scene,
    pose: Pose,
    params: Params,
) -> SensedView:
    """Render a view, measure depth (the sensor model ``static.sensor`` names), detect
    (``detector``, resolved by the caller), perceive, and score the
    same render truly (``true_view``; under jit it costs nothing where unused).

    Takes the static config and detector rather than a whole trial context so the
    oracle (no grid, no planner) senses through the same function. A detector that
    ``needs_unoccluded`` gets a second render of the fruit and peduncle geoms alone.
    """
    k_depth, k_detect = jax.random.split(key)
    true_depth, labels = render.render(scene, pose, static, params)
    depth = components.SENSORS.resolve(static.sensor).measure(k_depth, true_depth, static, params)
    unoccluded = None
    if detector.needs_unoccluded:
        _, unoccluded = render.render(sensor.silhouette_scene(scene, static), pose, static, params)
    frame = detector_mod.Frame(labels=labels, depth=true_depth, unoccluded_labels=unoccluded)
    detections = detector.detect(k_detect, frame, static, params)
    seen = scores.perceive(detections, depth, pose, static, params)
    truth = true_view(labels, true_depth, pose, static, params)
    return SensedView(depth, detections, seen, truth, labels)


def sense(
    key,
    static: StaticConfig,
    detector: detector_mod.Detector,
    scene: Scene,
    pose: Pose,
    params: Params,
):
    """``sense_view`` without the truth: (depth, detections, perception)."""
    view = sense_view(key, static, detector, scene, pose, params)
    return view.depth, view.detections, view.seen
