"""viz.notebook, viz.topdown, viz.style: overlays, mask composites, candidate poses, excluded
arcs, the top-down map, curves, and the one rear-arc test the planner and figures share."""

from __future__ import annotations

import types

import matplotlib

matplotlib.use("Agg")

import jax.numpy as jnp  # noqa: E402
import matplotlib.pyplot as plt  # noqa: E402
import numpy as np  # noqa: E402
import pytest  # noqa: E402

from gsnbv_jax import geometry, trial
from gsnbv_jax.perception import scores  # noqa: E402
from gsnbv_jax.planners import base, catalog  # noqa: E402
from gsnbv_jax.viz import notebook as notebook_plots
from gsnbv_jax.viz import topdown

ANGLE_TOL_DEG = 1.0  # azimuth sampling of excluded_azimuths: 720 points = 0.5 deg apart


def _seen(h=8, w=8):
    contour = np.zeros((h, w), bool)
    ring = np.zeros((h, w), bool)
    contour[3, 3:5] = True
    ring[1, 1:7] = True
    return types.SimpleNamespace(contour=contour, ring=ring, mask_open=contour.copy())


def test_overlay_paints_contour_and_ring_and_keeps_the_input():
    rgb = np.full((8, 8, 3), 7, np.uint8)
    out = notebook_plots.overlay_contour_ring(rgb, _seen())
    assert (out[3, 3] == notebook_plots.CONTOUR_RGB).all()
    assert (out[1, 6] == notebook_plots.RING_RGB).all()
    assert (out[6, 6] == 7).all() and (rgb == 7).all()
    with pytest.raises(ValueError, match="differ in size"):
        notebook_plots.overlay_contour_ring(np.zeros((4, 4, 3), np.uint8), _seen())


def test_mask_image_layers_and_box():
    seen = _seen(40, 50)
    fruit = np.zeros((40, 50), bool)
    fruit[20:25, 30:34] = True
    peduncle = np.zeros((40, 50), bool)
    peduncle[10:20, 31] = True
    dets = types.SimpleNamespace(
        fruit_mask=fruit, fruit_detected=True, peduncle_mask=peduncle, peduncle_detected=False
    )
    img = notebook_plots.mask_image(dets, seen)
    assert (img[22, 32] == notebook_plots.MASK_RGB["fruit"]).all()
    assert (img[15, 31] == 0).all()  # an undetected class is not drawn
    assert (img[1, 3] == notebook_plots.MASK_RGB["ring"]).all()  # the ring paints last
    rows, cols = notebook_plots.mask_box(dets, seen, margin=2)
    # Union of fruit (rows 20-24, cols 30-33) and ring (row 1, cols 1-6), 2 px margin, clipped.
    assert (rows.start, rows.stop, cols.start, cols.stop) == (0, 27, 0, 36)
    empty = types.SimpleNamespace(
        fruit_mask=fruit, fruit_detected=False, peduncle_mask=peduncle, peduncle_detected=False
    )
    blank = types.SimpleNamespace(contour=np.zeros((40, 50), bool), ring=np.zeros((40, 50), bool))
    assert notebook_plots.mask_box(empty, blank) == (slice(None), slice(None))


def test_poses_around_sit_on_circles_and_look_at_the_centre():
    center = np.array([0.01, -0.36, 0.56])
    axis = np.array([0.2, 0.0, 1.0]) / np.hypot(0.2, 1.0)
    radii, azimuths = [0.1, 0.2, 0.3], [0, 90, 180, 270]
    poses, shape = notebook_plots.poses_around(center, axis, radii, azimuths)
    assert shape == (3, 4) and poses.position.shape == (12, 3)
    offset = np.asarray(poses.position) - center
    dist = np.linalg.norm(offset, axis=1).reshape(shape)
    np.testing.assert_allclose(dist, np.repeat(np.array(radii)[:, None], 4, axis=1), atol=1e-6)
    np.testing.assert_allclose(offset @ axis, 0.0, atol=1e-6)  # in the plane normal to axis
    forward = np.asarray(poses.rotation)[:, :, 2]  # the camera's optical axis (+z)
    np.testing.assert_allclose(
        forward, -offset / np.linalg.norm(offset, axis=1)[:, None], atol=1e-5
    )
    theta = np.degrees(
        np.asarray(
            geometry.ring_azimuth(jnp.asarray(center), jnp.asarray(axis), poses.position[:4])
        )
    )
    np.testing.assert_allclose(theta, azimuths, atol=1e-3)


