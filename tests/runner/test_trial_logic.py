"""The trial loop's bookkeeping (Alg. 1, SPEC §5 and §8) on scripted observations.

A stub planner moves the camera 1 m along +x per call (so a pose tells which view it
is) and can answer "no candidate", "IK failed" or "stayed" at a chosen call; a stub sense
returns a perception whose s_pick follows a script per view; rendering, the map
update and the arm are stubbed out. Then: success = a pickable view (s_pick > 0.9)
within max_iterations; iterations = planner calls before the pickable view (0 when
the initial view is pickable); a trial ends without a new view on "no candidate"; on
"stayed" it senses again where it stands and goes on.
"""

from __future__ import annotations

import types

import jax
import jax.numpy as jnp
import numpy as np
import pytest

from gsnbv_jax import config, trial
from gsnbv_jax.mapping.traversal import grid_spec
from gsnbv_jax.perception import scores
from gsnbv_jax.perception.sense import SensedView
from gsnbv_jax.planners import base, catalog
from gsnbv_jax.sim.arm import IKResult
from gsnbv_jax.types import Pose

SIZE = 4  # image side of the stub perceptions (nothing reads their masks)
STEP = np.array([1.0, 0.0, 0.0], np.float32)


def scripted_perception(s_pick, params) -> scores.Perception:
    s_pick = jnp.asarray(s_pick, jnp.float32)
    mask = jnp.zeros((SIZE, SIZE), bool)
    return scores.Perception(
        s_dis=jnp.float32(1.0),
        s_occ=1.0 - s_pick,
        unoccluded=s_pick,
        s_pick=s_pick,
        pickable=s_pick > params.pick_threshold,
        d_fmin=jnp.float32(0.3),
        fruit_visible=jnp.asarray(True),
        fruit_position_new=jnp.asarray([0.01, -0.36, 0.559], jnp.float32),
        fruit_axis_new=jnp.asarray([0.0, 0.0, 1.0], jnp.float32),
        fruit_valid=jnp.asarray(True),
        fruit_point_count=jnp.int32(100),
        obstacle_pair=jnp.zeros((2, 3), jnp.float32),
        obstacle_valid=jnp.asarray(False),
        mask_open=mask,
        contour=mask,
        ring=mask,
        ring_outside_count=jnp.int32(0),
    )


def stub_planner(failure_at: dict[int, int]) -> base.Planner:
    """Call k (1-based) moves the camera by STEP, or fails as ``failure_at[k]`` says."""
    codes = np.zeros(64, np.int32)
    for call, code in failure_at.items():
        codes[call] = code

    def init(key, obs, params):
        return jnp.int32(0)

    def plan(key, calls, obs, vmap_, params):
        calls = calls + 1
        failure = jnp.asarray(codes)[calls]
        moves = failure == base.OK
        result = base.PlanResult(
            pose=Pose(
                jnp.where(moves, obs.pose.position + STEP, obs.pose.position), obs.pose.rotation
            ),
            q=obs.q,
            moved=moves,
            failure=failure,
            info=base.empty_info(1),
        )
        return result, calls

    return base.Planner(init=init, plan=plan, candidate_capacity=1)


