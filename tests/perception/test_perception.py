"""Perception (SPEC §3) and the detector stand-in (SPEC §2) against plain numpy + OpenCV.

The references below are written from SPEC, independently of gsnbv_jax: OpenCV for
the masks, float64 numpy for back-projection, means and fractions.
"""

from __future__ import annotations

import dataclasses
import functools

import cv2
import jax
import jax.numpy as jnp
import numpy as np
import pytest

from gsnbv_jax.config import Params, StaticConfig
from gsnbv_jax.geometry import look_at
from gsnbv_jax.perception import detector, scores
from gsnbv_jax.types import AVOCADO, BACKGROUND, PEDUNCLE

# float32 kernels against float64 references: a fraction of <= 1e5 pixels is a ratio
# of exact integer counts, so only the final division rounds.
S_OCC_TOL = 1e-6
# World points ~0.5 m from the origin in float32 (ulp 6e-8), summed over ~2e4
# pixels: the mean drifts by well under 1e-6 m; 1e-5 m leaves margin, and is 1000x
# below the effect of dropping one filtered point.
POSITION_TOL = 1e-5
# Unit vectors from two float32 points ~5 cm apart: ~1e-6 relative error.
AXIS_TOL = 1e-5

W = 640
STATIC = StaticConfig(image_size=W)
PARAMS_OFF = Params().replace(noise_on=0.0)
POSE = look_at(np.array([0.01, -0.10, 0.575]), np.array([0.01, -0.50, 0.55]))  # SPEC §1


@functools.partial(jax.jit, static_argnames=("static",))
def run_perceive(labels, depth, pose, params, key, static=STATIC):
    detections = detector.label_detector.detect(key, labels, static, params)
    return detections, scores.perceive(detections, depth, pose, static, params)


def perceive(labels, depth, params=PARAMS_OFF, static=STATIC, key=0):
    return run_perceive(
        jnp.asarray(labels, jnp.int32),
        jnp.asarray(depth, jnp.float32),
        POSE,
        params,
        jax.random.key(key),
        static=static,
    )


# ----------------------------------------------------------------- synthetic views


def ellipse(size, centre, axes, angle=0.0):
    image = np.zeros((size, size), np.uint8)
    cv2.ellipse(image, centre, axes, angle, 0, 360, 1, -1)
    return image > 0


def scene(size=W, centre=(320, 330), leaf=True, peduncle=True):
    """Ellipse fruit with a bulging surface, a nearer leaf band across it, far
    background, a no-return block, NaN specks, a surface just behind the fruit."""
    s = size / 640
    labels = np.full((size, size), BACKGROUND, np.int32)
    depth = np.full((size, size), 0.65, np.float64)
    depth[: int(120 * s)] = np.inf  # no return
    cx, cy = centre
    ax, ay = int(60 * s), int(80 * s)
    fruit = ellipse(size, centre, (ax, ay))
    rows, cols = np.indices((size, size))
    rho2 = ((cols + 0.5 - cx) / ax) ** 2 + ((rows + 0.5 - cy) / ay) ** 2
    bulge = 0.40 - 0.02 * np.sqrt(np.clip(1.0 - rho2, 0.0, 1.0))
    labels[fruit] = AVOCADO
    depth[fruit] = bulge[fruit]
    # Right of the fruit, within d_offset behind its front: occludes, not an obstacle.
    behind = (cols > cx + ax) & (cols < cx + ax + int(12 * s)) & (abs(rows - cy) < int(30 * s))
    depth[behind] = 0.41
    if leaf:  # a band crossing the whole fruit, nearer than it
        band = np.abs((rows - cy) - 0.4 * (cols - cx)) < int(12 * s)
        labels[band] = BACKGROUND
        depth[band] = 0.30
    if peduncle:
        top = cy - ay
        labels[top - int(40 * s) : top + 2, cx - 1 : cx + 2] = PEDUNCLE
    rng = np.random.default_rng(0)
    specks = rng.random((size, size)) < 0.01
    depth[specks & (rng.random((size, size)) < 0.5)] = np.nan
    depth[specks & ~np.isnan(depth)] = np.inf
    return labels, depth