def _obstacles(pairs):
    pairs = np.asarray(pairs, np.float32)
    return scores.ObstacleBuffer(
        pairs=jnp.asarray(pairs),
        valid=jnp.ones(len(pairs), bool),
        count=jnp.asarray(len(pairs), jnp.int32),
    )


def _ring_point(center, deg, r=0.2):
    theta = np.deg2rad(deg)
    return center + r * np.array([np.cos(theta), np.sin(theta), 0.0])


def test_excluded_azimuths_rear_arc_and_minor_obstacle_arcs():
    params = catalog.preset("quick").params
    center = np.array([0.0, -0.4, 0.5])
    axis = np.array([0.0, 0.0, 1.0])
    # Arm base straight toward +y of the fruit: the rear arc is centred on 270 deg.
    pair_a = [_ring_point(center, 80), _ring_point(center, 100)]
    pair_b = [_ring_point(center, 350), _ring_point(center, 10)]  # the minor arc wraps 0
    deg, rear, blocked = topdown.excluded_azimuths(
        center,
        axis,
        np.array([0.0, 0.0, 0.5]),
        params.gsnbv.rear_arc_deg,
        _obstacles([pair_a, pair_b]),
        obstacle_arcs=catalog.obstacle_arcs_of("gsnbv"),
    )
    rear_deg = deg[rear]
    assert abs(rear_deg.min() - 225) <= ANGLE_TOL_DEG and abs(rear_deg.max() - 315) <= ANGLE_TOL_DEG
    wrapped = (deg[blocked] + 180) % 360 - 180
    in_a = wrapped[(wrapped > 45) & (wrapped < 135)]
    in_b = wrapped[np.abs(wrapped) < 45]
    assert abs(in_a.min() - 80) <= ANGLE_TOL_DEG and abs(in_a.max() - 100) <= ANGLE_TOL_DEG
    assert abs(in_b.min() + 10) <= ANGLE_TOL_DEG and abs(in_b.max() - 10) <= ANGLE_TOL_DEG
    assert len(wrapped) == len(in_a) + len(in_b)  # nothing else: the major arcs stay usable
    _, _, none = topdown.excluded_azimuths(
        center, axis, np.zeros(3), params.gsnbv.rear_arc_deg, None
    )
    assert not none.any()


def test_rear_arc_is_the_planners_own_test():
    # GS-NBV's ring filter and the figures share base.in_rear_arc: a point 44 deg from
    # the arc's centre is in a 90 deg arc, one 46 deg away is not, across the wrap.
    centre = jnp.deg2rad(350.0)
    theta = jnp.deg2rad(jnp.array([350.0, 34.0, 36.0, 306.0, 304.0]))
    inside = np.asarray(base.in_rear_arc(theta, centre, jnp.float32(90.0)))
    assert inside.tolist() == [True, True, False, True, False]


def _fake_log(views=3, capacity=4):
    status = np.full((views, capacity), base.CAND_EMPTY, np.int32)
    status[1] = [base.CAND_QUEUED, base.CAND_CHOSEN, base.CAND_SIMILAR, base.CAND_EMPTY]
    status[2] = [base.CAND_LOW_GAIN, base.CAND_UNREACHABLE, base.CAND_CHOSEN, base.CAND_QUEUED]
    positions = np.random.default_rng(0).uniform(-0.2, 0.2, (views, capacity, 3))
    info = base.PlanInfo(
        positions=positions,
        gains=np.arange(views * capacity, dtype=float).reshape(views, capacity),
        utilities=np.ones((views, capacity)),
        status=status,
    )
    z = np.zeros
    fruit = np.tile([0.01, -0.36, 0.56], (views, 1))
    axes = np.tile([0.0, 0.0, 1.0], (views, 1))
    return trial.ViewLog(
        taken=np.array([True, True, False]),
        position=positions[:, 0],
        quat=z((views, 4)),
        s_dis=z(views),
        s_occ=z(views),
        unoccluded=z(views),
        s_pick=z(views),
        fruit_position=fruit,
        fruit_axis=axes,
        moved=z(views, bool),
        true_s_pick=z(views),
        q=z((views, 6)),
        candidates=info,
    )


