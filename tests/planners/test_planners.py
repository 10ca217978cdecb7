"""Interface tests over every registered planner, plus each planner's own guarantees."""

from __future__ import annotations

import jax
import jax.numpy as jnp
import numpy as np
import pytest

from gsnbv_jax import config, trial
from gsnbv_jax.planners import base, catalog, gnbv, gsnbv, scnbvp

# Small shapes keep compiles short; the planners' logic does not depend on them.
TEST_STATIC = {"ik_iterations": 30, "ik_restarts": 4, "scnbvp.pool": 16, "gnbv.ray_stride": 4}


@pytest.fixture(scope="module", params=catalog.planner_names())
def planner_setup(request, paper_scenes):
    name = request.param
    cfg = catalog.preset("quick", planner=name, **TEST_STATIC)
    loaded = paper_scenes[1]
    ctx = trial.make_context(cfg.static, loaded.scene)
    state = jax.jit(lambda k, s, p: trial.reset(k, ctx, s, p))(
        jax.random.key(0), loaded.scene, cfg.params
    )
    obs = trial.observation(state, loaded.scene)
    plan = jax.jit(ctx.planner.plan)
    return name, cfg, ctx, state, obs, plan


def _perturbed(params: config.Params) -> config.Params:
    """Every traced leaf moved a little, staying inside its allowed range."""
    changes = {}
    for name, field, leaf in config.knobs(params):
        lo, hi = field.metadata["range"]
        changes[name] = np.clip(np.asarray(leaf, np.float64) * 1.01 + 1e-4, lo, hi)
    changes["near"] = 0.031
    return params.replace_dotted(changes)


def test_plan_outputs_are_finite_and_shaped(planner_setup):
    name, cfg, ctx, state, obs, plan = planner_setup
    result, new_state = plan(
        jax.random.key(1), state.planner_state, obs, state.voxel_map, cfg.params
    )
    cap = ctx.planner.candidate_capacity
    assert result.info.positions.shape == (cap, 3)
    assert result.info.status.shape == (cap,)
    assert result.q.shape == (6,)
    assert result.pose.rotation.shape == (3, 3)
    for leaf in jax.tree.leaves((result, new_state)):
        if jnp.issubdtype(leaf.dtype, jnp.floating):
            assert np.all(np.isfinite(np.asarray(leaf))), name
    rot = np.asarray(result.pose.rotation)
    np.testing.assert_allclose(rot @ rot.T, np.eye(3), atol=1e-4)


def test_plan_is_deterministic_per_key(planner_setup):
    _, cfg, _, state, obs, plan = planner_setup
    a = plan(jax.random.key(3), state.planner_state, obs, state.voxel_map, cfg.params)
    b = plan(jax.random.key(3), state.planner_state, obs, state.voxel_map, cfg.params)
    for x, y in zip(jax.tree.leaves(a), jax.tree.leaves(b), strict=True):
        assert np.array_equal(np.asarray(x), np.asarray(y))


def test_new_traced_values_do_not_recompile(planner_setup):
    _, cfg, _, state, obs, plan = planner_setup
    plan(jax.random.key(1), state.planner_state, obs, state.voxel_map, cfg.params)
    before = plan._cache_size()
    out = plan(jax.random.key(2), state.planner_state, obs, state.voxel_map, _perturbed(cfg.params))
    jax.block_until_ready(out)
    assert plan._cache_size() == before


def test_registry_holds_the_three_planners():
    assert {"gnbv", "gsnbv", "scnbvp"} <= set(catalog.planner_names())
    with pytest.raises(ValueError, match="planner must be one of gnbv, gsnbv, scnbvp"):
        catalog.preset("quick", planner="no_such_planner")
    with pytest.raises(ValueError, match="planner must be one of"):
        catalog.make_planner(base.PlanContext(config.StaticConfig(planner="nope"), None, None))