@pytest.fixture()
def scripted(monkeypatch, paper_scenes):
    """run(script, max_iterations, failure_at) -> (TrialResult, ViewLog, calls) as numpy."""
    scene = paper_scenes[1].scene
    start = np.asarray(scene.initial_pose.position)
    params = catalog.default_params()

    def fake_ik(arm, position, axis, q_seed, static, params, scene=None):
        return IKResult(jnp.zeros(6), Pose(position, jnp.eye(3)), jnp.asarray(True), 0.0, 0.0)

    monkeypatch.setattr(trial, "solve_ik", fake_ik)  # where the trial looks it up
    monkeypatch.setattr(trial, "_map_update", lambda ctx, grid, vmap_, *a: vmap_)

    def run(script, max_iterations, failure_at=None, truth=None):
        table = jnp.asarray(script, jnp.float32)
        true_table = jnp.asarray(script if truth is None else truth, jnp.float32)

        def sense_view(key, static, detector, scene, pose, params):
            view = jnp.round(jnp.linalg.norm(pose.position - start)).astype(jnp.int32)
            seen = scripted_perception(table[view], params)
            truly = scripted_perception(true_table[view], params)  # the view scored truly
            return SensedView(None, None, seen, truly, jnp.zeros((SIZE, SIZE), jnp.int32))

        monkeypatch.setattr(trial, "sense_view", sense_view)
        monkeypatch.setattr(trial, "visible_fraction", lambda *a: jnp.float32(0.5))
        static = config.StaticConfig(max_iterations=max_iterations)
        grid = grid_spec(np.asarray(scene.map_min), np.asarray(scene.map_max), 0.05)
        ctx = trial.TrialContext(
            plan=base.PlanContext(static=static, grid=grid, arm=types.SimpleNamespace(home=None)),
            planner=stub_planner(failure_at or {}),
            detector=None,
        )

        @jax.jit
        def go(key):
            state = trial.reset(key, ctx, scene, params)
            state = jax.lax.while_loop(
                lambda s: ~s.done, lambda s: trial.step(ctx, scene, params, s), state
            )
            return trial.result_of(state, scene, params), state.log, state.planner_state

        result, log, calls = go(jax.random.key(0))
        return jax.tree.map(np.asarray, result), jax.tree.map(np.asarray, log), int(calls)

    return run


def test_initial_view_pickable_is_zero_iterations(scripted):
    result, log, calls = scripted([0.95, 0.1, 0.1, 0.1], max_iterations=3)
    assert bool(result.success) and int(result.iterations) == 0
    assert int(result.failure) == base.OK and calls == 0
    np.testing.assert_array_equal(log.taken, [True, False, False, False])


def test_iterations_are_planner_calls_before_the_pickable_view(scripted):
    script = [0.5, 0.6, 0.7, 0.95, 0.99, 0.99]
    result, log, calls = scripted(script, max_iterations=5)
    assert bool(result.success) and int(result.failure) == base.OK
    assert int(result.iterations) == 3 == calls  # views 1, 2, 3 each follow one call
    np.testing.assert_array_equal(log.taken, [True] * 4 + [False] * 2)
    np.testing.assert_allclose(log.s_pick[:4], script[:4], rtol=1e-6)
    np.testing.assert_array_equal(log.moved[:4], [False, True, True, True])
    # View k is where the k-th call moved the camera.
    np.testing.assert_allclose(log.position[3] - log.position[0], 3 * STEP, atol=1e-6)
    assert float(result.final_unoccluded) == pytest.approx(0.95)


def test_pickable_at_the_last_allowed_view_succeeds(scripted):
    result, log, calls = scripted([0.1, 0.2, 0.3, 0.95], max_iterations=3)
    assert bool(result.success) and int(result.iterations) == 3 == calls
    assert log.taken.all()


def test_never_pickable_fails_after_max_iterations(scripted):
    result, log, calls = scripted([0.1] * 5 + [0.99], max_iterations=4)
    assert not bool(result.success)
    assert int(result.failure) == base.MAX_ITERATIONS
    assert base.FAILURE_NAMES[int(result.failure)] == "max_iterations"
    assert int(result.iterations) == 4 == calls
    assert log.taken.shape == (5,) and log.taken.all()  # V = max_iterations + 1 slots


def test_zero_iterations_budget_takes_only_the_initial_view(scripted):
    result, log, calls = scripted([0.1], max_iterations=0)
    assert not bool(result.success) and calls == 0
    assert int(result.iterations) == 0 and log.taken.tolist() == [True]


