"""The realistic detector: recall and confidence fall with visibility, masks are off by
a few pixels, and leaves now and then pass for fruit (docs/scores.md "Sensing models").

``realistic_detector``, the built-in ``"realistic"`` (``StaticConfig.detector``;
``perception.components``). Per class c (avocado, peduncle), from the frame's label
image L and its occluder-free render U:

* v = |L == c| / |U == c|, the visible share of the class's unoccluded silhouette
  (0 when U has none);
* found with probability P = 1 / (1 + exp(-(v - recall_v50_c) / recall_width_c));
* confidence = confidence_max * sigmoid((v - confidence_v50) / confidence_width)
  + N(0, confidence_sigma), clipped to [0, 1];
* mask = L == c, dilated (o > 0) or eroded (o < 0) as a whole by o = round(U(-b, b))
  px, b = mask_bias_px_640 * W/640, then jittered per pixel as the label stand-in
  does (``jitter_mask``, mask_jitter_px_640);
* detected iff found, the mask keeps >= detect_min_area_px_640 (W/640)^2 px and the
  confidence >= detect_min_confidence (SPEC §2's floors, unchanged);
* a false positive with probability false_positive_rate_c: a disc of radius
  false_positive_radius_px_640_c * W/640 around a random leaf pixel (background
  with a return), cut to leaf pixels, confidence false_positive_confidence +
  N(0, confidence_sigma) and the same floors. A class's output is the union of its
  true and false masks (a semantic mask of the class), with the larger confidence.

So the effective recall is P times the chance the confidence clears the gate.
With noise off: found iff P >= 1/2, confidence at its mean, no mask bias or jitter,
no false positive.
"""

from __future__ import annotations

import jax
import jax.numpy as jnp
from jaxtyping import Array, Bool, Float, Int

from gsnbv_jax.config import Params, StaticConfig
from gsnbv_jax.perception import morphology
from gsnbv_jax.perception.detector import Detections, Detector, Frame, jitter_mask
from gsnbv_jax.types import AVOCADO, BACKGROUND, PEDUNCLE


def visible_fraction(mask: Bool[Array, "H W"], unoccluded: Bool[Array, "H W"]) -> Float[Array, ""]:
    """Visible pixels over unoccluded silhouette pixels, in [0, 1] (0 for no silhouette)."""
    full = jnp.sum(unoccluded, dtype=jnp.int32)
    seen = jnp.sum(mask & unoccluded, dtype=jnp.int32)
    return jnp.where(full > 0, seen / jnp.maximum(full, 1), 0.0).astype(jnp.float32)


def recall(v: Float[Array, "*s"], v50: Float[Array, ""], width: Float[Array, ""]):
    """P(found) = 1 / (1 + exp(-(v - v50) / width))."""
    return jax.nn.sigmoid((v - v50) / width)


def mean_confidence(v: Float[Array, "*s"], params: Params):
    """confidence_max * sigmoid((v - confidence_v50) / confidence_width)."""
    return params.confidence_max * jax.nn.sigmoid(
        (v - params.confidence_v50) / params.confidence_width
    )


def bias_mask(
    key: jax.Array, mask: Bool[Array, "H W"], bound_px: Float[Array, ""]
) -> Bool[Array, "H W"]:
    """The whole mask dilated or eroded by one integer o = round(U(-b, b)) px."""
    bound_px = jnp.maximum(bound_px, 0.0)
    offset = jnp.round(jax.random.uniform(key, minval=-bound_px, maxval=bound_px))
    offset = offset.astype(jnp.int32)
    size = jnp.abs(offset)
    grown = morphology.dilate_radius(mask, size)
    shrunk = morphology.erode_radius(mask, size)
    return jnp.where(offset > 0, grown, jnp.where(offset < 0, shrunk, mask))


def false_positive_blob(
    key: jax.Array, leaves: Bool[Array, "H W"], radius_px: Float[Array, ""]
) -> tuple[Bool[Array, "H W"], Bool[Array, ""]]:
    """A disc around a uniformly drawn leaf pixel, cut to leaves; (mask, any leaf)."""
    height, width = leaves.shape
    score = jnp.where(leaves, jax.random.uniform(key, leaves.shape), -1.0)
    centre = jnp.argmax(score)
    row0, col0 = centre // width, centre % width
    rows = jnp.arange(height)[:, None] - row0
    cols = jnp.arange(width)[None, :] - col0
    disc = (rows * rows + cols * cols).astype(jnp.float32) <= radius_px * radius_px
    return disc & leaves, jnp.any(leaves)