def test_each_planner_owns_its_params_group():
    params = catalog.default_params()
    assert {"gnbv", "gsnbv", "scnbvp"} <= set(params.groups)
    assert isinstance(params.gsnbv, gsnbv.GsnbvParams)
    assert float(params.gnbv.learning_rate) == pytest.approx(0.065)
    assert float(params.scnbvp.motion_lambda) == pytest.approx(1.0)
    # Shared defaults travel with the registration (SPEC §4, §6).
    assert float(catalog.preset("quick", planner="gnbv").params.semantic_kappa) == 1.0
    assert float(catalog.preset("quick", planner="gnbv").params.fruit_update_gain) == 1.0
    assert float(catalog.preset("quick", planner="scnbvp").params.semantic_kappa) == pytest.approx(
        0.9
    )
    assert float(catalog.preset("quick").params.fruit_update_gain) == pytest.approx(0.7)
    moved = params.replace_dotted({"gsnbv.ring_radius": 0.3, "near": 0.04})
    assert float(moved.gsnbv.ring_radius) == pytest.approx(0.3)
    assert float(moved.near) == pytest.approx(0.04)
    assert float(params.gsnbv.ring_radius) == pytest.approx(0.21)  # frozen: a copy changed
    with pytest.raises(ValueError, match="ring_radius: a planner's knob; use gsnbv.ring_radius"):
        params.replace(ring_radius=0.3)
    with pytest.raises(ValueError, match="gsnbv.ring_radius must be in"):
        config.check_params(params.replace_dotted({"gsnbv.ring_radius": 9.0}))
    with pytest.raises(ValueError, match="gnbv.clamp_z must be in"):
        config.check_params(params.replace_dotted({"gnbv.clamp_z": [-0.1, 3.0]}))
    # A planner-owned static field declares its owner.
    names = catalog.static_field_names()
    assert "scnbvp.pool" in names and "scnbvp_pool" not in names
    assert catalog.static_renamed()["scnbvp_pool"] == "scnbvp.pool"
    assert "image_size" in catalog.static_field_names()


# ----------------------------------------------------------------------------- GS-NBV


@pytest.fixture(scope="module")
def gsnbv_setup(paper_scenes):
    cfg = catalog.preset("quick", planner="gsnbv", **TEST_STATIC)
    loaded = paper_scenes[1]
    ctx = trial.make_context(cfg.static, loaded.scene)
    state = jax.jit(lambda k, s, p: trial.reset(k, ctx, s, p))(
        jax.random.key(0), loaded.scene, cfg.params
    )
    return cfg, ctx, state, trial.observation(state, loaded.scene)


def test_rear_arc_is_never_usable(gsnbv_setup):
    cfg, ctx, state, obs = gsnbv_setup
    ring = jax.jit(lambda o, p: gsnbv.ring_samples(ctx.plan, o, p))(obs, cfg.params)
    n = gsnbv.own(cfg.static).ring_points
    theta = np.arange(n) * 360.0 / n
    theta_base = np.degrees(
        float(base.arm_azimuth(obs.fruit.position, obs.fruit.axis, obs.scene.arm_base))
    )
    rel = (theta - theta_base + 180.0) % 360.0 - 180.0
    rear = np.abs(rel) < float(cfg.params.gsnbv.rear_arc_deg) / 2
    assert rear.sum() > 100
    assert not np.any(np.asarray(ring.usable)[rear])
    assert int(ring.count) > 4
    # Usable points come first in arc order, which starts at p_b1 = theta_base + rear/2.
    order = np.asarray(ring.order)[: int(ring.count)]
    key = (theta[order] - (theta_base + float(cfg.params.gsnbv.rear_arc_deg) / 2)) % 360.0
    assert np.all(np.diff(key) > 0)


def test_obstacle_arcs_follow_the_fruit_estimate():
    axis = jnp.array([0.0, 0.0, 1.0])
    pairs = jnp.zeros((3, 2, 3)).at[0].set(jnp.array([[0.1, 0.1, 0.5], [-0.1, 0.1, 0.5]]))
    buffer = type("B", (), {})()
    buffer.pairs, buffer.valid = pairs, jnp.array([True, False, False])
    theta = jnp.radians(jnp.arange(0.0, 360.0, 1.0))
    at_origin = np.asarray(gsnbv.excluded_by_obstacles(theta, jnp.zeros(3), axis, buffer))
    # Seen from the origin the pair spans azimuths 45..135 deg (the minor arc).
    assert at_origin[46:135].all() and not at_origin[:44].any() and not at_origin[137:].any()
    moved = np.asarray(gsnbv.excluded_by_obstacles(theta, jnp.array([0.0, 0.2, 0.5]), axis, buffer))
    # From (0, 0.2) the same points lie at 315 and 225 deg: the arc re-projects.
    assert moved[226:315].all() and not moved[:224].any() and not moved[317:].any()