def test_top_down_draws_taken_plans_by_status(paper_scenes):
    log = _fake_log()
    params = catalog.preset("quick").params
    fig, ax = plt.subplots()
    try:
        drawn = topdown.top_down(
            ax,
            paper_scenes[2].scene,
            log,
            params.gsnbv.ring_radius,
            params.gsnbv.rear_arc_deg,
            planner="gsnbv",
        )
        labels = set(ax.get_legend_handles_labels()[1])
    finally:
        plt.close(fig)
    # Only view 1 was taken after the initial one: plan 2's candidates are not drawn.
    assert drawn["status_counts"] == {"queued": 1, "chosen": 1, "dropped: similar": 1}
    assert drawn["views"] == [0, 1]
    assert {"true ring", "excluded: rear arc", "camera path", "obstacle (board)"} <= labels
    assert "excluded: obstacle arc" not in labels  # no obstacle buffer given
    assert len(drawn["excluded_deg"]["rear"]) == pytest.approx(720 * 90 / 360, abs=2)
    fig, ax = plt.subplots()
    try:
        drawn = topdown.top_down(
            ax,
            paper_scenes[1].scene,
            log,
            params.gsnbv.ring_radius,
            params.gsnbv.rear_arc_deg,
            plans=[2],
        )
        labels = set(ax.get_legend_handles_labels()[1])
    finally:
        plt.close(fig)
    assert sum(drawn["status_counts"].values()) == 4
    assert "excluded: rear arc" not in labels and "obstacle (board)" not in labels


def test_candidate_rows_skip_empty_slots():
    rows = notebook_plots.candidate_rows(_fake_log())
    assert [(r["plan"], r["status"]) for r in rows] == [
        (1, "queued"),
        (1, "chosen"),
        (1, "similar"),
    ]
    rows = notebook_plots.candidate_rows(_fake_log(), views=[2])
    assert [r["candidate"] for r in rows] == [0, 1, 2, 3] and rows[0]["gain"] == 8.0


def test_success_curve_sorts_filters_and_offsets():
    rows = [
        {
            "planner": "gsnbv",
            "scene": "all",
            "r": "0.3",
            "success_rate": 0.5,
            "success_lo": 0.2,
            "success_hi": 0.8,
        },
        {
            "planner": "gsnbv",
            "scene": "all",
            "r": "0.1",
            "success_rate": 1.0,
            "success_lo": 0.7,
            "success_hi": 1.0,
        },
        {
            "planner": "gsnbv",
            "scene": "paper_group1",
            "r": "0.2",
            "success_rate": 0.0,
            "success_lo": 0.0,
            "success_hi": 0.3,
        },
        {
            "planner": "gnbv",
            "scene": "all",
            "r": "0.2",
            "success_rate": 0.25,
            "success_lo": 0.1,
            "success_hi": 0.6,
        },
        {
            "planner": "gnbv",
            "scene": "all",
            "r": "0.5 0.5",
            "success_rate": 0.25,
            "success_lo": 0.1,
            "success_hi": 0.6,
        },  # a vector value: not on a numeric axis
    ]
    fig, ax = plt.subplots()
    try:
        out = notebook_plots.success_curve(ax, rows, "r", offset=0.01)
        lines = ax.get_lines()
    finally:
        plt.close(fig)
    np.testing.assert_allclose(out["gsnbv"][0], [0.1, 0.3])
    np.testing.assert_allclose(out["gsnbv"][1], [1.0, 0.5])
    np.testing.assert_allclose(out["gnbv"][0], [0.2])
    xs = sorted(float(x) for line in lines for x in line.get_xdata())
    assert 0.11 in [round(x, 6) for x in xs]  # drawn shifted by the offset


def test_shared_legend_lists_each_label_once():
    fig, axes = plt.subplots(1, 2)
    try:
        axes[0].plot([0, 1], label="a")
        axes[1].plot([0, 1], label="a")
        axes[1].plot([1, 0], label="b")
        legend = notebook_plots.shared_legend(fig, axes)
        assert [t.get_text() for t in legend.get_texts()] == ["a", "b"]
    finally:
        plt.close(fig)