def reference_view(labels, depth, size=W, offset=0.06):
    """SPEC §3 masks and s_occ with OpenCV + numpy (float64)."""
    k_open, k_outer, k_inner = (15, 9, 7) if size == 640 else (7, 5, 3)
    pad = k_outer // 2
    fruit = (labels == AVOCADO).astype(np.uint8)
    opened = cv2.morphologyEx(fruit, cv2.MORPH_OPEN, np.ones((k_open, k_open), np.uint8))
    canvas = cv2.copyMakeBorder(opened, pad, pad, pad, pad, cv2.BORDER_CONSTANT, value=0)
    ring_full = (cv2.dilate(canvas, np.ones((k_outer,) * 2, np.uint8)) > 0) & (
        cv2.dilate(canvas, np.ones((k_inner,) * 2, np.uint8)) == 0
    )
    ring = ring_full[pad:-pad, pad:-pad]
    outside = int(ring_full.sum() - ring.sum())
    with np.errstate(invalid="ignore"):
        valid = np.isfinite(depth) & (depth >= 0.03) & (depth <= 0.72)
    d_fmin = depth[(opened > 0) & valid].min()
    occluded = ring & valid & (np.where(valid, depth, np.inf) < d_fmin + offset)
    s_occ = (occluded.sum() + outside) / (ring.sum() + outside)
    obstacles = ring & valid & (np.where(valid, depth, np.inf) < d_fmin)
    return dict(
        opened=opened > 0,
        ring=ring,
        outside=outside,
        d_fmin=d_fmin,
        s_occ=s_occ,
        valid=valid,
        obstacles=obstacles,
    )


def reference_backproject(rows, cols, depth, size=W):
    focal, centre = 462.14 * size / 640, size / 2
    p_cam = np.stack(
        [(cols + 0.5 - centre) / focal * depth, (rows + 0.5 - centre) / focal * depth, depth], -1
    )
    rotation = np.asarray(POSE.rotation, np.float64)
    return p_cam @ rotation.T + np.asarray(POSE.position, np.float64)


def reference_pose(points, k=1.0, max_tilt_deg=30.0):
    mean, sigma = points.mean(0), points.std(0)
    kept = points[np.all(np.abs(points - mean) <= k * sigma, axis=1)]
    low, high = kept[np.argmin(kept[:, 2])], kept[np.argmax(kept[:, 2])]
    axis = (high - low) / np.linalg.norm(high - low)
    tilt, limit = np.arccos(axis[2]), np.deg2rad(max_tilt_deg)
    if tilt > limit:
        h = axis[:2] / np.linalg.norm(axis[:2])
        axis = np.array([np.sin(limit) * h[0], np.sin(limit) * h[1], np.cos(limit)])
    return kept.mean(0), axis


def reference_pca_pose(points, k=1.0, max_tilt_deg=30.0):
    """SPEC §3's filter, then the principal axis by SVD of the centred kept points."""
    mean, sigma = points.mean(0), points.std(0)
    kept = points[np.all(np.abs(points - mean) <= k * sigma, axis=1)]
    centre = kept.mean(0)
    axis = np.linalg.svd(kept - centre, full_matrices=False)[2][0]
    axis = -axis if axis[2] < 0 else axis
    tilt, limit = np.arccos(np.clip(axis[2], -1, 1)), np.deg2rad(max_tilt_deg)
    if tilt > limit:
        h = axis[:2] / np.linalg.norm(axis[:2])
        axis = np.array([np.sin(limit) * h[0], np.sin(limit) * h[1], np.cos(limit)])
    return centre, axis


def assert_finite(result):
    for name, leaf in dataclasses.asdict(result).items():
        if name != "d_fmin":
            assert np.all(np.isfinite(np.asarray(leaf, np.float64))), name


# ----------------------------------------------------------------- perception


def test_occlusion_rate_matches_reference():
    labels, depth = scene()
    ref = reference_view(labels, depth)
    assert 0.0 < ref["s_occ"] < 1.0 and ref["obstacles"].any()
    _, got = perceive(labels, depth)
    np.testing.assert_array_equal(np.asarray(got.mask_open), ref["opened"])
    np.testing.assert_array_equal(np.asarray(got.ring), ref["ring"])
    assert int(got.ring_outside_count) == ref["outside"] == 0
    assert float(got.d_fmin) == pytest.approx(ref["d_fmin"], abs=1e-7)
    assert abs(float(got.s_occ) - ref["s_occ"]) < S_OCC_TOL
    assert float(got.unoccluded) == pytest.approx(1.0 - float(got.s_occ))
    assert float(got.s_dis) == 1.0
    assert float(got.s_pick) == pytest.approx(1.0 - float(got.s_occ))
    assert bool(got.pickable) == (float(got.s_pick) > 0.9)
    assert_finite(got)