def test_similar_candidates_are_dropped_and_queue_refreshes(gsnbv_setup):
    cfg, ctx, state, obs = gsnbv_setup
    plan = jax.jit(ctx.planner.plan)
    result, st1 = plan(jax.random.key(0), state.planner_state, obs, state.voxel_map, cfg.params)
    status = np.asarray(result.info.status)
    positions = np.asarray(result.info.positions)
    sampled = status != base.CAND_EMPTY
    # Candidates within 0.1 m of the current camera are dropped as similar.
    near_camera = np.linalg.norm(positions - np.asarray(obs.pose.position), axis=1) < 0.1
    assert np.all(status[sampled & near_camera] == base.CAND_SIMILAR)
    assert np.any(status == base.CAND_CHOSEN)
    # A second plan from the moved camera: queued gains are kept, utilities refreshed.
    queued_before = np.asarray(st1.queue.valid)
    gains_before = np.asarray(st1.queue.gain)
    obs2 = obs._replace(pose=result.pose, q=result.q)
    _, st2 = plan(jax.random.key(1), st1, obs2, state.voxel_map, cfg.params)
    still = queued_before & np.asarray(st2.queue.valid)
    np.testing.assert_array_equal(np.asarray(st2.queue.gain)[still], gains_before[still])
    # Every new sample of the second call is far from every earlier sampled viewpoint.
    hist = np.asarray(st1.history)[np.asarray(st1.history_valid)]
    res2, _ = plan(jax.random.key(1), st1, obs2, state.voxel_map, cfg.params)
    new = np.asarray(res2.info.status) == base.CAND_QUEUED
    for p in np.asarray(res2.info.positions)[new]:
        assert np.min(np.linalg.norm(hist - p, axis=1)) >= float(
            cfg.params.gsnbv.dissimilarity_radius
        )


def test_sample_indices_are_equidistant_and_clipped():
    idx = np.asarray(gsnbv.sample_indices(jnp.asarray(101), 4, 0.0))
    np.testing.assert_array_equal(idx, [0, 33, 66, 100])
    np.testing.assert_array_equal(
        np.asarray(gsnbv.sample_indices(jnp.asarray(101), 4, 0.5)), [16, 50, 83, 100]
    )


def test_active_samples_space_like_a_smaller_capacity():
    # n as a traced count under a larger static capacity: its active slots are exactly
    # the smaller capacity's samples (the same floor((i + offset)(N - 1)/(n - 1))).
    for count in (2, 7, 101, 229):
        for offset in (0.0, 0.5, 0.25, 0.75, 0.125):
            for n in (2, 3, 4, 7):
                small = np.asarray(gsnbv.sample_indices(jnp.asarray(count), n, offset))
                big = np.asarray(
                    gsnbv.sample_indices(jnp.asarray(count), 9, offset, jnp.asarray(n))
                )
                np.testing.assert_array_equal(big[:n], small)
    n_of = lambda v: int(  # noqa: E731
        gsnbv.active_samples(
            9, catalog.default_params().replace_dotted({"gsnbv.active_samples": v})
        )
    )
    assert [n_of(v) for v in (0.0, 2.0, 4.4, 9.0, 12.0)] == [9, 2, 4, 9, 9]


def test_inactive_sample_slots_never_become_candidates(gsnbv_setup):
    cfg, ctx, state, obs = gsnbv_setup  # capacity n = 4
    plan = jax.jit(ctx.planner.plan)
    full, _ = plan(jax.random.key(0), state.planner_state, obs, state.voxel_map, cfg.params)
    two, _ = plan(
        jax.random.key(0),
        state.planner_state,
        obs,
        state.voxel_map,
        cfg.params.replace_dotted({"gsnbv.active_samples": 2.0}),
    )
    status = np.asarray(two.info.status).reshape(-1, 4)  # (tries, n)
    ran = np.any(status != base.CAND_EMPTY, axis=1)
    assert ran[0]
    # Slots 2 and 3 of every sampling that ran are dropped as never sampled.
    assert np.all(status[ran][:, 2:] == base.CAND_UNREACHABLE)
    # The two active samples sit at the arc's two ends, as n = 2 puts them; n = 4's
    # first and last samples are the same two ring points.
    first = np.asarray(two.info.positions)[:2]
    np.testing.assert_allclose(first, np.asarray(full.info.positions)[[0, 3]], atol=1e-6)


# ----------------------------------------------------------------------------- baselines


def test_rrt_nodes_stay_out_of_the_canopy(paper_scenes):
    cfg = catalog.preset("quick", planner="scnbvp", **TEST_STATIC)
    scene = paper_scenes[1].scene
    ctx = trial.make_context(cfg.static, scene)
    rrt = jax.jit(
        lambda k, s, g: scnbvp.rrt_toward(
            k, s, g, scene.canopy_min, scene.canopy_max, scene.fruit_position, ctx.plan, cfg.params
        )
    )
    start = jnp.array([0.01, -0.10, 0.575])
    for seed in range(20):
        goal = jnp.array([0.2, -0.36, 0.56])
        _, nodes, count = rrt(jax.random.key(seed), start, goal)
        nodes = np.asarray(nodes)[: int(count)]
        inside = np.all(
            (nodes >= np.asarray(scene.canopy_min)) & (nodes <= np.asarray(scene.canopy_max)),
            axis=1,
        )
        assert not inside.any()