def test_no_candidate_ends_the_trial_without_a_new_view(scripted):
    script = [0.1, 0.2, 0.99, 0.99, 0.99]
    result, log, calls = scripted(script, max_iterations=4, failure_at={2: base.NO_CANDIDATE})
    assert not bool(result.success)
    assert base.FAILURE_NAMES[int(result.failure)] == "no_candidate"
    # The trial ends where it stood before the failing call (its state, the planner's
    # included, is the one after call 1): no view, no further call.
    assert calls == 1
    np.testing.assert_array_equal(log.taken, [True, True, False, False, False])
    assert int(result.iterations) == 1  # views taken after the initial one
    assert float(result.final_unoccluded) == pytest.approx(0.2)  # the last real view


def test_failed_ik_keeps_the_camera_and_counts_the_iteration(scripted):
    # Call 1 fails IK: view 1 repeats view 0's pose (and s_pick); call 2 moves on.
    script = [0.1, 0.95, 0.2, 0.3]
    result, log, calls = scripted(script, max_iterations=3, failure_at={1: base.IK_FAILED})
    np.testing.assert_array_equal(log.moved[:3], [False, False, True])
    np.testing.assert_allclose(log.position[1], log.position[0])
    assert bool(result.success) and int(result.iterations) == 2 == calls
    # Failing IK at the budget's last call reads as the failure reason "ik".
    result, log, _ = scripted([0.1] * 4, max_iterations=3, failure_at={3: base.IK_FAILED})
    assert not bool(result.success) and int(result.failure) == base.IK_FAILED
    assert base.FAILURE_NAMES[int(result.failure)] == "ik" and log.taken.all()
    # ... but an earlier failed IK does not.
    result, _, _ = scripted([0.1] * 4, max_iterations=3, failure_at={1: base.IK_FAILED})
    assert int(result.failure) == base.MAX_ITERATIONS


def test_a_stay_keeps_the_pose_takes_a_new_view_and_the_trial_goes_on(scripted):
    # GS-NBV's empty queue (SPEC §5): calls 2 and 4 choose nothing. The camera stays,
    # senses again at the same pose, and the trial runs to its budget; a stay at the last
    # call is not an IK failure.
    script = [0.1, 0.2, 0.3, 0.99]
    stays = {2: base.STAYED, 4: base.STAYED}
    result, log, calls = scripted(script, max_iterations=4, failure_at=stays)
    assert calls == 4 and log.taken.all()
    np.testing.assert_array_equal(log.moved, [False, True, False, True, False])
    np.testing.assert_allclose(log.position[2], log.position[1])
    np.testing.assert_allclose(log.position[4], log.position[3])
    np.testing.assert_allclose(log.position[4] - log.position[0], 2 * STEP, atol=1e-6)
    np.testing.assert_allclose(log.s_pick, [0.1, 0.2, 0.2, 0.3, 0.3], rtol=1e-6)
    assert not bool(result.success) and int(result.iterations) == 4
    assert base.FAILURE_NAMES[int(result.failure)] == "max_iterations"


def test_a_believed_stop_on_a_view_not_truly_pickable_is_false_pickable(scripted):
    # The planner believes view 2 pickable (0.95); scored truly it is 0.7.
    result, log, _ = scripted([0.2, 0.5, 0.95, 0.99], 5, truth=[0.2, 0.5, 0.7, 0.99])
    assert bool(result.believed_success) and not bool(result.success)
    assert base.FAILURE_NAMES[int(result.failure)] == "false_pickable"
    assert int(result.iterations) == 2 and int(result.first_true_pickable) == -1
    np.testing.assert_allclose(float(result.best_true_s_pick), 0.7)
    np.testing.assert_allclose(log.true_s_pick[:3], [0.2, 0.5, 0.7])


def test_true_success_and_the_first_truly_pickable_view(scripted):
    # View 1 is truly pickable but the planner's noisy score misses it; it stops at view 3.
    result, _, _ = scripted([0.2, 0.85, 0.6, 0.95], 5, truth=[0.2, 0.93, 0.5, 0.96])
    assert bool(result.success) and bool(result.believed_success)
    assert int(result.failure) == base.OK and int(result.iterations) == 3
    assert int(result.first_true_pickable) == 1
    np.testing.assert_allclose(float(result.best_true_s_pick), 0.96)
