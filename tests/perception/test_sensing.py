"""The sensing models (docs/scores.md "Sensing models") against numpy references.

Small hand-built images: the stereo sensor's noise, range limits, dropout and
discontinuity band; the realistic detector's recall curve, confidence gate and false
positives; the ideal models bit for bit as before; noise off deterministic; sensing
knobs swept without a recompile.
"""

from __future__ import annotations

import dataclasses
import logging

import jax
import jax.numpy as jnp
import numpy as np
import pytest

from gsnbv_jax import trial
from gsnbv_jax.perception import components, detector, realistic, scores
from gsnbv_jax.perception import sense as sense_mod
from gsnbv_jax.planners import catalog
from gsnbv_jax.sim import render, sensor
from gsnbv_jax.study import spec as sweep_spec

SIZE = 64  # px of the hand-built images (the kernels take any shape)
STATIC = catalog.preset("quick").static  # 320 px: lengths at 640 px scale by 1/2
REALISTIC = dataclasses.replace(STATIC, sensor="realistic", detector="realistic")
PARAMS = catalog.preset("quick").params
# Every random effect but the one under test off.
QUIET = PARAMS.replace(
    stereo_subpixel=0.0,
    depth_dropout=0.0,
    edge_dropout=0.0,
    edge_flying=0.0,
    stereo_min_range=0.0,
)
# Binomial and sampling errors are checked at 4.5 standard errors: a false alarm
# about once in 150 000 checks.
Z_TOLERANCE = 4.5

_stereo = jax.jit(sensor.stereo_depth, static_argnums=2)


def _plane(z: float) -> jax.Array:
    return jnp.full((SIZE, SIZE), z, jnp.float32)


def _stereo_many(depth, params, keys: int):
    return np.asarray(
        jax.vmap(lambda k: _stereo(k, depth, STATIC, params))(
            jax.random.split(jax.random.key(7), keys)
        )
    )


# ----------------------------------------------------------------- depth sensor


@pytest.mark.parametrize("z", [0.2, 0.4, 0.65])
def test_stereo_sigma_grows_with_depth_squared(z):
    params = QUIET.replace(stereo_subpixel=0.08)
    got = _stereo_many(_plane(z), params, 8) - z
    n = got.size
    expected = z * z * 0.08 / (float(PARAMS.focal_640) * 0.050)  # numpy reference
    assert abs(got.std() - expected) < Z_TOLERANCE * expected / np.sqrt(2 * n)
    assert abs(got.mean()) < Z_TOLERANCE * expected / np.sqrt(n)
    np.testing.assert_allclose(float(sensor.stereo_sigma(jnp.float32(z), params)), expected, 1e-6)


def _no_data(depth) -> np.ndarray:
    """Pixels the stereo matcher gave no depth for (0 on a D4xx, SPEC §3)."""
    return np.asarray(depth) == sensor.INVALID_DEPTH


def test_min_range_gives_no_data_and_far_no_return():
    params = PARAMS.replace(depth_dropout=0.0)
    assert _no_data(_stereo_many(_plane(0.08), params, 2)).all()  # below 0.11 m
    assert np.isinf(_stereo_many(_plane(0.75), params, 2)).all()  # beyond far = 0.72
    assert np.isinf(_stereo_many(_plane(jnp.inf), params, 2)).all()
    near = _stereo_many(_plane(0.3), params, 2)
    assert np.isfinite(near).all() and not _no_data(near).any()
    off = params.replace(noise_on=0.0)
    assert _no_data(_stereo_many(_plane(0.1), off, 1)).all()


def test_dropout_share_matches_its_knob():
    p = 0.1
    got = _no_data(_stereo_many(_plane(0.3), QUIET.replace(depth_dropout=p), 4))
    assert abs(got.mean() - p) < Z_TOLERANCE * np.sqrt(p * (1 - p) / got.size)