def _floors(mask, confidence, static: StaticConfig, params: Params):
    scale = static.focal_scale
    area = jnp.sum(mask, dtype=jnp.int32).astype(jnp.float32)
    min_area = params.detect_min_area_px_640 * scale * scale
    return (area >= min_area) & (confidence >= params.detect_min_confidence)


def detect_class(
    key: jax.Array,
    mask: Bool[Array, "H W"],
    unoccluded: Bool[Array, "H W"],
    leaves: Bool[Array, "H W"],
    rates: tuple[jax.Array, jax.Array, jax.Array, jax.Array],
    static: StaticConfig,
    params: Params,
) -> tuple[Bool[Array, "H W"], Float[Array, ""], Bool[Array, ""]]:
    """(mask, confidence, detected) of one class; ``rates`` = (v50, width, fp rate,
    fp radius at 640 px)."""
    v50, width, fp_rate, fp_radius_640 = rates
    keys = jax.random.split(key, 7)
    noisy = params.noise_on > 0.5
    scale = static.focal_scale
    v = visible_fraction(mask, unoccluded)
    p_found = recall(v, v50, width)
    found = jnp.where(noisy, jax.random.uniform(keys[0]) < p_found, p_found >= 0.5)
    confidence = mean_confidence(v, params)
    noise = jax.random.normal(keys[1]) * params.confidence_sigma
    confidence = confidence + jnp.where(noisy, noise, 0.0)
    confidence = jnp.clip(confidence, 0.0, 1.0)
    moved = bias_mask(keys[2], mask, params.mask_bias_px_640 * scale)
    moved = jitter_mask(keys[3], moved, params.mask_jitter_px_640 * scale)
    mask = jnp.where(noisy, moved, mask)
    detected = found & jnp.any(unoccluded) & _floors(mask, confidence, static, params)

    blob, any_leaf = false_positive_blob(keys[4], leaves, fp_radius_640 * scale)
    fp_confidence = params.false_positive_confidence + (
        jax.random.normal(keys[5]) * params.confidence_sigma
    )
    fp_confidence = jnp.clip(fp_confidence, 0.0, 1.0)
    fp = noisy & any_leaf & (jax.random.uniform(keys[6]) < fp_rate)
    fp = fp & _floors(blob, fp_confidence, static, params)

    out_mask = (mask & detected) | (blob & fp)
    out_confidence = jnp.maximum(
        jnp.where(detected, confidence, 0.0), jnp.where(fp, fp_confidence, 0.0)
    )
    return out_mask, out_confidence, detected | fp


def detect_realistic(
    key: jax.Array, frame: Frame, static: StaticConfig, params: Params
) -> Detections:
    """The realistic detector on one ``Frame`` (with its ``unoccluded_labels``)."""
    labels: Int[Array, "H W"] = frame.labels
    if frame.unoccluded_labels is None:
        raise ValueError("the realistic detector needs the frame's unoccluded_labels")
    if labels.shape != (static.image_size, static.image_size):
        raise ValueError(f"labels must be {static.image_size}^2, got {labels.shape}")
    fruit_key, peduncle_key = jax.random.split(key)
    leaves = (labels == BACKGROUND) & jnp.isfinite(frame.depth)
    clear = frame.unoccluded_labels
    fruit = detect_class(
        fruit_key,
        labels == AVOCADO,
        clear == AVOCADO,
        leaves,
        (
            params.recall_v50_fruit,
            params.recall_width_fruit,
            params.false_positive_rate_fruit,
            params.false_positive_radius_px_640_fruit,
        ),
        static,
        params,
    )
    peduncle = detect_class(
        peduncle_key,
        labels == PEDUNCLE,
        clear == PEDUNCLE,
        leaves,
        (
            params.recall_v50_peduncle,
            params.recall_width_peduncle,
            params.false_positive_rate_peduncle,
            params.false_positive_radius_px_640_peduncle,
        ),
        static,
        params,
    )
    return Detections(
        fruit_mask=fruit[0],
        fruit_confidence=fruit[1],
        fruit_detected=fruit[2],
        peduncle_mask=peduncle[0],
        peduncle_confidence=peduncle[1],
        peduncle_detected=peduncle[2],
    )


realistic_detector = Detector(
    "realistic",
    detect_realistic,
    "recall and confidence fall with visibility; masks off by a few px; false positives",
    needs_unoccluded=True,
)
