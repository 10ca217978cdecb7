"""The detector interface and its stand-in: rendered labels plus the noise of SPEC §2.

The paper's YOLOv8 is replaced by the renderer's label image and a seeded noise
model. Any detector (a learned one included) is a ``Detector``: its name and one pure
function ``detect(key, frame, static, params) -> Detections``, registered by name in
``perception.components``.

The stand-in (``label_detector``), per class (avocado, peduncle):

* mask = pixels of that label; with noise on, each pixel's boundary offset is drawn
  independently, o = stochastic rounding of U(-j, j) with j = mask_jitter_px_640 *
  W/640, and the pixel takes the value of the mask dilated (o > 0) or eroded
  (o < 0) by a (2|o|+1) square there. Only pixels within |o| of the boundary can
  change, so the boundary moves by at most ceil(j) px, locally and unbiased, and a
  sub-pixel j (0.5 at 320 px) still jitters some boundary pixels.
* confidence ~ U(confidence_low, confidence_high); with noise off it is the mean,
  (low + high) / 2, so a noise-off run sees the noise model's expected value.
* detected iff the (jittered) mask has >= detect_min_area_px_640 * (W/640)^2
  pixels and confidence >= detect_min_confidence; an undetected class returns an
  empty mask and confidence 0.
"""

from __future__ import annotations

import dataclasses
from collections.abc import Callable
from typing import NamedTuple

import jax
import jax.numpy as jnp
from jaxtyping import Array, Bool, Float, Int

from gsnbv_jax.config import Params, StaticConfig
from gsnbv_jax.perception import morphology
from gsnbv_jax.types import AVOCADO, BACKGROUND, PEDUNCLE


@jax.tree_util.register_dataclass
@dataclasses.dataclass(frozen=True)
class Detections:
    """One view's detections: a mask, a confidence and a flag per class."""

    fruit_mask: Bool[Array, "H W"]  # empty when not detected
    fruit_confidence: Float[Array, ""]  # 0 when not detected
    fruit_detected: Bool[Array, ""]
    peduncle_mask: Bool[Array, "H W"]
    peduncle_confidence: Float[Array, ""]
    peduncle_detected: Bool[Array, ""]


class Frame(NamedTuple):
    """What a detector sees of one view (``trial.sense`` builds it), (H, W) each."""

    labels: Int[Array, "H W"]  # the renderer's class image
    depth: Float[Array, "H W"]  # noise-free z-depth, inf = no return
    # The class image with every background geom removed (the classes' unoccluded
    # silhouettes); None unless the detector asks for it (``needs_unoccluded``).
    unoccluded_labels: Int[Array, "H W"] | None = None


@dataclasses.dataclass(frozen=True)
class Detector:
    """A detector as registered (``perception.components``, by ``name``):
    ``detect(key, frame, static, params) -> Detections``, a pure function.

    ``frame`` is a ``Frame``; a detector that only reads labels may also accept the
    bare (H, W) int32 label image (the label stand-in does). ``needs_unoccluded``
    asks ``trial.sense`` for the second, occluder-free render.
    """

    name: str  # StaticConfig.detector, --sensor, a sweep's [static] detector
    detect: Callable[[jax.Array, Frame, StaticConfig, Params], Detections]
    description: str = ""  # one line, for listings
    needs_unoccluded: bool = False


def labels_of(frame: Frame | Int[Array, "H W"]) -> Int[Array, "H W"]:
    """The label image of a ``Frame``, or the argument itself when it is one."""
    return frame.labels if isinstance(frame, Frame) else frame


def jitter_mask(
    key: jax.Array, mask: Bool[Array, "H W"], radius_px: Float[Array, ""]
) -> Bool[Array, "H W"]:
    """Move each boundary pixel by an independent integer offset in [-ceil(r), ceil(r)].

    The offset is U(-r, r) stochastically rounded (floor(u + v), v ~ U(0, 1)), so its
    mean is 0 and a fractional r moves a matching share of pixels. (H, W) bool.
    """
    offset_key, rounding_key = jax.random.split(key)
    shape = mask.shape
    radius_px = jnp.maximum(radius_px, 0.0)
    u = jax.random.uniform(offset_key, shape, minval=-radius_px, maxval=radius_px)
    v = jax.random.uniform(rounding_key, shape)
    offset = jnp.floor(u + v).astype(jnp.int32)
    offset = jnp.where(radius_px > 0.0, offset, 0)  # r = 0 means exactly no jitter
    size = jnp.abs(offset)
    grown = morphology.dilate_radius(mask, size)
    shrunk = morphology.erode_radius(mask, size)
    return jnp.where(offset > 0, grown, jnp.where(offset < 0, shrunk, mask))