def test_gnbv_clamps_hold(paper_scenes):
    params = catalog.default_params()
    fruit = jnp.array([0.01, -0.36, 0.559])
    rng = np.random.default_rng(0)
    for p in rng.uniform(-1.0, 1.0, (50, 3)):
        c = np.asarray(gnbv.clamp_position(jnp.asarray(p, jnp.float32), fruit, -0.10, params))
        assert abs(c[0] - 0.01) <= 0.26 + 1e-6
        assert -0.36 - 0.148 - 1e-6 <= c[1] <= -0.10 + 1e-6
        assert 0.559 - 0.11 - 1e-6 <= c[2] <= 0.559 + 0.21 + 1e-6
        t = np.asarray(gnbv.clamp_target(jnp.asarray(p, jnp.float32), fruit, params))
        assert np.all(np.abs(t - np.asarray(fruit)) <= np.array([0.03, 0.03, 0.045]) + 1e-6)


@pytest.fixture(scope="module")
def gnbv_trial(paper_scenes):
    """One 3-iteration GNBV trial on the quick preset, paper scene Group 1 (seed 0)."""
    cfg = catalog.preset("quick", planner="gnbv", **TEST_STATIC, max_iterations=3)
    loaded = paper_scenes[1]
    ctx = trial.make_context(cfg.static, loaded.scene)
    run = jax.jit(lambda k, s, p: trial.run_trial(k, ctx, s, p))
    result, log = run(jax.random.key(0), loaded.scene, cfg.params)
    return cfg, jax.tree.map(np.asarray, result), jax.tree.map(np.asarray, log)


def test_gnbv_first_move_takes_effect(gnbv_trial):
    # The first AdamW step moves p by about the learning rate (6.5 cm) on every axis
    # the clamps leave free. Its target lies past a wrist singularity of the initial
    # configuration: with the 8 default IK restarts it was never reached, the camera
    # stayed and view 1 repeated view 0 in every trial (issue 16).
    cfg, _, log = gnbv_trial
    assert log.taken[1] and log.moved[1]
    step = log.position[1] - log.position[0]
    lr = float(cfg.params.gnbv.learning_rate)
    assert np.linalg.norm(step) > lr
    assert np.all(np.abs(step) <= lr + 2e-3)  # one Adam step: at most lr per axis (+ IK's 1 mm)
    assert not np.allclose(log.quat[1], log.quat[0], atol=1e-3)


def test_gnbv_trial_poses_stay_in_clamps(gnbv_trial):
    cfg, _, log = gnbv_trial
    taken = log.taken
    first = log.fruit_position[0]  # GNBV: the first estimate (no smoothing)
    y_start = log.position[0][1]
    params = cfg.params
    cx, cy = float(params.gnbv.clamp_x), float(params.gnbv.clamp_y_back)
    z_lo, z_hi = (float(v) for v in params.gnbv.clamp_z)
    # The achieved camera is FK of an IK solution for a clamped target: within IK's 1 mm.
    tol = 2e-3
    views = log.position[taken][1:]
    assert len(views) >= 1
    for p in views:
        assert abs(p[0] - first[0]) <= cx + tol
        assert first[1] - cy - tol <= p[1] <= y_start + tol
        assert first[2] + z_lo - tol <= p[2] <= first[2] + z_hi + tol


def test_gnbv_trial_counts_iterations(gnbv_trial):
    cfg, result, log = gnbv_trial
    n_taken = int(log.taken.sum())
    assert log.taken[:n_taken].all() and not log.taken[n_taken:].any()
    pickable = log.s_pick[:n_taken] > float(cfg.params.pick_threshold)
    # Views are taken until the first pickable one or the iteration budget: the
    # iteration count is the number of planner calls, one per view after the first.
    assert int(result.iterations) == n_taken - 1
    if bool(result.success):
        assert pickable[-1] and not pickable[:-1].any()
        assert int(result.failure) == base.OK
    else:
        assert not pickable.any()
        assert n_taken - 1 == cfg.static.max_iterations
        assert int(result.failure) in (base.MAX_ITERATIONS, base.IK_FAILED)