def test_clear_view_is_pickable_and_offset_is_traced():
    labels, depth = scene(leaf=False)
    depth[np.isfinite(depth) & (depth == 0.41)] = 0.65
    _, got = perceive(labels, depth)
    assert float(got.s_occ) == 0.0 and bool(got.pickable)
    # A larger d_offset reaches the far background (0.65 m): the ring is occluded.
    _, got = perceive(labels, depth, PARAMS_OFF.replace(occlusion_offset=0.3))
    ref = reference_view(labels, depth, offset=0.3)
    assert abs(float(got.s_occ) - ref["s_occ"]) < S_OCC_TOL and ref["s_occ"] > 0.5


def test_fruit_touching_border_counts_outside_ring_as_occluded():
    labels, depth = scene(centre=(30, 330), leaf=False, peduncle=False)
    ref = reference_view(labels, depth)
    _, got = perceive(labels, depth)
    assert ref["outside"] > 0
    assert int(got.ring_outside_count) == ref["outside"]
    assert abs(float(got.s_occ) - ref["s_occ"]) < S_OCC_TOL
    assert float(got.s_dis) == 0.0 and float(got.s_pick) == 0.0  # no peduncle


def test_fruit_position_and_axis_match_numpy():
    labels, depth = scene()
    _, got = perceive(labels, depth)
    ref = reference_view(labels, depth)
    rows, cols = np.nonzero((labels == AVOCADO) & ref["valid"])  # M, not M_open
    points = reference_backproject(rows, cols, depth[rows, cols])
    position, axis = reference_pose(points)
    assert int(got.fruit_point_count) == len(points)
    assert bool(got.fruit_valid)
    np.testing.assert_allclose(np.asarray(got.fruit_position_new), position, atol=POSITION_TOL)
    np.testing.assert_allclose(np.asarray(got.fruit_axis_new), axis, atol=AXIS_TOL)


