"""JAX morphology against OpenCV, pixel for pixel (DESIGN: reference checks).

Masks: uniform random noise (every border case at once) and blob-like masks
(ellipses, some cut by the image edge, as fruit silhouettes are), at 640^2 and
320^2, with the config's kernel sizes scaled to each width.
"""

from __future__ import annotations

import functools

import cv2
import jax
import jax.numpy as jnp
import numpy as np
import pytest

from gsnbv_jax.config import StaticConfig
from gsnbv_jax.perception import morphology

WIDTHS = (640, 320)
KERNEL_NAMES = ("open", "contour_erode", "ring_outer", "ring_inner")


def random_mask(rng: np.random.Generator, size: int, density: float) -> np.ndarray:
    return rng.random((size, size)) < density


def blob_mask(rng: np.random.Generator, size: int) -> np.ndarray:
    """A few filled ellipses, one centred on the image edge, plus specks."""
    image = np.zeros((size, size), np.uint8)
    for i in range(4):
        centre = (int(rng.integers(0, size)), int(rng.integers(0, size)))
        if i == 0:
            centre = (0, size // 2)  # cut by the left edge
        axes = (int(rng.integers(size // 40, size // 6)), int(rng.integers(size // 40, size // 6)))
        cv2.ellipse(image, centre, axes, float(rng.uniform(0, 180)), 0, 360, 1, -1)
    specks = rng.random((size, size)) < 0.002
    return (image > 0) | specks


def masks_for(size: int) -> list[np.ndarray]:
    rng = np.random.default_rng(size)
    return [random_mask(rng, size, 0.5), random_mask(rng, size, 0.9), blob_mask(rng, size)]


def square(k: int) -> np.ndarray:
    return np.ones((k, k), np.uint8)


@functools.partial(jax.jit, static_argnames=("op", "k"))
def jax_op(mask: jax.Array, op: str, k: int) -> jax.Array:
    return getattr(morphology, op)(mask, k)


@functools.partial(jax.jit, static_argnames=("outer", "inner"))
def jax_ring(mask: jax.Array, outer: int, inner: int) -> tuple[jax.Array, jax.Array]:
    return morphology.ring(mask, outer, inner)


def sizes_for(width: int) -> list[int]:
    static = StaticConfig(image_size=width)
    return sorted({static.kernel(name) for name in KERNEL_NAMES})


def test_scaled_kernels_are_spec_sizes():
    assert sizes_for(640) == [3, 7, 9, 15]
    assert sizes_for(320) == [3, 5, 7]


@pytest.mark.parametrize("width", WIDTHS)
def test_erode_dilate_open_match_opencv(width):
    for mask in masks_for(width):
        image = mask.astype(np.uint8)
        for k in sizes_for(width):
            expected = {
                "erode": cv2.erode(image, square(k)),
                "dilate": cv2.dilate(image, square(k)),
                "opening": cv2.morphologyEx(image, cv2.MORPH_OPEN, square(k)),
            }
            for op, reference in expected.items():
                got = np.asarray(jax_op(jnp.asarray(mask), op, k))
                np.testing.assert_array_equal(got, reference > 0, err_msg=f"{op} k={k} W={width}")


@pytest.mark.parametrize("width", WIDTHS)
def test_contour_and_ring_match_opencv(width):
    static = StaticConfig(image_size=width)
    k_open, k_erode = static.kernel("open"), static.kernel("contour_erode")
    k_outer, k_inner = static.kernel("ring_outer"), static.kernel("ring_inner")
    pad = k_outer // 2
    for mask in masks_for(width):
        opened = cv2.morphologyEx(mask.astype(np.uint8), cv2.MORPH_OPEN, square(k_open))
        contour = (opened > 0) & (cv2.erode(opened, square(k_erode)) == 0)
        got = np.asarray(jax_op(jnp.asarray(opened > 0), "contour", k_erode))
        np.testing.assert_array_equal(got, contour)

        canvas = cv2.copyMakeBorder(opened, pad, pad, pad, pad, cv2.BORDER_CONSTANT, value=0)
        ring_full = (cv2.dilate(canvas, square(k_outer)) > 0) & ~(
            cv2.dilate(canvas, square(k_inner)) > 0
        )
        ring_inside = ring_full[pad:-pad, pad:-pad]
        # Inside the image the padded ring is the unpadded one (outside never dilates).
        unpadded = (cv2.dilate(opened, square(k_outer)) > 0) & ~(
            cv2.dilate(opened, square(k_inner)) > 0
        )
        np.testing.assert_array_equal(ring_inside, unpadded)
        ring, outside = jax_ring(jnp.asarray(opened > 0), k_outer, k_inner)
        np.testing.assert_array_equal(np.asarray(ring), ring_inside)
        assert int(outside) == int(ring_full.sum() - ring_inside.sum())


def test_ring_outside_pixels_counted_for_border_fruit():
    mask = np.zeros((64, 64), bool)
    mask[20:40, 0:10] = True  # touches the left edge
    ring, outside = jax_ring(jnp.asarray(mask), 9, 7)
    # The ring is the border of rows 16..43 x cols -4..13; outside the image lie its
    # column -4 (28 px) and the top and bottom rows at cols -3..-1 (2 x 3 px).
    assert int(outside) == 28 + 6
    assert np.asarray(ring)[20:40, 0].sum() == 0


@functools.partial(jax.jit, static_argnames=("op",))
def jax_radius_op(mask: jax.Array, radius: jax.Array, op: str) -> jax.Array:
    return getattr(morphology, op)(mask, radius)


@pytest.mark.parametrize("width", WIDTHS)
def test_traced_radius_matches_opencv(width):
    mask = masks_for(width)[2]
    image = mask.astype(np.uint8)
    for radius in (0, 1, 2, 5):
        k = 2 * radius + 1
        for op, reference in (
            ("dilate_radius", cv2.dilate(image, square(k))),
            ("erode_radius", cv2.erode(image, square(k))),
        ):
            got = jax_radius_op(jnp.asarray(mask), jnp.int32(radius), op)
            np.testing.assert_array_equal(np.asarray(got), reference > 0, err_msg=f"{op} {radius}")


def test_per_pixel_radius_picks_each_pixels_own_window():
    rng = np.random.default_rng(7)
    mask = blob_mask(rng, 320)
    radius = rng.integers(0, 4, size=mask.shape).astype(np.int32)
    image = mask.astype(np.uint8)
    dilated = np.stack([cv2.dilate(image, square(2 * r + 1)) for r in range(4)])
    eroded = np.stack([cv2.erode(image, square(2 * r + 1)) for r in range(4)])
    rows, cols = np.indices(mask.shape)
    got = jax_radius_op(jnp.asarray(mask), jnp.asarray(radius), "dilate_radius")
    np.testing.assert_array_equal(np.asarray(got), dilated[radius, rows, cols] > 0)
    got = jax_radius_op(jnp.asarray(mask), jnp.asarray(radius), "erode_radius")
    np.testing.assert_array_equal(np.asarray(got), eroded[radius, rows, cols] > 0)


def test_vmap_over_masks():
    masks = jnp.asarray(np.stack(masks_for(320)))
    batched = jax.jit(jax.vmap(lambda m: morphology.opening(m, 7)))(masks)
    for mask, got in zip(masks_for(320), np.asarray(batched), strict=True):
        reference = cv2.morphologyEx(mask.astype(np.uint8), cv2.MORPH_OPEN, square(7))
        np.testing.assert_array_equal(got, reference > 0)


def test_even_kernel_rejected():
    with pytest.raises(ValueError, match="odd"):
        morphology.dilate(jnp.zeros((8, 8), bool), 4)
