"""Planners are blind to the truth (SPEC §3, "No detection yet"; issue 27).

The scene's true fruit pose (``Scene.fruit_position``, ``fruit_axis``) is read only by the
metrics, the oracle and scene statistics. A trial is run three times on one scene in one
compiled program: with the truth as it is, replaced by NaN, and moved by 10 cm; every
camera pose, joint configuration and view taken must be bit-identical. (One call per
truth, not one vmapped batch: XLA may vectorise a batch's rows unevenly, which moves a
float by an ulp between rows without any leak.) The scene's initial camera is
turned away from the fruit so that the first view sees no fruit: the trial then runs on
the no-detection prior, the place where a leak sat before (the prior lay on the true
line of sight). A control run with that leak put back (the prior read from the truth)
shows that the check does see one.
"""

from __future__ import annotations

import dataclasses

import jax
import jax.numpy as jnp
import numpy as np
import pytest

from gsnbv_jax import geometry, trial
from gsnbv_jax.planners import catalog
from gsnbv_jax.types import Pose

TURN_DEG = 50.0  # past the 34.7 deg half field of view: the fruit is out of the first view
MAX_ITERATIONS = 3
SEED = 3


def turned_away(scene):
    """The scene with its initial camera yawed TURN_DEG about world z (same position)."""
    c, s = np.cos(np.radians(TURN_DEG)), np.sin(np.radians(TURN_DEG))
    yaw = jnp.asarray([[c, -s, 0.0], [s, c, 0.0], [0.0, 0.0, 1.0]], jnp.float32)
    pose = scene.initial_pose
    return dataclasses.replace(scene, initial_pose=Pose(pose.position, yaw @ pose.rotation))


def with_truth(scene, position, axis):
    return dataclasses.replace(
        scene,
        fruit_position=jnp.asarray(position, jnp.float32),
        fruit_axis=jnp.asarray(axis, jnp.float32),
    )


def three_truths(scene):
    """The scene, its truth NaN, and its truth moved 10 cm and tilted."""
    moved_axis = geometry.normalize(jnp.asarray([0.3, 0.0, 1.0], jnp.float32))
    return [
        scene,
        with_truth(scene, jnp.full(3, jnp.nan), jnp.full(3, jnp.nan)),
        with_truth(scene, scene.fruit_position + jnp.asarray([0.1, 0.0, 0.0]), moved_axis),
    ]


def run_three(scene, planner: str, sensor: str, **static):
    cfg = catalog.preset(
        "quick",
        planner,
        max_iterations=MAX_ITERATIONS,
        sensor=sensor,
        detector=sensor,
        **{"gnbv.ray_stride": 4},
        **static,
    )
    ctx = trial.make_context(cfg.static, scene)
    key = trial.trial_key(SEED, 0)
    run = jax.jit(lambda s: trial.run_trial(key, ctx, s, cfg.params))
    runs = [jax.tree.map(np.asarray, run(s)) for s in three_truths(scene)]
    result, log = jax.tree.map(lambda *rows: np.stack(rows), *runs)
    return result, log


def path_of(log, i: int) -> dict[str, np.ndarray]:
    return {
        "taken": log.taken[i],
        "position": log.position[i],
        "quat": log.quat[i],
        "q": log.q[i],
        "s_pick": log.s_pick[i],
    }


def assert_same_paths(log) -> None:
    first = path_of(log, 0)
    for i in (1, 2):
        for name, value in path_of(log, i).items():
            np.testing.assert_array_equal(value, first[name], err_msg=f"{name}, truth {i}")


# Every planner with each sensor; the CI line runs one case and the leak control (about
# 40 s each from a cold cache on 2 cores), the rest are `slow`.
CASES = [
    ("gsnbv", "realistic"),
    pytest.param("scnbvp", "ideal", marks=pytest.mark.slow),
    pytest.param("gnbv", "realistic", marks=pytest.mark.slow),
    pytest.param("gsnbv", "ideal", marks=pytest.mark.slow),
    pytest.param("scnbvp", "realistic", marks=pytest.mark.slow),
    pytest.param("gnbv", "ideal", marks=pytest.mark.slow),
]


@pytest.mark.parametrize(("planner", "sensor"), CASES)
def test_camera_paths_do_not_read_the_truth(paper_scenes, planner, sensor):
    scene = turned_away(paper_scenes[1].scene)
    result, log = run_three(scene, planner, sensor)
    # The first view found no fruit, so the trial ran on the prior (else this checks little).
    assert (result.view0_state != trial.VIEW0_DETECTED).all()
    assert log.taken[0].sum() >= 2, "the planner should have moved at least once"
    assert_same_paths(log)


def test_the_check_sees_a_leak(paper_scenes, monkeypatch):
    """The leak hard-v1 had, put back: the no-detection prior read from the true fruit.
    The same check must fail."""
    honest_reset = trial.reset

    def leaky_reset(key, ctx, scene, params):
        monkeypatch.setattr(trial, "no_detection_prior", lambda *_: scene.fruit_position)
        return honest_reset(key, ctx, scene, params)

    monkeypatch.setattr(trial, "reset", leaky_reset)
    result, log = run_three(turned_away(paper_scenes[1].scene), "scnbvp", "ideal")
    assert (result.view0_state != trial.VIEW0_DETECTED).all()
    with pytest.raises(AssertionError):
        assert_same_paths(log)