def test_obstacle_pair_is_leftmost_and_rightmost():
    labels, depth = scene()
    ref = reference_view(labels, depth)
    rows, cols = np.nonzero(ref["obstacles"])
    left = np.lexsort((rows, cols))[0]  # min col, then min row
    right = np.lexsort((rows, -cols))[0]  # max col, then min row
    expected = reference_backproject(
        rows[[left, right]], cols[[left, right]], depth[rows[[left, right]], cols[[left, right]]]
    )
    _, got = perceive(labels, depth)
    assert bool(got.obstacle_valid)
    np.testing.assert_allclose(np.asarray(got.obstacle_pair), expected, atol=POSITION_TOL)

    buffer = scores.init_obstacles(STATIC)
    assert buffer.pairs.shape == (STATIC.obstacle_capacity // 2, 2, 3)
    buffer = scores.append_obstacles(buffer, got)
    assert int(buffer.count) == 1 and bool(buffer.valid[0]) and not bool(buffer.valid[1])
    np.testing.assert_array_equal(np.asarray(buffer.pairs[0]), np.asarray(got.obstacle_pair))
    _, clear = perceive(*scene(leaf=False))
    assert not bool(clear.obstacle_valid)
    assert int(scores.append_obstacles(buffer, clear).count) == 1
    for _ in range(buffer.valid.shape[0] + 2):  # a full buffer keeps its pairs
        buffer = scores.append_obstacles(buffer, got)
    assert int(buffer.count) == buffer.valid.shape[0] and bool(buffer.valid.all())


@pytest.mark.parametrize("diagonal", [False, True])
@pytest.mark.parametrize("gap, expected", [(5, 1.0), (6, 0.0)])
def test_discoverability_proximity(gap, expected, diagonal):
    """Nearest peduncle pixel `gap` px (Chebyshev, in pixel coordinates) from the fruit:
    beside it, or diagonally up and right of its top-right corner."""
    labels = np.zeros((W, W), np.int32)
    depth = np.full((W, W), 0.6)
    labels[300:340, 300:340] = AVOCADO
    depth[300:340, 300:340] = 0.4
    col = 339 + gap
    if diagonal:
        labels[300 - gap - 20 : 300 - gap + 1, col : col + 3] = PEDUNCLE
    else:
        labels[300:340, col : col + 3] = PEDUNCLE
    _, got = perceive(labels, depth)
    assert float(got.s_dis) == expected


def test_no_fruit_and_all_background():
    labels, depth = scene()
    for view_labels in (np.where(labels == AVOCADO, BACKGROUND, labels), np.zeros_like(labels)):
        detections, got = perceive(view_labels, depth)
        assert not bool(detections.fruit_detected)
        assert float(got.s_occ) == 1.0 and float(got.unoccluded) == 0.0
        assert float(got.s_pick) == 0.0 and float(got.s_dis) == 0.0
        assert not bool(got.pickable) and not bool(got.fruit_valid)
        assert not bool(got.obstacle_valid) and not np.asarray(got.ring).any()
        assert np.isinf(float(got.d_fmin))
        assert_finite(got)


def test_fruit_without_valid_depth():
    labels, depth = scene()
    depth[labels == AVOCADO] = np.nan
    _, got = perceive(labels, depth)
    assert not bool(got.fruit_visible) and not bool(got.fruit_valid)
    assert float(got.s_occ) == 1.0 and float(got.s_pick) == 0.0
    assert not bool(got.obstacle_valid)
    assert_finite(got)


def test_axis_clamped_to_exactly_max_tilt():
    rng = np.random.default_rng(3)
    params = Params()
    for azimuth in (0.3, 2.0, -2.5):
        tilt = np.deg2rad(60.0)
        direction = np.array(
            [np.sin(tilt) * np.cos(azimuth), np.sin(tilt) * np.sin(azimuth), np.cos(tilt)]
        )
        t = rng.uniform(-0.03, 0.03, 400)
        points = t[:, None] * direction + rng.normal(0, 0.002, (400, 3)) + [0.0, -0.4, 0.55]
        weights = np.ones(400, bool)
        weights[::7] = False  # masked points must not count
        position, axis, count = scores.estimate_fruit_pose(
            jnp.asarray(points, jnp.float32), jnp.asarray(weights), params
        )
        ref_position, ref_axis = reference_pose(points[weights])
        assert int(count) == weights.sum()
        np.testing.assert_allclose(np.asarray(position), ref_position, atol=POSITION_TOL)
        np.testing.assert_allclose(np.asarray(axis), ref_axis, atol=AXIS_TOL)
        assert np.degrees(np.arccos(float(axis[2]))) == pytest.approx(30.0, abs=1e-3)
        # Clamping alone keeps the vertical plane (the azimuth) of the axis.
        clamped = scores.clamp_tilt(jnp.asarray(direction, jnp.float32), jnp.float32(30.0))
        np.testing.assert_allclose(np.arctan2(clamped[1], clamped[0]), azimuth, atol=AXIS_TOL)
        assert np.degrees(np.arccos(float(clamped[2]))) == pytest.approx(30.0, abs=1e-3)
    upright = scores.clamp_tilt(jnp.asarray([0.0, 0.1, 0.995]), jnp.float32(30.0))
    np.testing.assert_array_equal(np.asarray(upright), np.float32([0.0, 0.1, 0.995]))


@pytest.mark.parametrize("tilt_deg, azimuth", [(12.0, 0.4), (25.0, -2.0), (60.0, 2.5), (0.0, 0.0)])
@pytest.mark.parametrize("downward", [False, True])
def test_pca_axis_matches_numpy(tilt_deg, azimuth, downward):
    # A cigar of points along a known direction, with noise and far outliers that the
    # 1-sigma filter drops; listed in either order along the line (PCA has no sign).
    rng = np.random.default_rng(int(tilt_deg) + 7 * downward)
    tilt = np.deg2rad(tilt_deg)
    direction = np.array(
        [np.sin(tilt) * np.cos(azimuth), np.sin(tilt) * np.sin(azimuth), np.cos(tilt)]
    )
    t = rng.uniform(-0.03, 0.03, 600) * (-1.0 if downward else 1.0)
    points = t[:, None] * direction + rng.normal(0, 0.003, (600, 3)) + [0.01, -0.36, 0.56]
    points[:20] += rng.normal(0, 0.2, (20, 3))  # outliers
    weights = np.ones(600, bool)
    weights[5::9] = False
    points[~weights] = np.nan  # masked points must not leak
    params = Params()
    position, axis, count = scores.estimate_fruit_pose(
        jnp.asarray(points, jnp.float32), jnp.asarray(weights), params, "pca"
    )
    ref_position, ref_axis = reference_pca_pose(points[weights])
    assert int(count) == weights.sum()
    np.testing.assert_allclose(np.asarray(position), ref_position, atol=POSITION_TOL)
    np.testing.assert_allclose(np.asarray(axis), ref_axis, atol=AXIS_TOL)
    assert float(axis[2]) > 0  # oriented up
    expected_tilt = min(tilt_deg, 30.0)
    assert np.degrees(np.arccos(float(axis[2]))) == pytest.approx(expected_tilt, abs=2.0)


def test_pca_axis_degenerate_and_static_flag():
    params = Params()
    one = jnp.asarray([[0.0, -0.4, 0.5]] * 5, jnp.float32)  # no spread: +z
    _, axis, _ = scores.estimate_fruit_pose(one, jnp.ones(5, bool), params, "pca")
    np.testing.assert_array_equal(np.asarray(axis), [0.0, 0.0, 1.0])
    _, axis, count = scores.estimate_fruit_pose(one, jnp.zeros(5, bool), params, "pca")
    assert int(count) == 0
    np.testing.assert_array_equal(np.asarray(axis), [0.0, 0.0, 1.0])
    with pytest.raises(ValueError, match="fruit_axis must be one of"):
        StaticConfig(fruit_axis="svd")
    assert StaticConfig().fruit_axis == "extremes"  # the paper's rule stays the default


def test_perceive_uses_the_static_axis_method():
    labels, depth = scene()
    ref = reference_view(labels, depth)
    rows, cols = np.nonzero((labels == AVOCADO) & ref["valid"])
    points = reference_backproject(rows, cols, depth[rows, cols])
    pca_static = dataclasses.replace(STATIC, fruit_axis="pca")
    _, got = perceive(labels, depth, static=pca_static)
    position, axis = reference_pca_pose(points)
    np.testing.assert_allclose(np.asarray(got.fruit_position_new), position, atol=POSITION_TOL)
    np.testing.assert_allclose(np.asarray(got.fruit_axis_new), axis, atol=AXIS_TOL)


def test_fruit_update_ema():
    labels, depth = scene()
    _, got = perceive(labels, depth)
    new = dataclasses.replace(
        got,
        fruit_position_new=jnp.asarray([1.0, 2.0, 3.0]),
        fruit_axis_new=jnp.asarray([1.0, 0.0, 0.0]),
    )
    first = scores.update_fruit(scores.init_fruit_estimate(), new, PARAMS_OFF)
    assert bool(first.valid)  # the first estimate is taken as is
    np.testing.assert_allclose(np.asarray(first.position), [1.0, 2.0, 3.0])
    prev = scores.FruitEstimate(
        position=jnp.zeros(3), axis=jnp.asarray([0.0, 0.0, 1.0]), valid=jnp.asarray(True)
    )
    updated = scores.update_fruit(prev, new, PARAMS_OFF)
    np.testing.assert_allclose(np.asarray(updated.position), [0.7, 1.4, 2.1], atol=1e-6)
    blended = np.array([0.7, 0.0, 0.3]) / np.linalg.norm([0.7, 0.0, 0.3])
    np.testing.assert_allclose(np.asarray(updated.axis), blended, atol=1e-6)
    missing = dataclasses.replace(new, fruit_valid=jnp.asarray(False))
    unchanged = scores.update_fruit(prev, missing, PARAMS_OFF)
    np.testing.assert_array_equal(np.asarray(unchanged.position), np.zeros(3))
    assert not bool(scores.update_fruit(scores.init_fruit_estimate(), missing, PARAMS_OFF).valid)


def test_quick_width_vmap_and_no_recompile():
    static = StaticConfig(image_size=320)
    views = [scene(size=320, centre=(160, 165)), scene(size=320, centre=(150, 170), leaf=False)]
    labels = jnp.asarray(np.stack([v[0] for v in views]), jnp.int32)
    depth = jnp.asarray(np.stack([v[1] for v in views]), jnp.float32)
    keys = jax.random.split(jax.random.key(0), 2)
    batched = jax.jit(
        jax.vmap(
            lambda lab, dep, key, params: run_perceive(lab, dep, POSE, params, key, static),
            in_axes=(0, 0, 0, None),
        )
    )
    _, got = batched(labels, depth, keys, PARAMS_OFF)
    for i, (view_labels, view_depth) in enumerate(views):
        ref = reference_view(view_labels, view_depth, size=320)
        assert abs(float(got.s_occ[i]) - ref["s_occ"]) < S_OCC_TOL
    batched(labels, depth, keys, PARAMS_OFF.replace(occlusion_offset=0.1, noise_on=1.0))
    assert batched._cache_size() == 1


# ----------------------------------------------------------------- detector


_detect = jax.jit(detector.label_detector.detect, static_argnums=2)


def detect(labels, params=PARAMS_OFF, key=0, static=STATIC):
    return _detect(jax.random.key(key), jnp.asarray(labels, jnp.int32), static, params)


@pytest.mark.parametrize("area, expected", [(29, False), (30, True)])
def test_detector_area_floor(area, expected):
    labels = np.zeros((W, W), np.int32)
    labels[100, 100 : 100 + area] = AVOCADO
    labels[200:210, 100 : 100 + area] = PEDUNCLE
    got = detect(labels)
    assert bool(got.fruit_detected) == expected and bool(got.peduncle_detected)
    assert np.asarray(got.fruit_mask).sum() == (area if expected else 0)


def test_detector_area_floor_scales_with_width():
    static = StaticConfig(image_size=320)
    labels = np.zeros((320, 320), np.int32)
    labels[10, 10:18] = AVOCADO  # 8 px >= 30 / 4
    labels[20, 10:17] = PEDUNCLE  # 7 px < 7.5
    got = detect(labels, static=static)
    assert bool(got.fruit_detected) and not bool(got.peduncle_detected)


def test_detector_confidence_floor():
    labels, _ = scene()
    low = detect(labels, PARAMS_OFF.replace(noise_on=1.0, confidence_low=0.5, confidence_high=0.61))
    assert not bool(low.fruit_detected) and not bool(low.peduncle_detected)
    at = detect(labels, PARAMS_OFF.replace(confidence_low=0.62, confidence_high=0.62))
    assert bool(at.fruit_detected)


def test_detector_noise_off_is_exact_and_deterministic():
    labels, _ = scene()
    a, b = detect(labels, key=0), detect(labels, key=1)
    for leaf_a, leaf_b in zip(jax.tree.leaves(a), jax.tree.leaves(b), strict=True):
        np.testing.assert_array_equal(np.asarray(leaf_a), np.asarray(leaf_b))
    np.testing.assert_array_equal(np.asarray(a.fruit_mask), labels == AVOCADO)
    assert float(a.fruit_confidence) == pytest.approx(0.875)


def test_detector_noise_on_varies_with_key_within_one_pixel():
    labels, _ = scene()
    noisy = PARAMS_OFF.replace(noise_on=1.0)
    a, a_again, b = detect(labels, noisy, 0), detect(labels, noisy, 0), detect(labels, noisy, 1)
    np.testing.assert_array_equal(np.asarray(a.fruit_mask), np.asarray(a_again.fruit_mask))
    assert not np.array_equal(np.asarray(a.fruit_mask), np.asarray(b.fruit_mask))
    assert float(a.fruit_confidence) != float(b.fruit_confidence)
    exact = (labels == AVOCADO).astype(np.uint8)
    inner = cv2.erode(exact, np.ones((3, 3), np.uint8)) > 0
    outer = cv2.dilate(exact, np.ones((3, 3), np.uint8)) > 0
    for got in (a, b):
        mask = np.asarray(got.fruit_mask)
        assert np.all(mask[inner]) and not np.any(mask[~outer])
        assert not np.array_equal(mask, exact > 0)
        assert 0.80 <= float(got.fruit_confidence) <= 0.95


def test_pixel_semantics():
    labels, _ = scene()
    got = detect(labels, PARAMS_OFF.replace(confidence_low=0.7, confidence_high=0.9))
    pixel_class, pixel_confidence = detector.pixel_semantics(got, PARAMS_OFF)
    np.testing.assert_array_equal(np.asarray(pixel_class), labels)
    expected = np.select([labels == AVOCADO, labels == PEDUNCLE], [0.8, 0.8], 0.5)
    np.testing.assert_allclose(np.asarray(pixel_confidence), expected, atol=1e-7)