def _step_image() -> jax.Array:
    """Columns < 32 at 0.3 m, the rest at 0.5 m: one vertical depth jump."""
    cols = jnp.arange(SIZE)[None, :]
    return jnp.broadcast_to(jnp.where(cols < SIZE // 2, 0.3, 0.5), (SIZE, SIZE)).astype(jnp.float32)


def test_band_only_touches_pixels_near_the_jump():
    depth = _step_image()
    # k = 4 px at 640 = 2 px at 320: the band is columns 30..33.
    params = QUIET.replace(edge_band_px_640=4.0, edge_dropout=0.5, edge_flying=0.5)
    got = _stereo_many(depth, params, 4)
    changed = got != np.asarray(depth)[None]
    band_cols = np.zeros(SIZE, bool)
    band_cols[SIZE // 2 - 2 : SIZE // 2 + 2] = True
    assert not changed[:, :, ~band_cols].any()
    assert changed[:, :, band_cols].all()  # no share keeps its depth here
    band = got[:, :, band_cols]
    flying = band[~_no_data(band)]
    assert flying.size and flying.min() >= 0.3 and flying.max() <= 0.5
    dropped = _no_data(band).mean()
    assert abs(dropped - 0.5) < Z_TOLERANCE * np.sqrt(0.25 / got[:, :, band_cols].size)
    # A jump below the threshold is no edge.
    small = QUIET.replace(edge_band_px_640=4.0, edge_dropout=1.0, edge_jump=0.3)
    assert (_stereo_many(depth, small, 1) == np.asarray(depth)).all()


def test_band_radius_follows_the_knob():
    depth = _step_image()
    for k640, half in ((2.0, 1), (6.0, 3)):
        params = QUIET.replace(edge_band_px_640=k640, edge_dropout=1.0)
        got = _no_data(_stereo_many(depth, params, 1)[0])
        cols = np.flatnonzero(got.all(axis=0))
        assert list(cols) == list(range(SIZE // 2 - half, SIZE // 2 + half)), k640


def test_noise_off_sensor_is_deterministic():
    params = PARAMS.replace(noise_on=0.0)
    depth = _step_image()
    a = np.asarray(_stereo(jax.random.key(0), depth, STATIC, params))
    b = np.asarray(_stereo(jax.random.key(1), depth, STATIC, params))
    np.testing.assert_array_equal(a, b)
    # The likeliest band outcome at the defaults (drop 0.5, fly 0.25, keep 0.25): drop.
    assert _no_data(a[:, SIZE // 2 - 1 : SIZE // 2 + 1]).all()
    np.testing.assert_array_equal(a[:, :28], np.float32(0.3))


def test_ideal_sensor_and_label_detector_are_unchanged(paper_scenes):
    scene = paper_scenes[1].scene
    pose = scene.initial_pose
    key = jax.random.key(3)
    ideal = components.DETECTORS.resolve("ideal")
    assert ideal.detect is components.DETECTORS.resolve("labels").detect
    assert components.SENSORS.resolve("ideal").measure is sensor.ideal_depth
    assert STATIC.sensor == "ideal" and STATIC.detector == "ideal"
    depth, dets, seen = jax.jit(sense_mod.sense, static_argnums=(1, 2))(
        key, STATIC, ideal, scene, pose, PARAMS
    )

    def before(key, scene, pose, params):  # sense as it was
        k_depth, k_detect = jax.random.split(key)
        depth, labels = render.render(scene, pose, STATIC, params)
        depth = render.add_depth_noise(k_depth, depth, params)
        dets = detector.detect_from_labels(k_detect, labels, STATIC, params)
        return depth, dets, scores.perceive(dets, depth, pose, STATIC, params)

    # The same computation on the same (traced) arguments: equal bit for bit.
    want = jax.jit(before)(key, scene, pose, PARAMS)
    got = (depth, dets, seen)
    for a, b in zip(jax.tree.leaves(got), jax.tree.leaves(want), strict=True):
        np.testing.assert_array_equal(np.asarray(a), np.asarray(b))


# ----------------------------------------------------------------- realistic detector


def _square_masks(visible_rows: int):
    """A 20 x 20 unoccluded square whose first ``visible_rows`` rows are visible."""
    rows = jnp.arange(SIZE)[:, None]
    cols = jnp.arange(SIZE)[None, :]
    square = (rows >= 10) & (rows < 30) & (cols >= 10) & (cols < 30)
    return square & (rows < 10 + visible_rows), square


# The class under test alone: no floors, no mask noise, no false positives.
BARE = PARAMS.replace(
    detect_min_confidence=0.0,
    detect_min_area_px_640=0.0,
    mask_bias_px_640=0.0,
    mask_jitter_px_640=0.0,
    false_positive_rate_fruit=0.0,
)
RATES = (PARAMS.recall_v50_fruit, PARAMS.recall_width_fruit, jnp.float32(0.0), jnp.float32(10.0))


def _detect_many(mask, clear, leaves, params, rates, keys: int):
    def one(key):
        return realistic.detect_class(key, mask, clear, leaves, rates, STATIC, params)

    return jax.jit(jax.vmap(one))(jax.random.split(jax.random.key(11), keys))


@pytest.mark.parametrize("visible_rows", [2, 4, 5, 6, 8, 12])
def test_recall_follows_the_logistic(visible_rows):
    mask, clear = _square_masks(visible_rows)
    v = visible_rows / 20
    keys = 3000
    _, _, detected = _detect_many(mask, clear, jnp.zeros_like(mask), BARE, RATES, keys)
    rate = float(np.mean(np.asarray(detected)))
    want = 1 / (1 + np.exp(-(v - 0.25) / 0.08))  # numpy reference at the defaults
    assert abs(rate - want) < Z_TOLERANCE * np.sqrt(max(want * (1 - want), 1e-4) / keys) + 1e-3


def test_confidence_falls_under_the_gate_at_low_visibility():
    found = (jnp.float32(0.0), jnp.float32(0.08), jnp.float32(0.0), RATES[3])  # v50 = 0
    for rows, want_detected in ((1, False), (10, True)):  # v = 0.05 and 0.5
        mask, clear = _square_masks(rows)
        v = rows / 20
        mean = 0.95 / (1 + np.exp(-(v - 0.10) / 0.10))
        assert (mean < 0.62) == (not want_detected)
        off = PARAMS.replace(noise_on=0.0, detect_min_area_px_640=0.0)
        _, conf, detected = _detect_many(mask, clear, jnp.zeros_like(mask), off, found, 1)
        assert bool(detected[0]) == want_detected
        # Noise on: the gate fires in most views at v = 0.05, in almost none at 0.5.
        on = PARAMS.replace(detect_min_area_px_640=0.0, false_positive_rate_fruit=0.0)
        _, _, detected = _detect_many(mask, clear, jnp.zeros_like(mask), on, found, 400)
        share = float(np.mean(np.asarray(detected)))
        assert share < 0.1 if not want_detected else share > 0.95


def test_false_positives_appear_at_their_rate_on_leaves_only():
    rate = 0.2
    empty = jnp.zeros((SIZE, SIZE), bool)
    leaves = jnp.zeros((SIZE, SIZE), bool).at[:, 40:].set(True)
    params = PARAMS.replace(confidence_sigma=0.0, detect_min_area_px_640=0.0)
    rates = (RATES[0], RATES[1], jnp.float32(rate), jnp.float32(10.0))
    keys = 3000
    masks, conf, detected = _detect_many(empty, empty, leaves, params, rates, keys)
    share = float(np.mean(np.asarray(detected)))
    assert abs(share - rate) < Z_TOLERANCE * np.sqrt(rate * (1 - rate) / keys)
    masks = np.asarray(masks)
    assert not masks[:, :, :40].any()  # on leaves only
    hit = np.asarray(detected)
    np.testing.assert_allclose(np.asarray(conf)[hit], 0.7, atol=1e-6)
    sizes = masks[hit].sum(axis=(1, 2))
    assert sizes.max() <= np.pi * 5**2 + 4 * 5 + 1  # a disc of radius 10 * 320/640 px
    # No leaf, no false positive.
    _, _, none = _detect_many(empty, empty, empty, params, rates, 200)
    assert not np.asarray(none).any()


def test_noise_off_detector_is_deterministic():
    mask, clear = _square_masks(6)  # v = 0.3 > v50: found
    leaves = ~clear
    off = PARAMS.replace(noise_on=0.0)
    got = _detect_many(mask, clear, leaves, off, RATES[:2] + (jnp.float32(0.9), RATES[3]), 5)
    for leaf in got:
        leaf = np.asarray(leaf)
        assert (leaf == leaf[:1]).all()
    assert bool(got[2][0])
    np.testing.assert_array_equal(np.asarray(got[0][0]), np.asarray(mask))  # no FP, no bias


def test_realistic_sense_on_the_paper_scene(paper_scenes):
    scene = paper_scenes[1].scene
    ctx_detector = components.DETECTORS.resolve("realistic")
    assert ctx_detector.needs_unoccluded
    sense = jax.jit(sense_mod.sense, static_argnums=(1, 2))
    depth, dets, seen = sense(
        jax.random.key(0), REALISTIC, ctx_detector, scene, scene.initial_pose, PARAMS
    )
    assert depth.shape == (320, 320) and dets.fruit_mask.shape == (320, 320)
    with pytest.raises(ValueError, match="silhouette_geoms"):
        trial.make_context(dataclasses.replace(REALISTIC, silhouette_geoms=2), scene)
    with pytest.raises(ValueError, match="detector must be one of"):
        catalog.preset("quick", detector="yolo")


# ----------------------------------------------------------------- sweeps


class _Compiles(logging.Handler):
    def __init__(self):
        super().__init__()
        self.count = 0

    def emit(self, record):
        if record.getMessage().startswith("Compiling jit(swept_sense)"):
            self.count += 1


def test_sensing_knobs_sweep_without_recompiling(paper_scenes):
    scene = paper_scenes[1].scene
    det = components.DETECTORS.resolve("realistic")

    @jax.jit
    def swept_sense(params):
        def one(p):
            _, dets, seen = sense_mod.sense(
                jax.random.key(0), REALISTIC, det, scene, scene.initial_pose, p
            )
            return seen.s_dis, dets.fruit_confidence

        return jax.vmap(one)(params)

    def batch(values):
        points = [
            PARAMS.replace(stereo_subpixel=s, edge_band_px_640=k, recall_v50_fruit=v)
            for s, k, v in values
        ]
        return jax.tree.map(lambda *xs: jnp.stack(xs), *points)

    handler = _Compiles()
    logger = logging.getLogger("jax")
    logger.addHandler(handler)
    try:
        with jax.log_compiles():
            swept_sense(batch([(0.08, 2.0, 0.25), (0.2, 6.0, 0.5)]))
            swept_sense(batch([(0.05, 0.0, 0.1), (0.3, 10.0, 0.9)]))
    finally:
        logger.removeHandler(handler)
    assert handler.count == 1


def test_sweep_files_and_studies_set_the_sensing_model():
    text = (
        "[static]\nsensor = 'realistic'\ndetector = 'realistic'\n"
        "[params]\nstereo_subpixel = { values = [0.05, 0.1] }\n"
    )
    spec = sweep_spec.parse(text, "t")
    assert spec.static_for(spec.points[0]).sensor == "realistic"
    with pytest.raises(sweep_spec.SweepFileError, match="sensor"):
        sweep_spec.parse(text.replace("sensor = 'realistic'", "sensor = 'lidar'"), "t")
    scenes = sweep_spec.SceneSpec(groups=(1,))
    ideal, ideal_text = sweep_spec.study_spec(("gsnbv",), scenes, 1, "quick")
    real, real_text = sweep_spec.study_spec(("gsnbv",), scenes, 1, "quick", sensor="realistic")
    assert ideal.text_hash != real.text_hash and '"sensor"' not in ideal_text
    static = real.static_for(real.points[0])
    assert (static.sensor, static.detector) == ("realistic", "realistic")
    assert components.sensing_names() == ("ideal", "realistic")
