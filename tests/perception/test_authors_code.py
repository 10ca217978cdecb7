"""The authors' code's choices (docs/planners.md), each behind a static flag that is off
by default: hand-built views and numpy references, so each flag is seen to change
exactly what it names."""

from __future__ import annotations

import dataclasses

import jax
import jax.numpy as jnp
import numpy as np
import pytest
from test_perception import STATIC, W, perceive, reference_view, scene

from gsnbv_jax import config, trial
from gsnbv_jax.planners import catalog, gsnbv
from gsnbv_jax.types import AVOCADO, PEDUNCLE


def test_every_flag_is_off_by_default_and_the_variant_turns_them_on():
    defaults = config.StaticConfig()
    assert set(config.AUTHORS_CODE) <= {f.name for f in dataclasses.fields(defaults)}
    assert not any(getattr(defaults, name) for name in config.AUTHORS_CODE)
    assert all(config.AUTHORS_CODE.values())
    # GS-NBV's three (each its own flag), in its own static group and its "authors" variant.
    own = {"rear_arc_fixed", "discard_low_gain", "stop_on_empty_queue"}
    assert own <= {f.name for f in dataclasses.fields(gsnbv.GsnbvStatic)}
    assert not any(getattr(gsnbv.GsnbvStatic(), name) for name in own)
    authors = catalog.variants()["authors"]
    assert {f"gsnbv.{name}" for name in own} <= set(authors)
    assert set(config.AUTHORS_CODE) <= set(authors) and all(authors.values())
    # A study under the variant sets them in GS-NBV's group.
    static = catalog.preset("quick", "gsnbv", **authors).static
    assert all(getattr(gsnbv.own(static), name) for name in own)


def test_dfmin_over_the_contour_only():
    labels, depth = scene(leaf=False)
    # The fruit's nearest point is inside its silhouette (a bulge), so over the contour
    # C only d_fmin is the depth of the silhouette's edge: deeper.
    ref = reference_view(labels, depth)
    _, paper = perceive(labels, depth)
    _, code = perceive(labels, depth, static=dataclasses.replace(STATIC, dfmin_contour_only=True))
    assert float(paper.d_fmin) == pytest.approx(ref["d_fmin"], abs=1e-6)
    contour = np.asarray(code.contour)
    with np.errstate(invalid="ignore"):
        valid = np.isfinite(depth) & (depth >= 0.03) & (depth <= 0.72)
    assert float(code.d_fmin) == pytest.approx(depth[contour & valid].min(), abs=1e-6)
    assert float(code.d_fmin) > float(paper.d_fmin) + 0.01


@pytest.mark.parametrize("row_gap, paper_expected, code_expected", [(7, 0.0, 1.0), (9, 0.0, 0.0)])
def test_proximity_rows_only(row_gap, paper_expected, code_expected):
    """A peduncle far to the side of the fruit (40 px of columns away) but `row_gap` rows
    above its top: the paper's 5 px Chebyshev rule rejects it, the code's 8 px rows-only
    rule accepts it within 8 rows."""
    labels = np.zeros((W, W), np.int32)
    depth = np.full((W, W), 0.6)
    labels[300:340, 300:340] = AVOCADO
    depth[300:340, 300:340] = 0.4
    top = 300 - row_gap
    labels[top - 30 : top + 1, 380:383] = PEDUNCLE
    _, paper = perceive(labels, depth)
    _, code = perceive(labels, depth, static=dataclasses.replace(STATIC, proximity_rows_only=True))
    assert float(paper.s_dis) == paper_expected
    assert float(code.s_dis) == code_expected


def test_gnbv_counts_an_undiscovered_view_as_pickable():
    labels, depth = scene()
    no_fruit = np.where(labels == AVOCADO, 0, labels)
    _, paper = perceive(no_fruit, depth)
    flagged = dataclasses.replace(STATIC, undiscovered_pickable=True)
    _, code = perceive(no_fruit, depth, static=flagged)
    assert float(code.s_dis) == 0.0 and float(code.s_occ) == 1.0
    assert not bool(paper.pickable) and bool(code.pickable)
    # A discovered but occluded view is not rewritten.
    _, seen = perceive(labels, depth, static=flagged)
    assert float(seen.s_dis) == 1.0 and bool(seen.pickable) == bool(float(seen.s_pick) > 0.9)


def test_rear_arc_hard_coded_in_world_azimuth():
    """Paper: 90 deg centred on the direction from the arm base; the code: [225, 315] deg
    world azimuth whatever the base's direction (numpy reference over 360 azimuths)."""
    params = catalog.default_params()
    theta = jnp.arange(360, dtype=jnp.float32) * (jnp.pi / 180)
    deg = np.arange(360)
    axis = jnp.asarray([0.0, 0.0, 1.0])
    base_pos = jnp.zeros(3)
    for fruit, rear_deg in (([0.0, -0.4, 0.5], 270.0), ([0.4, 0.0, 0.5], 0.0)):
        fruit = jnp.asarray(fruit)
        paper, _, _ = gsnbv.rear_arc(STATIC, params, fruit, axis, base_pos, theta)
        fixed = catalog.replace_static(STATIC, {"gsnbv.rear_arc_fixed": True})
        code, centre, half = gsnbv.rear_arc(fixed, params, fruit, axis, base_pos, theta)
        off = np.abs((deg - rear_deg + 180) % 360 - 180)
        # Exactly on an arc's end, float rounding decides: compare everywhere else.
        clear = (np.abs(off - 45) > 0.5) & (deg != 225) & (deg != 315)
        assert np.array_equal(np.asarray(paper)[clear], (off < 45)[clear])
        assert np.array_equal(np.asarray(code)[clear], ((deg > 225) & (deg < 315))[clear])
        assert float(np.degrees(centre)) == pytest.approx(270.0) and float(half) == pytest.approx(
            np.pi / 4
        )


@pytest.mark.slow  # CI time: 93 s cold
def test_roi_at_truth_and_fruit_frozen_once_discovered(paper_scenes):
    cfg = catalog.preset("quick", max_iterations=2)
    loaded = paper_scenes[1]
    flags = {"roi_at_truth": True, "freeze_fruit_on_discovery": True}
    results = {}
    for name, static in (("paper", cfg.static), ("code", dataclasses.replace(cfg.static, **flags))):
        ctx = trial.make_context(static, loaded.scene)
        run = jax.jit(lambda k, s, p, ctx=ctx: trial.run_trial(k, ctx, s, p))
        reset = jax.jit(lambda k, s, p, ctx=ctx: trial.reset(k, ctx, s, p))
        results[name] = (
            reset(jax.random.key(0), loaded.scene, cfg.params),
            run(jax.random.key(0), loaded.scene, cfg.params)[1],
        )
    paper_state, _ = results["paper"]
    code_state, code_log = results["code"]
    truth = np.asarray(loaded.scene.fruit_position)
    assert np.allclose(np.asarray(code_state.voxel_map.roi_center), truth)
    assert np.allclose(np.asarray(code_state.voxel_map.roi_size), [0.06, 0.06, 0.09])
    assert not np.allclose(np.asarray(paper_state.voxel_map.roi_center), truth, atol=1e-3)
    # Frozen after the first view that discovered the fruit: every later estimate equals it.
    taken = np.flatnonzero(np.asarray(code_log.taken))
    s_dis = np.asarray(code_log.s_dis)[taken]
    assert s_dis[0] == 1.0 and len(taken) >= 2
    positions = np.asarray(code_log.fruit_position)[taken]
    assert np.array_equal(positions[1:], np.broadcast_to(positions[0], positions[1:].shape))