def _detect_class(
    key: jax.Array,
    mask: Bool[Array, "H W"],
    static: StaticConfig,
    params: Params,
) -> tuple[Bool[Array, "H W"], Float[Array, ""], Bool[Array, ""]]:
    """(mask, confidence, detected) for one class's exact label mask."""
    jitter_key, confidence_key = jax.random.split(key)
    noisy = params.noise_on > 0.5
    scale = static.focal_scale  # W / 640
    jittered = jitter_mask(jitter_key, mask, params.mask_jitter_px_640 * scale)
    mask = jnp.where(noisy, jittered, mask)
    drawn = jax.random.uniform(
        confidence_key, minval=params.confidence_low, maxval=params.confidence_high
    )
    mean = 0.5 * (params.confidence_low + params.confidence_high)
    confidence = jnp.where(noisy, drawn, mean)
    area = jnp.sum(mask, dtype=jnp.int32).astype(jnp.float32)
    min_area = params.detect_min_area_px_640 * scale * scale
    detected = (area >= min_area) & (confidence >= params.detect_min_confidence)
    return mask & detected, jnp.where(detected, confidence, 0.0), detected


def detect_from_labels(
    key: jax.Array, labels: Frame | Int[Array, "H W"], static: StaticConfig, params: Params
) -> Detections:
    """The label-image stand-in for the detector (noise model of SPEC §2).

    ``labels`` is a ``Frame`` or the renderer's (H, W) int32 class image itself. All
    randomness comes from ``key``, split once per class and use.
    """
    labels = labels_of(labels)
    if labels.shape != (static.image_size, static.image_size):
        raise ValueError(f"labels must be {static.image_size}^2, got {labels.shape}")
    fruit_key, peduncle_key = jax.random.split(key)
    fruit_mask, fruit_confidence, fruit_detected = _detect_class(
        fruit_key, labels == AVOCADO, static, params
    )
    peduncle_mask, peduncle_confidence, peduncle_detected = _detect_class(
        peduncle_key, labels == PEDUNCLE, static, params
    )
    return Detections(
        fruit_mask=fruit_mask,
        fruit_confidence=fruit_confidence,
        fruit_detected=fruit_detected,
        peduncle_mask=peduncle_mask,
        peduncle_confidence=peduncle_confidence,
        peduncle_detected=peduncle_detected,
    )


label_detector = Detector("ideal", detect_from_labels, "SPEC §2: the rendered labels, jittered")
# The same detector under the name of what it reads (the oracle's, notebooks').
LABELS = dataclasses.replace(label_detector, name="labels", description="the same as ideal")


def pixel_semantics(
    detections: Detections, params: Params
) -> tuple[Int[Array, "H W"], Float[Array, "H W"]]:
    """Per-pixel (class, confidence) for the voxel map's semantic fusion (SPEC §4).

    Avocado pixels carry the fruit confidence, peduncle pixels the peduncle
    confidence, the rest is background at ``background_confidence``. Where jittered
    masks overlap, the class with the higher confidence wins (SPEC §4's rule for
    disagreeing observations); a tie goes to the peduncle, the rarer, thinner class.
    Returns (H, W) int32 and (H, W) float32.
    """
    fruit = detections.fruit_mask
    peduncle = detections.peduncle_mask
    peduncle_wins = peduncle & (
        ~fruit | (detections.peduncle_confidence >= detections.fruit_confidence)
    )
    fruit_wins = fruit & ~peduncle_wins
    pixel_class = jnp.where(
        peduncle_wins, PEDUNCLE, jnp.where(fruit_wins, AVOCADO, BACKGROUND)
    ).astype(jnp.int32)
    pixel_confidence = jnp.where(
        peduncle_wins,
        detections.peduncle_confidence,
        jnp.where(fruit_wins, detections.fruit_confidence, params.background_confidence),
    ).astype(jnp.float32)
    return pixel_class, pixel_confidence
